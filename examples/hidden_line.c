/* hidden_line: the classic hidden-line drawing with polygon offset. A wavy height field is drawn
 * twice per half of the image. Left half: the surface filled in the background colour with
 * GL_POLYGON_OFFSET_FILL (factor 1, units 1) pushing it back, then its edges as lines on top, so
 * only the visible edges show. Right half: the filled surface shaded by height, then the edges
 * in GL_POLYGON_MODE LINE pulled forward with GL_POLYGON_OFFSET_LINE (-1, -1). Without the
 * offset the lines would stitch through the surface (z-fighting). */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "gl_check.h"
#include "png_out.h"

enum { WIDTH = 320, HEIGHT = 200, N = 14 };

static float height_at(int i, int j) {
    const float x = (float)i / N * 6.0f - 3.0f, z = (float)j / N * 6.0f - 3.0f;
    return 0.6f * sinf(1.3f * x) * cosf(0.9f * z) + 0.15f * x;
}

static void surface(int shaded) {
    for (int j = 0; j < N; ++j) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= N; ++i) {
            for (int k = 1; k >= 0; --k) {
                const float y = height_at(i, j + k);
                if (shaded) glColor3f(0.35f + 0.3f * y, 0.5f, 0.75f - 0.3f * y);
                glVertex3f((float)i / N * 6.0f - 3.0f, y, (float)(j + k) / N * 6.0f - 3.0f);
            }
        }
        glEnd();
    }
}

static void view(int x) {
    glViewport(x, 0, WIDTH / 2, HEIGHT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)(WIDTH / 2) / HEIGHT, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(5.5, 4.5, 6.5, 0.0, -0.3, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char** argv) {
    const char* out = png_out_path(argc, argv, "hidden_line.png");
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char* buffer = malloc((size_t)WIDTH * HEIGHT * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "hidden_line: could not create an RGBA OSMesa context\n");
        return 1;
    }
    glClearColor(0.95f, 0.95f, 0.9f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    /* Left: hidden-line removal, the fill in the background colour pushed back. */
    view(0);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    glColor3f(0.95f, 0.95f, 0.9f);
    surface(0);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(0.1f, 0.1f, 0.3f);
    surface(0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* Right: shaded surface, its outline pulled forward. */
    view(WIDTH / 2);
    surface(1);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(0.05f, 0.05f, 0.05f);
    surface(0);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    glFinish();
    const int errors = gl_check_errors("hidden_line");
    const int written = png_out_write_rgba(out, buffer, WIDTH, HEIGHT);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return errors == 0 && written ? 0 : 1;
}
