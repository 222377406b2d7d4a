// glDrawPixels(GL_COLOR_INDEX) and glCopyPixels(GL_COLOR) in colour-index mode (spec 3.6.4,
// 3.6.5, 4.3.3): indices shifted / offset / mapped through I_TO_I, masked to the buffer's bits
// and written through the index fragment chain (depth, stencil, fog, logic op, IndexMask);
// RGBA formats are INVALID_OPERATION. Expected indices are computed by hand from the spec.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace {

class GlIndexPixels : public ::testing::Test {
  protected:
    static constexpr int kWidth = 8, kHeight = 6;

    void SetUp() override {
        ctx_ = OSMesaCreateContextExt(OSMESA_COLOR_INDEX, 16, 8, 0, nullptr);
        ASSERT_NE(ctx_, nullptr);
        buffer_.assign(kWidth * kHeight, 0xAB);
        ASSERT_TRUE(OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kWidth, kHeight));
        glDisable(GL_DITHER);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glClearIndex(0);
        glClear(GL_COLOR_BUFFER_BIT);
        ASSERT_EQ(glGetError(), GL_NO_ERROR);
    }
    void TearDown() override { OSMesaDestroyContext(ctx_); }

    unsigned at(int x, int y) {
        glFinish();
        return buffer_[static_cast<std::size_t>(y * kWidth + x)];
    }
    /// Draws the unsigned-byte indices `v` (w x h) with the window raster position (x, y).
    static void draw(int x, int y, int w, int h, const std::vector<GLubyte>& v) {
        glWindowPos2i(x, y);
        glDrawPixels(w, h, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, v.data());
    }

    OSMesaContext ctx_ = nullptr;
    std::vector<unsigned char> buffer_;
};

TEST_F(GlIndexPixels, IndicesAreWrittenAsGiven) {
    draw(1, 2, 3, 2, {5, 9, 200, 17, 33, 250});
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    EXPECT_EQ(at(1, 2), 5u);
    EXPECT_EQ(at(2, 2), 9u);
    EXPECT_EQ(at(3, 2), 200u);
    EXPECT_EQ(at(1, 3), 17u);
    EXPECT_EQ(at(2, 3), 33u);
    EXPECT_EQ(at(3, 3), 250u);
    EXPECT_EQ(at(0, 2), 0u); // outside the rectangle
    EXPECT_EQ(at(4, 3), 0u);
}

TEST_F(GlIndexPixels, ShiftAndOffsetThenMaskToEightBits) {
    glPixelTransferi(GL_INDEX_SHIFT, 2);
    glPixelTransferi(GL_INDEX_OFFSET, 3);
    draw(0, 0, 3, 1, {5, 9, 70});
    EXPECT_EQ(at(0, 0), 23u); // 5 * 4 + 3
    EXPECT_EQ(at(1, 0), 39u); // 9 * 4 + 3
    EXPECT_EQ(at(2, 0), 27u); // 70 * 4 + 3 = 283, AND 255 = 27
    // A right shift keeps the fraction (fixed point): 6 / 2 = 3, 7 / 2 = 3.5 rounds to 4 without
    // dither; offset -1 after the shift.
    glPixelTransferi(GL_INDEX_SHIFT, -1);
    glPixelTransferi(GL_INDEX_OFFSET, -1);
    draw(0, 1, 3, 1, {6, 7, 0});
    EXPECT_EQ(at(0, 1), 2u);   // 3 - 1
    EXPECT_EQ(at(1, 1), 3u);   // 3.5 - 1 = 2.5 -> 3
    EXPECT_EQ(at(2, 1), 255u); // -1 AND 255
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlIndexPixels, MapColorLooksUpIToI) {
    const GLuint map[4] = {40, 41, 42, 43};
    glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 4, map);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glPixelTransferi(GL_INDEX_OFFSET, 1);
    draw(0, 0, 3, 1, {0, 1, 6}); // +1 -> 1, 2, 7; AND 3 -> 1, 2, 3
    EXPECT_EQ(at(0, 0), 41u);
    EXPECT_EQ(at(1, 0), 42u);
    EXPECT_EQ(at(2, 0), 43u);
    // I_TO_R .. I_TO_A (RGBA mode) are not used in index mode.
    const GLfloat red[1] = {1.0f};
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 1, red);
    draw(3, 0, 1, 1, {2});
    EXPECT_EQ(at(3, 0), 43u);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlIndexPixels, IndexMaskAndLogicOpApply) {
    glClearIndex(0xA0);
    glClear(GL_COLOR_BUFFER_BIT);
    glIndexMask(0x0F);
    draw(0, 0, 1, 1, {0x35});
    EXPECT_EQ(at(0, 0), 0xA5u); // (0xA0 & ~0x0F) | (0x35 & 0x0F)
    glIndexMask(0xFF);
    glEnable(GL_INDEX_LOGIC_OP);
    glLogicOp(GL_XOR);
    draw(1, 0, 1, 1, {0x3C});
    EXPECT_EQ(at(1, 0), 0x9Cu); // 0xA0 ^ 0x3C
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlIndexPixels, DepthAndStencilTestsApply) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, kWidth, 0, kHeight, -1, 1); // eye z -> window z = (1 - z) / 2... for z in [-1,1]
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    const GLubyte near_index[1] = {60}, far_index[1] = {61};
    glRasterPos3f(1.5f, 1.5f, 0.5f); // ndc z = -0.5: window z 0.25 < 0.5 passes
    glDrawPixels(1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, near_index);
    glRasterPos3f(2.5f, 1.5f, -0.5f); // window z 0.75: fails
    glDrawPixels(1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, far_index);
    EXPECT_EQ(at(1, 1), 60u);
    EXPECT_EQ(at(2, 1), 0u);
    glDisable(GL_DEPTH_TEST);

    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xFF); // fails everywhere: nothing is written
    glStencilOp(GL_KEEP, GL_INCR, GL_INCR);
    draw(4, 4, 1, 1, {99});
    EXPECT_EQ(at(4, 4), 0u);
    glStencilFunc(GL_EQUAL, 0, 0xFF); // passes, and the stencil is incremented
    draw(5, 4, 1, 1, {98});
    EXPECT_EQ(at(5, 4), 98u);
    GLubyte s[2] = {9, 9};
    glReadPixels(4, 4, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    EXPECT_EQ(s[0], 0);
    EXPECT_EQ(s[1], 1);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlIndexPixels, FogAddsTheFogIndex) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, 0, 10);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 2.0f);
    glFogf(GL_FOG_INDEX, 8.0f);
    glRasterPos3f(0, 0, -0.5f); // window (4, 3), raster distance 0.5: f = (2 - 0.5) / 2 = 0.75
    const GLubyte idx[1] = {10};
    glDrawPixels(1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
    EXPECT_EQ(at(4, 3), 12u); // 10 + (1 - 0.75) * 8
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlIndexPixels, RgbaFormatsAreInvalidOperations) {
    const GLubyte px[4] = {1, 2, 3, 4};
    glWindowPos2i(0, 0);
    for (GLenum f :
         {GL_RGBA, GL_RGB, GL_RED, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_BGRA}) {
        glDrawPixels(1, 1, f, GL_UNSIGNED_BYTE, px);
        EXPECT_EQ(glGetError(), GL_INVALID_OPERATION) << std::hex << f;
    }
    EXPECT_EQ(at(0, 0), 0u);
    // Still an enum error first for a bad format.
    glDrawPixels(1, 1, GL_INTENSITY, GL_UNSIGNED_BYTE, px);
    EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
}

TEST_F(GlIndexPixels, CopyPixelsCopiesIndicesThroughTransfer) {
    draw(0, 0, 2, 1, {77, 130});
    glPixelTransferi(GL_INDEX_OFFSET, 200);
    glWindowPos2i(4, 2);
    glCopyPixels(0, 0, 2, 1, GL_COLOR);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    EXPECT_EQ(at(4, 2), 21u); // 77 + 200 = 277, AND 255
    EXPECT_EQ(at(5, 2), 74u); // 130 + 200 = 330, AND 255
    EXPECT_EQ(at(0, 0), 77u); // the source is unchanged
}

TEST_F(GlIndexPixels, BitmapDrawsTheRasterIndex) {
    glIndexi(42);
    glWindowPos2i(2, 5);
    const GLubyte bits[1] = {0xA0}; // pixels 0 and 2 of the row
    glBitmap(3, 1, 0, 0, 0, 0, bits);
    EXPECT_EQ(at(2, 5), 42u);
    EXPECT_EQ(at(3, 5), 0u);
    EXPECT_EQ(at(4, 5), 42u);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlIndexPixels, DisplayListReplaysTheCopiedIndices) {
    std::vector<GLubyte> v = {7, 8};
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glWindowPos2i(6, 0);
    glDrawPixels(2, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, v.data());
    glEndList();
    v = {0, 0}; // the list holds its own copy
    EXPECT_EQ(at(6, 0), 0u);
    glCallList(list);
    EXPECT_EQ(at(6, 0), 7u);
    EXPECT_EQ(at(7, 0), 8u);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

} // namespace
