// OSMesa render in place: for RGBA (UNSIGNED_BYTE, UNSIGNED_SHORT, FLOAT) and RGB_565 client
// buffers Candela draws straight into the client's memory, as Mesa does. The client sees every
// draw without glFinish, what it writes into its buffer is what the next draw blends with,
// OSMESA_Y_UP and OSMESA_ROW_LENGTH place the rows, and a buffer swapped in with
// OSMesaMakeCurrent is drawn on as it is. Other layouts (BGRA, ...) keep delivering at glFinish.
#include "gl_fixture.hpp"

#include <cstdint>
#include <vector>

namespace candela::test {
namespace {

/// A context of `format` with no ancillary buffers, destroyed with the test.
struct Context {
    explicit Context(GLenum format) : c(OSMesaCreateContextExt(format, 0, 0, 0, nullptr)) {}
    ~Context() { OSMesaDestroyContext(c); }
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
    OSMesaContext c;
};

/// A clear of the scissor box (x, y, w, h) to an exact colour, dithering off.
void clear_box(int x, int y, int w, int h, float r, float g, float b, float a) {
    glDisable(GL_DITHER);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, w, h);
    glClearColor(r, g, b, a);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

TEST(OsMesaInPlace, TheClientSeesADrawBeforeGlFinish) {
    Context ctx(OSMESA_RGBA);
    std::vector<std::uint8_t> buf(4 * 4 * 4, 0);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx.c, buf.data(), GL_UNSIGNED_BYTE, 4, 4));
    clear_box(1, 2, 1, 1, 1.0f, 0.2f, 0.6f, 0.4f); // pixel (1, 2), nothing else
    const std::uint8_t* p = &buf[(2 * 4 + 1) * 4];
    EXPECT_EQ(p[0], 255);
    EXPECT_EQ(p[1], 51);
    EXPECT_EQ(p[2], 153);
    EXPECT_EQ(p[3], 102);
    EXPECT_EQ(buf[0], 0); // (0, 0) untouched
    GLint w = 0, h = 0, format = 0;
    void* color = nullptr;
    ASSERT_TRUE(OSMesaGetColorBuffer(ctx.c, &w, &h, &format, &color));
    EXPECT_EQ(color, buf.data());
}

TEST(OsMesaInPlace, WhatTheClientWritesIsWhatTheNextDrawBlendsWith) {
    Context ctx(OSMESA_RGBA);
    std::vector<std::uint8_t> buf(2 * 2 * 4, 0);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx.c, buf.data(), GL_UNSIGNED_BYTE, 2, 2));
    glFinish();
    for (std::size_t i = 0; i < buf.size(); i += 4) { // the program paints its own background
        buf[i + 0] = 200, buf[i + 1] = 100, buf[i + 2] = 0, buf[i + 3] = 255;
    }
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT); // destination - (10, 20, 30, 5): order matters
    glColor4ub(10, 20, 30, 5);
    glRecti(-1, -1, 1, 1);
    glFinish();
    for (std::size_t i = 0; i < buf.size(); i += 4) {
        EXPECT_EQ(buf[i + 0], 190);
        EXPECT_EQ(buf[i + 1], 80);
        EXPECT_EQ(buf[i + 2], 0); // 0 - 30 clamps
        EXPECT_EQ(buf[i + 3], 250);
    }
    std::uint8_t read[4] = {};
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, read);
    EXPECT_EQ(read[0], 190);
}

TEST(OsMesaInPlace, YDownAndRowLengthPlaceTheRowsAndLeaveThePadding) {
    Context ctx(OSMESA_RGBA);
    const int row_length = 5, w = 3, h = 2;
    std::vector<std::uint8_t> buf(static_cast<std::size_t>(row_length * h * 4), 7);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx.c, buf.data(), GL_UNSIGNED_BYTE, w, h));
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, row_length);
    clear_box(0, 0, w, h, 0, 0, 0, 0);
    clear_box(0, 0, 1, 1, 1, 1, 1, 1); // GL's bottom-left pixel: the last client row
    EXPECT_EQ(buf[(1 * row_length + 0) * 4], 255);
    EXPECT_EQ(buf[(0 * row_length + 0) * 4], 0);
    EXPECT_EQ(buf[(0 * row_length + 3) * 4], 7); // beyond the width: the client's bytes
    EXPECT_EQ(buf[(1 * row_length + 4) * 4 + 3], 7);
    std::uint8_t read[4] = {};
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, read);
    EXPECT_EQ(read[0], 255);
    // Switching back to bottom-up rows reads the same memory the other way round.
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    glReadPixels(0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, read);
    EXPECT_EQ(read[0], 255);
}

TEST(OsMesaInPlace, ASwappedBufferIsDrawnOnAsItIs) {
    Context ctx(OSMESA_RGBA);
    std::vector<std::uint8_t> first(2 * 2 * 4, 0), second(2 * 2 * 4, 90);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx.c, first.data(), GL_UNSIGNED_BYTE, 2, 2));
    clear_box(0, 0, 2, 2, 1, 0, 0, 1);
    glFinish();
    ASSERT_TRUE(OSMesaMakeCurrent(ctx.c, second.data(), GL_UNSIGNED_BYTE, 2, 2));
    std::uint8_t read[4] = {};
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, read);
    EXPECT_EQ(read[0], 90); // the new buffer's own content, not the old image
    clear_box(1, 1, 1, 1, 0, 1, 0, 1);
    glFinish();
    EXPECT_EQ(first[0], 255); // the first buffer keeps its frame
    EXPECT_EQ(first[(1 * 2 + 1) * 4 + 1], 0);
    EXPECT_EQ(second[(1 * 2 + 1) * 4 + 1], 255);
    EXPECT_EQ(second[0], 90);
}

TEST(OsMesaInPlace, ShortFloatAnd565BuffersHoldTheStoredValues) {
    {
        Context ctx(OSMESA_RGBA);
        std::vector<std::uint16_t> buf(4, 0);
        ASSERT_TRUE(OSMesaMakeCurrent(ctx.c, buf.data(), GL_UNSIGNED_SHORT, 1, 1));
        clear_box(0, 0, 1, 1, 1.0f, 0.5f, 0.0f, 0.25f);
        EXPECT_EQ(buf[0], 65535);
        EXPECT_EQ(buf[1], 32768);
        EXPECT_EQ(buf[2], 0);
        EXPECT_EQ(buf[3], 16384);
    }
    {
        Context ctx(OSMESA_RGBA);
        std::vector<float> buf(4, -1.0f);
        ASSERT_TRUE(OSMesaMakeCurrent(ctx.c, buf.data(), GL_FLOAT, 1, 1));
        clear_box(0, 0, 1, 1, 0.25f, 0.5f, 0.75f, 1.0f);
        EXPECT_EQ(buf[0], 0.25f);
        EXPECT_EQ(buf[2], 0.75f);
    }
    {
        Context ctx(OSMESA_RGB_565);
        std::vector<std::uint16_t> buf(1, 0);
        ASSERT_TRUE(OSMesaMakeCurrent(ctx.c, buf.data(), GL_UNSIGNED_SHORT_5_6_5, 1, 1));
        clear_box(0, 0, 1, 1, 1.0f, 0.0f, 1.0f, 1.0f);
        EXPECT_EQ(buf[0], 0xF81F); // R in the high five bits, B in the low five
    }
}

TEST(OsMesaInPlace, BgraStillDeliversAtGlFinish) {
    Context ctx(OSMESA_BGRA);
    std::vector<std::uint8_t> buf(4, 9);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx.c, buf.data(), GL_UNSIGNED_BYTE, 1, 1));
    clear_box(0, 0, 1, 1, 1.0f, 0.0f, 0.2f, 1.0f);
    EXPECT_EQ(buf[0], 9); // not yet: Candela holds the image in its own RGBA8 plane
    glFinish();
    EXPECT_EQ(buf[0], 51); // B first
    EXPECT_EQ(buf[2], 255);
}

TEST(OsMesaInPlace, ARowLengthShorterThanTheWidthFallsBackToDelivery) {
    Context ctx(OSMESA_RGBA);
    std::vector<std::uint8_t> buf(4 * 4, 3);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx.c, buf.data(), GL_UNSIGNED_BYTE, 2, 2));
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 1); // rows overlap: no in-place layout
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    clear_box(0, 0, 2, 2, 1, 1, 1, 1);
    glFinish(); // delivered row by row, each row overwriting part of the one before
    EXPECT_EQ(buf[0], 255);
}

} // namespace
} // namespace candela::test
