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
using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using DU = hn::RebindToUnsigned<DF>;
using DH = hn::Half<DF>;                  // floats of one half
using DD = hn::Repartition<double, DF>;   // doubles of one half
using DIH = hn::Rebind<std::int32_t, DD>; // int32 of one half
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;
using VD = hn::Vec<DD>;
using MI = hn::Mask<DI>;

HWY_INLINE VF Clamp01(DF d, VF v) { // candela::clamp01: NaN and v <= 0 give 0
    return hn::IfThenElse(hn::Gt(v, hn::Zero(d)), hn::Min(v, hn::Set(d, 1.0f)), hn::Zero(d));
}

HWY_INLINE VD Unorm8Half(DD dd, VD c) {
    return hn::Add(hn::Mul(c, hn::Set(dd, 255.0)), hn::Set(dd, 0.5));
}

// unorm8_round of every lane, as int32 codes 0..255.
HWY_INLINE VI Unorm8(VF v) {
    const DF df;
    const DH dh;
    const DD dd;
    const DIH dih;
    const DI di;
    const VF c = Clamp01(df, v);
    const VD lo = Unorm8Half(dd, hn::PromoteTo(dd, hn::LowerHalf(dh, c)));
    const VD hi = Unorm8Half(dd, hn::PromoteTo(dd, hn::UpperHalf(dh, c)));
    return hn::Combine(di, hn::DemoteTo(dih, hi), hn::DemoteTo(dih, lo));
}

// depth_to_fixed(z, kDepthMax) of one half.
HWY_INLINE VD DepthFixedHalf(DD dd, VD z) {
    const VD max = hn::Set(dd, static_cast<double>(kDepthMax));
    const auto inside = hn::And(hn::Gt(z, hn::Zero(dd)), hn::Lt(z, hn::Set(dd, 1.0)));
    const VD fixed = hn::Add(hn::Mul(hn::IfThenElseZero(inside, z), max), hn::Set(dd, 0.5));
    return hn::IfThenElse(hn::Ge(z, hn::Set(dd, 1.0)), max, fixed);
}

// compare(f, z, stored) on 24-bit depths (signed lanes hold them exactly).
HWY_INLINE MI DepthPasses(CompareFunc f, VI z, VI stored) {
    const DI di;
    switch (f) {
    case CompareFunc::Never:
        return hn::FirstN(di, 0);
    case CompareFunc::Less:
        return hn::Lt(z, stored);
    case CompareFunc::Equal:
        return hn::Eq(z, stored);
    case CompareFunc::LessEqual:
        return hn::Not(hn::Gt(z, stored));
    case CompareFunc::Greater:
        return hn::Gt(z, stored);
    case CompareFunc::NotEqual:
        return hn::Ne(z, stored);
    case CompareFunc::GreaterEqual:
        return hn::Not(hn::Lt(z, stored));
    case CompareFunc::Always:
        break;
    }
    return hn::Eq(z, z);
}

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
    const DH dh;
    const VF gx = hn::Combine(df, hn::DemoteTo(dh, fx_hi), hn::DemoteTo(dh, fx_lo));
    const VF w = hn::Add(hn::Add(hn::Set(df, t.w0), hn::Mul(hn::Set(df, t.dwdx), gx)),
                         hn::Set(df, t.dwdy * gy));
    const VF rw = hn::Div(hn::Set(df, 1.0f), w);
    VF v[7];
    for (int c = 0; c < ch.count; ++c) {
        const int a = ch.attr[c];
        if (!ch.interpolated[c]) {
            v[c] = hn::Set(df, t.flat[a]);
        } else {
            const float* p = t.plane[a];
            const VF base = hn::Add(hn::Set(df, p[0]), hn::Mul(hn::Set(df, p[1]), gx));
            v[c] = hn::Mul(hn::Add(base, hn::Set(df, p[2] * gy)), rw);
        }
        if (!ctx.clamp_vertex_color && ctx.clamp_fragment_color) v[c] = Clamp01(df, v[c]);
    }
    if (ch.count == 7)
        for (int c = 0; c < 3; ++c) {
            v[c] = hn::Add(v[c], v[4 + c]);
            if (ctx.clamp_fragment_color) v[c] = Clamp01(df, v[c]);
        }
    const VI r = Unorm8(v[0]), g = Unorm8(v[1]), b = Unorm8(v[2]), al = Unorm8(v[3]);
    return hn::Or(hn::Or(r, hn::ShiftLeft<8>(g)),
                  hn::Or(hn::ShiftLeft<16>(b), hn::ShiftLeft<24>(al)));
}

void RasterSpansImpl(const TriangleSetup& t, const PixelRect& tile, const DrawContext& ctx,
                     FragmentQuad& q, SpanKernelKey key, TriangleFn reference) {
    const PixelRect r = clip_rect(t.box, tile);
    if (r.empty()) return;
    const DI di;
    const DU du;
    const DD dd;
    const DIH dih;
    const int lanes = static_cast<int>(hn::Lanes(di));
    const int half = lanes / 2;
    Framebuffer& fb = *ctx.target;
    const Channels ch = channels_of(ctx, key.color_sum);
    const bool flat = !ch.any_interpolated;
    const std::uint32_t flat_value = flat ? flat_pixel(t, ctx, ch) : 0;
    const bool depth = key.depth != DepthMode::Off;
    const bool depth_write = key.depth == DepthMode::TestAndWrite;

    for (int y = r.y0; y < r.y1; ++y) {
        const PixelSpan span = triangle_row_span(t, y, r.x0, r.x1);
        if (span.empty()) continue;
        const double fy = y + 0.5 - t.oy;
        const float gy = static_cast<float>(fy);
        const double zy = t.dzdy * fy;
        std::uint32_t* depth_row = depth ? fb.depth_row(y) : nullptr;
        auto* color_row = reinterpret_cast<std::uint32_t*>(fb.color_row(y));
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
            const VI px = hn::Iota(di, start);
            MI live = hn::And(hn::Gt(px, hn::Set(di, x - 1)), hn::Lt(px, hn::Set(di, span.x1)));
            const VD fx_lo = hn::Sub(hn::Iota(dd, start + 0.5), hn::Set(dd, t.ox));
            const VD fx_hi = hn::Sub(hn::Iota(dd, start + half + 0.5), hn::Set(dd, t.ox));
            if (depth) {
                const VD z0 = hn::Set(dd, t.z0), dzdx = hn::Set(dd, t.dzdx), zyv = hn::Set(dd, zy);
                const VD z_lo = hn::Add(hn::Add(z0, hn::Mul(dzdx, fx_lo)), zyv);
                const VD z_hi = hn::Add(hn::Add(z0, hn::Mul(dzdx, fx_hi)), zyv);
                const VI z = hn::Combine(di, hn::DemoteTo(dih, DepthFixedHalf(dd, z_hi)),
                                         hn::DemoteTo(dih, DepthFixedHalf(dd, z_lo)));
                const VI stored = hn::BitCast(di, hn::LoadU(du, depth_row + start));
                live = hn::And(live, DepthPasses(key.func, z, stored));
                if (depth_write)
                    hn::BlendedStore(hn::BitCast(du, z), hn::RebindMask(du, live), du,
                                     depth_row + start);
                if (hn::AllFalse(di, live)) continue;
            }
            const VI pixels = flat ? hn::Set(di, static_cast<std::int32_t>(flat_value))
                                   : ShadeStep(t, ctx, ch, fx_lo, fx_hi, gy);
            hn::BlendedStore(hn::BitCast(du, pixels), hn::RebindMask(du, live), du,
                             color_row + start);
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
