// Per-fragment operations in the pipeline: alpha test, stencil (two-sided, fail/zfail/zpass,
// masks), depth moved behind the tests that discard, blending (float reference and the exact
// fixed-point path), logic op, colour mask, dither.
#include "textured_scene.hpp"

#include "candela/blend.hpp"
#include "candela/fragment_fixed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace candela {
namespace {

using namespace test;

void quad(Renderer& r, const RenderState& s, Framebuffer& fb, float x0, float y0, float x1,
          float y1, Rgba c, float z = 0) {
    Mesh m;
    m.vertex(x0, y0, z, c);
    m.vertex(x1, y0, z, c);
    m.vertex(x1, y1, z, c);
    m.vertex(x0, y1, z, c);
    r.draw(s, PrimitiveType::Quads, m.stream(), fb);
}

TEST(AlphaTestRender, ComparesInTheBuffersFixedPoint) {
    // ref 0.5 is code 128 (127.5 rounds up); alpha 0.502 is code 128 too, so GREATER fails in
    // fixed point although 0.502 > 0.5 in float (spec 4.1.4). 0.51 (code 130) passes.
    Renderer r(RendererOptions{1});
    RenderState s = window_state(8, 8);
    s.fragment.alpha_test.enabled = true;
    s.fragment.alpha_test.func = CompareFunc::Greater;
    s.fragment.alpha_test.set_ref(0.5f);
    Framebuffer fb(8, 8);
    quad(r, s, fb, 0, 0, 4, 8, {1, 0, 0, 0.502f});
    quad(r, s, fb, 4, 0, 8, 8, {0, 1, 0, 0.51f});
    EXPECT_EQ(fb.pixel(1, 1), (Rgba8{0, 0, 0, 0}));
    EXPECT_EQ(fb.pixel(6, 1), to_rgba8({0, 1, 0, 0.51f}));
    // A float buffer compares in float: 0.502 > 0.5 passes.
    Framebuffer ff(FramebufferConfig{8, 8, PixelFormat::Rgba32F});
    quad(r, s, ff, 0, 0, 4, 8, {1, 0, 0, 0.502f});
    EXPECT_FLOAT_EQ(ff.read_color(1, 1).a, 0.502f);
}

TEST(AlphaTestRender, DepthIsTestedAfterTheAlphaTest) {
    // A fragment the alpha test discards must not write depth (early depth would).
    Renderer r(RendererOptions{1});
    RenderState s = window_state(8, 8);
    s.depth.test_enabled = true;
    s.fragment.alpha_test.enabled = true;
    s.fragment.alpha_test.func = CompareFunc::GreaterEqual;
    s.fragment.alpha_test.set_ref(0.5f);
    Framebuffer fb(8, 8);
    quad(r, s, fb, 0, 0, 8, 8, {1, 1, 1, 0.25f}, 0.5f); // discarded, in front
    EXPECT_EQ(fb.depth(3, 3), kDepthMax);
    quad(r, s, fb, 0, 0, 8, 8, {0, 0, 1, 1}, -0.5f); // behind, but nothing was written in front
    EXPECT_EQ(fb.pixel(3, 3), to_rgba8({0, 0, 1, 1}));
}

FramebufferConfig with_stencil(int w, int h) {
    FramebufferConfig c{w, h};
    c.stencil_bits = 8;
    return c;
}

TEST(StencilRender, FailDepthFailAndDepthPassOps) {
    Renderer r(RendererOptions{1});
    Framebuffer fb(with_stencil(12, 4));
    ClearRequest clear;
    clear.stencil = clear.depth = true;
    clear.stencil_value = 5;
    clear.depth_value = 0.5;
    fb.clear(clear);
    clear.depth = false;
    clear.stencil_value = 7;
    clear.scissor = ViewportRect{8, 0, 4, 4}; // region C holds 7
    fb.clear(clear);

    RenderState s = window_state(12, 4);
    s.depth.test_enabled = true;
    s.fragment.stencil.enabled = true;
    StencilFace& f = s.fragment.stencil.front;
    f.func = CompareFunc::Equal;
    f.ref = 5;
    f.fail = StencilOp::Zero;
    f.depth_fail = StencilOp::Decr;
    f.depth_pass = StencilOp::Incr;
    quad(r, s, fb, 0, 0, 4, 4, {1, 0, 0, 1}, 0.5f);  // A: window z 0.25 < 0.5, passes
    quad(r, s, fb, 4, 0, 8, 4, {0, 1, 0, 1}, -0.5f); // B: z 0.75, depth fails
    quad(r, s, fb, 8, 0, 12, 4, {0, 0, 1, 1}, 0.5f); // C: stencil 7 != 5, fails
    EXPECT_EQ(fb.stencil(1, 1), 6u);
    EXPECT_EQ(fb.stencil(5, 1), 4u);
    EXPECT_EQ(fb.stencil(9, 1), 0u);
    EXPECT_EQ(fb.pixel(1, 1), to_rgba8({1, 0, 0, 1}));
    EXPECT_EQ(fb.pixel(5, 1), (Rgba8{0, 0, 0, 0}));
    EXPECT_EQ(fb.pixel(9, 1), (Rgba8{0, 0, 0, 0}));
    EXPECT_EQ(fb.depth(1, 1), depth_to_fixed(0.25));
    EXPECT_EQ(fb.depth(9, 1), depth_to_fixed(0.5)); // a stencil failure writes no depth
}

TEST(StencilRender, TwoSidedFacesAndWriteMask) {
    Renderer r(RendererOptions{1});
    Framebuffer fb(with_stencil(8, 4));
    RenderState s = window_state(8, 4);
    s.fragment.stencil.enabled = true;
    StencilFace& front = s.fragment.stencil.front;
    front.depth_pass = StencilOp::Replace;
    front.ref = 0xAB;
    front.write_mask = 0x0F; // only the low nibble changes
    StencilFace& back = s.fragment.stencil.back;
    back.depth_pass = StencilOp::Invert;
    Mesh m; // CCW (front) on the left, CW (back) on the right
    for (auto [x, y] : {std::pair{0, 0}, {4, 0}, {4, 4}, {0, 4}, {4, 0}, {4, 4}, {8, 4}, {8, 0}})
        m.vertex(static_cast<float>(x), static_cast<float>(y), 0, Rgba{1, 1, 1, 1});
    ClearRequest c;
    c.stencil = true;
    c.stencil_value = 0x50;
    fb.clear(c);
    r.draw(s, PrimitiveType::Quads, m.stream(), fb);
    EXPECT_EQ(fb.stencil(1, 1), 0x5Bu); // (0xAB & 0x0F) | (0x50 & 0xF0)
    EXPECT_EQ(fb.stencil(6, 1), 0xAFu); // ~0x50 & 0xFF
}

TEST(StencilRender, MissingBuffersPassTheirTests) {
    Renderer r(RendererOptions{1});
    RenderState s = window_state(4, 4);
    s.fragment.stencil.enabled = true;
    s.fragment.stencil.front.func = CompareFunc::Never;
    s.depth.test_enabled = true;
    s.depth.func = CompareFunc::Never;
    FramebufferConfig c{4, 4};
    c.depth_bits = 0;
    Framebuffer fb(c); // no depth, no stencil
    quad(r, s, fb, 0, 0, 4, 4, {0.2f, 0.4f, 0.6f, 0.8f});
    EXPECT_EQ(fb.pixel(2, 2), to_rgba8({0.2f, 0.4f, 0.6f, 0.8f}));
    EXPECT_THROW(fb.depth(0, 0), FramebufferError);
}

TEST(BlendRender, FloatAndFixedPathsAgainstTheLibrary) {
    BlendState b;
    b.enabled = true;
    b.rgb_equation = BlendEquation::ReverseSubtract;
    b.alpha_equation = BlendEquation::Add;
    b.set_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusConstantColor, BlendFactor::One,
               BlendFactor::DstAlpha);
    b.set_color({0.1f, 0.3f, 0.6f, 0.2f});
    const Rgba src{0.2f, 0.45f, 0.7f, 0.6f}, dst{0.9f, 0.5f, 0.25f, 0.4f};
    for (bool fixed : {true, false}) {
        Renderer r(RendererOptions{1, fixed});
        RenderState s = window_state(4, 4);
        s.fragment.blend = b;
        Framebuffer fb(4, 4);
        fb.clear_color(dst);
        quad(r, s, fb, 0, 0, 4, 4, src);
        const Rgba d8 = from_codes<8>(to_codes<8>(dst));
        const Rgba8 want =
            fixed ? [&] {
                const CodeRgba o = blend_fixed<8>(b, to_codes<8>(b.color), to_codes<8>(src),
                                                  to_codes<8>(dst));
                return Rgba8{o.r, o.g, o.b, o.a};
            }()
                  : to_rgba8(blend(b, src, d8));
        EXPECT_EQ(fb.pixel(1, 2), want) << (fixed ? "fixed" : "float");
    }
}

TEST(BlendRender, FixedPathWithinOneLsbOfTheFloatPathOnRandomInputs) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0, 1);
    const BlendFactor factors[] = {BlendFactor::SrcAlpha,      BlendFactor::OneMinusSrcAlpha,
                                   BlendFactor::DstColor,      BlendFactor::OneMinusDstAlpha,
                                   BlendFactor::ConstantAlpha, BlendFactor::One};
    int equal = 0, total = 0;
    for (int i = 0; i < 60; ++i) {
        BlendState b;
        b.enabled = true;
        b.rgb_equation = static_cast<BlendEquation>(i % 5);
        b.set_func(factors[i % 6], factors[(i / 6) % 6], factors[(i + 2) % 6],
                   factors[(i + 3) % 6]);
        b.set_color({u(rng), u(rng), u(rng), u(rng)});
        const Rgba src{u(rng), u(rng), u(rng), u(rng)}, dst{u(rng), u(rng), u(rng), u(rng)};
        Rgba8 got[2];
        for (int fixed = 0; fixed < 2; ++fixed) {
            Renderer r(RendererOptions{1, fixed == 1});
            RenderState s = window_state(2, 2);
            s.fragment.blend = b;
            Framebuffer fb(2, 2);
            fb.clear_color(dst);
            quad(r, s, fb, 0, 0, 2, 2, src);
            got[fixed] = fb.pixel(0, 0);
        }
        const std::uint8_t* a = &got[0].r;
        const std::uint8_t* c = &got[1].r;
        for (int k = 0; k < 4; ++k) {
            EXPECT_LE(std::abs(a[k] - c[k]), 1) << "case " << i << " channel " << k;
            equal += a[k] == c[k];
            ++total;
        }
    }
    EXPECT_GT(equal, total * 3 / 4); // mostly identical; the differences are ties and quantization
}

TEST(LogicOpRender, ReplacesBlendingOnTheIntegerValues) {
    Renderer r(RendererOptions{1});
    RenderState s = window_state(4, 4);
    s.fragment.blend.enabled = true; // ignored while the logic op is on
    s.fragment.blend.set_func(BlendFactor::Zero, BlendFactor::One, BlendFactor::Zero,
                              BlendFactor::One);
    s.fragment.logic_op_enabled = true;
    s.fragment.logic_op = LogicOp::AndReverse; // s & ~d: not symmetric
    Framebuffer fb(4, 4);
    fb.clear_color({0x0F / 255.0f, 0xF0 / 255.0f, 0x55 / 255.0f, 1});
    quad(r, s, fb, 0, 0, 4, 4, {0xFF / 255.0f, 0x3C / 255.0f, 0xAA / 255.0f, 0x81 / 255.0f});
    EXPECT_EQ(fb.pixel(2, 2), (Rgba8{0xF0, 0x0C, 0xAA, 0x00}));
}

TEST(ColorMaskRender, MaskedChannelsKeepTheStoredValue) {
    Renderer r(RendererOptions{1});
    RenderState s = window_state(4, 4);
    s.fragment.color_mask = {true, false, true, false};
    Framebuffer fb(4, 4);
    fb.clear_color({0.1f, 0.2f, 0.3f, 0.4f});
    quad(r, s, fb, 0, 0, 4, 4, {0.9f, 0.8f, 0.7f, 0.6f});
    EXPECT_EQ(fb.pixel(1, 1), to_rgba8({0.9f, 0.2f, 0.7f, 0.4f}));
    s.fragment.color_mask = {false, false, false, false}; // depth still written
    s.depth.test_enabled = true;
    quad(r, s, fb, 0, 0, 4, 4, {0, 0, 0, 0}, 1.0f);
    EXPECT_EQ(fb.pixel(1, 1), to_rgba8({0.9f, 0.2f, 0.7f, 0.4f}));
    EXPECT_EQ(fb.depth(1, 1), 0u);
}

TEST(DitherRender, OrderedDitherAveragesToTheValueWithinOneLsb) {
    // Five-bit red: 10.375 / 31 lies between codes 10 and 11; the 4x4 ordered dither rounds
    // 16 * 0.375 = 6 of 16 pixels up (threshold (bayer + 0.5) / 16).
    const float v = 10.375f / 31;
    for (bool chain : {false, true}) { // the plain store, and the chain (via alpha test ALWAYS)
        Renderer r(RendererOptions{1});
        RenderState s = window_state(8, 8);
        s.fragment.dither = true;
        if (chain) s.fragment.alpha_test.enabled = true;
        Framebuffer fb(FramebufferConfig{8, 8, PixelFormat::Rgb565});
        quad(r, s, fb, 0, 0, 8, 8, {v, 0.5f, 0.5f, 1});
        int sum = 0;
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) {
                const int red = static_cast<int>(std::lround(fb.read_color(x, y).r * 31));
                EXPECT_TRUE(red == 10 || red == 11) << red;
                sum += red;
            }
        EXPECT_EQ(sum, 10 * 16 + 6);
        s.fragment.dither = false;
        quad(r, s, fb, 0, 0, 8, 8, {v, 0.5f, 0.5f, 1});
        EXPECT_EQ(std::lround(fb.read_color(3, 3).r * 31), 10);
    }
}

TEST(DitherRender, EightBitChannelsRoundToNearestWithDitherOn) {
    // Candela dithers only channels narrower than 8 bits (dither.hpp): RGBA8 stores the nearest
    // code whatever DITHER says, on the plain and the blended path.
    const float v = 100.375f / 255;
    for (bool blend : {false, true}) {
        Renderer r(RendererOptions{1});
        RenderState s = window_state(8, 8);
        s.fragment.dither = true;
        if (blend) {
            s.fragment.blend.enabled = true;
            s.fragment.blend.set_func(BlendFactor::One, BlendFactor::Zero, BlendFactor::One,
                                      BlendFactor::Zero);
        }
        Framebuffer fb(8, 8);
        quad(r, s, fb, 0, 0, 8, 8, {v, v, v, 1});
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) EXPECT_EQ(fb.pixel(x, y).g, 100) << x << "," << y;
    }
}

} // namespace
} // namespace candela
