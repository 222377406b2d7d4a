/* feedback_select: the GL's two non-drawing render modes (Red Book select.c, picksquare.c and
 * feedback.c). Prints to stdout, for comparison as text:
 *  - selection hit records of a named scene, over the whole view and through gluPickMatrix
 *    around two pixels, with a name hierarchy (glPushName/glLoadName/glPopName);
 *  - feedback tokens of known primitives: a culled triangle, line strips and independent lines,
 *    a line cut by the view volume, points, glPassThrough markers, lit colours and texture
 *    coordinates in GL_3D_COLOR and GL_4D_COLOR_TEXTURE; overflow (-1) of both buffers.
 * Where Mesa (Gallium's feedback stage) and the spec part, the program prints only what both
 * must agree on (docs/evaluators-feedback.md, "Differences from Mesa"; tests/gl/feedback_test.cpp
 * checks Candela's side against hand-computed values):
 *  - LINE_RESET_TOKEN prints as LINE: Mesa emits it only for polygon outlines, not at the start
 *    of strips and for each independent segment as spec 5.3 and 3.4.2 say;
 *  - no polygon is cut by the view volume: Mesa reports a clipped polygon as a fan of triangles,
 *    Candela as the one clipped polygon;
 *  - texturing is on while texture coordinates are fed back: with it off Mesa reports them
 *    without the texture matrix;
 *  - no flat-shaded primitive: Mesa reports each vertex's own colour, not the provoking one's.
 * Then draws the same scene in GL_RENDER mode into the PNG. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "gl_check.h"
#include "png_out.h"

enum { WIDTH = 96, HEIGHT = 64 };

static const char* token_name(int token) {
    switch (token) {
    case GL_POINT_TOKEN:
        return "POINT";
    case GL_LINE_TOKEN:
    case GL_LINE_RESET_TOKEN: /* see the top of the file */
        return "LINE";
    case GL_POLYGON_TOKEN:
        return "POLYGON";
    case GL_PASS_THROUGH_TOKEN:
        return "PASS_THROUGH";
    case GL_BITMAP_TOKEN:
        return "BITMAP";
    case GL_DRAW_PIXEL_TOKEN:
        return "DRAW_PIXEL";
    case GL_COPY_PIXEL_TOKEN:
        return "COPY_PIXEL";
    default:
        return "?";
    }
}

/* Three decimals; values within 5e-4 of zero print as 0 so that -0 and tiny values agree. */
static void print_value(float v) {
    printf(" %.3f", fabsf(v) < 5e-4f ? 0.0f : v);
}

static void print_feedback(const char* what, const GLfloat* buf, GLint n, int per_vertex) {
    printf("feedback %s: %d values\n", what, n);
    GLint i = 0;
    while (i < n) {
        const int token = (int)buf[i++];
        printf("  %s", token_name(token));
        int vertices = 0;
        if (token == GL_PASS_THROUGH_TOKEN) {
            print_value(buf[i++]);
        } else if (token == GL_POLYGON_TOKEN) {
            vertices = (int)buf[i++];
            printf(" %d", vertices);
        } else if (token == GL_LINE_TOKEN || token == GL_LINE_RESET_TOKEN) {
            vertices = 2;
        } else {
            vertices = 1;
        }
        printf("\n");
        for (int v = 0; v < vertices && i < n; ++v) {
            printf("   ");
            for (int k = 0; k < per_vertex && i < n; ++k) print_value(buf[i++]);
            printf("\n");
        }
    }
}

/* Hit depths print as z * 2^-24 rounded: the scaling of window z to 32 bits is done in float
 * by Mesa, so the low bits are the implementation's. */
static void print_hits(const char* what, const GLuint* buf, GLint hits) {
    printf("select %s: %d hits\n", what, hits);
    GLint i = 0;
    for (GLint h = 0; h < hits; ++h) {
        const GLuint names = buf[i];
        printf("  names %u z %.0f..%.0f:", names, (double)buf[i + 1] / 16777216.0,
               (double)buf[i + 2] / 16777216.0);
        for (GLuint k = 0; k < names; ++k) printf(" %u", buf[i + 3 + k]);
        printf("\n");
        i += 3 + (GLint)names;
    }
}

/* A scene of named objects at distinct depths. */
static void scene(int with_names) {
    if (with_names) glLoadName(1);
    glColor3f(0.9f, 0.2f, 0.2f);
    glBegin(GL_TRIANGLES); /* left, depth from -0.5 to 0.5 */
    glVertex3f(-0.9f, -0.8f, -0.5f);
    glVertex3f(-0.1f, -0.8f, 0.0f);
    glVertex3f(-0.5f, 0.6f, 0.5f);
    glEnd();
    if (with_names) glLoadName(2);
    glColor3f(0.2f, 0.8f, 0.3f);
    glRectf(-0.3f, -0.3f, 0.5f, 0.4f); /* middle, overlaps the triangle, z 0 */
    if (with_names) {
        glLoadName(3);
        glPushName(30); /* a part of object 3 */
    }
    glColor3f(0.2f, 0.3f, 0.9f);
    glBegin(GL_QUADS);
    glVertex3f(0.4f, 0.1f, 0.8f);
    glVertex3f(0.9f, 0.1f, 0.8f);
    glVertex3f(0.9f, 0.9f, -0.8f);
    glVertex3f(0.4f, 0.9f, -0.8f);
    glEnd();
    if (with_names) glLoadName(31);
    glColor3f(0.9f, 0.9f, 0.2f);
    glBegin(GL_LINES);
    glVertex3f(0.3f, -0.9f, 0.25f);
    glVertex3f(0.95f, -0.2f, -0.25f);
    glEnd();
    if (with_names) {
        glPopName();
        glLoadName(4); /* entirely outside the view: never a hit */
    }
    glBegin(GL_POINTS);
    glVertex3f(3.0f, 0.0f, 0.0f);
    glEnd();
}

static void selection(void) {
    GLuint buf[128];
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    glSelectBuffer(128, buf);

    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    scene(1);
    print_hits("whole view", buf, glRenderMode(GL_RENDER));

    /* gluPickMatrix around two pixels, as a picking program does for a mouse click. */
    const double picks[2][2] = {{30.0, 30.0}, {80.0, 50.0}};
    for (int p = 0; p < 2; ++p) {
        glMatrixMode(GL_PROJECTION);
        glPushMatrix();
        glLoadIdentity();
        gluPickMatrix(picks[p][0], picks[p][1], 5.0, 5.0, viewport);
        glMatrixMode(GL_MODELVIEW);
        glRenderMode(GL_SELECT);
        glInitNames();
        glPushName(0);
        scene(1);
        char what[64];
        snprintf(what, sizeof what, "pick %.0f,%.0f", picks[p][0], picks[p][1]);
        print_hits(what, buf, glRenderMode(GL_RENDER));
        glMatrixMode(GL_PROJECTION);
        glPopMatrix();
        glMatrixMode(GL_MODELVIEW);
    }

    /* Overflow: a buffer of 5 values for two hits. */
    GLuint small[5];
    glSelectBuffer(5, small);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    scene(1);
    printf("select overflow: %d\n", glRenderMode(GL_RENDER));
    GLint depth = -1;
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    printf("name stack depth after leaving SELECT: %d\n", depth);
}

static void feedback(void) {
    GLfloat buf[1024];
    glFeedbackBuffer(1024, GL_3D_COLOR, buf);
    glRenderMode(GL_FEEDBACK);
    glPassThrough(1.0f);
    glBegin(GL_TRIANGLES); /* inside the view volume, smooth colours and depths */
    glColor4f(1, 0, 0, 1);
    glVertex3f(-0.5f, -0.5f, -0.5f);
    glColor4f(0, 1, 0, 0.5f);
    glVertex3f(0.5f, -0.5f, 0.0f);
    glColor4f(0, 0, 1, 0.25f);
    glVertex3f(0.0f, 0.75f, 0.5f);
    glEnd();
    glPassThrough(2.0f);
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLES); /* clockwise: culled */
    glVertex2f(0, 0);
    glVertex2f(0, 0.5f);
    glVertex2f(0.5f, 0);
    glEnd();
    glDisable(GL_CULL_FACE);
    glPassThrough(3.0f);
    glColor3f(0.25f, 0.5f, 0.75f);
    glBegin(GL_LINE_STRIP);
    glVertex2f(-1.0f, -0.75f);
    glVertex2f(0.0f, 0.0f);
    glVertex2f(0.5f, -0.5f);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(0.0f, 0.0f);
    glVertex2f(0.25f, 0.0f);
    glVertex2f(0.0f, 0.5f);
    glVertex2f(-0.5f, 0.5f);
    glEnd();
    glBegin(GL_LINES); /* crosses the right edge: clipped */
    glVertex2f(0.5f, 0.25f);
    glVertex2f(1.5f, 0.75f);
    glEnd();
    glBegin(GL_POINTS);
    glVertex3f(0.25f, 0.5f, -0.25f);
    glVertex3f(1.5f, 0.0f, 0.0f); /* outside: not reported */
    glEnd();
    glPassThrough(4.0f);
    print_feedback("3D_COLOR", buf, glRenderMode(GL_RENDER), 7);

    /* Lit colour and texture coordinates in 4D_COLOR_TEXTURE; w is the clip w. */
    const GLfloat zero[4] = {0, 0, 0, 1}, emission[4] = {0.2f, 0.4f, 0.6f, 1},
                  diffuse[4] = {0.5f, 0.25f, 0, 0.5f}, light_pos[4] = {0, 0, 1, 0};
    glFeedbackBuffer(1024, GL_4D_COLOR_TEXTURE, buf);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emission);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.0f, 0.0f);
    glMatrixMode(GL_MODELVIEW);
    const GLubyte texel[4] = {255, 255, 255, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glRenderMode(GL_FEEDBACK);
    glNormal3f(0.0f, 0.6f, 0.8f);
    glTexCoord4f(0.1f, 0.2f, 0.3f, 0.4f);
    glBegin(GL_POINTS);
    glVertex4f(0.5f, -1.0f, 1.0f, 2.0f);
    glEnd();
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0.0f, 0.0f);
    glVertex3f(-0.5f, -0.5f, 0.0f);
    glTexCoord2f(1.0f, 0.0f);
    glVertex3f(0.5f, -0.5f, 0.0f);
    glTexCoord2f(0.5f, 1.0f);
    glVertex3f(0.0f, 0.5f, 0.0f);
    glEnd();
    print_feedback("4D_COLOR_TEXTURE", buf, glRenderMode(GL_RENDER), 12);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_LIGHTING);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    /* 2D and 3D, and overflow. */
    glFeedbackBuffer(1024, GL_2D, buf);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_LINE_LOOP);
    glVertex2f(0.0f, 0.0f);
    glVertex2f(0.5f, 0.0f);
    glVertex2f(0.5f, 0.5f);
    glEnd();
    print_feedback("2D", buf, glRenderMode(GL_RENDER), 2);
    glFeedbackBuffer(5, GL_3D, buf);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glVertex2f(0.0f, 0.0f);
    glVertex2f(0.5f, 0.0f);
    glEnd();
    printf("feedback overflow: %d\n", glRenderMode(GL_RENDER));
}

static void queries(void) {
    GLint v = 0;
    glGetIntegerv(GL_RENDER_MODE, &v);
    printf("GL_RENDER_MODE is GL_RENDER: %d\n", v == GL_RENDER);
    glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &v);
    printf("GL_MAX_NAME_STACK_DEPTH >= 64: %d\n", v >= 64);
    glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &v);
    printf("GL_FEEDBACK_BUFFER_SIZE: %d\n", v);
    glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &v);
    printf("GL_FEEDBACK_BUFFER_TYPE is GL_3D: %d\n", v == GL_3D);
    glGetIntegerv(GL_SELECTION_BUFFER_SIZE, &v);
    printf("GL_SELECTION_BUFFER_SIZE: %d\n", v);
    const GLint r = glRenderMode(GL_POINT);
    printf("glRenderMode(GL_POINT): %d, error 0x%04X\n", r, (unsigned)glGetError());
    GLuint sel[4];
    glSelectBuffer(4, sel);
    glRenderMode(GL_SELECT);
    glSelectBuffer(4, sel);
    printf("glSelectBuffer in GL_SELECT mode: error 0x%04X\n", (unsigned)glGetError());
    glLoadName(1);
    printf("glLoadName on an empty stack: error 0x%04X\n", (unsigned)glGetError());
    glPopName();
    printf("glPopName on an empty stack: error 0x%04X\n", (unsigned)glGetError());
    glGetIntegerv(GL_RENDER_MODE, &v);
    printf("GL_RENDER_MODE is GL_SELECT: %d\n", v == GL_SELECT);
    printf("glRenderMode(GL_RENDER) without hits: %d\n", glRenderMode(GL_RENDER));
}

static void draw(void) {
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glInitNames(); /* ignored in GL_RENDER mode */
    glPushName(5);
    scene(0);
    glDisable(GL_DEPTH_TEST);
    glFinish();
}

int main(int argc, char** argv) {
    const char* out = png_out_path(argc, argv, "feedback_select.png");
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char* buffer = malloc((size_t)WIDTH * HEIGHT * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "feedback_select: could not create an RGBA OSMesa context\n");
        return 1;
    }
    glPointSize(3.0f);
    selection();
    feedback();
    queries();
    draw();
    const int pending = gl_check_errors("feedback_select");
    const int written = png_out_write_rgba(out, buffer, WIDTH, HEIGHT);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return pending == 0 && written ? 0 : 1;
}
