/* bezier_surface: a lit bicubic Bezier patch (Red Book bezmesh), its normals from GL_AUTO_NORMAL,
 * drawn with glMapGrid2 + glEvalMesh2(GL_FILL); beside it the same patch's control net as
 * glEvalMesh2(GL_LINE) with an evaluated colour map. Asymmetric control points so a swapped u/v or
 * a flipped normal shows. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "gl_check.h"
#include "png_out.h"

enum { WIDTH = 256, HEIGHT = 160 };

/* 4 x 4 control points, u along the first index. */
static const GLfloat kPoints[4][4][3] = {
    {{-1.5f, -1.5f, 4.0f}, {-0.5f, -1.5f, 2.0f}, {0.5f, -1.5f, -1.0f}, {1.5f, -1.5f, 2.0f}},
    {{-1.5f, -0.5f, 1.0f}, {-0.5f, -0.5f, 3.0f}, {0.5f, -0.5f, 0.0f}, {1.5f, -0.5f, -1.0f}},
    {{-1.5f, 0.5f, 4.0f}, {-0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 3.0f}, {1.5f, 0.5f, 4.0f}},
    {{-1.5f, 1.5f, -2.0f}, {-0.5f, 1.5f, -2.0f}, {0.5f, 1.5f, 0.0f}, {1.5f, 1.5f, -1.0f}}};

/* Two colours along u, two along v: red, green, blue, yellow corners. */
static const GLfloat kColors[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}},
                                         {{0, 0, 1, 1}, {1, 1, 0, 1}}};

static void draw(void) {
    const GLfloat ambient[4] = {0.25f, 0.25f, 0.3f, 1}, position[4] = {1, 2, 3, 0};
    const GLfloat diffuse[4] = {0.9f, 0.9f, 0.9f, 1}, specular[4] = {1, 1, 1, 1};
    const GLfloat mat_diffuse[4] = {1.0f, 0.6f, 0.3f, 1}, mat_specular[4] = {0.6f, 0.6f, 0.6f, 1};

    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-6.4, 6.4, -4.0, 4.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &kPoints[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);

    /* Left: lit, filled. */
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mat_specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    /* With u along x and v along y the mesh's quad strips wind clockwise while AUTO_NORMAL
     * (dp/du x dp/dv) points to +z: clockwise is the front, so the lit side faces the viewer. */
    glFrontFace(GL_CW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glPushMatrix();
    glTranslatef(-3.0f, 0, 0);
    glRotatef(-40.0f, 1, 0, 0);
    glRotatef(20.0f, 0, 0, 1);
    glScalef(1.3f, 1.3f, 0.8f);
    glMapGrid2f(16, 0, 1, 12, 0, 1);
    glEvalMesh2(GL_FILL, 0, 16, 0, 12);
    glPopMatrix();

    /* Right: the mesh as lines coloured by a bilinear colour map, unlit. */
    glDisable(GL_LIGHTING);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, &kColors[0][0][0]);
    glEnable(GL_MAP2_COLOR_4);
    glPushMatrix();
    glTranslatef(3.2f, 0, 0);
    glRotatef(-60.0f, 1, 0, 0);
    glRotatef(20.0f, 0, 0, 1);
    glMapGrid2f(8, 0, 1, 6, 0, 1);
    glEvalMesh2(GL_LINE, 0, 8, 0, 6);
    glPointSize(3.0f);
    glEvalMesh2(GL_POINT, 0, 8, 0, 6);
    glPopMatrix();
    glFinish();
}

int main(int argc, char** argv) {
    const char* out = png_out_path(argc, argv, "bezier_surface.png");
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char* buffer = malloc((size_t)WIDTH * HEIGHT * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "bezier_surface: could not create an RGBA OSMesa context\n");
        return 1;
    }
    draw();
    const int pending = gl_check_errors("bezier_surface");
    const int written = png_out_write_rgba(out, buffer, WIDTH, HEIGHT);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return pending == 0 && written ? 0 : 1;
}
