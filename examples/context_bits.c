/* context_bits: which OSMesa contexts can be created, and the depth, stencil and accumulation
 * bits they report. Asks OSMesaCreateContextExt for depth, stencil and accumulation sizes in and
 * beyond the ranges Mesa grants (negative, zero, between the sizes it has, above its largest),
 * OSMesaCreateContext for each RGBA format, and OSMesaCreateContextAttribs with its defaults and
 * each attribute; prints one line a request ("NULL" when refused). Colour-index contexts are left
 * out (Mesa 22 refuses them). Then draws with depth, stencil and accumulation in the context of
 * the largest request and writes the picture. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>

#include "gl_check.h"
#include "png_out.h"

enum { WIDTH = 32, HEIGHT = 32 };

static unsigned char g_buffer[WIDTH * HEIGHT * 4];

/* The client buffer type OSMesaMakeCurrent takes for a format. */
static GLenum type_for(GLenum format) {
    return format == OSMESA_RGB_565 ? GL_UNSIGNED_SHORT_5_6_5 : GL_UNSIGNED_BYTE;
}

/* Prints what a created context reports, or NULL, and destroys it. */
static void report(const char* request, OSMesaContext c, GLenum format) {
    GLint depth = -1, stencil = -1, accum[4] = {-1, -1, -1, -1};
    if (!c) {
        printf("%s: NULL\n", request);
        return;
    }
    if (!OSMesaMakeCurrent(c, g_buffer, type_for(format), WIDTH, HEIGHT)) {
        printf("%s: created, MakeCurrent failed\n", request);
        OSMesaDestroyContext(c);
        return;
    }
    glGetIntegerv(GL_DEPTH_BITS, &depth);
    glGetIntegerv(GL_STENCIL_BITS, &stencil);
    glGetIntegerv(GL_ACCUM_RED_BITS, &accum[0]);
    glGetIntegerv(GL_ACCUM_GREEN_BITS, &accum[1]);
    glGetIntegerv(GL_ACCUM_BLUE_BITS, &accum[2]);
    glGetIntegerv(GL_ACCUM_ALPHA_BITS, &accum[3]);
    printf("%s: depth %d stencil %d accum %d %d %d %d error 0x%04X\n", request, depth, stencil,
           accum[0], accum[1], accum[2], accum[3], (unsigned)glGetError());
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
}

static void ext(GLenum format, const char* format_name, int depth, int stencil, int accum) {
    char request[96];
    snprintf(request, sizeof request, "Ext(%s, %d, %d, %d)", format_name, depth, stencil, accum);
    report(request, OSMesaCreateContextExt(format, depth, stencil, accum, NULL), format);
}

static void attribs(const char* request, const int* list) {
    report(request, OSMesaCreateContextAttribs(list, NULL), OSMESA_RGBA);
}

static void requests(void) {
    static const int kDepths[] = {-1, 0, 1, 8, 15, 16, 17, 23, 24, 25, 31, 32, 33, 1000, INT_MAX};
    static const int kStencils[] = {-1, 0, 1, 7, 8, 9, 16};
    static const int kAccums[] = {-1, 0, 1, 8, 15, 16, 17, 32, INT_MAX};
    for (size_t d = 0; d < sizeof kDepths / sizeof kDepths[0]; ++d)
        for (size_t s = 0; s < sizeof kStencils / sizeof kStencils[0]; ++s)
            ext(OSMESA_RGBA, "RGBA", kDepths[d], kStencils[s], 0);
    for (size_t a = 0; a < sizeof kAccums / sizeof kAccums[0]; ++a) {
        ext(OSMESA_RGBA, "RGBA", 0, 0, kAccums[a]);
        ext(OSMESA_RGBA, "RGBA", 32, 8, kAccums[a]);
    }
    {
        static const struct {
            GLenum format;
            const char* name;
        } kFormats[] = {{OSMESA_RGBA, "RGBA"},
                        {OSMESA_BGRA, "BGRA"},
                        {OSMESA_ARGB, "ARGB"},
                        {OSMESA_RGB_565, "RGB_565"}};
        for (size_t f = 0; f < sizeof kFormats / sizeof kFormats[0]; ++f) {
            char request[64];
            snprintf(request, sizeof request, "Create(%s)", kFormats[f].name);
            report(request, OSMesaCreateContext(kFormats[f].format, NULL), kFormats[f].format);
            ext(kFormats[f].format, kFormats[f].name, 32, 9, 17);
        }
    }
    {
        const int none[] = {0};
        const int d32[] = {OSMESA_DEPTH_BITS, 32, 0}, d33[] = {OSMESA_DEPTH_BITS, 33, 0};
        const int d16[] = {OSMESA_DEPTH_BITS, 16, 0}, d8[] = {OSMESA_DEPTH_BITS, 8, 0};
        const int dneg[] = {OSMESA_DEPTH_BITS, -1, 0}, s9[] = {OSMESA_STENCIL_BITS, 9, 0};
        const int sneg[] = {OSMESA_STENCIL_BITS, -1, 0}, a17[] = {OSMESA_ACCUM_BITS, 17, 0};
        const int aneg[] = {OSMESA_ACCUM_BITS, -1, 0};
        const int all[] = {OSMESA_FORMAT,
                           OSMESA_BGRA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           8,
                           OSMESA_ACCUM_BITS,
                           16,
                           OSMESA_PROFILE,
                           OSMESA_COMPAT_PROFILE,
                           0};
        const int bad_format[] = {OSMESA_FORMAT, 0x1234, 0};
        const int bad_profile[] = {OSMESA_PROFILE, 0x1234, 0};
        const int unknown[] = {0x9999, 1, 0};
        attribs("Attribs()", none);
        attribs("Attribs(DEPTH 32)", d32);
        attribs("Attribs(DEPTH 33)", d33);
        attribs("Attribs(DEPTH 16)", d16);
        attribs("Attribs(DEPTH 8)", d8);
        attribs("Attribs(DEPTH -1)", dneg);
        attribs("Attribs(STENCIL 9)", s9);
        attribs("Attribs(STENCIL -1)", sneg);
        attribs("Attribs(ACCUM 17)", a17);
        attribs("Attribs(ACCUM -1)", aneg);
        attribs("Attribs(BGRA, DEPTH 24, STENCIL 8, ACCUM 16, COMPAT)", all);
        attribs("Attribs(FORMAT 0x1234)", bad_format);
        attribs("Attribs(PROFILE 0x1234)", bad_profile);
        attribs("Attribs(0x9999)", unknown);
    }
}

static void quad(float x0, float y0, float x1, float y1, float z) {
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

/* Depth (a far quad behind a near one), stencil (a mask that keeps the right half) and the
 * accumulation buffer (the picture halved and added back) of one context. */
static void draw(void) {
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    quad(0.0f, -1.0f, 1.0f, 1.0f, 0.9f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.9f, 0.6f, 0.1f);
    quad(-0.5f, -0.5f, 0.5f, 0.5f, -0.5f);
    glColor3f(0.1f, 0.5f, 0.9f);
    quad(-0.75f, -0.75f, 0.75f, 0.25f, 0.5f);
    glDisable(GL_STENCIL_TEST);
    glAccum(GL_LOAD, 0.5f);
    glAccum(GL_ACCUM, 0.25f);
    glAccum(GL_RETURN, 1.0f);
}

int main(int argc, char** argv) {
    OSMesaContext ctx;
    int errors;
    requests();
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 32, 9, 17, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, g_buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "context_bits: no context with depth, stencil and accumulation\n");
        return 1;
    }
    draw();
    glFinish();
    errors = gl_check_errors("context_bits");
    if (!png_out_write_rgba(png_out_path(argc, argv, "context_bits.png"), g_buffer, WIDTH, HEIGHT))
        errors = 1;
    OSMesaDestroyContext(ctx);
    return errors ? 1 : 0;
}
