// Hostile sizes (issue 16): viewports far outside the window. Each must answer at once, as Mesa
// 22.3 does (values measured with llvmpipe and stated below).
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

} // namespace
} // namespace candela::test
