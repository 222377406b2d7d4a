/* gl_workloads: whole-program GL 1.x timing. The same source is built against Mesa's libOSMesa
 * (gl_workloads_mesa) and against Candela's candela-gl (gl_workloads_candela); bench/gl/run.sh
 * runs both, Mesa under llvmpipe and softpipe, at the same thread count, and prints one table.
 *
 *   gl_workloads [--size N] [--seconds S] [WORKLOAD ...]   (GL_WORKLOADS_DUMP=DIR: frames as PPM)
 *
 * Each workload draws frames into an RGBA8 + 24-bit depth OSMesa buffer until S seconds have
 * passed (at least 3 frames after one warm-up frame) and prints one line:
 *   <workload> <frames> <ms per frame> <checksum> <fragments a frame writes>
 * (the last from one more, untimed frame under a GL_SAMPLES_PASSED query).
 * The checksum (a sum over the last frame) shows that both libraries drew something alike; it is
 * not compared, since the images differ by rounding. */
#define _POSIX_C_SOURCE 199309L
#define GL_GLEXT_PROTOTYPES 1 /* GL 1.5 occlusion queries */
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct {
    const char* name;
    const char* what;
    void (*setup)(int size);
    void (*frame)(int size);
    int fixed_size; /* the buffer's size whatever --size says (0: --size) */
} Workload;

static double now_seconds(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void perspective(double fovy_degrees, double aspect, double near, double far) {
    const double top = near * tan(fovy_degrees * 3.14159265358979323846 / 360.0);
    glFrustum(-top * aspect, top * aspect, -top, top, near, far);
}

/* The viewport over the whole buffer, a projection, and an identity modelview. */
static void begin_view(int size, int orthographic) {
    glViewport(0, 0, size, size);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (orthographic)
        glOrtho(-1, 1, -1, 1, -1, 1);
    else
        perspective(60.0, 1.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* --- lit_spheres: vertex-bound lighting, 2 lights, smooth shading ----------------------------- */

enum { SPHERE_SLICES = 32, SPHERE_STACKS = 24, SPHERE_GRID = 6 };
static GLuint sphere_list;

static void emit_sphere(float radius) {
    const float pi = 3.14159265f;
    for (int j = 0; j < SPHERE_STACKS; ++j) {
        const float t0 = pi * ((float)j / SPHERE_STACKS - 0.5f);
        const float t1 = pi * ((float)(j + 1) / SPHERE_STACKS - 0.5f);
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= SPHERE_SLICES; ++i) {
            const float p = 2.0f * pi * (float)i / SPHERE_SLICES;
            const float n1[3] = {cosf(t1) * cosf(p), cosf(t1) * sinf(p), sinf(t1)};
            const float n0[3] = {cosf(t0) * cosf(p), cosf(t0) * sinf(p), sinf(t0)};
            glNormal3fv(n1);
            glVertex3f(radius * n1[0], radius * n1[1], radius * n1[2]);
            glNormal3fv(n0);
            glVertex3f(radius * n0[0], radius * n0[1], radius * n0[2]);
        }
        glEnd();
    }
}

static void lit_spheres_setup(int size) {
    begin_view(size, 0);
    const float dir[4] = {0.4f, 0.6f, 1.0f, 0.0f};
    const float pos[4] = {-3.0f, 2.0f, -4.0f, 1.0f};
    const float warm[4] = {1.0f, 0.8f, 0.6f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT1, GL_POSITION, pos);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT1, GL_SPECULAR, warm);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    const float spec[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    sphere_list = glGenLists(1);
    glNewList(sphere_list, GL_COMPILE);
    emit_sphere(0.45f);
    glEndList();
}

static void lit_spheres_frame(int size) {
    (void)size;
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int y = 0; y < SPHERE_GRID; ++y)
        for (int x = 0; x < SPHERE_GRID; ++x) {
            glColor3f(0.2f + 0.13f * (float)x, 0.3f + 0.1f * (float)y, 0.6f);
            glPushMatrix();
            glTranslatef(-2.5f + (float)x, -2.5f + (float)y, -8.0f);
            glCallList(sphere_list);
            glPopMatrix();
        }
}

/* --- fill: eight overlapping full-screen Gouraud quads with depth test, the first in front ---- */

static void fill_setup(int size) {
    begin_view(size, 1);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
}

static void fill_frame(int size) {
    (void)size;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int layer = 0; layer < 8; ++layer) {
        /* glOrtho's depth grows as eye z falls: each layer lies behind the one before, so the
         * first is written and the other seven fail LEQUAL (an occlusion query counts 512^2). */
        const float z = 0.9f - 0.2f * (float)layer;
        glBegin(GL_QUADS);
        glColor3f(0.1f * (float)layer, 0.2f, 0.9f);
        glVertex3f(-1, -1, z);
        glColor3f(0.9f, 0.1f * (float)layer, 0.2f);
        glVertex3f(1, -1, z);
        glColor3f(0.3f, 0.9f, 0.1f * (float)layer);
        glVertex3f(1, 1, z);
        glColor3f(0.5f, 0.5f, 0.5f);
        glVertex3f(-1, 1, z);
        glEnd();
    }
}

/* --- textured: four full-screen quads, 256x256 RGBA texture, trilinear, MODULATE -------------- */

static GLuint bench_texture;

static void make_texture(void) {
    enum { T = 256 };
    unsigned char* texels = malloc((size_t)T * T * 4);
    for (int y = 0; y < T; ++y)
        for (int x = 0; x < T; ++x) {
            unsigned char* p = texels + ((size_t)y * T + (size_t)x) * 4;
            const int check = ((x >> 4) ^ (y >> 4)) & 1;
            p[0] = (unsigned char)(check ? 230 : x);
            p[1] = (unsigned char)(check ? 200 : y);
            p[2] = (unsigned char)(check ? 60 : 255 - x);
            p[3] = (unsigned char)(128 + (x ^ y) / 2);
        }
    glGenTextures(1, &bench_texture);
    glBindTexture(GL_TEXTURE_2D, bench_texture);
    /* Mipmaps by hand (GL 1.1): a 2x2 box filter per level. */
    int level = 0, n = T;
    unsigned char* cur = texels;
    for (;;) {
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, cur);
        if (n == 1) break;
        const int h = n / 2;
        unsigned char* next = malloc((size_t)h * h * 4);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < h; ++x)
                for (int c = 0; c < 4; ++c) {
                    const int s = cur[((2 * y) * n + 2 * x) * 4 + c] +
                                  cur[((2 * y) * n + 2 * x + 1) * 4 + c] +
                                  cur[((2 * y + 1) * n + 2 * x) * 4 + c] +
                                  cur[((2 * y + 1) * n + 2 * x + 1) * 4 + c];
                    next[(y * h + x) * 4 + c] = (unsigned char)((s + 2) / 4);
                }
        if (cur != texels) free(cur);
        cur = next;
        n = h;
        ++level;
    }
    if (cur != texels) free(cur);
    free(texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

static void textured_setup(int size) {
    begin_view(size, 0);
    make_texture();
    glEnable(GL_TEXTURE_2D);
}

static void textured_quads(int layers) {
    for (int layer = 0; layer < layers; ++layer) {
        const float z = -1.0f - 0.1f * (float)layer;
        const float reps = 2.0f + (float)layer;
        glBegin(GL_QUADS);
        glColor4f(1.0f, 0.9f, 0.8f, 0.6f);
        glTexCoord2f(0, 0);
        glVertex3f(-1.5f, -1.5f, z - 2.0f); /* tilted: the LOD varies across the quad */
        glTexCoord2f(reps, 0);
        glVertex3f(1.5f, -1.5f, z - 2.0f);
        glTexCoord2f(reps, reps);
        glVertex3f(1.5f, 1.5f, z);
        glTexCoord2f(0, reps);
        glVertex3f(-1.5f, 1.5f, z);
        glEnd();
    }
}

static void textured_frame(int size) {
    (void)size;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    textured_quads(4);
}

/* --- textured_fog_blend: the textured frame with linear fog and alpha blending ---------------- */

static void textured_fog_blend_setup(int size) {
    textured_setup(size);
    const float fog_color[4] = {0.7f, 0.7f, 0.75f, 1.0f};
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.5f);
    glFogf(GL_FOG_END, 4.0f);
    glEnable(GL_FOG);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_BLEND);
}

static void textured_fog_blend_frame(int size) {
    (void)size;
    glClearColor(0.2f, 0.25f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    textured_quads(4);
}

/* --- small_triangles: setup-bound, 40000 tiny unlit triangles from a vertex array ------------- */

enum { SMALL_TRIANGLES = 40000 };
static float* small_positions;
static unsigned char* small_colors;

static void small_triangles_setup(int size) {
    begin_view(size, 1);
    glTranslatef(-1, -1, 0); /* the unit square fills the window */
    glScalef(2, 2, 1);
    glEnable(GL_DEPTH_TEST);
    small_positions = malloc(sizeof(float) * 3 * 3 * SMALL_TRIANGLES);
    small_colors = malloc(4 * 3 * SMALL_TRIANGLES);
    unsigned state = 12345u;
    const float cell = 3.0f / (float)size;
    for (int t = 0; t < SMALL_TRIANGLES; ++t) {
        state = state * 1664525u + 1013904223u;
        const float x = (float)(state >> 8) / 16777216.0f;
        state = state * 1664525u + 1013904223u;
        const float y = (float)(state >> 8) / 16777216.0f;
        float* p = small_positions + t * 9;
        const float corners[9] = {x, y, 0.5f, x + cell, y, 0.0f, x, y + cell, -0.5f};
        memcpy(p, corners, sizeof corners);
        for (int v = 0; v < 3; ++v) {
            unsigned char* c = small_colors + (t * 3 + v) * 4;
            c[0] = (unsigned char)(t * 7);
            c[1] = (unsigned char)(t * 13 + v * 50);
            c[2] = (unsigned char)(200 - v * 60);
            c[3] = 255;
        }
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, small_positions);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, small_colors);
}

static void small_triangles_frame(int size) {
    (void)size;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, 3 * SMALL_TRIANGLES);
}

/* --- clear: glClear of colour and depth, nothing drawn --------------------------------------- */

static void clear_setup(int size) {
    begin_view(size, 1);
    glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
}

static void clear_frame(int size) {
    (void)size;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* --- small_frame: the typical small program's frame, one quad -------------------------------- */

static void small_frame_setup(int size) {
    begin_view(size, 1);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
}

static void small_frame_frame(int size) {
    (void)size;
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POLYGON);
    glColor3f(1, 0, 0);
    glVertex2f(-0.5f, -0.5f);
    glColor3f(0, 1, 0);
    glVertex2f(0.5f, -0.5f);
    glColor3f(0, 0, 1);
    glVertex2f(0.5f, 0.5f);
    glColor3f(1, 1, 1);
    glVertex2f(-0.5f, 0.5f);
    glEnd();
    glFlush();
}

/* --- tex_image, tex_image_mipmap, tex_subimage: texture uploads from client memory ----------- */

enum { UPLOAD_SIZE = 2048, SUBIMAGE_SIZE = 512 };
static unsigned char* upload_texels;

static unsigned char* make_pattern(int n) {
    unsigned char* texels = malloc((size_t)n * (size_t)n * 4);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            unsigned char* p = texels + ((size_t)y * (size_t)n + (size_t)x) * 4;
            p[0] = (unsigned char)x;
            p[1] = (unsigned char)y;
            p[2] = (unsigned char)(x ^ y);
            p[3] = (unsigned char)(x + y);
        }
    return texels;
}

static void tex_image_setup(int size) {
    begin_view(size, 1);
    upload_texels = make_pattern(UPLOAD_SIZE);
    GLuint name;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
}

static void tex_image_mipmap_setup(int size) {
    tex_image_setup(size);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
}

static void tex_image_frame(int size) {
    (void)size;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, UPLOAD_SIZE, UPLOAD_SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 upload_texels);
}

static void tex_subimage_setup(int size) {
    tex_image_mipmap_setup(size);
    tex_image_frame(size);
}

static void tex_subimage_frame(int size) {
    (void)size;
    glTexSubImage2D(GL_TEXTURE_2D, 0, 256, 512, SUBIMAGE_SIZE, SUBIMAGE_SIZE, GL_RGBA,
                    GL_UNSIGNED_BYTE, upload_texels);
}

/* --- read_pixels, draw_pixels: whole-buffer pixel rectangles --------------------------------- */

static unsigned char* pixel_rectangle;

static void pixels_setup(int size) {
    begin_view(size, 1);
    pixel_rectangle = make_pattern(size);
    glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

static void read_pixels_frame(int size) {
    glReadPixels(0, 0, size, size, GL_RGBA, GL_UNSIGNED_BYTE, pixel_rectangle);
}

static void draw_pixels_frame(int size) {
    glRasterPos2f(-1, -1);
    glDrawPixels(size, size, GL_RGBA, GL_UNSIGNED_BYTE, pixel_rectangle);
}

/* --- accum: eight accumulation passes (the jittered-antialiasing pattern), then RETURN ------- */

static void accum_setup(int size) {
    begin_view(size, 1);
    glClearAccum(0, 0, 0, 0);
}

static void accum_frame(int size) {
    glClear(GL_ACCUM_BUFFER_BIT);
    for (int pass = 0; pass < 8; ++pass) {
        glClear(GL_COLOR_BUFFER_BIT);
        const float d = 0.5f * (float)pass / (float)size;
        glBegin(GL_TRIANGLES);
        glColor3f(1, 0.5f, 0.2f);
        glVertex2f(-0.8f + d, -0.8f);
        glColor3f(0.2f, 1, 0.5f);
        glVertex2f(0.8f + d, -0.7f);
        glColor3f(0.5f, 0.2f, 1);
        glVertex2f(0.0f + d, 0.8f);
        glEnd();
        glAccum(GL_ACCUM, 1.0f / 8.0f);
    }
    glAccum(GL_RETURN, 1.0f);
}

/* --- immediate_lit, list_lit: lit triangles through glBegin/glEnd and a display list --------- */

enum { IMMEDIATE_TRIANGLES = 300000, LIST_TRIANGLES = 200000, MESH_COLUMNS = 500 };

static void lit_view(int size) {
    begin_view(size, 1);
    const float dir[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
}

/* A wavy grid of `triangles` small triangles over the view, one normal per vertex. */
static void emit_lit_triangles(int triangles) {
    const int rows = triangles / (2 * MESH_COLUMNS);
    const float dx = 2.0f / MESH_COLUMNS, dy = 2.0f / (float)rows;
    glBegin(GL_TRIANGLES);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < MESH_COLUMNS; ++c) {
            const float x0 = -1 + dx * (float)c, y0 = -1 + dy * (float)r;
            const float corners[6][2] = {{x0, y0},      {x0 + dx, y0},      {x0, y0 + dy},
                                         {x0 + dx, y0}, {x0 + dx, y0 + dy}, {x0, y0 + dy}};
            for (int v = 0; v < 6; ++v) {
                const float x = corners[v][0], y = corners[v][1];
                glNormal3f(0.3f * sinf(7 * x), 0.3f * cosf(5 * y), 1.0f);
                glVertex3f(x, y, 0.1f * sinf(3 * x + 2 * y));
            }
        }
    glEnd();
}

static void immediate_lit_setup(int size) {
    lit_view(size);
}

static void immediate_lit_frame(int size) {
    (void)size;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    emit_lit_triangles(IMMEDIATE_TRIANGLES);
}

static GLuint lit_list;

static void list_lit_setup(int size) {
    lit_view(size);
    lit_list = glGenLists(1);
    glNewList(lit_list, GL_COMPILE);
    emit_lit_triangles(LIST_TRIANGLES);
    glEndList();
}

static void list_lit_frame(int size) {
    (void)size;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glCallList(lit_list);
}

/* --- mesh_8_lights, strip_list_two_sided, clipped_mesh: large meshes (issue 14) ---------------
   A 501 x 501 height field (500k triangles) with per-vertex normals, viewed in perspective. */

enum { MESH_N = 501 };
static float* mesh_vertices; /* xyz per grid point */
static float* mesh_normals;
static GLuint* mesh_indices; /* 3 per triangle */
static GLuint mesh_list;

static float mesh_height(float x, float y) {
    return 0.15f * sinf(6.0f * x) * cosf(5.0f * y);
}

static void make_mesh(void) {
    if (mesh_vertices) return;
    mesh_vertices = malloc(sizeof(float) * 3 * MESH_N * MESH_N);
    mesh_normals = malloc(sizeof(float) * 3 * MESH_N * MESH_N);
    mesh_indices = malloc(sizeof(GLuint) * 6 * (MESH_N - 1) * (MESH_N - 1));
    for (int j = 0; j < MESH_N; ++j)
        for (int i = 0; i < MESH_N; ++i) {
            const float x = -1.2f + 2.4f * (float)i / (MESH_N - 1);
            const float y = -1.2f + 2.4f * (float)j / (MESH_N - 1);
            float* p = mesh_vertices + 3 * (j * MESH_N + i);
            float* n = mesh_normals + 3 * (j * MESH_N + i);
            p[0] = x, p[1] = y, p[2] = mesh_height(x, y);
            /* (-dh/dx, -dh/dy, 1), normalized */
            const float dx = 0.9f * cosf(6.0f * x) * cosf(5.0f * y);
            const float dy = -0.75f * sinf(6.0f * x) * sinf(5.0f * y);
            const float len = sqrtf(dx * dx + dy * dy + 1.0f);
            n[0] = -dx / len, n[1] = -dy / len, n[2] = 1.0f / len;
        }
    GLuint* t = mesh_indices;
    for (int j = 0; j + 1 < MESH_N; ++j)
        for (int i = 0; i + 1 < MESH_N; ++i) {
            const GLuint a = (GLuint)(j * MESH_N + i), b = a + 1, c = a + MESH_N, d = c + 1;
            *t++ = a, *t++ = b, *t++ = d;
            *t++ = a, *t++ = d, *t++ = c;
        }
}

/* Eight lights of every kind: three directional, three positional with attenuation, two spots. */
static void eight_lights(void) {
    for (int k = 0; k < 8; ++k) {
        const GLenum light = GL_LIGHT0 + (GLenum)k;
        const float color[4] = {0.08f + 0.03f * (float)k, 0.15f, 0.3f - 0.03f * (float)k, 1.0f};
        glLightfv(light, GL_DIFFUSE, color);
        glLightfv(light, GL_SPECULAR, color);
        if (k < 3) {
            const float dir[4] = {cosf((float)k), sinf((float)k), 1.0f, 0.0f};
            glLightfv(light, GL_POSITION, dir);
        } else {
            const float pos[4] = {-1.5f + 0.5f * (float)(k - 3), 1.0f, 1.2f, 1.0f};
            glLightfv(light, GL_POSITION, pos);
            glLightf(light, GL_LINEAR_ATTENUATION, 0.3f);
            if (k >= 6) {
                const float spot[3] = {0.2f, -0.4f, -1.0f};
                glLightfv(light, GL_SPOT_DIRECTION, spot);
                glLightf(light, GL_SPOT_CUTOFF, 40.0f);
                glLightf(light, GL_SPOT_EXPONENT, 8.0f);
            }
        }
        glEnable(light);
    }
    const float spec[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    glEnable(GL_LIGHTING);
}

static void mesh_view(int size, float distance) {
    begin_view(size, 0);
    glEnable(GL_DEPTH_TEST);
    glTranslatef(0.0f, 0.0f, -distance);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
}

static void mesh_arrays(void) {
    make_mesh();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh_vertices);
    glNormalPointer(GL_FLOAT, 0, mesh_normals);
}

static void mesh_8_lights_setup(int size) {
    mesh_view(size, 2.6f);
    eight_lights();
    mesh_arrays();
}

static void mesh_frame(int size) {
    (void)size;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, 6 * (MESH_N - 1) * (MESH_N - 1), GL_UNSIGNED_INT, mesh_indices);
}

/* The same mesh as one triangle strip a row in a display list, lit on both sides, the rows'
   colours tracked by COLOR_MATERIAL. */
static void strip_list_two_sided_setup(int size) {
    mesh_view(size, 2.6f);
    eight_lights();
    make_mesh();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    mesh_list = glGenLists(1);
    glNewList(mesh_list, GL_COMPILE);
    for (int j = 0; j + 1 < MESH_N; ++j) {
        glColor3f(0.4f + 0.5f * (float)j / MESH_N, 0.6f, 0.8f - 0.5f * (float)j / MESH_N);
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i < MESH_N; ++i) {
            const int top = (j + 1) * MESH_N + i, bottom = j * MESH_N + i;
            glNormal3fv(mesh_normals + 3 * top);
            glVertex3fv(mesh_vertices + 3 * top);
            glNormal3fv(mesh_normals + 3 * bottom);
            glVertex3fv(mesh_vertices + 3 * bottom);
        }
        glEnd();
    }
    glEndList();
}

static void strip_list_frame(int size) {
    (void)size;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glCallList(mesh_list);
}

/* The indexed mesh close enough to cross the near plane, cut by two user clip planes. */
static void clipped_mesh_setup(int size) {
    mesh_view(size, 0.9f);
    eight_lights();
    mesh_arrays();
    const double plane0[4] = {1.0, 0.3, 0.0, 0.4}, plane1[4] = {-0.2, 1.0, 0.0, 0.5};
    glClipPlane(GL_CLIP_PLANE0, plane0);
    glClipPlane(GL_CLIP_PLANE1, plane1);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE1);
}

/* --- small_draws: many small draws and nothing between them (per-draw costs) ------------------ */

enum { SMALL_DRAWS = 20000 };

static void small_draws_setup(int size) {
    begin_view(size, 1);
    glEnable(GL_DEPTH_TEST);
}

/* 20k glBegin/glEnd quads of a few pixels, each with its own colour, no state change: what a
   GL 1.x program drawing many small objects pays per draw. */
static void small_draws_frame(int size) {
    (void)size;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const int grid = 141;
    const float cell = 2.0f / (float)grid;
    for (int q = 0; q < SMALL_DRAWS; ++q) {
        const float x = -1 + cell * (float)(q % grid), y = -1 + cell * (float)(q / grid);
        glColor3f((float)(q % 7) / 6.0f, (float)(q % 11) / 10.0f, 0.5f);
        glBegin(GL_QUADS);
        glVertex2f(x, y);
        glVertex2f(x + cell, y);
        glVertex2f(x + cell, y + cell);
        glVertex2f(x, y + cell);
        glEnd();
    }
}

/* --- state_changes: many small draws, each after a state change ------------------------------ */

enum { STATE_QUADS = 20000 };
static GLuint state_textures[2];

static void state_changes_setup(int size) {
    begin_view(size, 1);
    unsigned char* texels = make_pattern(16);
    glGenTextures(2, state_textures);
    for (int t = 0; t < 2; ++t) {
        glBindTexture(GL_TEXTURE_2D, state_textures[t]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    free(texels);
    glEnable(GL_TEXTURE_2D);
}

static void state_changes_frame(int size) {
    (void)size;
    glClear(GL_COLOR_BUFFER_BIT);
    const int grid = 141; /* about sqrt(20000) cells a side */
    const float cell = 2.0f / (float)grid;
    for (int q = 0; q < STATE_QUADS; ++q) {
        switch (q % 3) {
        case 0:
            glBindTexture(GL_TEXTURE_2D, state_textures[(q / 3) & 1]);
            break;
        case 1:
            if ((q / 3) & 1)
                glEnable(GL_BLEND);
            else
                glDisable(GL_BLEND);
            break;
        default:
            glBlendFunc((q / 3) & 1 ? GL_SRC_ALPHA : GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
            break;
        }
        const float x = -1 + cell * (float)(q % grid), y = -1 + cell * (float)(q / grid);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0);
        glVertex2f(x, y);
        glTexCoord2f(1, 0);
        glVertex2f(x + cell, y);
        glTexCoord2f(1, 1);
        glVertex2f(x + cell, y + cell);
        glTexCoord2f(0, 1);
        glVertex2f(x, y + cell);
        glEnd();
    }
}

/* --- fragment workloads of issue 12: overdraw, alpha test, blending, two units, stencil ------- */

/* Twelve tilted full-screen smooth layers (LESS), drawn in the order given. */
static void overdraw_layers(int back_to_front) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < 12; ++i) {
        const int layer = back_to_front ? i : 11 - i; /* layer 0 is the farthest */
        const float z = -0.9f + 0.15f * (float)layer, tilt = 0.04f * (float)(layer % 3);
        glBegin(GL_QUADS);
        glColor3f(0.08f * (float)layer, 0.3f, 0.9f - 0.05f * (float)layer);
        glVertex3f(-1, -1, z - tilt);
        glColor3f(0.9f, 0.07f * (float)layer, 0.2f);
        glVertex3f(1, -1, z + tilt);
        glColor3f(0.3f, 0.9f, 0.06f * (float)layer);
        glVertex3f(1, 1, z + tilt);
        glColor3f(0.5f, 0.5f, 0.5f);
        glVertex3f(-1, 1, z - tilt);
        glEnd();
    }
}
static void overdraw_setup(int size) {
    begin_view(size, 1);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
}
static void overdraw_back_to_front_frame(int size) {
    (void)size;
    overdraw_layers(1);
}
static void overdraw_front_to_back_frame(int size) {
    (void)size;
    overdraw_layers(0);
}

/* A floor and a wall receding into the distance: mipmapped, LINEAR_MIPMAP_LINEAR, MODULATE,
 * alpha test. */
static void alpha_tested_setup(int size) {
    textured_setup(size);
    glEnable(GL_DEPTH_TEST);
    glAlphaFunc(GL_GREATER, 0.55f);
    glEnable(GL_ALPHA_TEST);
}
static void alpha_tested_frame(int size) {
    (void)size;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor4f(1, 1, 1, 1);
    glBegin(GL_QUADS); /* the floor */
    glTexCoord2f(0, 0);
    glVertex3f(-4, -1, -1);
    glTexCoord2f(8, 0);
    glVertex3f(4, -1, -1);
    glTexCoord2f(8, 16);
    glVertex3f(4, -1, -19);
    glTexCoord2f(0, 16);
    glVertex3f(-4, -1, -19);
    glEnd();
    glBegin(GL_QUADS); /* the wall */
    glTexCoord2f(0, 0);
    glVertex3f(-4, -1, -19);
    glTexCoord2f(8, 0);
    glVertex3f(4, -1, -19);
    glTexCoord2f(8, 4);
    glVertex3f(4, 3, -19);
    glTexCoord2f(0, 4);
    glVertex3f(-4, 3, -19);
    glEnd();
}

/* Blending only: eight full-screen SRC_ALPHA / ONE_MINUS_SRC_ALPHA smooth layers, no depth. */
static void blend_only_setup(int size) {
    begin_view(size, 1);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_BLEND);
}
static void blend_only_frame(int size) {
    (void)size;
    glClear(GL_COLOR_BUFFER_BIT);
    for (int layer = 0; layer < 8; ++layer) {
        glBegin(GL_QUADS);
        glColor4f(0.1f * (float)layer, 0.2f, 0.9f, 0.3f);
        glVertex2f(-1, -1);
        glColor4f(0.9f, 0.1f * (float)layer, 0.2f, 0.6f);
        glVertex2f(1, -1);
        glColor4f(0.3f, 0.9f, 0.1f * (float)layer, 0.45f);
        glVertex2f(1, 1);
        glColor4f(0.5f, 0.5f, 0.5f, 0.2f);
        glVertex2f(-1, 1);
        glEnd();
    }
}

/* Two texture units: the trilinear texture MODULATEd on unit 0, a 64x64 LINEAR one ADDed on
 * unit 1 (GL 1.3 multitexture). */
static void two_units_setup(int size) {
    textured_setup(size);
    enum { T = 64 };
    static unsigned char texels[T * T * 4];
    for (int i = 0; i < T * T; ++i) {
        texels[i * 4 + 0] = (unsigned char)((i * 7) & 0x3F);
        texels[i * 4 + 1] = (unsigned char)((i / T) & 0x3F);
        texels[i * 4 + 2] = (unsigned char)((i % T) & 0x3F);
        texels[i * 4 + 3] = 255;
    }
    GLuint second;
    glGenTextures(1, &second);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, second);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, T, T, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
}
static void two_units_frame(int size) {
    (void)size;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int layer = 0; layer < 4; ++layer) {
        const float z = -1.0f - 0.1f * (float)layer, reps = 2.0f + (float)layer;
        glBegin(GL_QUADS);
        glColor4f(1.0f, 0.9f, 0.8f, 0.6f);
        glMultiTexCoord2f(GL_TEXTURE0, 0, 0);
        glMultiTexCoord2f(GL_TEXTURE1, 0, 0);
        glVertex3f(-1.5f, -1.5f, z - 2.0f);
        glMultiTexCoord2f(GL_TEXTURE0, reps, 0);
        glMultiTexCoord2f(GL_TEXTURE1, 3, 0);
        glVertex3f(1.5f, -1.5f, z - 2.0f);
        glMultiTexCoord2f(GL_TEXTURE0, reps, reps);
        glMultiTexCoord2f(GL_TEXTURE1, 3, 3);
        glVertex3f(1.5f, 1.5f, z);
        glMultiTexCoord2f(GL_TEXTURE0, 0, reps);
        glMultiTexCoord2f(GL_TEXTURE1, 0, 3);
        glVertex3f(-1.5f, 1.5f, z);
        glEnd();
    }
}

/* A stencil pass: colour writes off, INCR on the front faces and DECR on the back ones of eight
 * overlapping full-screen quads (a shadow-volume count). */
static void stencil_pass_setup(int size) {
    begin_view(size, 1);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
}
static void stencil_pass_frame(int size) {
    (void)size;
    glClear(GL_STENCIL_BUFFER_BIT);
    for (int layer = 0; layer < 8; ++layer) {
        const int front = layer % 2 == 0;
        glStencilOp(GL_KEEP, GL_KEEP, front ? GL_INCR : GL_DECR);
        const float d = 0.05f * (float)layer;
        glBegin(GL_QUADS);
        glVertex2f(-1 + d, -1);
        glVertex2f(1, -1 + d);
        glVertex2f(1 - d, 1);
        glVertex2f(-1, 1 - d);
        glEnd();
    }
}

/* fill into an RGB565 buffer with GL_DITHER (on by default), and into an RGBA float buffer. */
static void fill_rgb565_dither_frame(int size) {
    fill_frame(size);
}
static void fill_rgba_float_frame(int size) {
    fill_frame(size);
}

static const Workload workloads[] = {
    {"lit_spheres", "36 spheres x 1536 triangles, 2 lights, colour material, display list",
     lit_spheres_setup, lit_spheres_frame, 0},
    {"fill", "8 full-screen Gouraud quads, depth test, the first in front (7 rejected)", fill_setup,
     fill_frame, 0},
    {"textured", "4 tilted full-screen quads, 256^2 RGBA texture, trilinear, MODULATE",
     textured_setup, textured_frame, 0},
    {"textured_fog_blend", "textured + linear fog + SRC_ALPHA blending", textured_fog_blend_setup,
     textured_fog_blend_frame, 0},
    {"small_triangles", "40000 3-pixel triangles from client vertex arrays, depth test",
     small_triangles_setup, small_triangles_frame, 0},
    /* Fragment workloads (issue 12). */
    {"overdraw_back_to_front", "12 tilted full-screen smooth layers, depth LESS, back to front",
     overdraw_setup, overdraw_back_to_front_frame, 0},
    {"overdraw_front_to_back", "the same front to back (most fragments fail the depth test)",
     overdraw_setup, overdraw_front_to_back_frame, 0},
    {"alpha_tested_mipmap", "floor and wall, 256^2 trilinear texture, MODULATE, alpha test",
     alpha_tested_setup, alpha_tested_frame, 0},
    {"blend_only", "8 full-screen smooth layers, SRC_ALPHA blending, no depth", blend_only_setup,
     blend_only_frame, 0},
    {"two_units", "textured + a second unit ADDing a 64^2 LINEAR texture", two_units_setup,
     two_units_frame, 0},
    {"stencil_pass", "8 full-screen quads, colour off, stencil INCR / DECR", stencil_pass_setup,
     stencil_pass_frame, 0},
    {"fill_rgb565_dither", "fill into an RGB565 buffer, GL_DITHER on", fill_setup,
     fill_rgb565_dither_frame, 0},
    {"fill_rgba_float", "fill into an RGBA GL_FLOAT buffer", fill_setup, fill_rgba_float_frame, 0},
    /* Fixed costs and data paths (docs/performance.md's second table). */
    {"clear", "glClear(COLOR+DEPTH) of a 1024^2 RGBA8 + depth buffer", clear_setup, clear_frame,
     1024},
    {"small_frame", "250^2: clear, one glBegin(GL_POLYGON) quad, glFlush", small_frame_setup,
     small_frame_frame, 250},
    {"tex_image", "glTexImage2D 2048^2 RGBA8 from client memory", tex_image_setup, tex_image_frame,
     0},
    {"tex_image_mipmap", "the same with GENERATE_MIPMAP", tex_image_mipmap_setup, tex_image_frame,
     0},
    {"tex_subimage", "glTexSubImage2D 512^2 into a GENERATE_MIPMAP 2048^2 texture",
     tex_subimage_setup, tex_subimage_frame, 0},
    {"read_pixels", "glReadPixels 1024^2 RGBA/UNSIGNED_BYTE", pixels_setup, read_pixels_frame,
     1024},
    {"draw_pixels", "glDrawPixels 1024^2 RGBA/UNSIGNED_BYTE", pixels_setup, draw_pixels_frame,
     1024},
    {"accum", "512^2: 8 glAccum(ACCUM) passes over a drawn triangle, then RETURN", accum_setup,
     accum_frame, 512},
    {"immediate_lit", "300k lit triangles in glBegin/glEnd (glNormal3f + glVertex3f)",
     immediate_lit_setup, immediate_lit_frame, 0},
    {"list_lit", "replaying a 200k-triangle lit display list", list_lit_setup, list_lit_frame, 0},
    {"state_changes", "20k small textured quads, each after a bind, enable or blend func",
     state_changes_setup, state_changes_frame, 0},
    {"small_draws", "20k small glBegin/glEnd quads, no state change between them",
     small_draws_setup, small_draws_frame, 0},
    /* Large meshes (issue 14). */
    {"mesh_8_lights", "500k-triangle indexed mesh (glDrawElements), 8 lights of every kind",
     mesh_8_lights_setup, mesh_frame, 0},
    {"strip_list_two_sided", "the mesh as strips in a display list, two-sided, COLOR_MATERIAL",
     strip_list_two_sided_setup, strip_list_frame, 0},
    {"clipped_mesh", "the indexed mesh across the near plane and two user clip planes",
     clipped_mesh_setup, mesh_frame, 0},
};
enum { WORKLOAD_COUNT = sizeof workloads / sizeof workloads[0] };

static unsigned long checksum(const unsigned char* buffer, int size) {
    unsigned long sum = 0;
    for (long i = 0; i < (long)size * size * 4; ++i) sum += buffer[i];
    return sum;
}

static int run(const Workload* w, int size, double seconds) {
    if (w->fixed_size) size = w->fixed_size;
    /* The buffer: RGBA8 unless the workload asks for RGB565 or RGBA float. */
    const int rgb565 = w->frame == fill_rgb565_dither_frame;
    const int rgba_float = w->frame == fill_rgba_float_frame;
    OSMesaContext ctx = OSMesaCreateContextExt(rgb565 ? OSMESA_RGB_565 : OSMESA_RGBA, 24,
                                               w->frame == stencil_pass_frame ? 8 : 0,
                                               w->frame == accum_frame ? 16 : 0, NULL);
    unsigned char* buffer = calloc((size_t)size * (size_t)size, rgba_float ? 16 : 4);
    const GLenum type = rgb565 ? GL_UNSIGNED_SHORT_5_6_5 : rgba_float ? GL_FLOAT : GL_UNSIGNED_BYTE;
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, type, size, size)) {
        fprintf(stderr, "gl_workloads: could not create a %dx%d OSMesa context for %s\n", size,
                size, w->name);
        return 1;
    }
    w->setup(size);
    w->frame(size); /* warm-up: code generation (llvmpipe), caches, lazily built state */
    glFinish();
    int frames = 0;
    const double start = now_seconds();
    double elapsed = 0;
    while (frames < 3 || elapsed < seconds) {
        w->frame(size);
        glFinish();
        ++frames;
        elapsed = now_seconds() - start;
    }
    /* One more frame, untimed, under an occlusion query: the fragments a frame writes (passing
     * every test), for fragments per second. */
    GLuint query = 0;
    glGenQueries(1, &query);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    w->frame(size);
    glEndQuery(GL_SAMPLES_PASSED);
    GLuint fragments = 0;
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &fragments);
    glDeleteQueries(1, &query);
    glFinish();
    const GLenum error = glGetError();
    printf("%s %d %.3f %lu %u\n", w->name, frames, 1e3 * elapsed / frames, checksum(buffer, size),
           fragments);
    fflush(stdout);
    /* GL_WORKLOADS_DUMP=DIR: the last frame of each RGBA8 workload as DIR/<name>.ppm, to look at.
     */
    const char* dump = getenv("GL_WORKLOADS_DUMP");
    if (dump && !rgb565 && !rgba_float) {
        char path[4096];
        snprintf(path, sizeof path, "%s/%s.ppm", dump, w->name);
        FILE* f = fopen(path, "wb");
        if (f) {
            fprintf(f, "P6\n%d %d\n255\n", size, size);
            for (int y = size - 1; y >= 0; --y) /* rows bottom-up in the buffer */
                for (int x = 0; x < size; ++x) fwrite(buffer + ((size_t)y * size + x) * 4, 1, 3, f);
            fclose(f);
        }
    }
    OSMesaDestroyContext(ctx);
    free(buffer);
    if (error != GL_NO_ERROR) {
        fprintf(stderr, "gl_workloads: %s raised GL error 0x%x\n", w->name, error);
        return 1;
    }
    return 0;
}

int main(int argc, char** argv) {
    int size = 512;
    double seconds = 1.0;
    const char* selected[WORKLOAD_COUNT];
    int selected_count = 0;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--size") && i + 1 < argc) {
            size = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "--seconds") && i + 1 < argc) {
            seconds = atof(argv[++i]);
        } else if (!strcmp(argv[i], "--list")) {
            for (int k = 0; k < WORKLOAD_COUNT; ++k)
                printf("%-20s %s\n", workloads[k].name, workloads[k].what);
            return 0;
        } else if (argv[i][0] == '-' || selected_count == WORKLOAD_COUNT) {
            fprintf(stderr, "usage: %s [--size N] [--seconds S] [--list] [WORKLOAD ...]\n",
                    argv[0]);
            return 2;
        } else {
            selected[selected_count++] = argv[i];
        }
    }
    if (size < 16 || size > 4096) {
        fprintf(stderr, "gl_workloads: --size must be in 16..4096\n");
        return 2;
    }
    int status = 0;
    for (int k = 0; k < WORKLOAD_COUNT; ++k) {
        int wanted = selected_count == 0;
        for (int s = 0; s < selected_count; ++s) wanted |= !strcmp(selected[s], workloads[k].name);
        if (wanted) status |= run(&workloads[k], size, seconds);
    }
    for (int s = 0; s < selected_count; ++s) {
        int known = 0;
        for (int k = 0; k < WORKLOAD_COUNT; ++k) known |= !strcmp(selected[s], workloads[k].name);
        if (!known) {
            fprintf(stderr, "gl_workloads: unknown workload '%s' (see --list)\n", selected[s]);
            status = 2;
        }
    }
    return status;
}
