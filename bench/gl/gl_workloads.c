/* gl_workloads: whole-program GL 1.x timing. The same source is built against Mesa's libOSMesa
 * (gl_workloads_mesa) and against Candela's candela-gl (gl_workloads_candela); bench/gl/run.sh
 * runs both, Mesa under llvmpipe and softpipe, at the same thread count, and prints one table.
 *
 *   gl_workloads [--size N] [--seconds S] [WORKLOAD ...]
 *
 * Each workload draws frames into an RGBA8 + 24-bit depth OSMesa buffer until S seconds have
 * passed (at least 3 frames after one warm-up frame) and prints one line:
 *   <workload> <frames> <ms per frame> <checksum>
 * The checksum (a sum over the last frame) shows that both libraries drew something alike; it is
 * not compared, since the images differ by rounding. */
#define _POSIX_C_SOURCE 199309L
#include <GL/gl.h>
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

/* --- fill: fill rate, eight overlapping full-screen Gouraud quads with depth test ------------- */

static void fill_setup(int size) {
    begin_view(size, 1);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
}

static void fill_frame(int size) {
    (void)size;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int layer = 0; layer < 8; ++layer) {
        const float z = 0.9f - 0.2f * (float)layer; /* each layer in front: every fragment writes */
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

static const Workload workloads[] = {
    {"lit_spheres", "36 spheres x 1536 triangles, 2 lights, colour material, display list",
     lit_spheres_setup, lit_spheres_frame},
    {"fill", "8 full-screen Gouraud quads, depth test, each layer in front", fill_setup,
     fill_frame},
    {"textured", "4 tilted full-screen quads, 256^2 RGBA texture, trilinear, MODULATE",
     textured_setup, textured_frame},
    {"textured_fog_blend", "textured + linear fog + SRC_ALPHA blending", textured_fog_blend_setup,
     textured_fog_blend_frame},
    {"small_triangles", "40000 3-pixel triangles from client vertex arrays, depth test",
     small_triangles_setup, small_triangles_frame},
};
enum { WORKLOAD_COUNT = sizeof workloads / sizeof workloads[0] };

static unsigned long checksum(const unsigned char* buffer, int size) {
    unsigned long sum = 0;
    for (long i = 0; i < (long)size * size * 4; ++i) sum += buffer[i];
    return sum;
}

static int run(const Workload* w, int size, double seconds) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char* buffer = malloc((size_t)size * (size_t)size * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, size, size)) {
        fprintf(stderr, "gl_workloads: could not create a %dx%d RGBA OSMesa context\n", size, size);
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
    const GLenum error = glGetError();
    printf("%s %d %.3f %lu\n", w->name, frames, 1e3 * elapsed / frames, checksum(buffer, size));
    fflush(stdout);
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
