// Feedback and selection (spec 5.2, 5.3): feedback buffers of known primitives against
// hand-computed window coordinates and colours, selection hit records, errors and queries.
// The fixture's drawable is 8 x 6 with identity matrices, so window x = 4 (x + 1),
// y = 3 (y + 1), z = (z + 1) / 2.
#include "gl_fixture.hpp"

#include <vector>

namespace candela::test {
namespace {

using GlFeedback = GlTest;

void expect_values(const std::vector<GLfloat>& got, GLint count, const std::vector<GLfloat>& want) {
    ASSERT_EQ(count, static_cast<GLint>(want.size()));
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-5f) << i;
}

TEST_F(GlFeedback, ClippedTriangleIsOnePolygonWithInterpolatedColours) {
    std::vector<GLfloat> buf(64, -7.0f);
    glFeedbackBuffer(64, GL_3D_COLOR, buf.data());
    EXPECT_EQ(glRenderMode(GL_FEEDBACK), 0);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1);
    glVertex3f(-0.5f, -0.5f, -0.5f);
    glColor4f(0, 1, 0, 0.5f);
    glVertex3f(0.5f, -0.5f, 0.0f);
    glColor4f(0, 0, 1, 0.25f);
    glVertex3f(0.0f, 2.0f, 0.5f); // above y = 1: clipped away
    glEnd();
    const GLint n = glRenderMode(GL_RENDER);
    // B->C leaves at t = 0.6 (x 0.2, z 0.3), A->C at t = 0.6 from A (x -0.2, z 0.1).
    expect_values(buf, n, {GL_POLYGON_TOKEN, 4,
                           /*A*/ 2,          1.5f, 0.25f, 1,    0,    0,    1,
                           /*B*/ 6,          1.5f, 0.5f,  0,    1,    0,    0.5f,
                           /*B->C*/ 4.8f,    6,    0.65f, 0,    0.4f, 0.6f, 0.35f,
                           /*A->C*/ 3.2f,    6,    0.55f, 0.4f, 0,    0.6f, 0.55f});
    EXPECT_EQ(buf[30], -7.0f); // nothing written past the count
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlFeedback, CulledTrianglesAreNotReported) {
    std::vector<GLfloat> buf(32, 0);
    glFeedbackBuffer(32, GL_2D, buf.data());
    glEnable(GL_CULL_FACE); // back faces
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0); // clockwise: back facing, culled
    glVertex2f(0, 0.5f);
    glVertex2f(0.5f, 0);
    glVertex2f(0, 0); // counter-clockwise: kept
    glVertex2f(0.5f, 0);
    glVertex2f(0, 0.5f);
    glEnd();
    expect_values(buf, glRenderMode(GL_RENDER), {GL_POLYGON_TOKEN, 3, 4, 3, 6, 3, 4, 4.5f});
}

TEST_F(GlFeedback, LineStripsResetOnceAndIndependentLinesEveryTime) {
    std::vector<GLfloat> buf(64, 0);
    glFeedbackBuffer(64, GL_2D, buf.data());
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_LINE_STRIP);
    glVertex2f(-1, -1);
    glVertex2f(0, 0);
    glVertex2f(0.5f, -0.5f);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(0, 0);
    glVertex2f(0.25f, 0);
    glVertex2f(0, 0.5f);
    glVertex2f(-0.5f, 0.5f);
    glEnd();
    glPassThrough(42.5f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(0, 0);
    glVertex2f(0.5f, 0);
    glVertex2f(0.5f, 1.0f / 3);
    glEnd();
    expect_values(buf, glRenderMode(GL_RENDER),
                  {GL_LINE_RESET_TOKEN,
                   0,
                   0,
                   4,
                   3,
                   GL_LINE_TOKEN,
                   4,
                   3,
                   6,
                   1.5f,
                   GL_LINE_RESET_TOKEN,
                   4,
                   3,
                   5,
                   3,
                   GL_LINE_RESET_TOKEN,
                   4,
                   4.5f,
                   2,
                   4.5f,
                   GL_PASS_THROUGH_TOKEN,
                   42.5f,
                   GL_LINE_RESET_TOKEN,
                   4,
                   3,
                   6,
                   3,
                   GL_LINE_TOKEN,
                   6,
                   3,
                   6,
                   4,
                   GL_LINE_TOKEN,
                   6,
                   4,
                   4,
                   3});
}

TEST_F(GlFeedback, PolygonOutlinesResetOncePerPolygonAndHideInnerEdges) {
    std::vector<GLfloat> buf(64, 0);
    glFeedbackBuffer(64, GL_2D, buf.data());
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glRenderMode(GL_FEEDBACK);
    glRectf(-0.5f, -0.5f, 0.0f, 0.25f); // a polygon: window (2, 1.5) .. (4, 3.75)
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glBegin(GL_QUADS); // one point per corner: the split's diagonal adds none
    glVertex2f(0.5f, 0.5f);
    glVertex2f(0.75f, 0.5f);
    glVertex2f(0.75f, 1.0f);
    glVertex2f(0.5f, 1.0f);
    glEnd();
    // The fan's inner edge v0-v2 is hidden; one reset for the whole outline.
    expect_values(buf, glRenderMode(GL_RENDER),
                  {GL_LINE_RESET_TOKEN, 2, 1.5f, 4, 1.5f, GL_LINE_TOKEN, 4, 1.5f, 4, 3.75f,
                   GL_LINE_TOKEN, 4, 3.75f, 2, 3.75f, GL_LINE_TOKEN, 2, 3.75f, 2, 1.5f,
                   // the quad's triangles (v0,v1,v3), (v1,v2,v3): corners in that order
                   GL_POINT_TOKEN, 6, 4.5f, GL_POINT_TOKEN, 6, 6, GL_POINT_TOKEN, 7, 4.5f,
                   GL_POINT_TOKEN, 7, 6});
}

TEST_F(GlFeedback, FourDColorTextureReportsClipWLitColourAndTextureCoordinates) {
    std::vector<GLfloat> buf(32, 0);
    glFeedbackBuffer(32, GL_4D_COLOR_TEXTURE, buf.data());
    // Lighting with only emission and no ambient: the lit colour is the emission with the
    // diffuse alpha, not the current colour.
    const GLfloat zero[4] = {0, 0, 0, 1}, emission[4] = {0.2f, 0.4f, 0.6f, 1},
                  diffuse[4] = {0, 0, 0, 0.5f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emission);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glEnable(GL_LIGHTING);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.5f, 0, 0); // texture matrix applied, texturing itself off
    glRenderMode(GL_FEEDBACK);
    glColor3f(0.9f, 0.9f, 0.9f);
    glTexCoord4f(0.1f, 0.2f, 0.3f, 0.4f);
    glBegin(GL_POINTS);
    glVertex4f(0.5f, -1.0f, 1.0f, 2.0f); // ndc (0.25, -0.5, 0.5)
    glEnd();
    // s' = s + 0.5 q
    expect_values(
        buf, glRenderMode(GL_RENDER),
        {GL_POINT_TOKEN, 5, 1.5f, 0.75f, 2, 0.2f, 0.4f, 0.6f, 0.5f, 0.3f, 0.2f, 0.3f, 0.4f});
}

TEST_F(GlFeedback, FlatShadingReportsTheProvokingColourAndTwoSidedTheBackColour) {
    std::vector<GLfloat> buf(64, 0);
    glFeedbackBuffer(64, GL_3D_COLOR, buf.data());
    glShadeModel(GL_FLAT);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_LINES);
    glColor3f(1, 0, 0);
    glVertex2f(0, 0);
    glColor3f(0, 0, 1);
    glVertex2f(0.5f, 0); // the provoking vertex of a line is the last
    glEnd();
    expect_values(buf, glRenderMode(GL_RENDER),
                  {GL_LINE_RESET_TOKEN, 4, 3, 0.5f, 0, 0, 1, 1, 6, 3, 0.5f, 0, 0, 1, 1});

    // Two-sided lighting: a clockwise (back-facing) triangle reports the back material's colour.
    glShadeModel(GL_SMOOTH);
    const GLfloat zero[4] = {0, 0, 0, 1}, front[4] = {0.1f, 0.2f, 0.3f, 1},
                  back[4] = {0.7f, 0.5f, 0.25f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_EMISSION, front);
    glMaterialfv(GL_BACK, GL_EMISSION, back);
    glEnable(GL_LIGHTING);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glVertex2f(0, 0.5f);
    glVertex2f(0.5f, 0);
    glEnd();
    expect_values(buf, glRenderMode(GL_RENDER),
                  {GL_POLYGON_TOKEN,
                   3,
                   4,
                   3,
                   0.5f,
                   0.7f,
                   0.5f,
                   0.25f,
                   1,
                   4,
                   4.5f,
                   0.5f,
                   0.7f,
                   0.5f,
                   0.25f,
                   1,
                   6,
                   3,
                   0.5f,
                   0.7f,
                   0.5f,
                   0.25f,
                   1});
}

TEST_F(GlFeedback, OverflowReturnsMinusOneAndFillsTheBuffer) {
    std::vector<GLfloat> buf(8, -1.0f);
    glFeedbackBuffer(3, GL_3D, buf.data());
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glVertex3f(0, 0, 0);
    glEnd();
    EXPECT_EQ(glRenderMode(GL_RENDER), -1);
    EXPECT_EQ(buf[0], static_cast<GLfloat>(GL_POINT_TOKEN));
    EXPECT_EQ(buf[1], 4.0f);
    EXPECT_EQ(buf[2], 3.0f);
    EXPECT_EQ(buf[3], -1.0f); // z did not fit
}

TEST_F(GlFeedback, NothingIsDrawnOrClearedInFeedbackAndSelectMode) {
    std::vector<GLfloat> fb(256);
    GLuint sel[64];
    glFeedbackBuffer(256, GL_2D, fb.data());
    glSelectBuffer(64, sel);
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f); // in RENDER mode: the colour that must stay
    glClear(GL_COLOR_BUFFER_BIT);
    for (GLenum mode : {GL_FEEDBACK, GL_SELECT}) {
        glRenderMode(mode);
        glClearColor(0, 1, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glRectf(-1, -1, 1, 1);
        glRenderMode(GL_RENDER);
    }
    glFinish();
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) ASSERT_EQ(pixel(x, y)[1], 102) << x << "," << y;
}

TEST_F(GlFeedback, SelectionHitRecordsWithScaledDepths) {
    GLuint buf[32];
    for (GLuint& v : buf) v = 0xDEADBEEF;
    glSelectBuffer(32, buf);
    EXPECT_EQ(glRenderMode(GL_SELECT), 0);
    glInitNames();
    glPushName(7);
    glBegin(GL_TRIANGLES); // z_ndc -0.5, 0, 0.5: window 0.25 .. 0.75
    glVertex3f(-0.5f, -0.5f, -0.5f);
    glVertex3f(0.5f, -0.5f, 0.0f);
    glVertex3f(0.0f, 0.5f, 0.5f);
    glEnd();
    glLoadName(9); // writes the record of name 7
    glPushName(11);
    glBegin(GL_POINTS);
    glVertex3f(3, 0, 0); // outside: no hit
    glEnd();
    glPopName(); // no hit pending: no record
    glBegin(GL_POINTS);
    glVertex3f(0, 0, 0.0f); // window z 0.5
    glEnd();
    GLint depth = -1;
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 1);
    EXPECT_EQ(glRenderMode(GL_RENDER), 2); // the pending hit is written on leaving
    const GLuint want[] = {1, 1073741824u, 3221225472u, 7, 1, 2147483648u, 2147483648u, 9};
    for (int i = 0; i < 8; ++i) EXPECT_EQ(buf[i], want[i]) << i;
    EXPECT_EQ(buf[8], 0xDEADBEEFu);
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 0); // the name stack is cleared on leaving SELECT mode
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlFeedback, SelectionOverflowAndFarPlaneSaturates) {
    GLuint buf[4] = {0, 0, 0, 0};
    glSelectBuffer(4, buf);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(1);
    glPushName(2);
    glBegin(GL_POINTS);
    glVertex3f(0, 0, 1.0f); // window z 1: 2^32 - 1
    glEnd();
    EXPECT_EQ(glRenderMode(GL_RENDER), -1); // 5 values in a buffer of 4
    EXPECT_EQ(buf[0], 2u);
    EXPECT_EQ(buf[1], 0xFFFFFFFFu);
    EXPECT_EQ(buf[2], 0xFFFFFFFFu);
    EXPECT_EQ(buf[3], 1u);
}

TEST_F(GlFeedback, EvaluatedVerticesReachFeedbackWithoutChangingCurrentColour) {
    std::vector<GLfloat> buf(64, 0);
    glFeedbackBuffer(64, GL_3D_COLOR, buf.data());
    const GLfloat v[2 * 3] = {-1, -1, 0, 1, 0.5f, 0};
    const GLfloat c[2 * 4] = {1, 0, 0, 1, 0, 0, 1, 0};
    glMap1f(GL_MAP1_VERTEX_3, 0, 2, 3, 2, v);
    glMap1f(GL_MAP1_COLOR_4, 0, 2, 4, 2, c);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(2, 0, 2);
    glRenderMode(GL_FEEDBACK);
    glEvalMesh1(GL_LINE, 0, 2);
    // u = 0, 1, 2: points (-1,-1), (0,-0.25), (1,0.5); colours red, half, blue.
    expect_values(buf, glRenderMode(GL_RENDER), {GL_LINE_RESET_TOKEN,
                                                 0,
                                                 0,
                                                 0.5f,
                                                 1,
                                                 0,
                                                 0,
                                                 1,
                                                 4,
                                                 2.25f,
                                                 0.5f,
                                                 0.5f,
                                                 0,
                                                 0.5f,
                                                 0.5f,
                                                 GL_LINE_TOKEN,
                                                 4,
                                                 2.25f,
                                                 0.5f,
                                                 0.5f,
                                                 0,
                                                 0.5f,
                                                 0.5f,
                                                 8,
                                                 4.5f,
                                                 0.5f,
                                                 0,
                                                 0,
                                                 1,
                                                 0});
    GLfloat cur[4];
    glGetFloatv(GL_CURRENT_COLOR, cur);
    EXPECT_EQ(cur[0], 1.0f);
    EXPECT_EQ(cur[1], 1.0f);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlFeedback, ErrorsChangeNothing) {
    EXPECT_EQ(glRenderMode(GL_SELECT), 0); // no selection buffer yet
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    EXPECT_EQ(glRenderMode(GL_FEEDBACK), 0);
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    GLint mode = 0;
    glGetIntegerv(GL_RENDER_MODE, &mode);
    EXPECT_EQ(mode, GL_RENDER);
    EXPECT_EQ(glRenderMode(GL_POINT), 0);
    EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
    // Name commands outside SELECT mode are ignored.
    glPushName(3);
    glLoadName(4);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    GLfloat fb[8];
    glFeedbackBuffer(8, GL_3D_COLOR_TEXTURE + 100, fb);
    EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
    glFeedbackBuffer(-1, GL_2D, fb);
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    GLint size = -1;
    glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &size);
    EXPECT_EQ(size, 0);
    glSelectBuffer(-2, nullptr);
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);

    GLuint sel[8];
    glSelectBuffer(8, sel);
    glRenderMode(GL_SELECT);
    glSelectBuffer(8, sel); // not in SELECT mode
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    glLoadName(1); // empty stack
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    glPopName();
    EXPECT_EQ(glGetError(), GL_STACK_UNDERFLOW);
    GLint max_depth = 0;
    glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &max_depth);
    EXPECT_EQ(max_depth, 64);
    for (GLint i = 0; i < max_depth; ++i) glPushName(static_cast<GLuint>(i));
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    glPushName(99);
    EXPECT_EQ(glGetError(), GL_STACK_OVERFLOW);
    GLint depth = 0;
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 64);
    glBegin(GL_POINTS);
    EXPECT_EQ(glRenderMode(GL_RENDER), 0);
    glEnd();
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    glGetIntegerv(GL_RENDER_MODE, &mode);
    EXPECT_EQ(mode, GL_SELECT);
    EXPECT_EQ(glRenderMode(GL_RENDER), 0); // no hit
}

TEST_F(GlFeedback, StateQueriesAndPointersRoundTrip) {
    GLfloat fb[16];
    GLuint sel[12];
    glFeedbackBuffer(16, GL_3D_COLOR_TEXTURE, fb);
    glSelectBuffer(12, sel);
    GLint v = 0;
    glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &v);
    EXPECT_EQ(v, 16);
    glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &v);
    EXPECT_EQ(v, GL_3D_COLOR_TEXTURE);
    glGetIntegerv(GL_SELECTION_BUFFER_SIZE, &v);
    EXPECT_EQ(v, 12);
    void* p = nullptr;
    glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
    EXPECT_EQ(p, fb);
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
    EXPECT_EQ(p, sel);
    glRenderMode(GL_FEEDBACK);
    glGetIntegerv(GL_RENDER_MODE, &v);
    EXPECT_EQ(v, GL_FEEDBACK);
    EXPECT_EQ(glRenderMode(GL_RENDER), 0);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlFeedback, NameCommandsAndPassThroughAreRecordedInLists) {
    GLuint sel[16];
    glSelectBuffer(16, sel);
    glNewList(1, GL_COMPILE);
    glPushName(5);
    glBegin(GL_POINTS);
    glVertex3f(0, 0, -1);
    glEnd();
    glEndList();
    glRenderMode(GL_SELECT);
    glInitNames();
    glCallList(1);
    EXPECT_EQ(glRenderMode(GL_RENDER), 1);
    EXPECT_EQ(sel[0], 1u);
    EXPECT_EQ(sel[1], 0u);
    EXPECT_EQ(sel[3], 5u);
    GLfloat fb[4] = {0, 0, 0, 0};
    glFeedbackBuffer(4, GL_2D, fb);
    glNewList(2, GL_COMPILE);
    glPassThrough(3.0f);
    glEndList();
    glRenderMode(GL_FEEDBACK);
    glCallList(2);
    EXPECT_EQ(glRenderMode(GL_RENDER), 2);
    EXPECT_EQ(fb[0], static_cast<GLfloat>(GL_PASS_THROUGH_TOKEN));
    EXPECT_EQ(fb[1], 3.0f);
}

} // namespace
} // namespace candela::test
