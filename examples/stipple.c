/* stipple: line stipple and polygon stipple. Top: stippled lines, one pattern per row, with
 * factors 1, 2 and 5, a 3-pixel-wide stippled line, a line strip whose pattern runs on across its
 * vertices and GL_LINES segments that each restart it. Bottom: a triangle and a quad filled
 * through two 32x32 polygon stipples (a halftone given MSB first, a diagonal given with
 * GL_UNPACK_LSB_FIRST and a row length), over a smooth background. The program prints
 * glGetPolygonStipple's bytes under two pack modes (compared line by line with Mesa's). */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gl_check.h"
#include "png_out.h"

enum { WIDTH = 256, HEIGHT = 256 };

static void stippled_line(float y, GLint factor, GLushort pattern, float width) {
    glLineStipple(factor, pattern);
    glLineWidth(width);
    glBegin(GL_LINES);
    glVertex2f(10.0f, y);
    glVertex2f(246.0f, y + 6.0f);
    glEnd();
}

static void print_stipple(const char* what) {
    GLubyte bytes[32 * 8];
    memset(bytes, 0x5A, sizeof bytes);
    glGetPolygonStipple(bytes);
    printf("%s:", what);
    for (int i = 0; i < 24; ++i) printf(" %02x", bytes[i]);
    printf("\n");
}

int main(int argc, char** argv) {
    const char* out = png_out_path(argc, argv, "stipple.png");
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char* buffer = malloc((size_t)WIDTH * HEIGHT * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "stipple: could not create an RGBA OSMesa context\n");
        return 1;
    }
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Lines. */
    glEnable(GL_LINE_STIPPLE);
    glColor3f(1.0f, 0.85f, 0.3f);
    stippled_line(240.0f, 1, 0x0F0F, 1.0f);
    stippled_line(228.0f, 2, 0x3F07, 1.0f);
    stippled_line(216.0f, 5, 0xAAAA, 1.0f);
    glColor3f(0.4f, 0.9f, 1.0f);
    stippled_line(200.0f, 3, 0x27FF, 3.0f);
    glLineWidth(1.0f);
    glLineStipple(2, 0x1C47);
    glColor3f(0.9f, 0.4f, 0.9f);
    glBegin(GL_LINE_STRIP); /* the counter continues across the strip's vertices */
    glVertex2f(12.0f, 150.0f);
    glVertex2f(70.0f, 185.0f);
    glVertex2f(130.0f, 150.0f);
    glVertex2f(190.0f, 185.0f);
    glVertex2f(244.0f, 152.0f);
    glEnd();
    glColor3f(0.5f, 1.0f, 0.5f);
    glBegin(GL_LINES); /* each segment restarts it */
    glVertex2f(12.0f, 140.5f);
    glVertex2f(70.0f, 140.5f);
    glVertex2f(76.0f, 140.5f);
    glVertex2f(134.0f, 140.5f);
    glVertex2f(140.0f, 120.0f);
    glVertex2f(240.0f, 138.0f);
    glEnd();
    glColor3f(1.0f, 0.5f, 0.4f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(20.0f, 128.5f);
    glVertex2f(110.0f, 128.5f);
    glVertex2f(65.0f, 112.0f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);

    /* Polygon stipples. */
    GLubyte halftone[128], diagonal[32 * 8];
    for (int y = 0; y < 32; ++y)
        for (int b = 0; b < 4; ++b)
            halftone[y * 4 + b] =
                (GLubyte)((y % 2) ? 0xAA : 0x55) ^ (GLubyte)(y % 4 == 0 ? 0xF0 : 0);
    memset(diagonal, 0, sizeof diagonal);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            if (((x + y) % 8) < 3)
                diagonal[y * 8 + x / 8] |= (GLubyte)(1u << (x % 8)); /* LSB first */

    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS); /* background, colours affine in x and y (any split shades alike) */
    glColor3f(0.2f, 0.2f, 0.5f);
    glVertex2f(0.0f, 0.0f);
    glColor3f(0.2f, 0.5f, 0.2f);
    glVertex2f(256.0f, 0.0f);
    glColor3f(0.5f, 0.5f, 0.0f);
    glVertex2f(256.0f, 100.0f);
    glColor3f(0.5f, 0.2f, 0.3f);
    glVertex2f(0.0f, 100.0f);
    glEnd();

    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(halftone);
    print_stipple("halftone");
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 0.2f);
    glVertex2f(10.0f, 8.0f);
    glColor3f(1.0f, 0.3f, 0.1f);
    glVertex2f(120.0f, 20.0f);
    glColor3f(0.9f, 0.9f, 0.9f);
    glVertex2f(50.0f, 95.0f);
    glEnd();

    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 64);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPolygonStipple(diagonal);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    print_stipple("diagonal");
    glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 3);
    print_stipple("diagonal packed lsb-first skip 3");
    glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glColor3f(0.3f, 1.0f, 1.0f);
    glRectf(140.0f, 10.0f, 247.0f, 91.0f);
    glDisable(GL_POLYGON_STIPPLE);

    glFinish();
    const int errors = gl_check_errors("stipple");
    const int written = png_out_write_rgba(out, buffer, WIDTH, HEIGHT);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return errors == 0 && written ? 0 : 1;
}
