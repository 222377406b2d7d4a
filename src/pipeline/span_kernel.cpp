// The SIMD span kernel (span_kernel.hpp). Each target's copy follows the quad reference
// (raster.hpp raster_triangle, fragment_pipeline.hpp process_quad) operation for operation:
//   fx = (px + 0.5) - ox in double; z = (z0 + dzdx fx) + dzdy fy; depth = trunc(z max + 0.5)
//   with 0 below (or NaN) and max from 1; gx = float(fx); 1/w = 1 / ((w0 + dwdx gx) + dwdy gy);
//   a = ((a0 + dadx gx) + dady gy) * (1/w); colour sum and clamps as shade_from_attributes and
//   color_sum; each channel clamped, then trunc(double(c) * 255 + 0.5) (unorm8_round).
// Doubles take two half-width vectors per step; the build has no FMA contraction (ISO C++
// mode), so every product and sum rounds as the scalar one does.
#include "span_kernel.hpp"

#include "triangle_span.hpp"

#include <cstdint>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "pipeline/span_kernel.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep
#include <hwy/highway.h>

#include "pipeline/span_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace candela::pipeline {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_TARGET == HWY_SCALAR
// One lane has no halves to hold doubles beside floats: the reference draws.
void RasterSpansImpl(const TriangleSetup& t, const PixelRect& r, const DrawContext& ctx,
                     FragmentQuad& q, SpanKernelKey, TriangleFn reference) {
    reference(t, r, ctx, q);
}
#else

// The eight colour channels a draw reads: primary r, g, b, a, then secondary r, g, b (its
// alpha is not summed), each interpolated or flat.
struct Channels {
    int count = 4;
    int attr[7] = {};
    bool interpolated[7] = {};
    bool any_interpolated = false;
};

Channels channels_of(const DrawContext& ctx, bool color_sum) {
    Channels ch;
    ch.count = color_sum ? 7 : 4;
    for (int c = 0; c < ch.count; ++c) {
        ch.attr[c] = c < 4 ? ctx.raster.primary + c : ctx.raster.secondary + (c - 4);
        ch.interpolated[c] = ch.attr[c] < ctx.raster.interp;
        ch.any_interpolated |= ch.interpolated[c];
    }
    return ch;
}

// A flat triangle's one pixel value, by the scalar stages.
std::uint32_t flat_pixel(const TriangleSetup& t, const DrawContext& ctx, const Channels& ch) {
    float v[7];
    for (int c = 0; c < ch.count; ++c) {
        v[c] = t.flat[ch.attr[c]];
        if (!ctx.clamp_vertex_color && ctx.clamp_fragment_color) v[c] = clamp01(v[c]);
    }
    if (ch.count == 7)
        for (int c = 0; c < 3; ++c)
            v[c] = ctx.clamp_fragment_color ? clamp01(v[c] + v[4 + c]) : v[c] + v[4 + c];
    return static_cast<std::uint32_t>(unorm8_round(v[0])) |
           static_cast<std::uint32_t>(unorm8_round(v[1])) << 8 |
           static_cast<std::uint32_t>(unorm8_round(v[2])) << 16 |
           static_cast<std::uint32_t>(unorm8_round(v[3])) << 24;
}

// The RGBA8 pixels of one step (lanes from x = start), packed r | g << 8 | b << 16 | a << 24.
HWY_INLINE VI ShadeStep(const TriangleSetup& t, const DrawContext& ctx, const Channels& ch,
                        VD fx_lo, VD fx_hi, float gy) {
    const DF df;
    const VF gx = PlaneX(fx_lo, fx_hi);
    const VF rw = InverseW(t, gx, gy);
    VF v[7];
    for (int c = 0; c < ch.count; ++c) {
        v[c] = Attribute(t, ctx.raster.interp, ch.attr[c], gx, gy, rw);
        if (!ctx.clamp_vertex_color && ctx.clamp_fragment_color) v[c] = Clamp01(df, v[c]);
    }
    if (ch.count == 7)
        for (int c = 0; c < 3; ++c) {
            v[c] = hn::Add(v[c], v[4 + c]);
            if (ctx.clamp_fragment_color) v[c] = Clamp01(df, v[c]);
        }
    return PackRgba8(Unorm8(v[0]), Unorm8(v[1]), Unorm8(v[2]), Unorm8(v[3]));
}

void RasterSpansImpl(const TriangleSetup& t, const PixelRect& tile, const DrawContext& ctx,
                     FragmentQuad& q, SpanKernelKey key, TriangleFn reference) {
    const PixelRect r = clip_rect(t.box, tile);
    if (r.empty()) return;
    const DI di;
    const int lanes = static_cast<int>(hn::Lanes(di));
    Framebuffer& fb = *ctx.target;
    const Channels ch = channels_of(ctx, key.color_sum);
    const bool flat = !ch.any_interpolated;
    const std::uint32_t flat_value = flat ? flat_pixel(t, ctx, ch) : 0;
    const bool depth = key.depth != DepthMode::Off;
    const bool depth_write = key.depth == DepthMode::TestAndWrite;

    const LaneNumbers lane_numbers = MakeLaneNumbers();
    for (int y = r.y0; y < r.y1; ++y) {
        const PixelSpan span = triangle_row_span(t, y, r.x0, r.x1);
        if (span.empty()) continue;
        const double fy = y + 0.5 - t.oy;
        const float gy = static_cast<float>(fy);
        const double zy = t.dzdy * fy;
        std::uint32_t* depth_row = depth ? fb.depth_row(y) : nullptr;
        Rgba8* color_row = fb.color_row(y);
        for (int x = span.x0; x < span.x1; x += lanes) {
            // A step keeps inside the tile (its loads and blended stores touch only this
            // worker's pixels): the last one moves back, masking what the one before drew.
            int start = x;
            if (start + lanes > tile.x1) {
                start = tile.x1 - lanes;
                if (start < tile.x0) { // a tile narrower than a step
                    reference(t, PixelRect{x, y, span.x1, y + 1}, ctx, q);
                    break;
                }
            }
            const auto [px, fx_lo, fx_hi] = StepAt(lane_numbers, start, t.ox);
            MI live = hn::And(hn::Gt(px, hn::Set(di, x - 1)), hn::Lt(px, hn::Set(di, span.x1)));
            if (depth) {
                live = DepthStep(t, zy, fx_lo, fx_hi, static_cast<double>(kDepthMax), key.func,
                                 depth_write, live, depth_row + start);
                if (hn::AllFalse(di, live)) continue;
            }
            const VI pixels = flat ? hn::Set(di, static_cast<std::int32_t>(flat_value))
                                   : ShadeStep(t, ctx, ch, fx_lo, fx_hi, gy);
            StorePixels(pixels, live, color_row + start);
        }
    }
}
#endif

} // namespace HWY_NAMESPACE
} // namespace candela::pipeline
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace candela::pipeline {

HWY_EXPORT(RasterSpansImpl);

void raster_triangle_spans(const TriangleSetup& t, const PixelRect& tile, const DrawContext& ctx,
                           FragmentQuad& q, SpanKernelKey key, TriangleFn reference) {
    HWY_DYNAMIC_DISPATCH(RasterSpansImpl)(t, tile, ctx, q, key, reference);
}

} // namespace candela::pipeline
#endif
