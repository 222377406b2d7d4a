/* draw_pixels: a synthetic image (a gradient with a checker) drawn with glDrawPixels in
 * several ways: plain; zoomed by 2 and mirrored by a negative zoom; with per-component scale
 * and bias; as colour indices through the I_TO_RGBA maps; depth
 * pixels written under depth test ALWAYS and then a depth-tested colour rectangle
 * behind them; and glCopyPixels of a region onto an overlapping one with a zoom. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "gl_check.h"
#include "png_out.h"

enum { WIDTH = 256, HEIGHT = 256, IW = 40, IH = 30 };

static GLubyte image[IH][IW][4];
static GLubyte indices[IH][IW];
static GLfloat depths[IH][IW];

static void make_images(void) {
    for (int j = 0; j < IH; ++j)
        for (int i = 0; i < IW; ++i) {
            const int check = ((i / 5) + (j / 5)) % 2;
            image[j][i][0] = (GLubyte)(i * 255 / (IW - 1));
            image[j][i][1] = (GLubyte)(j * 255 / (IH - 1));
            image[j][i][2] = (GLubyte)(check ? 200 : 60);
            image[j][i][3] = (GLubyte)(128 + i * 3);
            indices[j][i] = (GLubyte)((i / 4 + j / 6) & 7);
            depths[j][i] = 0.2f + 0.6f * (float)i / (IW - 1);
        }
}

int main(int argc, char** argv) {
    const char* out = png_out_path(argc, argv, "draw_pixels.png");
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char* buffer = malloc((size_t)WIDTH * HEIGHT * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "draw_pixels: could not create an RGBA OSMesa context\n");
        return 1;
    }
    make_images();
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glDisable(GL_DITHER);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* Plain, and with row length / skip: the right half of the image only. */
    glRasterPos2i(8, 216);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, IW);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, IW / 2);
    glRasterPos2i(56, 216);
    glDrawPixels(IW / 2, IH, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);

    /* Zoom 2 and a mirror (negative x zoom draws leftwards from the raster position). */
    glPixelZoom(2.0f, 2.0f);
    glRasterPos2i(88, 196);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glPixelZoom(-1.0f, 1.0f);
    glRasterPos2i(248, 216);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glPixelZoom(1.0f, -2.0f);
    glRasterPos2i(200, 190);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glPixelZoom(1.0f, 1.0f);

    /* Scale and bias of every component. */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.3f);
    glPixelTransferf(GL_BLUE_SCALE, 1.5f);
    glPixelTransferf(GL_BLUE_BIAS, -0.2f);
    glPixelTransferf(GL_ALPHA_SCALE, 0.5f);
    glRasterPos2i(8, 150);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    glPixelTransferf(GL_BLUE_SCALE, 1.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.0f);
    glPixelTransferf(GL_ALPHA_SCALE, 1.0f);

    /* Colour indices through the index-to-RGBA maps (a palette of 8). */
    GLfloat ir[8], ig[8], ib[8], ia[8];
    for (int i = 0; i < 8; ++i) {
        ir[i] = (float)(i & 1);
        ig[i] = (float)((i >> 1) & 1) * 0.8f;
        ib[i] = (float)((i >> 2) & 1) * 0.6f + 0.2f;
        ia[i] = 1.0f;
    }
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 8, ir);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 8, ig);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 8, ib);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 8, ia);
    glPixelZoom(2.0f, 1.0f);
    glRasterPos2i(104, 150);
    glDrawPixels(IW, IH, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, indices);
    glPixelZoom(1.0f, 1.0f);

    /* Depth pixels (ALWAYS writes them), then a colour image behind and in front of them. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColor3f(0.9f, 0.9f, 0.2f);
    glRasterPos3f(8.0f, 80.0f, 0.0f);
    glPixelZoom(3.0f, 1.5f);
    glDrawPixels(IW, IH, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    glPixelZoom(1.0f, 1.0f);
    glDepthFunc(GL_LESS);
    glRasterPos3f(20.0f, 86.0f, 0.0f); /* depth 0.5: in front of the left part only */
    glPixelZoom(2.0f, 1.0f);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glPixelZoom(1.0f, 1.0f);
    glDisable(GL_DEPTH_TEST);

    /* Blended pixels over the scene. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glRasterPos2i(150, 90);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glDisable(GL_BLEND);

    /* CopyPixels: the plain image onto an overlapping place, and a zoomed, biased copy. */
    glRasterPos2i(20, 10);
    glDrawPixels(IW, IH, GL_BGRA, GL_UNSIGNED_BYTE, image);
    glRasterPos2i(30, 20);
    glCopyPixels(20, 10, IW, IH, GL_COLOR);
    glPixelTransferf(GL_BLUE_BIAS, 0.4f);
    glPixelZoom(2.0f, 2.0f);
    glRasterPos2i(110, 10);
    glCopyPixels(20, 10, 60, 40, GL_COLOR);
    glPixelZoom(1.0f, 1.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.0f);
    glFinish();

    if (gl_check_errors("draw_pixels")) return 1;
    if (!png_out_write_rgba(out, buffer, WIDTH, HEIGHT)) return 1;
    OSMesaDestroyContext(ctx);
    free(buffer);
    return 0;
}
