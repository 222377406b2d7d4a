// glPushClientAttrib / glPopClientAttrib and the framebuffer-to-texture copies glCopyTexImage1D,
// glCopyTexSubImage1D/2D: hand-made states and images, errors, display-list behaviour.
#include "gl_fixture.hpp"

#include <array>

namespace candela::test {
namespace {

using ClientAttribTest = GlTest;

TEST_F(ClientAttribTest, PixelStoreBitRestoresPackAndUnpackModes) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glPixelStorei(GL_PACK_ROW_LENGTH, 7);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    GLint depth = 0;
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 3);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPopClientAttrib();
    GLint v = 0;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &v);
    EXPECT_EQ(v, 2);
    glGetIntegerv(GL_PACK_ROW_LENGTH, &v);
    EXPECT_EQ(v, 7);
    glGetIntegerv(GL_UNPACK_LSB_FIRST, &v);
    EXPECT_EQ(v, GL_FALSE);
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 0);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(ClientAttribTest, VertexArrayBitRestoresArraysAndOnlyThem) {
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, kWidth, 0, kHeight, -1, 1);
    static const GLfloat verts[2] = {2.5f, 3.5f};
    static const GLfloat other[2] = {6.5f, 1.5f};
    glVertexPointer(2, GL_FLOAT, 0, verts);
    glEnableClientState(GL_VERTEX_ARRAY);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glVertexPointer(2, GL_FLOAT, 0, other);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8); // not in the group: stays
    glPopClientAttrib();
    void* p = nullptr;
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    EXPECT_EQ(p, static_cast<const void*>(verts));
    GLint v = 0;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &v);
    EXPECT_EQ(v, 8);
    glDrawArrays(GL_POINTS, 0, 1); // the restored, enabled array
    glFinish();
    EXPECT_EQ(pixel(2, 3)[0], 255);
    EXPECT_NE(pixel(6, 1)[0], 255);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(ClientAttribTest, StackOverflowAndUnderflowChangeNothing) {
    GLint max = 0;
    glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &max);
    EXPECT_EQ(max, 16);
    glPopClientAttrib();
    EXPECT_EQ(glGetError(), GL_STACK_UNDERFLOW);
    for (int i = 0; i < max; ++i) glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    EXPECT_EQ(glGetError(), GL_STACK_OVERFLOW);
    GLint depth = 0;
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 16);
    glPopClientAttrib(); // the 16th push, from before the alignment change
    GLint v = 0;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &v);
    EXPECT_EQ(v, 4);
}

TEST_F(ClientAttribTest, NotCompiledIntoListsAndRefusedInsideBeginEnd) {
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT); // runs now
    glEndList();
    GLint depth = 0;
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 1);
    glCallList(list); // empty list: no second push
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 1);
    glBegin(GL_POINTS);
    glPopClientAttrib();
    glEnd();
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    EXPECT_EQ(depth, 1);
}

// ---- copies ---------------------------------------------------------------------------------

class CopyTexTest : public GlTest {
  protected:
    void SetUp() override {
        GlTest::SetUp();
        glMatrixMode(GL_PROJECTION);
        glOrtho(0, kWidth, 0, kHeight, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glDisable(GL_DITHER);
        // Column x has red 30 * x, row y green 40 * y: every pixel distinct.
        glBegin(GL_POINTS);
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                glColor4ub(static_cast<GLubyte>(30 * x), static_cast<GLubyte>(40 * y), 200, 255);
                glVertex2f(x + 0.5f, y + 0.5f);
            }
        glEnd();
    }
    // Reads the bound texture's level 0 texels by drawing? Use the texel values through
    // glGetTexLevelParameter for sizes and a textured draw for texels.
    std::array<unsigned char, 4> texel_drawn_at(int x, int y) {
        const unsigned char* p = pixel(x, y);
        return {p[0], p[1], p[2], p[3]};
    }
};

TEST_F(CopyTexTest, CopyTexSubImage2DReplacesARegion) {
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    std::array<GLubyte, 4 * 4 * 4> black{};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, black.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 2, 3, 1, 2,
                        2); // framebuffer (3..4, 1..2) -> (1..2, 2..3)
    ASSERT_EQ(glGetError(), GL_NO_ERROR);
    // Draw the texture 1:1 over the lower-left 4 x 4 pixels.
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(0, 0);
    glTexCoord2f(1, 0);
    glVertex2f(4, 0);
    glTexCoord2f(1, 1);
    glVertex2f(4, 4);
    glTexCoord2f(0, 1);
    glVertex2f(0, 4);
    glEnd();
    glFinish();
    const auto a = texel_drawn_at(1, 2); // framebuffer (3, 1)
    EXPECT_EQ(a[0], 90);
    EXPECT_EQ(a[1], 40);
    const auto b = texel_drawn_at(2, 3); // framebuffer (4, 2)
    EXPECT_EQ(b[0], 120);
    EXPECT_EQ(b[1], 80);
    const auto c = texel_drawn_at(0, 0); // untouched: black
    EXPECT_EQ(c[0], 0);
    EXPECT_EQ(c[3], 0);
}

TEST_F(CopyTexTest, CopyTexImage1DAndSubImage1D) {
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_1D, tex);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 2, 3, 4, 0); // row 3, x 2..5
    ASSERT_EQ(glGetError(), GL_NO_ERROR);
    GLint w = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH, &w);
    EXPECT_EQ(w, 4);
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 3, 7, 0, 1); // texel 3 <- framebuffer (7, 0)
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_1D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord1f(0);
    glVertex2f(0, 5);
    glTexCoord1f(1);
    glVertex2f(4, 5);
    glTexCoord1f(1);
    glVertex2f(4, 6);
    glTexCoord1f(0);
    glVertex2f(0, 6);
    glEnd();
    glFinish();
    EXPECT_EQ(texel_drawn_at(0, 5)[0], 60); // framebuffer (2, 3)
    EXPECT_EQ(texel_drawn_at(0, 5)[1], 120);
    EXPECT_EQ(texel_drawn_at(2, 5)[0], 120); // framebuffer (4, 3)
    EXPECT_EQ(texel_drawn_at(3, 5)[0], 210); // framebuffer (7, 0)
    EXPECT_EQ(texel_drawn_at(3, 5)[1], 0);
}

TEST_F(CopyTexTest, CopyErrorsChangeNothing) {
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2); // no image yet
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    std::array<GLubyte, 2 * 2 * 4> img{};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 0, 0, 2, 2); // beyond the image
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, -1, 1);
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    glCopyTexSubImage2D(GL_TEXTURE_1D, 0, 0, 0, 0, 0, 1, 1); // a 2D command on a 1D target
    EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
    glCopyTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 0);
    EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1);
    glEnd();
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    GLint w = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    EXPECT_EQ(w, 2);
}

TEST_F(CopyTexTest, CompiledCopyReadsTheFramebufferWhenTheListRuns) {
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    std::array<GLubyte, 4> img{};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 5, 5, 1, 1);
    glEndList();
    // Repaint pixel (5, 5) before running the list.
    glBegin(GL_POINTS);
    glColor4ub(11, 22, 33, 255);
    glVertex2f(5.5f, 5.5f);
    glEnd();
    glCallList(list);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glRectf(0, 0, 1, 1);
    glFinish();
    EXPECT_EQ(pixel(0, 0)[0], 11);
    EXPECT_EQ(pixel(0, 0)[1], 22);
    EXPECT_EQ(pixel(0, 0)[2], 33);
}

} // namespace
} // namespace candela::test
