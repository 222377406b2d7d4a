/* color_index: a colour-index OSMesa context (OSMESA_COLOR_INDEX, one GL_UNSIGNED_BYTE index per
 * pixel), with the picture mapped through a palette this program defines and written as RGBA PNG.
 *   top half:    two GLU spheres under colour-index lighting, each with its own ramp given by
 *                glMaterialfv(GL_FRONT, GL_COLOR_INDEXES, {ambient, diffuse, specular}): a red ramp
 *                (16 .. 64 .. 79) and a teal ramp (80 .. 128 .. 143), both rising to white above
 *                the diffuse index for the highlight;
 *   bottom half: a row of lit spheres receding in depth under GL_LINEAR fog. Colour-index fog
 *                adds to the index (spec 3.10: I = i + (1 - f) * FOG_INDEX), so the spheres are
 *                lit within a short gold ramp (144 .. 152 .. 159) and glFogi(GL_FOG_INDEX, 32)
 *                moves a fully fogged fragment 32 entries up, into the ramp 160 .. 191 that
 *                fades from gold to the fog colour; an unlit ground strip drawn with glIndexf,
 *                smoothly interpolated from 150 near to 146 far, fogged too;
 *   a few flat glIndexf triangles in the palette's fixed colours (1 .. 6).
 * Exits with status 77 ("skipped") when the OSMesa in use has no colour-index support: Mesa 22's
 * OSMesaCreateContextExt(OSMESA_COLOR_INDEX, ...) returns a context but OSMesaMakeCurrent refuses
 * it ("unsupported format/type"). */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "gl_check.h"
#include "png_out.h"

enum { WIDTH = 256, HEIGHT = 256, SKIP = 77 };

struct rgb {
    unsigned char r, g, b;
};

static struct rgb mix(struct rgb a, struct rgb b, int i, int n) {
    const struct rgb c = {(unsigned char)(a.r + (b.r - a.r) * i / n),
                          (unsigned char)(a.g + (b.g - a.g) * i / n),
                          (unsigned char)(a.b + (b.b - a.b) * i / n)};
    return c;
}

/* Fills palette[first .. last] with a ramp from `from` to `to` (both ends included). */
static void ramp(struct rgb palette[256], int first, int last, struct rgb from, struct rgb to) {
    for (int i = first; i <= last; ++i) palette[i] = mix(from, to, i - first, last - first);
}

static void make_palette(struct rgb palette[256]) {
    const struct rgb black = {0, 0, 0}, white = {255, 255, 255};
    for (int i = 0; i < 256; ++i) palette[i] = (struct rgb){255, 0, 255}; /* unused: magenta */
    palette[0] = (struct rgb){14, 16, 40};                                /* background */
    palette[1] = (struct rgb){230, 60, 40};
    palette[2] = (struct rgb){60, 200, 70};
    palette[3] = (struct rgb){60, 90, 230};
    palette[4] = (struct rgb){240, 220, 60};
    palette[5] = (struct rgb){220, 80, 220};
    palette[6] = (struct rgb){80, 220, 220};
    ramp(palette, 16, 64, black, (struct rgb){220, 40, 30});
    ramp(palette, 64, 79, (struct rgb){220, 40, 30}, white);
    ramp(palette, 80, 128, black, (struct rgb){30, 190, 170});
    ramp(palette, 128, 143, (struct rgb){30, 190, 170}, white);
    const struct rgb fog = {170, 150, 190}, gold = {235, 180, 40}, dark = {90, 60, 10};
    ramp(palette, 144, 152, dark, gold);
    ramp(palette, 152, 159, gold, white);
    ramp(palette, 160, 191, gold, fog);
    ramp(palette, 192, 207, fog, fog);
}

static void lit_sphere(GLUquadric* quadric, float x, float y, float z, float radius,
                       const float indexes[3]) {
    glMaterialfv(GL_FRONT, GL_COLOR_INDEXES, indexes);
    glPushMatrix();
    glTranslatef(x, y, z);
    gluSphere(quadric, radius, 32, 24);
    glPopMatrix();
}

static void draw(void) {
    glClearIndex(0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Colour-index lighting uses the lights' colours only through their luminance weights. */
    const float key_position[4] = {-3.0f, 4.0f, 2.0f, 1.0f};
    const float fill_direction[4] = {1.0f, 0.2f, 0.4f, 0.0f};
    const float fill_diffuse[4] = {0.3f, 0.35f, 0.5f, 1.0f};
    const float fill_specular[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, key_position);
    glLightfv(GL_LIGHT1, GL_POSITION, fill_direction);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_diffuse);
    glLightfv(GL_LIGHT1, GL_SPECULAR, fill_specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);

    GLUquadric* quadric = gluNewQuadric();
    const float red_ramp[3] = {16.0f, 64.0f, 79.0f};
    const float teal_ramp[3] = {80.0f, 128.0f, 143.0f};
    const float fog_ramp[3] = {144.0f, 152.0f, 159.0f};
    glEnable(GL_LIGHTING);
    lit_sphere(quadric, -1.6f, 1.7f, -8.0f, 1.3f, red_ramp);
    lit_sphere(quadric, 1.7f, 1.5f, -9.0f, 1.4f, teal_ramp);

    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 6.0f);
    glFogf(GL_FOG_END, 30.0f);
    glFogi(GL_FOG_INDEX, 32);
    glEnable(GL_FOG);
    for (int i = 0; i < 6; ++i)
        lit_sphere(quadric, -2.2f + 0.9f * (float)i, -1.3f, -7.0f - 4.0f * (float)i, 0.55f,
                   fog_ramp);
    glDisable(GL_LIGHTING);
    gluDeleteQuadric(quadric);

    glBegin(GL_QUADS);
    glIndexf(150.0f);
    glVertex3f(-4.0f, -2.0f, -5.0f);
    glVertex3f(4.0f, -2.0f, -5.0f);
    glIndexf(146.0f);
    glVertex3f(4.0f, -2.0f, -32.0f);
    glVertex3f(-4.0f, -2.0f, -32.0f);
    glEnd();
    glDisable(GL_FOG);

    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 6; ++i) {
        const float x = -2.6f + 1.05f * (float)i;
        glIndexi(i + 1);
        /* at z = -12 the top of the view is y = 4.37 (fovy 40) */
        glVertex3f(x, 3.8f, -12.0f), glVertex3f(x + 0.8f, 3.7f, -12.0f);
        glVertex3f(x + 0.4f, 4.3f, -12.0f);
    }
    glEnd();
}

int main(int argc, char** argv) {
    const char* out = png_out_path(argc, argv, "color_index.png");
    unsigned char* indices = malloc((size_t)WIDTH * HEIGHT);
    unsigned char* rgba = malloc((size_t)WIDTH * HEIGHT * 4);
    if (!indices || !rgba) {
        fprintf(stderr, "color_index: out of memory\n");
        return 1;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_COLOR_INDEX, 16, 0, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "color_index: OSMesaCreateContextExt(OSMESA_COLOR_INDEX) failed: this "
                        "OSMesa has no colour-index contexts; skipping\n");
        free(indices);
        free(rgba);
        return SKIP;
    }
    if (!OSMesaMakeCurrent(ctx, indices, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "color_index: OSMesaMakeCurrent refused the colour-index context with a "
                        "GL_UNSIGNED_BYTE buffer: no colour-index rendering here; skipping\n");
        OSMesaDestroyContext(ctx);
        free(indices);
        free(rgba);
        return SKIP;
    }
    GLboolean index_mode = GL_FALSE;
    GLint index_bits = 0;
    glGetBooleanv(GL_INDEX_MODE, &index_mode);
    glGetIntegerv(GL_INDEX_BITS, &index_bits);
    if (!index_mode || index_bits < 8) {
        fprintf(stderr,
                "color_index: context is not in colour-index mode with 8 index bits "
                "(GL_INDEX_MODE %d, GL_INDEX_BITS %d)\n",
                (int)index_mode, (int)index_bits);
        OSMesaDestroyContext(ctx);
        free(indices);
        free(rgba);
        return 1;
    }

    draw();
    glFinish();
    const int errors = gl_check_errors("color_index");

    struct rgb palette[256];
    make_palette(palette);
    for (size_t i = 0; i < (size_t)WIDTH * HEIGHT; ++i) {
        const struct rgb c = palette[indices[i]];
        rgba[4 * i] = c.r, rgba[4 * i + 1] = c.g, rgba[4 * i + 2] = c.b, rgba[4 * i + 3] = 255;
    }
    const int written = png_out_write_rgba(out, rgba, WIDTH, HEIGHT);
    OSMesaDestroyContext(ctx);
    free(indices);
    free(rgba);
    return errors == 0 && written ? 0 : 1;
}
