/* bezier_curve: Red Book bezcurve. A cubic Bezier curve drawn with glMapGrid1 + glEvalMesh1
 * (GL_LINE), the same curve point by point with glEvalCoord1 in a GL_POINTS Begin/End, a
 * rational (MAP1_VERTEX_4) quadratic arc with a colour map, and the control points. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "gl_check.h"
#include "png_out.h"

enum { WIDTH = 160, HEIGHT = 128 };

static const GLfloat kCubic[4][3] = {
    {-4.0f, -3.0f, 0.0f}, {-2.0f, 4.0f, 0.0f}, {2.0f, -4.0f, 0.0f}, {4.0f, 3.5f, 0.0f}};
/* A quarter circle as a rational quadratic: weights 1, sqrt(2)/2, 1 (x, y, z premultiplied). */
static const GLfloat kArc[3][4] = {{3.0f, 0.0f, 0.0f, 1.0f},
                                   {2.1213203f, 2.1213203f, 0.0f, 0.70710678f},
                                   {0.0f, 3.0f, 0.0f, 1.0f}};
static const GLfloat kArcColors[2][4] = {{1.0f, 0.2f, 0.1f, 1.0f}, {0.1f, 0.4f, 1.0f, 1.0f}};

static void draw(void) {
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* A quarter pixel off the integer grid: no point centre falls on a pixel edge, where
     * implementations break ties differently. */
    glOrtho(-5.015625, 4.984375, -4.015625, 3.984375, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &kCubic[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glColor3f(0.1f, 0.1f, 0.1f);
    glMapGrid1f(30, 0.0f, 1.0f);
    glEvalMesh1(GL_LINE, 0, 30);

    /* The same curve sampled by glEvalCoord1 over a reversed domain, shifted down. */
    glPushMatrix();
    glTranslatef(0.0f, -0.6f, 0.0f);
    glMap1f(GL_MAP1_VERTEX_3, 2.0f, -1.0f, 3, 4, &kCubic[0][0]);
    glColor3f(0.0f, 0.6f, 0.0f);
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i <= 12; ++i) glEvalCoord1f(2.0f - 3.0f * (GLfloat)i / 12.0f);
    glEnd();
    glPopMatrix();

    /* The rational arc with an evaluated colour, through glEvalMesh1(GL_POINT) and LINE. */
    glDisable(GL_MAP1_VERTEX_3);
    glMap1f(GL_MAP1_VERTEX_4, 0.0f, 1.0f, 4, 3, &kArc[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 2, &kArcColors[0][0]);
    glEnable(GL_MAP1_VERTEX_4);
    glEnable(GL_MAP1_COLOR_4);
    glPushMatrix();
    glTranslatef(-4.5f, -3.5f, 0.0f);
    glMapGrid1f(20, 0.0f, 1.0f);
    glEvalMesh1(GL_LINE, 0, 20);
    glEvalMesh1(GL_POINT, 0, 20);
    glPopMatrix();
    glDisable(GL_MAP1_COLOR_4);
    glDisable(GL_MAP1_VERTEX_4);

    /* Control points of the cubic. */
    glPointSize(5.0f);
    glColor3f(0.9f, 0.6f, 0.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 4; ++i) glVertex3fv(&kCubic[i][0]);
    glEnd();
    glFinish();
}

int main(int argc, char** argv) {
    const char* out = png_out_path(argc, argv, "bezier_curve.png");
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char* buffer = malloc((size_t)WIDTH * HEIGHT * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "bezier_curve: could not create an RGBA OSMesa context\n");
        return 1;
    }
    draw();
    const int pending = gl_check_errors("bezier_curve");
    const int written = png_out_write_rgba(out, buffer, WIDTH, HEIGHT);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return pending == 0 && written ? 0 : 1;
}
