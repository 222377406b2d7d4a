/* point_params: GL 1.4 point parameters. A 9 x 6 grid of points on a floor receding from 3 to
 * 28 units, drawn with glPointSize(48) and distance attenuation (a, b, c) = (0.2, 0.05, 0.012):
 * size = 48 / sqrt(a + b d + c d^2), d = the eye distance. The left half clamps the sizes to
 * [2, 24] with POINT_SIZE_MIN/MAX, the right half to [6, 12]. Both set a fade threshold, which
 * changes nothing without multisampling (spec 3.3). */
#define GL_GLEXT_PROTOTYPES 1 /* glPointParameter* (GL 1.4) */
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "gl_check.h"
#include "png_out.h"

enum { WIDTH = 320, HEIGHT = 200 };

static void grid(void) {
    glBegin(GL_POINTS);
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 9; ++i) {
            glColor3f(0.3f + 0.08f * (float)i, 0.9f - 0.12f * (float)j, 0.5f);
            glVertex3f(-4.0f + (float)i, -1.5f, -3.0f - 5.0f * (float)j);
        }
    glEnd();
}

int main(int argc, char** argv) {
    const char* out = png_out_path(argc, argv, "point_params.png");
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char* buffer = malloc((size_t)WIDTH * HEIGHT * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "point_params: could not create an RGBA OSMesa context\n");
        return 1;
    }
    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    const float attenuation[3] = {0.2f, 0.05f, 0.012f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, attenuation);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 4.0f);
    glPointSize(48.0f);
    for (int half = 0; half < 2; ++half) {
        glViewport(half * WIDTH / 2, 0, WIDTH / 2, HEIGHT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(50.0, (double)(WIDTH / 2) / HEIGHT, 1.0, 40.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glPointParameterf(GL_POINT_SIZE_MIN, half ? 6.0f : 2.0f);
        glPointParameteri(GL_POINT_SIZE_MAX, half ? 12 : 24);
        grid();
    }
    GLfloat range[2], att[3];
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, att);
    glGetFloatv(GL_POINT_SIZE_MIN, &range[0]);
    glGetFloatv(GL_POINT_SIZE_MAX, &range[1]);
    printf("attenuation %.3f %.3f %.3f size range %.1f %.1f\n", att[0], att[1], att[2], range[0],
           range[1]);

    glFinish();
    const int errors = gl_check_errors("point_params");
    const int written = png_out_write_rgba(out, buffer, WIDTH, HEIGHT);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return errors == 0 && written ? 0 : 1;
}
