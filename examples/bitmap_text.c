/* bitmap_text: the GL 1.x way of drawing text, a hand-made 5x7 bitmap font in display lists
 * (glBitmap advancing the raster position, glListBase + glCallLists per string), over a
 * depth-tested scene: labels placed with glRasterPos in eye space (one lit raster colour, one
 * label behind a wall where the raster position's depth fails the depth test), one label
 * clipped away (invalid raster position: nothing drawn), and rows written with glWindowPos, one
 * with an LSB-first font, one running off the window's edge. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gl_check.h"
#include "png_out.h"

enum { WIDTH = 256, HEIGHT = 192 };

/* Glyphs for ' ', digits, A-Z: 7 rows of 5 bits, top row first (as one draws them). */
static const char* const kGlyphs[] = {
    " ", "     |     |     |     |     |     |     ",
    "0", " ### |#   #|#  ##|# # #|##  #|#   #| ### ",
    "1", "  #  | ##  |  #  |  #  |  #  |  #  | ### ",
    "2", " ### |#   #|    #|  ## | #   |#    |#####",
    "3", "#####|   # |  #  |   # |    #|#   #| ### ",
    "A", " ### |#   #|#   #|#####|#   #|#   #|#   #",
    "B", "#### |#   #|#   #|#### |#   #|#   #|#### ",
    "C", " ### |#   #|#    |#    |#    |#   #| ### ",
    "D", "#### |#   #|#   #|#   #|#   #|#   #|#### ",
    "E", "#####|#    |#    |#### |#    |#    |#####",
    "F", "#####|#    |#    |#### |#    |#    |#    ",
    "G", " ### |#   #|#    |# ###|#   #|#   #| ####",
    "H", "#   #|#   #|#   #|#####|#   #|#   #|#   #",
    "I", " ### |  #  |  #  |  #  |  #  |  #  | ### ",
    "L", "#    |#    |#    |#    |#    |#    |#####",
    "M", "#   #|## ##|# # #|# # #|#   #|#   #|#   #",
    "N", "#   #|##  #|# # #|#  ##|#   #|#   #|#   #",
    "O", " ### |#   #|#   #|#   #|#   #|#   #| ### ",
    "P", "#### |#   #|#   #|#### |#    |#    |#    ",
    "R", "#### |#   #|#   #|#### |# #  |#  # |#   #",
    "S", " ####|#    |#    | ### |    #|    #|#### ",
    "T", "#####|  #  |  #  |  #  |  #  |  #  |  #  ",
    "W", "#   #|#   #|#   #|# # #|# # #|## ##|#   #",
    "X", "#   #|#   #| # # |  #  | # # |#   #|#   #",
};

/* One byte per row, bottom row first (glBitmap's order); msb_first picks the bit order. */
static void glyph_bits(const char* rows, GLubyte out[7], int msb_first) {
    for (int r = 0; r < 7; ++r) {
        const char* row = rows + (6 - r) * 6; /* bottom row first */
        GLubyte b = 0;
        for (int c = 0; c < 5; ++c)
            if (row[c] == '#') b |= (GLubyte)(msb_first ? 0x80 >> c : 1 << c);
        out[r] = b;
    }
}

static GLuint make_font(int msb_first) {
    const GLuint base = glGenLists(128);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_LSB_FIRST, msb_first ? GL_FALSE : GL_TRUE);
    for (size_t i = 0; i < sizeof kGlyphs / sizeof kGlyphs[0]; i += 2) {
        GLubyte bits[7];
        glyph_bits(kGlyphs[i + 1], bits, msb_first);
        glNewList(base + (GLuint)kGlyphs[i][0], GL_COMPILE);
        glBitmap(5, 7, 0.0f, 0.0f, 6.0f, 0.0f, bits); /* the image is copied into the list */
        glEndList();
    }
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    return base;
}

static void print(GLuint font, const char* s) {
    glListBase(font);
    glCallLists((GLsizei)strlen(s), GL_UNSIGNED_BYTE, s);
}

int main(int argc, char** argv) {
    const char* out = png_out_path(argc, argv, "bitmap_text.png");
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char* buffer = malloc((size_t)WIDTH * HEIGHT * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "bitmap_text: could not create an RGBA OSMesa context\n");
        return 1;
    }
    glClearColor(0.08f, 0.1f, 0.16f, 1.0f);
    glDisable(GL_DITHER);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const GLuint font = make_font(1);
    const GLuint font_lsb = make_font(0);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);

    /* A grey wall at z = -6 covering the right half: labels behind it fail the depth test. */
    glColor3f(0.35f, 0.35f, 0.4f);
    glBegin(GL_QUADS);
    glVertex3f(0.0f, -4.0f, -6.0f);
    glVertex3f(5.0f, -4.0f, -6.0f);
    glVertex3f(5.0f, 4.0f, -6.0f);
    glVertex3f(0.0f, 4.0f, -6.0f);
    glEnd();

    /* Plain labels in the raster colour, in front of and behind the wall. */
    glColor3f(1.0f, 0.85f, 0.2f);
    glRasterPos3f(-2.6f, 1.6f, -4.0f);
    print(font, "HELLO BITMAP 0123");
    glColor3f(0.3f, 1.0f, 0.5f);
    glRasterPos3f(-4.5f, 0.6f, -8.0f); /* behind the wall: its right part is hidden */
    print(font, "DEPTH TESTED LABEL");

    /* Lit raster colour: the label's colour is the lighting of its raster position. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat light_pos[4] = {-1.0f, 1.0f, 1.0f, 0.0f};
    const GLfloat red[4] = {0.9f, 0.2f, 0.1f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glRasterPos3f(-2.6f, -0.2f, -4.0f);
    print(font, "LIT COLOR");
    glDisable(GL_LIGHTING);

    /* Not shown: fog of bitmap fragments. The spec fogs them by the raster distance (Candela
     * does); Mesa's gallium drivers draw bitmaps unfogged (docs/pixel-rectangles.md). */
    glDisable(GL_DEPTH_TEST);
    /* Clipped: outside the frustum, so nothing is drawn and the position stays invalid. */
    glRasterPos3f(0.0f, 0.0f, 5.0f);
    print(font, "XXXX");

    /* Window coordinates and the LSB-first font. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glWindowPos2i(6, 6);
    print(font_lsb, "WINDOW POS 123");
    glColor3f(1.0f, 0.4f, 0.8f);
    glWindowPos2f(250.0f, 20.0f); /* runs off the right edge */
    print(font, "EDGE");
    glFinish();

    if (gl_check_errors("bitmap_text")) return 1;
    if (!png_out_write_rgba(out, buffer, WIDTH, HEIGHT)) return 1;
    OSMesaDestroyContext(ctx);
    free(buffer);
    return 0;
}
