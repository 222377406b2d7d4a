/* smooth_aa: antialiased points and lines, blended over a dark background with
 * (SRC_ALPHA, ONE_MINUS_SRC_ALPHA). Top: GL_LINE_SMOOTH lines of widths 1, 2 and 3.5 in a fan of
 * angles. Bottom: GL_POINT_SMOOTH points of sizes 1 to 9 at fractional positions. The spec
 * multiplies alpha by the pixel's coverage (3.3.2, 3.4.3); Mesa's llvmpipe does for lines and
 * draws smooth points as round discs of full coverage (docs/rasterization.md). */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "gl_check.h"
#include "png_out.h"

enum { WIDTH = 256, HEIGHT = 256 };

int main(int argc, char** argv) {
    const char* out = png_out_path(argc, argv, "smooth_aa.png");
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char* buffer = malloc((size_t)WIDTH * HEIGHT * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "smooth_aa: could not create an RGBA OSMesa context\n");
        return 1;
    }
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DITHER);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);

    glEnable(GL_LINE_SMOOTH);
    const float widths[3] = {1.0f, 2.0f, 3.5f};
    for (int w = 0; w < 3; ++w) {
        glLineWidth(widths[w]);
        const float cx = 45.0f + 83.0f * (float)w, cy = 150.0f;
        glBegin(GL_LINES);
        for (int k = 0; k < 9; ++k) {
            const float a = 0.13f + 0.37f * (float)k;
            glColor4f(1.0f, 0.6f + 0.04f * (float)k, 0.2f + 0.08f * (float)k, 1.0f);
            glVertex2f(cx + 6.0f * cosf(a), cy + 6.0f * sinf(a));
            glVertex2f(cx + 38.3f * cosf(a), cy + 38.3f * sinf(a));
        }
        glEnd();
    }
    glDisable(GL_LINE_SMOOTH);

    glEnable(GL_POINT_SMOOTH);
    for (int s = 1; s <= 9; ++s) {
        glPointSize((float)s);
        glBegin(GL_POINTS);
        glColor4f(0.3f, 0.9f, 1.0f, 1.0f);
        glVertex2f(14.0f + 26.0f * (float)(s - 1) + 0.3f, 70.3f);
        glColor4f(1.0f, 1.0f, 0.4f, 0.8f);
        glVertex2f(14.0f + 26.0f * (float)(s - 1) + 0.5f, 35.5f);
        glEnd();
    }
    glDisable(GL_POINT_SMOOTH);

    glFinish();
    const int errors = gl_check_errors("smooth_aa");
    const int written = png_out_write_rgba(out, buffer, WIDTH, HEIGHT);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return errors == 0 && written ? 0 : 1;
}
