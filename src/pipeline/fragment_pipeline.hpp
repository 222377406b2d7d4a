#pragma once
// The fast fragment pipeline for one quad, specialized at compile time per StateKey features
// (shade model, depth test function, depth write, colour sum, dither): no state switch runs per
// pixel. The stage building blocks here are shared with the general chain (fragment_program.hpp).

#include "candela/compare.hpp"
#include "candela/dither.hpp"
#include "fragment.hpp"
#include "vertex_lighting.hpp"

namespace candela::pipeline {

enum class DepthMode { Off, TestOnly, TestAndWrite };

template <CompareFunc F, bool Write>
inline void depth_test(FragmentQuad& q, Framebuffer& fb) {
    for (int l = 0; l < 4; ++l) {
        if (!(q.mask & (1u << l))) continue;
        std::uint32_t* d = fb.depth_row(q.y + (l >> 1)) + q.x + (l & 1);
        const std::uint32_t z = depth_to_fixed(q.z[l]);
        if (compare(F, z, *d)) {
            if constexpr (Write) *d = z;
        } else {
            q.mask &= ~(1u << l);
        }
    }
}

/// Flat and smooth: the colours are attributes (flat ones copied from the provoking vertex).
template <bool Secondary>
inline void shade_from_attributes(FragmentQuad& q, const DrawContext& ctx) {
    const RasterLayout& r = ctx.raster;
    for (int c = 0; c < 4; ++c)
        for (int l = 0; l < 4; ++l) {
            q.color[c][l] = q.attr[r.primary + c][l];
            if constexpr (Secondary) q.secondary[c][l] = q.attr[r.secondary + c][l];
        }
    // Unclamped vertex colours (CLAMP_VERTEX_COLOR FALSE) meet the fragment colour clamp as
    // they enter the fragment stage: every later stage sees colours in [0,1] as usual.
    if (!ctx.clamp_vertex_color && ctx.clamp_fragment_color)
        for (int c = 0; c < 4; ++c)
            for (int l = 0; l < 4; ++l) {
                q.color[c][l] = clamp01(q.color[c][l]);
                if constexpr (Secondary) q.secondary[c][l] = clamp01(q.secondary[c][l]);
            }
}

/// Phong: the lighting library's reference equation per fragment, with the interpolated eye
/// position and the renormalized interpolated normal; clamped like vertex colours (2.14.6) unless
/// neither the vertex nor the fragment colour clamp is on.
inline void shade_per_fragment(FragmentQuad& q, const DrawContext& ctx) {
    const RasterLayout& r = ctx.raster;
    const bool back = ctx.two_sided && !q.front_facing;
    for (int l = 0; l < 4; ++l) {
        if (!(q.mask & (1u << l))) continue;
        const Vec4 p{q.attr[r.eye_pos][l], q.attr[r.eye_pos + 1][l], q.attr[r.eye_pos + 2][l],
                     q.attr[r.eye_pos + 3][l]};
        const Vec3 n = normalize(Vec3{q.attr[r.eye_normal][l], q.attr[r.eye_normal + 1][l],
                                      q.attr[r.eye_normal + 2][l]});
        const Rgba cc{q.attr[r.current_color][l], q.attr[r.current_color + 1][l],
                      q.attr[r.current_color + 2][l], q.attr[r.current_color + 3][l]};
        const LitFragment lit = light_fragment(ctx.lighting, back, p, n, cc);
        const bool clamp = ctx.clamp_vertex_color || ctx.clamp_fragment_color;
        const Rgba a = clamp ? clamp01(lit.primary) : lit.primary;
        const Rgba s = clamp ? clamp01(lit.secondary) : lit.secondary;
        q.color[0][l] = a.r;
        q.color[1][l] = a.g;
        q.color[2][l] = a.b;
        q.color[3][l] = a.a;
        q.secondary[0][l] = s.r;
        q.secondary[1][l] = s.g;
        q.secondary[2][l] = s.b;
        q.secondary[3][l] = s.a;
    }
}

/// Colour sum (3.9): RGB of primary + secondary, alpha of primary, clamped when fragment colours
/// are (ARB_color_buffer_float).
inline void color_sum(FragmentQuad& q, const DrawContext& ctx) {
    if (!ctx.clamp_fragment_color) {
        for (int c = 0; c < 3; ++c)
            for (int l = 0; l < 4; ++l) q.color[c][l] += q.secondary[c][l];
        return;
    }
    for (int c = 0; c < 3; ++c)
        for (int l = 0; l < 4; ++l) q.color[c][l] = clamp01(q.color[c][l] + q.secondary[c][l]);
}

/// Round to nearest unorm8 (2.14.9). DITHER changes nothing at 8 bits (dither.hpp:
/// kDitherBelowBits), so the fast path has no dithered variant.
/// to_unorm8 without branches, so a quad's 16 channels convert as one vector loop: NaN and
/// f <= 0 give 0, f >= 1 gives 255, and otherwise floor(f * 255 + 0.5) with the product and
/// the sum exact in double, which is Unorm<8>::from_float's round-half-up
/// (tests/pipeline/unorm8_round_test.cpp checks every float in [0, 1] and a sample of the rest).
inline std::uint8_t unorm8_round(float f) {
    const float c = f > 0.0f ? (f < 1.0f ? f : 1.0f) : 0.0f;
    return static_cast<std::uint8_t>(static_cast<int>(static_cast<double>(c) * 255.0 + 0.5));
}

inline void write_color(const FragmentQuad& q, Framebuffer& fb) {
    static_assert(!dithers_channel(8), "the RGBA8 fast path assumes 8-bit channels round");
    std::uint8_t code[4][4];
    for (int c = 0; c < 4; ++c)
        for (int l = 0; l < 4; ++l) code[c][l] = unorm8_round(q.color[c][l]);
    Rgba8* rows[2] = {nullptr, nullptr}; // a row of the quad outside the buffer has no lanes
    if (q.mask & 0x3u) rows[0] = fb.color_row(q.y) + q.x;
    if (q.mask & 0xCu) rows[1] = fb.color_row(q.y + 1) + q.x;
    for (int l = 0; l < 4; ++l)
        if (q.mask & (1u << l))
            rows[l >> 1][l & 1] = {code[0][l], code[1][l], code[2][l], code[3][l]};
}

/// The fast path: no fragment operation beyond the depth test, into RGBA8 with a 24-bit (or no)
/// depth buffer. Early depth is right here because nothing later can discard.
template <ShadeModel S, DepthMode D, CompareFunc F, bool ColorSum>
void process_quad(FragmentQuad& q, const DrawContext& ctx) {
    Framebuffer& fb = *ctx.target;
    if constexpr (D != DepthMode::Off) {
        depth_test<F, D == DepthMode::TestAndWrite>(q, fb);
        if (!q.mask) return;
    }
    if constexpr (S == ShadeModel::Phong)
        shade_per_fragment(q, ctx);
    else
        shade_from_attributes<ColorSum>(q, ctx);
    if constexpr (ColorSum || S == ShadeModel::Phong) color_sum(q, ctx); // Phong implies lighting
    write_color(q, fb);
}

} // namespace candela::pipeline
