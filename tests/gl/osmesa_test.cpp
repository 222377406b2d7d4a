// OSMesa contexts: argument checks, delivery into the client buffer in every format and row
// order, glReadPixels packing.
#include "gl_fixture.hpp"

#include <cstdint>
#include <cstring>

namespace candela::test {
namespace {

/// Clears the bottom-left quadrant (scissored) to `c`, the rest to (0.25, 0.5, 0.75, 1).
void clear_two_colors(float r, float g, float b, float a, int w, int h) {
    glDisable(GL_DITHER); // exact rounding (clears are dithered like fragments when enabled)
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, w / 2, h / 2);
    glClearColor(r, g, b, a);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glFinish();
}

TEST(OsMesa, MakeCurrentChecksItsArguments) {
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    ASSERT_NE(c, nullptr);
    unsigned char buf[16 * 4];
    EXPECT_FALSE(OSMesaMakeCurrent(c, nullptr, GL_UNSIGNED_BYTE, 4, 4));
    EXPECT_FALSE(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 0, 4));
    EXPECT_FALSE(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_SHORT_5_6_5, 4, 4)); // RGBA needs bytes
    EXPECT_TRUE(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 4));
    EXPECT_EQ(OSMesaGetCurrentContext(), c);
    GLint w = 0, fmt = 0;
    OSMesaGetIntegerv(OSMESA_WIDTH, &w);
    OSMesaGetIntegerv(OSMESA_FORMAT, &fmt);
    EXPECT_EQ(w, 4);
    EXPECT_EQ(fmt, OSMESA_RGBA);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    EXPECT_EQ(vp[2], 4); // the first binding sets the viewport to the drawable
    OSMesaDestroyContext(c);
    EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
    EXPECT_EQ(OSMesaCreateContextExt(0x1234, 16, 0, 0, nullptr), nullptr);
}

TEST(OsMesa, DeliversRgbaBottomRowFirstByDefault) {
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    std::vector<unsigned char> buf(4 * 4 * 4, 0);
    ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 4, 4));
    clear_two_colors(1.0f, 0.0f, 0.2f, 0.6f, 4, 4);
    const unsigned char* bottom_left = &buf[0];
    const unsigned char* top_right = &buf[(3 * 4 + 3) * 4];
    EXPECT_EQ(bottom_left[0], 255);
    EXPECT_EQ(bottom_left[2], 51);  // 0.2 * 255
    EXPECT_EQ(bottom_left[3], 153); // 0.6 * 255
    EXPECT_EQ(top_right[0], 64);    // round(0.25 * 255) = 64 (63.75)
    EXPECT_EQ(top_right[1], 128);   // 127.5 rounds up
    EXPECT_EQ(top_right[2], 191);
    OSMesaDestroyContext(c);
}

TEST(OsMesa, YDownAndRowLengthAndBgra) {
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_BGRA, 0, 0, 0, nullptr);
    const int row_length = 6;
    std::vector<unsigned char> buf(row_length * 4 * 4, 7);
    ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 4, 4));
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, row_length);
    clear_two_colors(1.0f, 0.0f, 0.2f, 0.6f, 4, 4);
    const unsigned char* bottom_left = &buf[(3 * row_length + 0) * 4]; // last client row
    EXPECT_EQ(bottom_left[0], 51);                                     // B first
    EXPECT_EQ(bottom_left[2], 255);
    EXPECT_EQ(buf[(0 * row_length + 0) * 4 + 0], 191); // top row, background blue
    EXPECT_EQ(buf[(0 * row_length + 5) * 4], 7);       // padding beyond the width untouched
    OSMesaDestroyContext(c);
}

TEST(OsMesa, Rgb565AndFloatBuffers) {
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGB_565, 0, 0, 0, nullptr);
    std::vector<std::uint16_t> b565(4 * 4, 0);
    ASSERT_TRUE(OSMesaMakeCurrent(c, b565.data(), GL_UNSIGNED_SHORT_5_6_5, 4, 4));
    clear_two_colors(1.0f, 0.0f, 0.2f, 0.6f, 4, 4);
    // 0.2 -> 51/255 -> round(51 * 31 / 255) = 6; red 31; green 0.
    EXPECT_EQ(b565[0], (31 << 11) | (0 << 5) | 6);
    OSMesaDestroyContext(c);

    OSMesaContext f = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    std::vector<float> bf(4 * 4 * 4, -1.0f);
    ASSERT_TRUE(OSMesaMakeCurrent(f, bf.data(), GL_FLOAT, 4, 4));
    clear_two_colors(1.0f, 0.0f, 0.2f, 0.6f, 4, 4);
    EXPECT_FLOAT_EQ(bf[2], 0.2f); // a float colour buffer: no 8-bit step in between
    GLint red_bits = 0;
    glGetIntegerv(GL_RED_BITS, &red_bits);
    EXPECT_EQ(red_bits, 32);
    OSMesaDestroyContext(f);
}

/// Draws a full-window quad of colour (r, g, b, a) with additive blending over a clear colour
/// (0.75, 0.5, 0.25, 1): sums beyond 1 survive only in an unclamped float buffer.
void add_over_clear(float r, float g, float b, float a) {
    glDisable(GL_DITHER);
    glClearColor(0.75f, 0.5f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4f(r, g, b, a);
    glRectf(-1, -1, 1, 1);
    glFinish();
}

TEST(OsMesa, FloatBufferKeepsValuesBeyondOneUntilColorClampIsOn) {
    OSMesaContext f = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    std::vector<float> bf(4 * 4 * 4, -1.0f);
    ASSERT_TRUE(OSMesaMakeCurrent(f, bf.data(), GL_FLOAT, 4, 4));
    add_over_clear(0.5f, 0.75f, 0.125f, 0.5f);
    EXPECT_FLOAT_EQ(bf[0], 1.25f); // FIXED_ONLY: a float buffer is not clamped
    EXPECT_FLOAT_EQ(bf[1], 1.25f);
    EXPECT_FLOAT_EQ(bf[2], 0.375f);
    EXPECT_FLOAT_EQ(bf[3], 1.5f);
    OSMesaColorClamp(GL_TRUE); // Mesa: CLAMP_FRAGMENT_COLOR = TRUE
    GLint clamp = 0;
    glGetIntegerv(GL_CLAMP_FRAGMENT_COLOR, &clamp);
    EXPECT_EQ(clamp, GL_TRUE);
    add_over_clear(0.5f, 0.75f, 0.125f, 0.5f);
    EXPECT_FLOAT_EQ(bf[0], 1.0f);
    EXPECT_FLOAT_EQ(bf[2], 0.375f);
    OSMesaColorClamp(GL_FALSE); // back to FIXED_ONLY
    glGetIntegerv(GL_CLAMP_FRAGMENT_COLOR, &clamp);
    EXPECT_EQ(clamp, GL_FIXED_ONLY);
    OSMesaDestroyContext(f);
}

TEST(OsMesa, ShortBufferRendersAtSixteenBits) {
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_BGRA, 0, 0, 0, nullptr);
    std::vector<std::uint16_t> b(4 * 4 * 4, 0);
    ASSERT_TRUE(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_SHORT, 4, 4));
    // 0.3 has no 8-bit code; at 16 bits 0.3f (0.30000001) * 65535 = 19660.5008 -> 19661.
    clear_two_colors(0.3f, 0.0f, 0.9f, 1.0f, 4, 4);
    EXPECT_EQ(b[0], 58981); // blue first (BGRA): 0.9f is 0.89999998, * 65535 = 58981.4985
    EXPECT_EQ(b[2], 19661);
    GLint green_bits = 0;
    glGetIntegerv(GL_GREEN_BITS, &green_bits);
    EXPECT_EQ(green_bits, 16);
    // In an unorm buffer the sum is clamped whatever the clamp setting.
    add_over_clear(0.5f, 0.75f, 0.125f, 0.5f);
    EXPECT_EQ(b[2], 65535);
    OSMesaDestroyContext(c);
}

TEST(OsMesa, AncillaryBuffersAsRequestedAndColorIndexRefused) {
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 8, 16, nullptr);
    ASSERT_NE(c, nullptr);
    unsigned char buf[4 * 4 * 4];
    ASSERT_TRUE(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 4));
    GLint depth = 0, stencil = 0, accum = 0;
    glGetIntegerv(GL_DEPTH_BITS, &depth);
    glGetIntegerv(GL_STENCIL_BITS, &stencil);
    glGetIntegerv(GL_ACCUM_RED_BITS, &accum);
    EXPECT_EQ(depth, 24); // with stencil, Mesa packs a 24-bit depth plane (osmesa_planes.hpp)
    EXPECT_EQ(stencil, 8);
    EXPECT_EQ(accum, 16);
    // Accumulation: LOAD 0.5 of a cleared colour, ADD -0.25, RETURN 2 -> 2 * (0.5 c - 0.25).
    glDisable(GL_DITHER);
    glClearColor(1.0f, 0.8f, 0.4f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_LOAD, 0.5f);
    glAccum(GL_ADD, -0.25f);
    glAccum(GL_RETURN, 2.0f);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    GLfloat px[4];
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_FLOAT, px);
    EXPECT_NEAR(px[0], 0.5f, 1.0f / 255);
    EXPECT_NEAR(px[1], 0.3f, 1.0f / 255);
    EXPECT_NEAR(px[2], 0.0f, 1.0f / 255); // 2 * (0.2 - 0.25) < 0 clamps to 0
    glAccum(GL_RETURN + 7, 1.0f);
    EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
    OSMesaDestroyContext(c);
    OSMesaContext n = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    unsigned char nb[4 * 4 * 4];
    ASSERT_TRUE(OSMesaMakeCurrent(n, nb, GL_UNSIGNED_BYTE, 4, 4));
    glAccum(GL_LOAD, 1.0f); // no accumulation buffer
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    OSMesaDestroyContext(n);
    // OSMESA_COLOR_INDEX contexts: tests/gl/color_index_test.cpp
}

/// The bits a context reports for a request, or -1 for all when it is refused.
struct ReportedBits {
    GLint depth = -1, stencil = -1, accum = -1;
    bool operator==(const ReportedBits&) const = default;
};

ReportedBits reported_bits(OSMesaContext c) {
    ReportedBits r;
    if (!c) return r;
    unsigned char buf[4 * 4 * 4];
    EXPECT_TRUE(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 4));
    glGetIntegerv(GL_DEPTH_BITS, &r.depth);
    glGetIntegerv(GL_STENCIL_BITS, &r.stencil);
    glGetIntegerv(GL_ACCUM_ALPHA_BITS, &r.accum);
    OSMesaDestroyContext(c);
    return r;
}

ReportedBits ext_bits(GLint depth, GLint stencil, GLint accum) {
    return reported_bits(OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, nullptr));
}

// Values measured with Mesa 22.3 (llvmpipe); examples/context_bits compares the whole range
// with Mesa as a differential test (mesa_diff_context_bits).
TEST(OsMesa, ContextPlanesAsMesaGrantsThem) {
    const ReportedBits refused;
    EXPECT_EQ(ext_bits(32, 0, 0), (ReportedBits{24, 0, 0})); // no 32-bit depth: 24, as Mesa
    EXPECT_EQ(ext_bits(33, 9, 17), (ReportedBits{24, 8, 16}));
    EXPECT_EQ(ext_bits(INT32_MAX, INT32_MAX, INT32_MAX), (ReportedBits{24, 8, 16}));
    EXPECT_EQ(ext_bits(23, 0, 0), (ReportedBits{16, 0, 0}));
    EXPECT_EQ(ext_bits(15, 0, 0), (ReportedBits{0, 0, 0}));  // Mesa grants no depth below 16
    EXPECT_EQ(ext_bits(1, 1, 1), (ReportedBits{24, 8, 16})); // stencil packs with depth 24
    EXPECT_EQ(ext_bits(0, 1, 0), (ReportedBits{0, 8, 0}));
    EXPECT_EQ(ext_bits(-1, 0, 0), refused);
    EXPECT_EQ(ext_bits(0, -1, 0), refused);
    EXPECT_EQ(ext_bits(0, 0, -1), refused);
    EXPECT_EQ(reported_bits(OSMesaCreateContext(OSMESA_RGBA, nullptr)), (ReportedBits{24, 8, 0}));
    const int none[] = {0};
    EXPECT_EQ(reported_bits(OSMesaCreateContextAttribs(none, nullptr)), (ReportedBits{0, 0, 0}));
    const int d32[] = {OSMESA_DEPTH_BITS, 32, OSMESA_ACCUM_BITS, 17, 0};
    EXPECT_EQ(reported_bits(OSMesaCreateContextAttribs(d32, nullptr)), (ReportedBits{24, 0, 16}));
    const int negative[] = {OSMESA_STENCIL_BITS, -1, 0};
    EXPECT_EQ(reported_bits(OSMesaCreateContextAttribs(negative, nullptr)), refused);
}

using GlReadPixels = GlTest;

TEST_F(GlReadPixels, PacksFormatsTypesAndAlignment) {
    clear_two_colors(1.0f, 0.0f, 0.2f, 0.6f, kWidth, kHeight);
    unsigned char rgb[2 * 3 * 2 + 2 + 8] = {};
    glPixelStorei(GL_PACK_ALIGNMENT, 4); // rows of 2 RGB pixels = 6 bytes, padded to 8
    glReadPixels(3, 2, 2, 2, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    EXPECT_EQ(rgb[0], 255); // (3,2) is inside the scissored quadrant
    EXPECT_EQ(rgb[3], 64);  // (4,2) is outside
    EXPECT_EQ(rgb[8], 64);  // second row (y = 3) starts at byte 8
    GLfloat lum = 0;
    glReadPixels(0, 0, 1, 1, GL_LUMINANCE, GL_FLOAT, &lum);
    EXPECT_FLOAT_EQ(lum, 1.0f); // R + G + B clamped
    GLushort a16 = 0;
    glReadPixels(0, 0, 1, 1, GL_ALPHA, GL_UNSIGNED_SHORT, &a16);
    EXPECT_EQ(a16, 153 * 257);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, rgb); // 5_6_5 is RGB only
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    glPixelStorei(GL_PACK_ALIGNMENT, 3);
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
}

} // namespace
} // namespace candela::test
