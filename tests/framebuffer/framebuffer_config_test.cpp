// Framebuffer configurations: formats, optional planes, clears with scissor and masks, glAccum.
#include "candela/framebuffer.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace candela {
namespace {

TEST(FramebufferConfig, RejectsBadBitCountsWithAMessage) {
    FramebufferConfig c{4, 4};
    c.depth_bits = 12;
    try {
        Framebuffer fb(c);
        FAIL() << "accepted depth_bits 12";
    } catch (const FramebufferError& e) {
        EXPECT_NE(std::string(e.what()).find("depth_bits 12"), std::string::npos);
    }
    c.depth_bits = 24;
    c.stencil_bits = 4;
    EXPECT_THROW(Framebuffer{c}, FramebufferError);
    c.stencil_bits = 0;
    c.accum_bits = 8;
    EXPECT_THROW(Framebuffer{c}, FramebufferError);
}

TEST(FramebufferConfig, PlanesExistAsConfigured) {
    Framebuffer plain(3, 2);
    EXPECT_TRUE(plain.has_depth());
    EXPECT_FALSE(plain.has_stencil());
    EXPECT_FALSE(plain.has_accum());
    EXPECT_THROW(plain.stencil(0, 0), FramebufferError);
    EXPECT_THROW(plain.accum(AccumOp::Add, 1, std::nullopt, {}), FramebufferError);
    FramebufferConfig c{3, 2, PixelFormat::Rgb565, 16, 8, 16};
    Framebuffer fb(c);
    EXPECT_TRUE(fb.has_stencil() && fb.has_accum());
    EXPECT_EQ(fb.depth_max(), 65535u);
    EXPECT_EQ(fb.depth(1, 1), 65535u);
    EXPECT_THROW(fb.color_row(0), FramebufferError); // direct rows are RGBA8's
    fb.clear_depth(0.5);
    EXPECT_EQ(fb.depth(0, 0), 32768u); // 32767.5 rounds up
}

TEST(FramebufferConfig, ReadColorDecodesEveryFormat) {
    Framebuffer h(FramebufferConfig{2, 2, PixelFormat::Rgba16F});
    h.store_color(1, 0, {1.5f, -0.25f, 0.5f, 2}, /*clamp=*/false);
    EXPECT_EQ(h.read_color(1, 0).r, 1.5f);
    EXPECT_EQ(h.read_color(1, 0).g, -0.25f);
    h.store_color(1, 0, {1.5f, -0.25f, 0.5f, 2}, /*clamp=*/true);
    EXPECT_EQ(h.read_color(1, 0).r, 1.0f);
    Framebuffer s(FramebufferConfig{2, 2, PixelFormat::Srgb8Alpha8});
    s.store_color(0, 1, {0.5f, 0.2f, 0.0f, 0.5f});
    EXPECT_EQ(s.pixel(0, 1).r, srgb8_encode(0.5f));  // pixel(): the encoded bytes
    EXPECT_NEAR(s.read_color(0, 1).r, 0.5f, 0.003f); // read_color: linear
    Framebuffer p(FramebufferConfig{2, 2, PixelFormat::Rgb565});
    p.store_color(0, 0, {1, 0.5f, 0.25f, 0.3f});
    const Rgba c = p.read_color(0, 0);
    EXPECT_EQ(c.r, 1.0f);
    EXPECT_FLOAT_EQ(c.g, 32 / 63.0f); // 31.5 rounds up
    EXPECT_FLOAT_EQ(c.b, 8 / 31.0f);  // 7.75 -> 8
    EXPECT_EQ(c.a, 1.0f);             // no alpha channel reads 1
}

TEST(FramebufferClear, ScissorAndColourMask) {
    for (PixelFormat f : {PixelFormat::Rgba8, PixelFormat::Rgba4444, PixelFormat::Rgba32F}) {
        Framebuffer fb(FramebufferConfig{6, 5, f});
        fb.clear_color({0.2f, 0.4f, 0.6f, 0.8f});
        ClearRequest q;
        q.color = true;
        q.color_value = {1, 0, 1, 0};
        q.color_mask = {true, false, true, false};
        q.scissor = ViewportRect{2, 1, 3, 10}; // reaches past the top: clipped
        fb.clear(q);
        const Rgba in = fb.read_color(3, 4), out = fb.read_color(1, 4), below = fb.read_color(3, 0);
        const Rgba orig = fb.read_color(5, 0);
        EXPECT_EQ(in.r, 1.0f);
        EXPECT_EQ(in.g, orig.g); // masked: kept
        EXPECT_EQ(in.b, 1.0f);
        EXPECT_EQ(in.a, orig.a);
        EXPECT_EQ(out.r, orig.r); // outside the scissor box
        EXPECT_EQ(below.b, orig.b);
        EXPECT_EQ(fb.read_color(5, 4).r, orig.r) << "x = 5 is outside [2, 5)";
    }
}

TEST(FramebufferClear, DepthMaskStencilMaskAndAccum) {
    FramebufferConfig c{4, 4};
    c.stencil_bits = 8;
    c.accum_bits = 16;
    Framebuffer fb(c);
    ClearRequest q;
    q.depth = q.stencil = q.accum = true;
    q.depth_value = 0.25;
    q.depth_mask = false;
    q.stencil_value = 0x1FF; // the low 8 bits: 0xFF
    q.stencil_mask = 0x3C;
    q.accum_value = {-0.5f, 0.25f, 1, -1};
    q.scissor = ViewportRect{0, 0, 2, 2};
    fb.clear(q);
    EXPECT_EQ(fb.depth(0, 0), kDepthMax); // depth mask off
    EXPECT_EQ(fb.stencil(1, 1), 0x3Cu);
    EXPECT_EQ(fb.stencil(3, 3), 0u);
    EXPECT_NEAR(fb.accum_buffer().value_at(1, 0).r, -0.5f, 1e-4);
    EXPECT_EQ(fb.accum_buffer().value_at(3, 0).r, 0.0f);
    q.depth_mask = true;
    fb.clear(q);
    EXPECT_EQ(fb.depth(0, 0), depth_to_fixed(0.25));
}

TEST(FramebufferAccum, LoadAccumAddMultReturnWithNegativeValues) {
    FramebufferConfig c{3, 3};
    c.accum_bits = 16;
    Framebuffer fb(c);
    fb.clear_color({0.2f, 0.4f, 0.6f, 0.8f});
    fb.accum(AccumOp::Load, 0.5f, std::nullopt, {});   // (0.1, 0.2, 0.3, 0.4)
    fb.accum(AccumOp::Accum, -1.0f, std::nullopt, {}); // (-0.1, -0.2, -0.3, -0.4)
    fb.accum(AccumOp::Add, 0.3f, std::nullopt, {});    // (0.2, 0.1, 0, -0.1)
    fb.accum(AccumOp::Mult, -2.0f, std::nullopt, {});  // (-0.4, -0.2, 0, 0.2)
    const Rgba a = fb.accum_buffer().value_at(1, 1);
    // 0.2, 0.4, 0.6, 0.8 are read back from RGBA8 (51/255 ...), the rest is 16-bit quantization.
    const float r8 = 51 / 255.0f, g8 = 102 / 255.0f, b8 = 153 / 255.0f, a8 = 204 / 255.0f;
    EXPECT_NEAR(a.r, -2 * (0.5f * r8 - r8 + 0.3f), 3e-4);
    EXPECT_NEAR(a.g, -2 * (0.5f * g8 - g8 + 0.3f), 3e-4);
    EXPECT_NEAR(a.b, -2 * (0.5f * b8 - b8 + 0.3f), 3e-4);
    EXPECT_NEAR(a.a, -2 * (0.5f * a8 - a8 + 0.3f), 3e-4);
    // RETURN -1 through a mask without green, inside a scissor box: clamp(-acc) to [0, 1].
    fb.accum(AccumOp::Return, -1.0f, ViewportRect{1, 1, 2, 2}, ColorMask{true, false, true, true});
    const Rgba8 p = fb.pixel(2, 2);
    EXPECT_EQ(p.r, to_unorm8(-a.r));
    EXPECT_EQ(p.g, 102);                                   // masked
    EXPECT_EQ(p.b, to_unorm8(-a.b));                       // 0
    EXPECT_EQ(p.a, 0);                                     // -0.2 clamps to 0
    EXPECT_EQ(fb.pixel(0, 0), (Rgba8{51, 102, 153, 204})); // outside the box
}

TEST(FramebufferClear, DitheredClearStaysWithinOneLsb) {
    Framebuffer fb(FramebufferConfig{4, 4, PixelFormat::Rgb565});
    ClearRequest q;
    q.color = true;
    q.dither = true;
    q.color_value = {10.5f / 31, 0, 0, 1};
    fb.clear(q);
    int low = 0, high = 0;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const float r = fb.read_color(x, y).r * 31;
            low += std::abs(r - 10) < 1e-4f;
            high += std::abs(r - 11) < 1e-4f;
        }
    EXPECT_EQ(low, 8);
    EXPECT_EQ(high, 8);
}

TEST(FramebufferClear, DitheredScissoredClearIsThePerPixelDither) {
    // The clear packs the 4x4 pattern once; every pixel must equal dithering it on its own,
    // also where the scissor box starts off the 4x4 grid.
    for (PixelFormat f : {PixelFormat::Rgba8, PixelFormat::Rgb565, PixelFormat::Rgba4444}) {
        Framebuffer fb(FramebufferConfig{9, 7, f});
        fb.clear_color({0, 0, 0, 0});
        ClearRequest q;
        q.color = true;
        q.dither = true;
        q.color_value = {0.3f, 0.61f, 0.07f, 0.55f};
        q.scissor = ViewportRect{3, 1, 5, 5};
        fb.clear(q);
        for (int y = 0; y < 7; ++y)
            for (int x = 0; x < 9; ++x) {
                const bool inside = x >= 3 && x < 8 && y >= 1 && y < 6;
                Framebuffer one(FramebufferConfig{9, 7, f});
                one.store_color(x, y,
                                inside ? dither_for_format(fb.format_info(), q.color_value, x, y)
                                       : Rgba{0, 0, 0, 0});
                EXPECT_EQ(fb.read_color(x, y), one.read_color(x, y)) << x << "," << y;
            }
    }
}

} // namespace
} // namespace candela

namespace candela {
namespace {

TEST(FramebufferConfig, CopiesAreIndependentValues) {
    FramebufferConfig c{2, 2, PixelFormat::Rgb565};
    c.stencil_bits = 8;
    c.accum_bits = 16;
    Framebuffer a(c);
    a.store_color(1, 1, {1, 0, 0, 1});
    a.set_stencil(1, 1, 9);
    Framebuffer b = a;
    b.store_color(1, 1, {0, 1, 0, 1});
    EXPECT_EQ(a.read_color(1, 1).r, 1.0f);
    EXPECT_EQ(b.read_color(1, 1).g, 1.0f);
    EXPECT_EQ(b.stencil(1, 1), 9u);
    EXPECT_TRUE(b.has_accum());
}

} // namespace
} // namespace candela

namespace candela {
namespace {

TEST(FramebufferIndex, ClearsByIndexThroughMaskAndScissorAndShowsThePalette) {
    FramebufferConfig c{4, 4};
    c.index_bits = 12;
    Framebuffer fb(c);
    EXPECT_TRUE(fb.index_mode());
    ClearRequest q;
    q.color = true;
    q.index_value = 4096 + 0x2B7 + 0.4f; // rounds to 0x12B7, keeps 12 bits
    fb.clear(q);
    EXPECT_EQ(fb.index(3, 3), 0x2B7u);
    q.index_value = 0xFFF;
    q.index_mask = 0x00F;
    q.scissor = ViewportRect{1, 1, 2, 2};
    fb.clear(q);
    EXPECT_EQ(fb.index(1, 1), 0x2BFu);
    EXPECT_EQ(fb.index(0, 0), 0x2B7u); // outside the scissor box
    Palette p(12);
    p.set(0x2BF, {0.25f, 0.5f, 0.75f, 1});
    fb.set_palette(p);
    EXPECT_EQ(fb.pixel(1, 1), (Rgba8{64, 128, 191, 255}));
    EXPECT_EQ(fb.to_image().at(1, 2, 1), 128); // row 1 from the bottom is image row 2 of 4
    EXPECT_THROW(fb.set_palette(Palette(8)), FramebufferError);
    EXPECT_THROW(fb.clear_color({1, 0, 0, 1}), FramebufferError);
}

TEST(FramebufferIndex, ConfigurationErrorsNameTheField) {
    FramebufferConfig c{4, 4};
    c.index_bits = 10;
    EXPECT_THROW(Framebuffer{c}, FramebufferError);
    c.index_bits = 8;
    c.accum_bits = 16; // accumulation is RGBA only
    EXPECT_THROW(Framebuffer{c}, FramebufferError);
    c.accum_bits = 0;
    c.depth_bits = 32;
    EXPECT_NO_THROW(Framebuffer{c});
}

TEST(FramebufferAccum, ReturnIsDitheredWhenAsked) {
    // Dithering applies to channels narrower than 8 bits (dither.hpp): RGB565 here.
    FramebufferConfig c{4, 4, PixelFormat::Rgb565};
    c.accum_bits = 16;
    Framebuffer fb(c);
    fb.clear_color({0.5f, 0.25f, 0.75f, 1}); // stored red 16/31; ACCUM/LOAD read it back
    fb.accum(AccumOp::Load, 1.0f, std::nullopt, {});
    // RETURN 0.3: red 16/31 * 0.3 * 31 = 4.8 codes (the accumulation buffer's 16 bits keep it)
    const double codes = fb.accum_buffer().value_at(0, 0).r * 0.3 * 31;
    ASSERT_GT(codes - std::floor(codes), 0.1); // not near a code: dithering has work to do
    fb.accum(AccumOp::Return, 0.3f, std::nullopt, {}, false);
    const auto red = [&](int x, int y) {
        return static_cast<int>(std::lround(fb.read_color(x, y).r * 31));
    };
    EXPECT_EQ(red(0, 0), std::lround(codes));
    EXPECT_EQ(red(3, 2), std::lround(codes));
    fb.accum(AccumOp::Return, 0.3f, std::nullopt, {}, true);
    int sum = 0, ups = 0;
    const int low = static_cast<int>(std::floor(codes));
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            EXPECT_TRUE(red(x, y) == low || red(x, y) == low + 1) << red(x, y);
            sum += red(x, y);
            ups += red(x, y) == low + 1;
        }
    EXPECT_GT(ups, 0);                        // some round up ...
    EXPECT_LT(ups, 16);                       // ... not all
    EXPECT_NEAR(sum / 16.0, codes, 1.0 / 16); // the 4x4 block averages to the value
}

} // namespace
} // namespace candela
