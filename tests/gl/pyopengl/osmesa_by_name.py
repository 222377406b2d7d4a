"""PyOpenGL with PYOPENGL_PLATFORM=osmesa loads libOSMesa by name. With Candela's library
directory first on LD_LIBRARY_PATH it must get Candela (issue 6, packaging), and draw with it.

Run by ctest (tests/gl/CMakeLists.txt) with that environment; exits non-zero on any mismatch.
"""
import os
import sys

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
from OpenGL import GL, arrays, osmesa  # noqa: E402  (the platform must be set first)

W, H = 16, 12
ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
if not ctx:
    sys.exit("OSMesaCreateContextExt failed")
buf = arrays.GLubyteArray.zeros((H, W, 4))
if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, W, H):
    sys.exit("OSMesaMakeCurrent failed")

vendor = GL.glGetString(GL.GL_VENDOR)
if vendor != b"Candela":
    sys.exit(f"GL_VENDOR is {vendor!r}: PyOpenGL did not load Candela's libOSMesa")

# A lit triangle over a clear colour: light 0 (white diffuse, direction +z) on the default
# material (diffuse 0.8, ambient 0.2 under scene ambient 0.2): 0.8 + 0.04 = 0.84 -> 214.
GL.glClearColor(0.1, 0.2, 0.3, 1.0)
GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
GL.glEnable(GL.GL_LIGHTING)
GL.glEnable(GL.GL_LIGHT0)
GL.glBegin(GL.GL_TRIANGLES)
GL.glNormal3f(0, 0, 1)
GL.glVertex2f(-1, -1)
GL.glVertex2f(1, -1)
GL.glVertex2f(0, 1)
GL.glEnd()
GL.glFinish()

pixels = bytes(GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE))
centre = pixels[(6 * W + 8) * 4:(6 * W + 8) * 4 + 4]
corner = pixels[(11 * W + 0) * 4:(11 * W + 0) * 4 + 4]  # top left: outside the triangle
if centre != bytes([214, 214, 214, 255]):
    sys.exit(f"lit centre pixel {list(centre)}, expected [214, 214, 214, 255]")
if corner != bytes([26, 51, 77, 255]):
    sys.exit(f"clear-colour corner pixel {list(corner)}, expected [26, 51, 77, 255]")
if GL.glGetError() != GL.GL_NO_ERROR:
    sys.exit("a GL error is pending")
osmesa.OSMesaDestroyContext(ctx)
print("PyOpenGL drew through", vendor.decode())
