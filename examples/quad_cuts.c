/* quad_cuts: how GL_QUADS, GL_QUAD_STRIP and glEvalMesh2(GL_FILL) are cut into triangles and
 * which vertex colours a flat quad, under both provoking-vertex conventions. Each 32x32 cell draws
 * one irregular quad (or a strip of two) with four different vertex colours, so the diagonal of
 * the cut shows in smooth shading and the provoking vertex in flat shading:
 *   rows 0-3: GL_QUADS by glBegin/glEnd, glDrawArrays, glDrawElements, a display list of
 *             glBegin/glEnd, a display list of glDrawArrays, GL_COMPILE_AND_EXECUTE,
 *             glArrayElement, glMultiDrawArrays (one row each for last/smooth, last/flat,
 *             first/smooth, first/flat);
 *   row 4-5:  GL_QUAD_STRIP of two quads by glBegin/glEnd, glDrawArrays, glDrawElements and a
 *             display list, the four convention x shading pairs in two rows;
 *   row 6:    glEvalMesh2(GL_FILL) of a bilinear patch (4 pairs), a concave quad by glBegin
 *             (last, first) and by glDrawElements (last, first);
 *   row 7:    polygon mode GL_LINE (the hidden diagonal): quads by glBegin and glDrawElements,
 *             a quad strip, glEvalMesh2(GL_FILL), a filled quad while only back faces are
 *             GL_LINE, glDrawRangeElements smooth and flat, and a quad drawn with a second one
 *             that the view volume clips (which moves the whole draw to Mesa's other cut). */
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gl_check.h"
#include "png_out.h"

enum { CELL = 32, COLUMNS = 8, ROWS = 8, WIDTH = CELL * COLUMNS, HEIGHT = CELL * ROWS };

enum Method {
    IMMEDIATE,
    DRAW_ARRAYS,
    DRAW_ELEMENTS,
    LIST_IMMEDIATE,
    LIST_DRAW_ARRAYS,
    COMPILE_AND_EXECUTE,
    ARRAY_ELEMENT,
    MULTI_DRAW_ARRAYS,
    DRAW_RANGE_ELEMENTS
};

static const GLfloat kQuad[4][2] = {{2, 2}, {30, 4}, {28, 30}, {4, 27}};
static const GLfloat kConcave[4][2] = {{2, 2}, {30, 4}, {12, 12}, {4, 27}};
/* kQuad and a quad that reaches past the right edge of the cell's view volume. */
static const GLfloat kWithClipped[8][2] = {{2, 2},   {30, 4},  {28, 30}, {4, 27},
                                           {20, 12}, {44, 14}, {42, 20}, {22, 19}};
/* A strip of two quads: polygon order s0 s1 s3 s2, then s2 s3 s5 s4. */
static const GLfloat kStrip[6][2] = {{2, 2}, {30, 3}, {3, 15}, {29, 17}, {2, 30}, {30, 29}};
static const GLfloat kColors[8][4] = {{0.9f, 0.1f, 0.2f, 1.0f}, {0.2f, 0.8f, 0.1f, 1.0f},
                                      {0.1f, 0.3f, 0.9f, 1.0f}, {0.9f, 0.8f, 0.2f, 1.0f},
                                      {0.7f, 0.2f, 0.8f, 1.0f}, {0.1f, 0.8f, 0.7f, 1.0f},
                                      {0.6f, 0.6f, 0.6f, 1.0f}, {0.3f, 0.1f, 0.5f, 1.0f}};

static PFNGLPROVOKINGVERTEXEXTPROC g_provoking;
static PFNGLMULTIDRAWARRAYSPROC g_multi_draw_arrays;
static PFNGLDRAWRANGEELEMENTSPROC g_draw_range_elements;

static void cell(int column, int row) {
    glViewport(column * CELL, row * CELL, CELL, CELL);
}

static void convention(int first, int flat) {
    g_provoking(first ? GL_FIRST_VERTEX_CONVENTION_EXT : GL_LAST_VERTEX_CONVENTION_EXT);
    glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
}

/* Draws n vertices of `positions` (coloured kColors[0..n-1]) as `mode` by `method`. */
static void draw(enum Method method, GLenum mode, const GLfloat (*positions)[2], int n) {
    static const GLuint kIndices[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    const GLint first = 0;
    const GLsizei count = n;
    GLuint list = 0;
    glVertexPointer(2, GL_FLOAT, 0, positions);
    glColorPointer(4, GL_FLOAT, 0, kColors);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    if (method == LIST_IMMEDIATE || method == LIST_DRAW_ARRAYS || method == COMPILE_AND_EXECUTE) {
        list = glGenLists(1);
        glNewList(list, method == COMPILE_AND_EXECUTE ? GL_COMPILE_AND_EXECUTE : GL_COMPILE);
    }
    switch (method) {
    case IMMEDIATE:
    case LIST_IMMEDIATE:
    case COMPILE_AND_EXECUTE:
        glBegin(mode);
        for (int i = 0; i < n; ++i) {
            glColor4fv(kColors[i]);
            glVertex2fv(positions[i]);
        }
        glEnd();
        break;
    case DRAW_ARRAYS:
    case LIST_DRAW_ARRAYS:
        glDrawArrays(mode, 0, n);
        break;
    case DRAW_ELEMENTS:
        glDrawElements(mode, n, GL_UNSIGNED_INT, kIndices);
        break;
    case ARRAY_ELEMENT:
        glBegin(mode);
        for (int i = 0; i < n; ++i) glArrayElement(i);
        glEnd();
        break;
    case MULTI_DRAW_ARRAYS:
        g_multi_draw_arrays(mode, &first, &count, 1);
        break;
    case DRAW_RANGE_ELEMENTS:
        g_draw_range_elements(mode, 0, (GLuint)n - 1, n, GL_UNSIGNED_INT, kIndices);
        break;
    }
    if (list) {
        glEndList();
        if (method != COMPILE_AND_EXECUTE) glCallList(list);
        glDeleteLists(list, 1);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
}

/* A bilinear patch over kQuad's corners (u from v0 to v1, v from v0 to v3) with their colours,
 * evaluated as one 1x1 mesh. */
static void eval_quad(void) {
    GLfloat points[2][2][3], colors[2][2][4];
    static const int kCorner[2][2] = {{0, 1}, {3, 2}}; /* [v][u] */
    for (int v = 0; v < 2; ++v)
        for (int u = 0; u < 2; ++u) {
            const int k = kCorner[v][u];
            points[v][u][0] = kQuad[k][0];
            points[v][u][1] = kQuad[k][1];
            points[v][u][2] = 0.0f;
            memcpy(colors[v][u], kColors[k], sizeof colors[v][u]);
        }
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, &points[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, &colors[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2f(1, 0, 1, 1, 0, 1);
    glEvalMesh2(GL_FILL, 0, 1, 0, 1);
    glDisable(GL_MAP2_VERTEX_3);
    glDisable(GL_MAP2_COLOR_4);
}

static void scene(void) {
    for (int pair = 0; pair < 4; ++pair) { /* (last, smooth) (last, flat) (first, ...) */
        const int first = pair / 2, flat = pair % 2;
        convention(first, flat);
        for (int m = IMMEDIATE; m <= MULTI_DRAW_ARRAYS; ++m) {
            cell(m, pair);
            draw((enum Method)m, GL_QUADS, kQuad, 4);
        }
        for (int m = IMMEDIATE; m <= LIST_IMMEDIATE; ++m) {
            cell(m + 4 * (pair % 2), 4 + pair / 2);
            draw((enum Method)m, GL_QUAD_STRIP, kStrip, 6);
        }
        cell(pair, 6);
        eval_quad();
    }
    for (int first = 0; first < 2; ++first) {
        convention(first, 1);
        cell(4 + first, 6);
        draw(IMMEDIATE, GL_QUADS, kConcave, 4);
        cell(6 + first, 6);
        draw(DRAW_ELEMENTS, GL_QUADS, kConcave, 4);
    }
    convention(0, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    cell(0, 7);
    draw(IMMEDIATE, GL_QUADS, kQuad, 4);
    cell(1, 7);
    draw(DRAW_ELEMENTS, GL_QUADS, kQuad, 4);
    cell(2, 7);
    draw(IMMEDIATE, GL_QUAD_STRIP, kStrip, 6);
    cell(3, 7);
    eval_quad();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE); /* the quad faces the front: filled, cut as in LINE mode */
    cell(4, 7);
    draw(IMMEDIATE, GL_QUADS, kQuad, 4);
    glPolygonMode(GL_BACK, GL_FILL);
    cell(5, 7);
    draw(DRAW_RANGE_ELEMENTS, GL_QUADS, kQuad, 4);
    convention(0, 1);
    cell(6, 7);
    draw(DRAW_RANGE_ELEMENTS, GL_QUADS, kQuad, 4);
    convention(0, 0);
    cell(7, 7);
    draw(IMMEDIATE, GL_QUADS, kWithClipped, 8);
}

int main(int argc, char** argv) {
    unsigned char* buffer = calloc((size_t)WIDTH * HEIGHT * 4, 1);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    int errors;
    if (!buffer || !ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "quad_cuts: no OSMesa context\n");
        return 1;
    }
    g_provoking = (PFNGLPROVOKINGVERTEXEXTPROC)OSMesaGetProcAddress("glProvokingVertexEXT");
    g_multi_draw_arrays = (PFNGLMULTIDRAWARRAYSPROC)OSMesaGetProcAddress("glMultiDrawArrays");
    g_draw_range_elements = (PFNGLDRAWRANGEELEMENTSPROC)OSMesaGetProcAddress("glDrawRangeElements");
    if (!g_provoking || !g_multi_draw_arrays || !g_draw_range_elements) {
        fprintf(stderr, "quad_cuts: needs EXT_provoking_vertex and GL 1.4 draws\n");
        return 77;
    }
    glDisable(GL_DITHER);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, CELL, 0, CELL, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    scene();
    glFinish();
    errors = gl_check_errors("quad_cuts");
    if (!png_out_write_rgba(png_out_path(argc, argv, "quad_cuts.png"), buffer, WIDTH, HEIGHT))
        errors = 1;
    OSMesaDestroyContext(ctx);
    free(buffer);
    return errors ? 1 : 0;
}
