// GENERATE_MIPMAP on a cube map: each face derives its levels when its base image is loaded,
// as Mesa does, so loading the faces one by one raises no error (issue 19). Expected texels
// measured with Mesa 22.3 (llvmpipe) on the same images.
#include "gl_fixture.hpp"

#include <array>

namespace candela::test {
namespace {

using GlCubeMipmap = GlTest;

/// A 4x4 face: red 200 in the left half and 100 in the right, green 40 * face, blue 30 in the
/// bottom half and 90 in the top.
std::array<unsigned char, 4 * 4 * 4> face_image(int face) {
    std::array<unsigned char, 4 * 4 * 4> px{};
    for (int i = 0; i < 16; ++i) {
        px[4 * i] = i % 4 < 2 ? 200 : 100;
        px[4 * i + 1] = static_cast<unsigned char>(40 * face);
        px[4 * i + 2] = i / 4 < 2 ? 30 : 90;
        px[4 * i + 3] = 255;
    }
    return px;
}

TEST_F(GlCubeMipmap, FacesLoadedOneByOneDeriveTheirOwnLevels) {
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_GENERATE_MIPMAP, GL_TRUE);
    for (int f = 0; f < 6; ++f) {
        const auto px = face_image(f);
        const GLenum face = static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f);
        glTexImage2D(face, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
        EXPECT_EQ(glGetError(), GL_NO_ERROR) << "face " << f;
        GLint width = 0;
        glGetTexLevelParameteriv(face, 1, GL_TEXTURE_WIDTH, &width);
        EXPECT_EQ(width, 2) << "face " << f; // derived as soon as the face is loaded
    }
    for (int f = 0; f < 6; ++f) {
        const GLenum face = static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f);
        unsigned char level1[2 * 2 * 4] = {}, level2[4] = {};
        glGetTexImage(face, 1, GL_RGBA, GL_UNSIGNED_BYTE, level1);
        glGetTexImage(face, 2, GL_RGBA, GL_UNSIGNED_BYTE, level2);
        const unsigned char g = static_cast<unsigned char>(40 * f);
        const unsigned char bottom_left[4] = {200, g, 30, 255}, bottom_right[4] = {100, g, 30, 255};
        const unsigned char top_left[4] = {200, g, 90, 255}, last[4] = {150, g, 60, 255};
        for (int k = 0; k < 4; ++k) {
            EXPECT_EQ(level1[k], bottom_left[k]) << "face " << f << " channel " << k;
            EXPECT_EQ(level1[4 + k], bottom_right[k]) << "face " << f << " channel " << k;
            EXPECT_EQ(level1[8 + k], top_left[k]) << "face " << f << " channel " << k;
            EXPECT_EQ(level2[k], last[k]) << "face " << f << " channel " << k;
        }
    }
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    // Complete now: a mipmapped cube map samples as texture (spec 3.8.10).
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glDisable(GL_DITHER);
    glBegin(GL_QUADS);
    glTexCoord3f(1.0f, 0.0f, 0.0f); // +X everywhere: face 0, green 0
    glVertex2f(-1.0f, -1.0f);
    glVertex2f(1.0f, -1.0f);
    glVertex2f(1.0f, 1.0f);
    glVertex2f(-1.0f, 1.0f);
    glEnd();
    glFinish();
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    // An incomplete cube map would disable texturing and leave the white current colour; face
    // +X has green 0 and red between its halves' 100 and 200.
    const unsigned char* p = pixel(kWidth / 2, kHeight / 2);
    EXPECT_EQ(p[1], 0);
    EXPECT_GE(p[0], 100);
    EXPECT_LE(p[0], 200);
    glDeleteTextures(1, &tex);
}

} // namespace
} // namespace candela::test
