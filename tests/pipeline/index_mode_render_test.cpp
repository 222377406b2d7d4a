// Colour-index mode through the Renderer: 8- and 12-bit index buffers, masking of large indices,
// stencil and depth in index mode, the stages that must not act (alpha test, blending,
// texturing), the mismatch errors, and DEPTH32F depth testing.
#include "pipeline_test_util.hpp"

#include <gtest/gtest.h>

namespace candela {
namespace {

using namespace test;

Framebuffer index_buffer(int bits, int depth_bits = 24, int stencil_bits = 0) {
    FramebufferConfig c{8, 8};
    c.index_bits = bits;
    c.depth_bits = depth_bits;
    c.stencil_bits = stencil_bits;
    return Framebuffer(c);
}

RenderState index_state() {
    RenderState s = window_state(8, 8);
    s.fragment.index.mode = true;
    return s;
}

// A full-window quad at object z with the given colour index on every vertex.
VertexStream index_quad(Mesh& m, std::vector<float>& idx, float z, float index) {
    m.vertex(0, 0, z);
    m.vertex(8, 0, z);
    m.vertex(8, 8, z);
    m.vertex(0, 8, z);
    idx.assign(4, index);
    VertexStream v = m.stream();
    v.color_index = AttributeArray::array(idx.data(), 1);
    return v;
}

void draw_index(Renderer& r, const RenderState& s, Framebuffer& fb, float z, float index) {
    Mesh m;
    std::vector<float> idx;
    r.draw(s, PrimitiveType::Quads, index_quad(m, idx, z, index), fb);
}

TEST(IndexModeRender, EightAndTwelveBitBuffersKeepTheirLowBits) {
    Renderer r(RendererOptions{1});
    for (const int bits : {8, 12}) {
        Framebuffer fb = index_buffer(bits);
        draw_index(r, index_state(), fb, 0, 0x1A5 + 0.25f); // 421.25
        const std::uint32_t want = bits == 8 ? 0xA5u : 0x1A5u;
        EXPECT_EQ(fb.index(3, 4), want) << bits;
        // 2^bits + 7 wraps to 7 (vertex masking, 2.14.6).
        draw_index(r, index_state(), fb, 0, static_cast<float>((1 << bits) + 7));
        EXPECT_EQ(fb.index(0, 0), 7u) << bits;
        // Readback through the palette: the grey ramp shows entry 7 as 7 / (2^bits - 1).
        const auto grey = to_unorm8(7.0f / static_cast<float>((1 << bits) - 1));
        EXPECT_EQ(fb.pixel(0, 0), (Rgba8{grey, grey, grey, 255}));
    }
}

TEST(IndexModeRender, WriteMaskAndLogicOpActOnTwelveBits) {
    Renderer r(RendererOptions{1});
    Framebuffer fb = index_buffer(12);
    ClearRequest clear;
    clear.color = true;
    clear.index_value = 0x5C3;
    fb.clear(clear);
    RenderState s = index_state();
    s.fragment.index.logic_op_enabled = true;
    s.fragment.logic_op = LogicOp::Xor;
    s.fragment.index.write_mask = 0xF0F;
    draw_index(r, s, fb, 0, 0x9A6);
    // (0x5C3 ^ 0x9A6) = 0xC65; masked bits 0xF0F from it, 0x0F0 kept from 0x5C3.
    EXPECT_EQ(fb.index(5, 5), (0xC65u & 0xF0Fu) | (0x5C3u & 0x0F0u));
}

TEST(IndexModeRender, StencilAndDepthApplyAlphaTestAndBlendingDoNot) {
    Renderer r(RendererOptions{1});
    Framebuffer fb = index_buffer(8, 24, 8);
    RenderState s = index_state();
    // The alpha test would reject everything and blending would zero the colour in RGBA mode.
    s.fragment.alpha_test.enabled = true;
    s.fragment.alpha_test.func = CompareFunc::Never;
    s.fragment.blend.enabled = true;
    s.fragment.blend.src_rgb = s.fragment.blend.src_alpha = BlendFactor::Zero;
    s.fragment.blend.dst_rgb = s.fragment.blend.dst_alpha = BlendFactor::Zero;
    s.depth.test_enabled = true;
    s.depth.func = CompareFunc::Less;
    draw_index(r, s, fb, 0.5f, 40); // window depth 0.25
    EXPECT_EQ(fb.index(1, 1), 40u);
    draw_index(r, s, fb, -0.5f, 50); // farther: fails the depth test
    EXPECT_EQ(fb.index(1, 1), 40u);
    s.fragment.stencil.enabled = true;
    s.fragment.stencil.front.func = s.fragment.stencil.back.func = CompareFunc::Equal;
    s.fragment.stencil.front.ref = s.fragment.stencil.back.ref = 1; // stored 0: fails
    draw_index(r, s, fb, 0.9f, 60);
    EXPECT_EQ(fb.index(1, 1), 40u);
    s.fragment.stencil.front.ref = s.fragment.stencil.back.ref = 0;
    draw_index(r, s, fb, 0.9f, 60);
    EXPECT_EQ(fb.index(1, 1), 60u);
}

TEST(IndexModeRender, ModeMustMatchTheTarget) {
    Renderer r(RendererOptions{1});
    Framebuffer rgba(8, 8);
    EXPECT_THROW(draw_index(r, index_state(), rgba, 0, 3), DrawError);
    Framebuffer index = index_buffer(8);
    EXPECT_THROW(draw_index(r, window_state(8, 8), index, 0, 3), DrawError);
    EXPECT_THROW(index.store_color(0, 0, {1, 1, 1, 1}), FramebufferError);
    EXPECT_THROW(rgba.index(0, 0), FramebufferError);
}

TEST(Depth32F, StoresTheFloatAndTestsInFloatOrder) {
    Renderer r(RendererOptions{1});
    FramebufferConfig c{8, 8};
    c.depth_bits = 32;
    Framebuffer fb(c);
    EXPECT_EQ(fb.depth_max(), kDepth32FMax);
    EXPECT_EQ(fb.depth(0, 0), std::bit_cast<std::uint32_t>(1.0f)); // initial clear 1.0
    fb.clear_depth(0.3);
    EXPECT_EQ(depth_from_fixed(fb.depth(2, 2), fb.depth_max()), 0.3f); // float round trip
    // Two depths that 16-bit unorm cannot tell apart: 0.5 and 0.5 + 2^-20.
    RenderState s = window_state(8, 8);
    s.depth.test_enabled = true;
    s.depth.func = CompareFunc::Less;
    fb.clear_depth(1.0);
    auto quad = [&](double wz, Rgba col) {
        Mesh m;
        const auto z = static_cast<float>(1.0 - 2.0 * wz); // window depth (1 - z) / 2
        m.vertex(0, 0, z, col);
        m.vertex(8, 0, z, col);
        m.vertex(8, 8, z, col);
        m.vertex(0, 8, z, col);
        r.draw(s, PrimitiveType::Quads, m.stream(), fb);
    };
    quad(0.5 + 1.0 / (1 << 20), {1, 0, 0, 1});
    quad(0.5, {0, 0, 1, 1}); // nearer by 2^-20: passes
    EXPECT_EQ(fb.pixel(4, 4), (Rgba8{0, 0, 255, 255}));
    EXPECT_EQ(fb.depth(4, 4), std::bit_cast<std::uint32_t>(0.5f));
    quad(0.5 + 1.0 / (1 << 20), {0, 1, 0, 1}); // farther: fails
    EXPECT_EQ(fb.pixel(4, 4), (Rgba8{0, 0, 255, 255}));
    EXPECT_EQ(depth_to_fixed(-1.0, kDepth32FMax), 0u);
    EXPECT_EQ(depth_to_fixed(2.0, kDepth32FMax), kDepth32FMax);
}

} // namespace
} // namespace candela
