// Hostile sizes (issue 16): viewports far outside the window, texture images too large to hold,
// display-list ranges of 2^31 names. Each must answer at once, as Mesa 22.3 does where it
// answers at all (values measured with llvmpipe and stated below).
#include "gl_fixture.hpp"

#include <array>

namespace candela::test {
namespace {

using GlRobustness = GlTest;

std::array<GLint, 4> viewport() {
    std::array<GLint, 4> v{};
    glGetIntegerv(GL_VIEWPORT, v.data());
    return v;
}

void draw_lower_right_triangle() {
    glBegin(GL_TRIANGLES);
    glVertex2f(-1.0f, -1.0f);
    glVertex2f(1.0f, -1.0f);
    glVertex2f(1.0f, 1.0f);
    glEnd();
    glFinish();
}

TEST_F(GlRobustness, ViewportIsClampedToMesasBoundsAndDrawsRaiseNothing) {
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(-(1 << 30), -(1 << 30), 1 << 30, 1 << 30);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    EXPECT_EQ(viewport(), (std::array<GLint, 4>{-32768, -32768, 16384, 16384}));
    draw_lower_right_triangle(); // entirely left of and below the window
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    EXPECT_EQ(pixel(kWidth - 1, 0)[0], 0);

    glViewport(1 << 30, 1 << 30, 10, 10);
    EXPECT_EQ(viewport(), (std::array<GLint, 4>{32767, 32767, 10, 10}));
    draw_lower_right_triangle();
    EXPECT_EQ(glGetError(), GL_NO_ERROR);

    // Only the size is clamped here: the triangle's lower-right half covers the window's.
    glViewport(0, 0, 1 << 30, 1 << 30);
    EXPECT_EQ(viewport(), (std::array<GLint, 4>{0, 0, 16384, 16384}));
    draw_lower_right_triangle();
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    EXPECT_EQ(pixel(kWidth - 1, 0)[0], 255);
    EXPECT_EQ(pixel(0, kHeight - 1)[0], 0);

    glViewport(0, 0, -1, 4);
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    EXPECT_EQ(viewport(), (std::array<GLint, 4>{0, 0, 16384, 16384})); // unchanged
}

GLint level0_width(GLenum target) {
    GLint w = -1;
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_WIDTH, &w);
    return w;
}

TEST_F(GlRobustness, TextureImageOverOneGibibyteIsOutOfMemoryAndChangesNothing) {
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    const unsigned char texels[2 * 2 * 4] = {};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    ASSERT_EQ(glGetError(), GL_NO_ERROR);
    // 16384 x 16384 RGBA32F is 4 GiB: Mesa answers OUT_OF_MEMORY at once, the level keeps its
    // image.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F_ARB, 16384, 16384, 0, GL_RGBA, GL_FLOAT, nullptr);
    EXPECT_EQ(glGetError(), GL_OUT_OF_MEMORY);
    EXPECT_EQ(level0_width(GL_TEXTURE_2D), 2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F_ARB, 16384, 8192, 0, GL_RGBA, GL_FLOAT, nullptr);
    EXPECT_EQ(glGetError(), GL_OUT_OF_MEMORY); // 2 GiB
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 2048, 2048, 2048, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 nullptr);
    EXPECT_EQ(glGetError(), GL_OUT_OF_MEMORY); // 32 GiB, within MAX_3D_TEXTURE_SIZE
    // Proxies answer the same question without an error: refused as width 0, and 1 GiB
    // (8192 x 8192 RGBA32F, 16384 x 16384 RGBA8) accepted.
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA32F_ARB, 16384, 16384, 0, GL_RGBA, GL_FLOAT,
                 nullptr);
    EXPECT_EQ(level0_width(GL_PROXY_TEXTURE_2D), 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA32F_ARB, 8192, 8192, 0, GL_RGBA, GL_FLOAT, nullptr);
    EXPECT_EQ(level0_width(GL_PROXY_TEXTURE_2D), 8192);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 nullptr);
    EXPECT_EQ(level0_width(GL_PROXY_TEXTURE_2D), 16384);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    glDeleteTextures(1, &tex);
}

TEST_F(GlRobustness, ListRangesOfBillionsOfNamesAreReservedAndFreedAtOnce) {
    // Spec 5.4: glGenLists returns 0 only when no run of `range` unused names is left (no error
    // then). Mesa 22 does not return from this call; Candela keeps names as ranges.
    const GLuint first = glGenLists(0x7fffffff);
    EXPECT_EQ(first, 1u);
    EXPECT_TRUE(glIsList(1));
    EXPECT_TRUE(glIsList(0x7fffffffu));
    EXPECT_FALSE(glIsList(0x80000000u));
    EXPECT_EQ(glGenLists(0x7fffffff), 0x80000000u); // names 0x80000000 .. 0xfffffffe
    EXPECT_EQ(glGenLists(2), 0u);                   // only 0xffffffff is left
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    EXPECT_EQ(glGenLists(1), 0xffffffffu);
    EXPECT_EQ(glGenLists(1), 0u);

    // A reserved name takes a list; deleting the whole range frees the names and the list.
    glNewList(5, GL_COMPILE);
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glEndList();
    glDeleteLists(1, 0x7fffffff);
    EXPECT_FALSE(glIsList(5));
    EXPECT_TRUE(glIsList(0x80000000u));
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glCallList(5); // deleted: nothing runs
    GLfloat clear[4] = {-1, -1, -1, -1};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    EXPECT_EQ(clear[0], 0.0f);
    EXPECT_EQ(glGenLists(3), 1u); // the freed run is found again
    glDeleteLists(0x80000000u, 0x7fffffff);
    glDeleteLists(0xffffffffu, 0x7fffffff); // runs past the last name: what exists is freed
    EXPECT_FALSE(glIsList(0xffffffffu));
    EXPECT_EQ(glGenLists(-1), 0u);
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    EXPECT_EQ(glGenLists(0), 0u);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

} // namespace
} // namespace candela::test
