// The span chain kernel (chain_span_kernel.hpp). Per lane, in the reference's order:
//   z, 1/w and the attributes from the planes (span_simd-inl.h); (s, t) = (s * 1/q, t * 1/q);
//   [early depth]; the lengths lod_length(ds * w, dt * h) of each quad's row and column
//   differences and lambda = float(lod_log2(max(row, column))) (lod_math.hpp, in double);
//   final_lod and the level / filter choice (fast_sampler.cpp at_lambda, in float where the
//   double of the reference is exact); each level: u = double(s) * w (- 0.5), floor, frac in
//   double to float, wrap; texels gathered and lerped a + f * (b - a); the environment
//   saturated; colour sum; fog; the alpha test on unorm8 codes; [stencil and depth, or late
//   depth]; the RGBA8 codes
//   of store_rgba8, blended as blend_fixed<8> (products exact in 32-bit lanes, one rounding).
#include "chain_span_kernel.hpp"

#include "candela/dither.hpp"
#include "candela/fog.hpp"
#include "candela/fragment_tests.hpp"
#include "candela/lod_math.hpp"
#include "fragment_program.hpp"
#include "triangle_span.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "pipeline/chain_span_kernel.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep
#include <hwy/highway.h>

#include "pipeline/span_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace candela::pipeline {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_TARGET == HWY_SCALAR
void RasterChainImpl(const TriangleSetup& t, const PixelRect& r, const DrawContext& ctx,
                     FragmentQuad& q, TriangleFn reference) {
    reference(t, r, ctx, q);
}
#else

struct Texel {
    VF r, g, b, a;
};

HWY_INLINE Texel Lerp(const Texel& a, const Texel& b, VF f) { // a + f * (b - a) per channel
    return {
        hn::Add(a.r, hn::Mul(f, hn::Sub(b.r, a.r))), hn::Add(a.g, hn::Mul(f, hn::Sub(b.g, a.g))),
        hn::Add(a.b, hn::Mul(f, hn::Sub(b.b, a.b))), hn::Add(a.a, hn::Mul(f, hn::Sub(b.a, a.a)))};
}

HWY_INLINE Texel Select(MF m, const Texel& yes, const Texel& no) {
    return {hn::IfThenElse(m, yes.r, no.r), hn::IfThenElse(m, yes.g, no.g),
            hn::IfThenElse(m, yes.b, no.b), hn::IfThenElse(m, yes.a, no.a)};
}

// Texels (i, j) of a level of RGBA8 code words: one 32-bit gather, each channel decoded to the
// value its code stands for.
HWY_INLINE Texel FetchCodes(const FastSampler::Level& img, VI at) {
    const DI di;
    const VI words = hn::GatherIndex(di, reinterpret_cast<const std::int32_t*>(img.codes), at);
    return {DecodeUnorm8(Rgba8Channel<0>(words)), DecodeUnorm8(Rgba8Channel<1>(words)),
            DecodeUnorm8(Rgba8Channel<2>(words)), DecodeUnorm8(Rgba8Channel<3>(words))};
}

// Texels (i, j) of a level: code words as above; each 16-byte float texel as two 64-bit
// gathers, (r, g) and (b, a), half the elements of four float gathers, even and odd floats then
// parting the channels.
HWY_INLINE Texel Fetch(const FastSampler::Level& img, VI i, VI j) {
    const DF df;
    const DI di;
    if (img.codes) return FetchCodes(img, hn::Add(hn::Mul(j, hn::Set(di, img.width)), i));
    const hn::Repartition<std::uint64_t, DF> d64;
    const hn::Repartition<std::int64_t, DF> di64;
    const hn::Half<DI> dih;
    const auto* base = reinterpret_cast<const std::uint64_t*>(img.texels);
    const VI at = hn::ShiftLeft<1>(hn::Add(hn::Mul(j, hn::Set(di, img.width)), i)); // in u64
    const auto lo = hn::PromoteTo(di64, hn::LowerHalf(dih, at));
    const auto hi = hn::PromoteTo(di64, hn::UpperHalf(dih, at));
    const auto one = hn::Set(di64, 1);
    const VF rg_lo = hn::BitCast(df, hn::GatherIndex(d64, base, lo));
    const VF rg_hi = hn::BitCast(df, hn::GatherIndex(d64, base, hi));
    const VF ba_lo = hn::BitCast(df, hn::GatherIndex(d64, base, hn::Add(lo, one)));
    const VF ba_hi = hn::BitCast(df, hn::GatherIndex(d64, base, hn::Add(hi, one)));
    return {hn::ConcatEven(df, rg_hi, rg_lo), hn::ConcatOdd(df, rg_hi, rg_lo),
            hn::ConcatEven(df, ba_hi, ba_lo), hn::ConcatOdd(df, ba_hi, ba_lo)};
}

// coordinate(s) * size (- 0.5 for LINEAR) in double, its floor as integers and, for LINEAR, the
// fraction float(u - floor(u)) (linear_axis / nearest_axis). Non-finite coordinates are 0; GL_CLAMP
// clamps to [0, 1] first (exact in float, as in the reference's double).
HWY_INLINE VI AxisFloor(VF coord, int size, bool linear, bool clamp01, VF* frac) {
    const DD dd;
    const DF df;
    VF c = hn::IfThenElseZero(hn::Lt(hn::Abs(coord), hn::Set(df, HUGE_VALF)), coord);
    if (clamp01) c = hn::Min(hn::Max(c, hn::Zero(df)), hn::Set(df, 1.0f));
    VD lo = hn::Mul(LowerToDouble(c), hn::Set(dd, static_cast<double>(size)));
    VD hi = hn::Mul(UpperToDouble(c), hn::Set(dd, static_cast<double>(size)));
    if (linear) {
        lo = hn::Sub(lo, hn::Set(dd, 0.5));
        hi = hn::Sub(hi, hn::Set(dd, 0.5));
    }
    const VD flo = hn::Floor(lo), fhi = hn::Floor(hi);
    if (frac) *frac = ToFloat(hn::Sub(lo, flo), hn::Sub(hi, fhi));
    return ToInt(flo, fhi);
}

HWY_INLINE VI Clamp(VI k, int lo, int hi) {
    const DI di;
    return hn::Min(hn::Max(k, hn::Set(di, lo)), hn::Set(di, hi));
}

// One axis's wrap of floor index k (wrap_texel_index): REPEAT by the power-of-two mask,
// CLAMP_TO_EDGE to the edge texels; GL_CLAMP to the edge for NEAREST, to the border (-1, size)
// for LINEAR.
HWY_INLINE VI Wrap(VI k, int size, int mask, bool repeat, bool clamp, bool linear) {
    const DI di;
    if (repeat) return hn::And(k, hn::Set(di, mask));
    if (clamp && linear) return Clamp(k, -1, size);
    return Clamp(k, 0, size - 1);
}

// fetch(): texels of the image, the border texel at indices outside it (GL_CLAMP's LINEAR).
HWY_INLINE Texel FetchOrBorder(const FastSampler::Level& img, VI i, VI j, bool border,
                               const Rgba& b) {
    if (!border) return Fetch(img, i, j);
    const DF df;
    const DI di;
    const MI inside =
        hn::And(hn::And(hn::Gt(i, hn::Set(di, -1)), hn::Lt(i, hn::Set(di, img.width))),
                hn::And(hn::Gt(j, hn::Set(di, -1)), hn::Lt(j, hn::Set(di, img.height))));
    const Texel t = Fetch(img, Clamp(i, 0, img.width - 1), Clamp(j, 0, img.height - 1));
    const Texel out{hn::Set(df, b.r), hn::Set(df, b.g), hn::Set(df, b.b), hn::Set(df, b.a)};
    return Select(hn::RebindMask(df, inside), t, out);
}

// One level, one filter (level_lanes; sample_nearest / sample_linear for GL_CLAMP).
HWY_INLINE Texel SampleLevel(const FastSampler::Level& img, bool linear,
                             const FastSampler::Prepared& sp, VF s, VF t) {
    const DI di;
    if (!linear) {
        const VI i = Wrap(AxisFloor(s, img.width, false, sp.clamp_s, nullptr), img.width,
                          img.mask_w, sp.repeat_s, sp.clamp_s, false);
        const VI j = Wrap(AxisFloor(t, img.height, false, sp.clamp_t, nullptr), img.height,
                          img.mask_h, sp.repeat_t, sp.clamp_t, false);
        return Fetch(img, i, j);
    }
    VF alpha, beta;
    const VI ks = AxisFloor(s, img.width, true, sp.clamp_s, &alpha);
    const VI kt = AxisFloor(t, img.height, true, sp.clamp_t, &beta);
    const VI one = hn::Set(di, 1);
    const VI i0 = Wrap(ks, img.width, img.mask_w, sp.repeat_s, sp.clamp_s, true);
    const VI i1 = sp.repeat_s
                      ? hn::And(hn::Add(i0, one), hn::Set(di, img.mask_w))
                      : Wrap(hn::Add(ks, one), img.width, img.mask_w, false, sp.clamp_s, true);
    const VI j0 = Wrap(kt, img.height, img.mask_h, sp.repeat_t, sp.clamp_t, true);
    const VI j1 = sp.repeat_t
                      ? hn::And(hn::Add(j0, one), hn::Set(di, img.mask_h))
                      : Wrap(hn::Add(kt, one), img.height, img.mask_h, false, sp.clamp_t, true);
    const bool border = sp.clamp_s || sp.clamp_t;
    const Texel bottom = Lerp(FetchOrBorder(img, i0, j0, border, sp.border),
                              FetchOrBorder(img, i1, j0, border, sp.border), alpha);
    const Texel top = Lerp(FetchOrBorder(img, i0, j1, border, sp.border),
                           FetchOrBorder(img, i1, j1, border, sp.border), alpha);
    return Lerp(bottom, top, beta);
}

// The lanes of `want` sampled at their level (`level`), each with its filter (`linear`): one
// pass per level and filter present.
HWY_INLINE Texel SampleLevels(const FastSampler::Prepared& sp, MI want, VI level, MI linear, VF s,
                              VF t, Texel out) {
    const DI di;
    const DF df;
    while (!hn::AllFalse(di, want)) {
        const int l =
            hn::GetLane(hn::MinOfLanes(di, hn::IfThenElse(want, level, hn::Set(di, 1 << 30))));
        const MI at = hn::And(want, hn::Eq(level, hn::Set(di, l)));
        const FastSampler::Level& img = (*sp.levels)[static_cast<std::size_t>(l)];
        const MI lin = hn::And(at, linear), near = hn::AndNot(linear, at);
        if (!hn::AllFalse(di, lin))
            out = Select(hn::RebindMask(df, lin), SampleLevel(img, true, sp, s, t), out);
        if (!hn::AllFalse(di, near))
            out = Select(hn::RebindMask(df, near), SampleLevel(img, false, sp, s, t), out);
        want = hn::AndNot(at, want);
    }
    return out;
}

// lod_log2 of every lane (lod_math.hpp), operation for operation.
HWY_INLINE VD Log2(VD x) {
    const DD dd;
    const hn::RebindToUnsigned<DD> du64;
    const hn::RebindToSigned<DD> di64;
    const auto tiny = hn::Lt(x, hn::Set(dd, 0x1p-1022));
    const VD xs = hn::IfThenElse(tiny, hn::Mul(x, hn::Set(dd, 0x1p54)), x);
    const VD adjust = hn::IfThenElseZero(tiny, hn::Set(dd, -54.0));
    const auto bits = hn::BitCast(du64, xs);
    const auto biased = hn::And(hn::ShiftRight<52>(bits), hn::Set(du64, 0x7FFu));
    VD e = hn::Sub(hn::ConvertTo(dd, hn::BitCast(di64, biased)), hn::Set(dd, 1023.0));
    VD m = hn::BitCast(dd, hn::Or(hn::And(bits, hn::Set(du64, 0xFFFFFFFFFFFFFull)),
                                  hn::Set(du64, 0x3FF0000000000000ull)));
    const auto big = hn::Gt(m, hn::Set(dd, lod_detail::kSqrt2));
    m = hn::IfThenElse(big, hn::Mul(m, hn::Set(dd, 0.5)), m);
    e = hn::IfThenElse(big, hn::Add(e, hn::Set(dd, 1.0)), e);
    const VD one = hn::Set(dd, 1.0);
    const VD z = hn::Div(hn::Sub(m, one), hn::Add(m, one));
    const VD z2 = hn::Mul(z, z);
    const auto& c = lod_detail::kSeries;
    VD p = hn::Set(dd, c[lod_detail::kTerms - 1]);
    for (int i = lod_detail::kTerms - 2; i >= 0; --i)
        p = hn::Add(hn::Mul(p, z2), hn::Set(dd, c[static_cast<std::size_t>(i)]));
    VD r = hn::Add(hn::Add(e, adjust), hn::Mul(z, p));
    const VD inf = hn::Set(dd, std::numeric_limits<double>::infinity());
    r = hn::IfThenElse(hn::Eq(x, inf), inf, r);
    r = hn::IfThenElse(hn::Gt(x, hn::Zero(dd)), r,
                       hn::Set(dd, std::numeric_limits<double>::quiet_NaN()));
    return hn::IfThenElse(hn::Eq(x, hn::Zero(dd)), hn::Neg(inf), r);
}

// lod_length(ds * w, dt * h) of one half: sqrt of the summed squares in double.
HWY_INLINE VD LengthHalf(VD ds, VD dt, double w, double h) {
    const DD dd;
    const VD a = hn::Mul(ds, hn::Set(dd, w)), b = hn::Mul(dt, hn::Set(dd, h));
    return hn::Sqrt(hn::Add(hn::Mul(a, a), hn::Mul(b, b)));
}

// lambda_base of every lane of one row: float(lod_log2(max(row length, column length))), the
// row length from the lane pair's difference, the column one from the lane's own (std::max's
// choice: the row unless it is less).
HWY_INLINE VF LambdaBase(const FastSampler::Prepared& sp, VF dsx, VF dtx, VF dsy, VF dty) {
    const auto rho = [&sp](VD rx, VD ry, VD cx, VD cy) {
        const VD row = LengthHalf(rx, ry, sp.base_w, sp.base_h);
        const VD column = LengthHalf(cx, cy, sp.base_w, sp.base_h);
        return Log2(hn::IfThenElse(hn::Lt(row, column), column, row));
    };
    return ToFloat(
        rho(LowerToDouble(dsx), LowerToDouble(dtx), LowerToDouble(dsy), LowerToDouble(dty)),
        rho(UpperToDouble(dsx), UpperToDouble(dtx), UpperToDouble(dsy), UpperToDouble(dty)));
}

// at_lambda for the live lanes of one row.
HWY_INLINE Texel AtLambda(const FastSampler::Prepared& sp, MI live, VF lambda_base, VF s, VF t) {
    const DF df;
    const DI di;
    const MI all = live;
    if (sp.mag_is_min) {
        const Texel zero{hn::Zero(df), hn::Zero(df), hn::Zero(df), hn::Zero(df)};
        return SampleLevels(sp, all, hn::Set(di, sp.base), sp.mag_linear ? all : hn::FirstN(di, 0),
                            s, t, zero);
    }
    // final_lod: NaN to 0, plus the bias, clamped to [min_lod, max_lod] as std::max / std::min.
    VF lf = hn::IfThenZeroElse(hn::IsNaN(lambda_base), lambda_base);
    lf = hn::Add(lf, hn::Set(df, sp.bias));
    lf = hn::IfThenElse(hn::Lt(lf, hn::Set(df, sp.min_lod)), hn::Set(df, sp.min_lod), lf);
    lf = hn::IfThenElse(hn::Lt(hn::Set(df, sp.max_lod), lf), hn::Set(df, sp.max_lod), lf);
    const MI mag = hn::RebindMask(di, hn::Le(lf, hn::Set(df, sp.switch_over)));
    const MI none = hn::FirstN(di, 0);
    VI level = hn::Set(di, sp.base);
    MI linear = sp.mag_linear ? mag : none; // the mag lanes' filter; the others' below
    MI two = none;                          // lanes that lerp level and level + 1
    VF frac = hn::Zero(df);
    const float span = static_cast<float>(sp.q - sp.base); // q - base, exact
    switch (sp.min_filter) {
    case MinFilter::Nearest:
        break;
    case MinFilter::Linear:
        linear = hn::Or(linear, hn::AndNot(mag, all));
        break;
    case MinFilter::NearestMipmapNearest:
    case MinFilter::LinearMipmapNearest: {
        // d = base if lambda <= 1/2; base + ceil(lambda + 1/2) - 1 = base + ceil(lambda - 1/2)
        // while base + lambda <= q + 1/2; q beyond (lambda - 1/2 is exact in float there).
        const VF half = hn::Set(df, 0.5f);
        const VI near_level =
            hn::Add(hn::Set(di, sp.base), hn::ConvertTo(di, hn::Ceil(hn::Sub(lf, half))));
        VI d = hn::IfThenElse(hn::RebindMask(di, hn::Le(lf, hn::Add(hn::Set(df, span), half))),
                              near_level, hn::Set(di, sp.q));
        d = hn::IfThenElse(hn::RebindMask(di, hn::Le(lf, half)), hn::Set(di, sp.base), d);
        level = hn::IfThenElse(mag, level, d);
        if (sp.min_filter == MinFilter::LinearMipmapNearest)
            linear = hn::Or(linear, hn::AndNot(mag, all));
        break;
    }
    case MinFilter::NearestMipmapLinear:
    case MinFilter::LinearMipmapLinear: {
        // base + lambda >= q: level q alone; else floor(lambda) and the next, weight
        // lambda - floor(lambda) (exact in float).
        const MI at_q = hn::RebindMask(di, hn::Ge(lf, hn::Set(df, span)));
        const VF fl = hn::Floor(lf);
        const VI d1 = hn::Add(hn::Set(di, sp.base), hn::ConvertTo(di, fl));
        level = hn::IfThenElse(mag, level, hn::IfThenElse(at_q, hn::Set(di, sp.q), d1));
        two = hn::AndNot(hn::Or(mag, at_q), all);
        frac = hn::Sub(lf, fl);
        if (sp.min_filter == MinFilter::LinearMipmapLinear)
            linear = hn::Or(linear, hn::AndNot(mag, all));
        break;
    }
    }
    const Texel zero{hn::Zero(df), hn::Zero(df), hn::Zero(df), hn::Zero(df)};
    const Texel first = SampleLevels(sp, all, level, linear, s, t, zero);
    if (hn::AllFalse(di, two)) return first;
    const Texel second = SampleLevels(sp, two, hn::Add(level, hn::Set(di, 1)), linear, s, t, zero);
    return Select(hn::RebindMask(df, two), Lerp(first, second, frac), first);
}

// The colour of every lane, as the chain's stages change it.
struct Color {
    VF r, g, b, a;
};

// One FastTexEnv unit: REPLACE, MODULATE, ADD or INTERPOLATE of TEXTURE / PREVIOUS, saturated.
HWY_INLINE Color TexEnv(const FastTexEnv::Unit& u, const Texel& t, const Color& prev) {
    const DF df;
    const auto pick = [](bool texture, VF tv, VF pv) { return texture ? tv : pv; };
    Color c;
    const VF r0 = pick(u.rgb_src_texture[0], t.r, prev.r),
             g0 = pick(u.rgb_src_texture[0], t.g, prev.g),
             b0 = pick(u.rgb_src_texture[0], t.b, prev.b);
    if (u.rgb_modulate) {
        c.r = Clamp01(df, hn::Mul(r0, pick(u.rgb_src_texture[1], t.r, prev.r)));
        c.g = Clamp01(df, hn::Mul(g0, pick(u.rgb_src_texture[1], t.g, prev.g)));
        c.b = Clamp01(df, hn::Mul(b0, pick(u.rgb_src_texture[1], t.b, prev.b)));
    } else if (u.rgb_add) {
        c.r = Clamp01(df, hn::Add(r0, pick(u.rgb_src_texture[1], t.r, prev.r)));
        c.g = Clamp01(df, hn::Add(g0, pick(u.rgb_src_texture[1], t.g, prev.g)));
        c.b = Clamp01(df, hn::Add(b0, pick(u.rgb_src_texture[1], t.b, prev.b)));
    } else if (u.rgb_interpolate) { // a0 a2 + a1 (1 - a2)
        const bool t1 = u.rgb_src_texture[1], t2 = u.rgb_src_texture[2];
        const VF one = hn::Set(df, 1.0f);
        const auto lerp = [&](VF a0, VF a1, VF a2) {
            return Clamp01(df, hn::Add(hn::Mul(a0, a2), hn::Mul(a1, hn::Sub(one, a2))));
        };
        const VF w2a = pick(t2, t.a, prev.a);
        c.r = lerp(r0, pick(t1, t.r, prev.r), u.rgb_arg2_alpha ? w2a : pick(t2, t.r, prev.r));
        c.g = lerp(g0, pick(t1, t.g, prev.g), u.rgb_arg2_alpha ? w2a : pick(t2, t.g, prev.g));
        c.b = lerp(b0, pick(t1, t.b, prev.b), u.rgb_arg2_alpha ? w2a : pick(t2, t.b, prev.b));
    } else {
        c.r = Clamp01(df, r0);
        c.g = Clamp01(df, g0);
        c.b = Clamp01(df, b0);
    }
    const VF a0 = pick(u.alpha_src_texture[0], t.a, prev.a);
    const VF a1 = pick(u.alpha_src_texture[1], t.a, prev.a);
    c.a = u.alpha_modulate ? Clamp01(df, hn::Mul(a0, a1))
          : u.alpha_add    ? Clamp01(df, hn::Add(a0, a1))
                           : Clamp01(df, a0);
    return c;
}

// fog_factor for the per-fragment modes (saturated; EXP and EXP2 through std::exp per lane).
HWY_INLINE VF FogFactor(SpanChain::Fog mode, const FogState& fog, VF c) {
    const DF df;
    if (mode == SpanChain::Fog::Linear) {
        if (fog.end == fog.start)
            return hn::IfThenElseZero(hn::Lt(c, hn::Set(df, fog.end)), hn::Set(df, 1.0f));
        return Clamp01(df,
                       hn::Div(hn::Sub(hn::Set(df, fog.end), c), hn::Set(df, fog.end - fog.start)));
    }
    alignas(64) float v[64];
    hn::Store(c, df, v);
    for (std::size_t l = 0; l < hn::Lanes(df); ++l) {
        if (mode == SpanChain::Fog::Exp) {
            v[l] = std::exp(-fog.density * v[l]);
        } else {
            const float dc = fog.density * v[l];
            v[l] = std::exp(-(dc * dc));
        }
    }
    return Clamp01(df, hn::Load(df, v));
}

// apply_fog: f c + (1 - f) fog colour for RGB, alpha unchanged.
HWY_INLINE Color ApplyFog(const Rgba& fog, VF f, const Color& c) {
    const DF df;
    const VF g = hn::Sub(hn::Set(df, 1.0f), f);
    const auto mix = [&](VF v, float fc) {
        return hn::Add(hn::Mul(f, v), hn::Mul(g, hn::Set(df, fc)));
    };
    return {mix(c.r, fog.r), mix(c.g, fog.g), mix(c.b, fog.b), c.a};
}

// Codes of one channel of the four (r, g, b, a) of a colour.
struct Codes {
    VI c[4];
};

HWY_INLINE VI
DivMaxRound(VI x) { // fixed_detail::div_max_round<8>: (t + (t >> 8)) >> 8, t = x + 128
    const DI di;
    const VI t = hn::Add(x, hn::Set(di, 128));
    return hn::ShiftRight<8>(hn::Add(t, hn::ShiftRight<8>(t)));
}

// blend_fixed<8>'s factor of channel ch.
HWY_INLINE VI BlendFactorCodes(BlendFactor f, int ch, const Codes& s, const Codes& d,
                               const CodeRgba& k) {
    const DI di;
    const VI m = hn::Set(di, 255);
    const std::uint8_t kc[4] = {k.r, k.g, k.b, k.a};
    switch (f) {
    case BlendFactor::Zero:
        return hn::Zero(di);
    case BlendFactor::One:
        return m;
    case BlendFactor::SrcColor:
        return s.c[ch];
    case BlendFactor::OneMinusSrcColor:
        return hn::Sub(m, s.c[ch]);
    case BlendFactor::DstColor:
        return d.c[ch];
    case BlendFactor::OneMinusDstColor:
        return hn::Sub(m, d.c[ch]);
    case BlendFactor::SrcAlpha:
        return s.c[3];
    case BlendFactor::OneMinusSrcAlpha:
        return hn::Sub(m, s.c[3]);
    case BlendFactor::DstAlpha:
        return d.c[3];
    case BlendFactor::OneMinusDstAlpha:
        return hn::Sub(m, d.c[3]);
    case BlendFactor::ConstantColor:
        return hn::Set(di, kc[ch]);
    case BlendFactor::OneMinusConstantColor:
        return hn::Set(di, 255 - kc[ch]);
    case BlendFactor::ConstantAlpha:
        return hn::Set(di, k.a);
    case BlendFactor::OneMinusConstantAlpha:
        return hn::Set(di, 255 - k.a);
    case BlendFactor::SrcAlphaSaturate:
        return ch == 3 ? m : hn::Min(s.c[3], hn::Sub(m, d.c[3]));
    }
    return hn::Zero(di);
}

// blend_fixed<8> of every lane: Min / Max pick a code; Add, Subtract and ReverseSubtract round
// the exact Cs S +- Cd D once (saturated).
HWY_INLINE Codes BlendFixed(const BlendState& st, const CodeRgba& k, const Codes& s,
                            const Codes& d) {
    const DI di;
    Codes out;
    for (int ch = 0; ch < 4; ++ch) {
        const bool alpha = ch == 3;
        const BlendEquation eq = alpha ? st.alpha_equation : st.rgb_equation;
        const VI cs = s.c[ch], cd = d.c[ch];
        if (eq == BlendEquation::Min) {
            out.c[ch] = hn::Min(cs, cd);
            continue;
        }
        if (eq == BlendEquation::Max) {
            out.c[ch] = hn::Max(cs, cd);
            continue;
        }
        const VI ps = hn::Mul(cs, BlendFactorCodes(alpha ? st.src_alpha : st.src_rgb, ch, s, d, k));
        const VI pd = hn::Mul(cd, BlendFactorCodes(alpha ? st.dst_alpha : st.dst_rgb, ch, s, d, k));
        if (eq == BlendEquation::Add) {
            out.c[ch] = DivMaxRound(hn::Min(hn::Add(ps, pd), hn::Set(di, 255 * 255)));
        } else {
            const VI p = eq == BlendEquation::Subtract ? ps : pd,
                     q = eq == BlendEquation::Subtract ? pd : ps;
            out.c[ch] = hn::IfThenElseZero(hn::Gt(p, q), DivMaxRound(hn::Sub(p, q)));
        }
    }
    return out;
}

HWY_INLINE Codes Unpack(VI pixels) {
    const DI di;
    const VI byte = hn::Set(di, 0xFF);
    return {{hn::And(pixels, byte), hn::And(hn::ShiftRight<8>(pixels), byte),
             hn::And(hn::ShiftRight<16>(pixels), byte),
             hn::BitCast(di, hn::ShiftRight<24>(hn::BitCast(DU(), pixels)))}};
}

// stencil_op_value on an 8-bit buffer.
HWY_INLINE VI StencilOpValue(StencilOp op, VI s, std::int32_t ref) {
    const DI di;
    const VI one = hn::Set(di, 1), max = hn::Set(di, 255);
    switch (op) {
    case StencilOp::Keep:
        return s;
    case StencilOp::Zero:
        return hn::Zero(di);
    case StencilOp::Replace:
        return hn::Set(di, ref);
    case StencilOp::Incr:
        return hn::Min(hn::Add(s, one), max);
    case StencilOp::Decr:
        return hn::Max(hn::Sub(s, one), hn::Zero(di));
    case StencilOp::Invert:
        return hn::Xor(s, max);
    case StencilOp::IncrWrap:
        return hn::And(hn::Add(s, one), max);
    case StencilOp::DecrWrap:
        return hn::And(hn::Sub(s, one), max);
    }
    return s;
}

// stencil_depth_stage on one row of a step: the stencil test (ref func stored, both masked),
// the depth test for the lanes that pass it, each live lane's stencil updated by the operation
// its outcomes select through the write mask. Returns the lanes that pass both.
HWY_INLINE MI StencilDepthStep(const StencilFace& f, const TriangleSetup& tri, double zy, VD fx_lo,
                               VD fx_hi, const FragmentProgram& p, MI live, std::uint8_t* stencil,
                               std::uint32_t* depth) {
    const DI di;
    const hn::Rebind<std::uint8_t, DI> d8;
    const VI stored = hn::PromoteTo(di, hn::LoadU(d8, stencil));
    const auto ref = static_cast<std::int32_t>(stencil_reference(f, 8));
    const VI value_mask = hn::Set(di, static_cast<std::int32_t>(f.value_mask & 0xFFu));
    const MI spass = hn::And(live, DepthPasses(f.func, hn::And(hn::Set(di, ref), value_mask),
                                               hn::And(stored, value_mask)));
    const MI dpass = p.depth_on ? DepthStep(tri, zy, fx_lo, fx_hi, static_cast<double>(p.depth_max),
                                            p.depth_func, p.depth_write, spass, depth)
                                : spass;
    const VI value = hn::IfThenElse(dpass, StencilOpValue(f.depth_pass, stored, ref),
                                    hn::IfThenElse(spass, StencilOpValue(f.depth_fail, stored, ref),
                                                   StencilOpValue(f.fail, stored, ref)));
    const VI write = hn::Set(di, static_cast<std::int32_t>(f.write_mask & 0xFFu));
    const VI updated = hn::Or(hn::And(value, write), hn::AndNot(write, stored));
    hn::StoreU(hn::DemoteTo(d8, hn::IfThenElse(live, updated, stored)), d8, stencil);
    return dpass;
}

// quantize_unorm(v, bits, threshold) of every lane: floor(clamp(v) * (2^bits - 1) + threshold)
// in double, at most 2^bits - 1 (with the dither's threshold, or 1/2: unorm_from_float).
HWY_INLINE VI Quantize(VF v, int max, VF threshold) {
    const DD dd;
    const DI di;
    const VF c = Clamp01(DF(), v);
    const VD m = hn::Set(dd, static_cast<double>(max));
    const VD lo = hn::Add(hn::Mul(LowerToDouble(c), m), LowerToDouble(threshold));
    const VD hi = hn::Add(hn::Mul(UpperToDouble(c), m), UpperToDouble(threshold));
    return hn::Min(ToInt(lo, hi), hn::Set(di, max));
}

// store_generic's RGB565 replace: each channel quantized (dithered by the lane's threshold) and
// packed r << 11 | g << 5 | b; the row's other pixels are written back as they were.
HWY_INLINE void StoreRgb565(const Color& c, VF threshold, MI live, std::byte* row) {
    const DI di;
    const hn::Rebind<std::uint16_t, DI> d16;
    auto* at = reinterpret_cast<std::uint16_t*>(row);
    const VI packed = hn::Or(hn::Or(hn::ShiftLeft<11>(Quantize(c.r, 31, threshold)),
                                    hn::ShiftLeft<5>(Quantize(c.g, 63, threshold))),
                             Quantize(c.b, 31, threshold));
    const VI old = hn::PromoteTo(di, hn::LoadU(d16, at));
    hn::StoreU(hn::DemoteTo(d16, hn::IfThenElse(live, packed, old)), d16, at);
}

// store_generic's RGBA32F replace: the colour (clamped when fragment colours are) as the four
// floats of each live pixel; the others are written back as they were.
HWY_INLINE void StoreRgba32f(const Color& c, bool clamp, MI live, std::byte* row) {
    const DF df;
    auto* at = reinterpret_cast<float*>(row);
    VF r, g, b, a;
    hn::LoadInterleaved4(df, at, r, g, b, a);
    const MF m = hn::RebindMask(df, live);
    const auto pick = [&](VF v, VF old) {
        return hn::IfThenElse(m, clamp ? Clamp01(df, v) : v, old);
    };
    hn::StoreInterleaved4(pick(c.r, r), pick(c.g, g), pick(c.b, b), pick(c.a, a), df, at);
}

// One pixel row of a step: where it is, what it covers, its texture coordinates.
struct Row {
    bool active = false; // inside the triangle's rectangle (its memory may be touched)
    int y = 0;
    float gy = 0;
    double zy = 0;
    MI live;
    VF rw;
    VF s[kMaxTextureUnits], t[kMaxTextureUnits]; // per texture unit: (s, t) / q
};

void RasterChainImpl(const TriangleSetup& tri, const PixelRect& tile, const DrawContext& ctx,
                     FragmentQuad& q, TriangleFn reference) {
    const PixelRect r = clip_rect(tri.box, tile);
    if (r.empty()) return;
    const DF df;
    const DI di;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const FragmentProgram& p = *ctx.program;
    const SpanChain& chain = p.span_chain;
    const int units = chain.units;
    std::array<FastSampler::Prepared, kMaxTextureUnits> prepared{};
    for (int u = 0; u < units; ++u)
        prepared[static_cast<std::size_t>(u)] =
            p.active[static_cast<std::size_t>(u)]->sampler.prepared_state();
    const RasterLayout& lay = ctx.raster;
    const int interp = lay.interp;
    const bool clamp_colors = !ctx.clamp_vertex_color && ctx.clamp_fragment_color;
    const auto depth_max = static_cast<double>(p.depth_max);
    // alpha_test_fixed's reference code (the fragment's is its unorm8 code).
    // Without a colour store or an alpha test the colour has no effect: a stencil or depth pass.
    const bool needs_color = chain.store || chain.alpha_test;
    const auto alpha_ref = static_cast<std::int32_t>(
        std::floor(static_cast<double>(saturate(p.alpha.ref)) * 255.0 + 0.5));

    const LaneNumbers lane_numbers = MakeLaneNumbers();
    for (int y = r.y0 & ~1; y < r.y1; y += 2) {
        PixelSpan spans[2];
        for (int j = 0; j < 2; ++j)
            if (y + j >= r.y0 && y + j < r.y1) spans[j] = triangle_row_span(tri, y + j, r.x0, r.x1);
        if (spans[0].empty() && spans[1].empty()) continue;
        const int x_begin = (spans[0].empty()   ? spans[1].x0
                             : spans[1].empty() ? spans[0].x0
                                                : std::min(spans[0].x0, spans[1].x0)) &
                            ~1;
        const int x_end =
            std::max(spans[0].empty() ? 0 : spans[0].x1, spans[1].empty() ? 0 : spans[1].x1);
        for (int x = x_begin; x < x_end; x += lanes) {
            // Steps are whole quads inside the tile (their loads and blended stores touch only
            // this worker's pixels); the last moves back, masking what the one before drew.
            int start = x;
            if (start + lanes > tile.x1) start = tile.x1 - lanes;
            if (start < tile.x0 || (start & 1)) { // no whole-quad step fits: the reference
                reference(tri, clip_rect(PixelRect{x, y, x + lanes, y + 2}, r), ctx, q);
                continue;
            }
            const auto [px, fx_lo, fx_hi] = StepAt(lane_numbers, start, tri.ox);
            const VF gx = PlaneX(fx_lo, fx_hi);
            Row rows[2];
            bool too_large = false;
            for (int j = 0; j < 2; ++j) {
                Row& row = rows[j];
                row.y = y + j;
                row.active = row.y >= r.y0 && row.y < r.y1;
                const double fy = row.y + 0.5 - tri.oy;
                row.gy = static_cast<float>(fy);
                row.zy = tri.dzdy * fy;
                row.rw = InverseW(tri, gx, row.gy);
                const PixelSpan& sp_row = spans[j];
                row.live = sp_row.empty()
                               ? hn::FirstN(di, 0)
                               : hn::And(hn::Gt(px, hn::Set(di, std::max(x, sp_row.x0) - 1)),
                                         hn::Lt(px, hn::Set(di, sp_row.x1)));
                for (int u = 0; u < units; ++u) {
                    const int a = p.active[static_cast<std::size_t>(u)]->attr;
                    const VF inv = hn::Div(hn::Set(df, 1.0f),
                                           Attribute(tri, interp, a + 3, gx, row.gy, row.rw));
                    const VF s = hn::Mul(Attribute(tri, interp, a, gx, row.gy, row.rw), inv);
                    const VF t = hn::Mul(Attribute(tri, interp, a + 1, gx, row.gy, row.rw), inv);
                    row.s[u] = s;
                    row.t[u] = t;
                    // Texel indices are 32-bit here: a live coordinate this large takes the
                    // reference (non-finite ones are 0 there, as here).
                    const VF limit = hn::Set(df, 65536.0f);
                    const auto large = [&](VF c) {
                        const VF m = hn::Abs(c);
                        return hn::And(hn::Lt(m, hn::Set(df, HUGE_VALF)),
                                       hn::Not(hn::Lt(m, limit)));
                    };
                    const MF big = hn::Or(large(s), large(t));
                    too_large |= !hn::AllFalse(di, hn::And(row.live, hn::RebindMask(di, big)));
                }
            }
            if (too_large) {
                reference(tri, clip_rect(PixelRect{x, y, start + lanes, y + 2}, r), ctx, q);
                continue;
            }
            if (chain.early_depth)
                for (Row& row : rows)
                    if (row.active && !hn::AllFalse(di, row.live))
                        row.live = DepthStep(tri, row.zy, fx_lo, fx_hi, depth_max, p.depth_func,
                                             p.depth_write, row.live,
                                             ctx.target->depth_row(row.y) + start);
            if (hn::AllFalse(di, hn::Or(rows[0].live, rows[1].live))) continue;

            // Lane differences: a quad's row difference is odd lane - even lane, its column
            // difference is the upper row - the lower one.
            VF lambda[2][kMaxTextureUnits];
            for (int u = 0; u < (needs_color ? units : 0); ++u) {
                const FastSampler::Prepared& sp = prepared[static_cast<std::size_t>(u)];
                lambda[0][u] = lambda[1][u] = hn::Zero(df);
                if (sp.mag_is_min) continue;
                const VF dsy = hn::Sub(rows[1].s[u], rows[0].s[u]);
                const VF dty = hn::Sub(rows[1].t[u], rows[0].t[u]);
                for (int j = 0; j < 2; ++j) {
                    const VF s = rows[j].s[u], t = rows[j].t[u];
                    lambda[j][u] = LambdaBase(sp, hn::Sub(hn::DupOdd(s), hn::DupEven(s)),
                                              hn::Sub(hn::DupOdd(t), hn::DupEven(t)), dsy, dty);
                }
            }
            for (int j = 0; j < 2; ++j) {
                Row& row = rows[j];
                if (!row.active || hn::AllFalse(di, row.live)) continue;
                const auto attribute = [&](int k) {
                    const VF v = Attribute(tri, interp, k, gx, row.gy, row.rw);
                    return clamp_colors ? Clamp01(df, v) : v;
                };
                Color c{hn::Zero(df), hn::Zero(df), hn::Zero(df), hn::Zero(df)};
                VI alpha = hn::Zero(di);
                if (needs_color) {
                    c = {attribute(lay.primary), attribute(lay.primary + 1),
                         attribute(lay.primary + 2), attribute(lay.primary + 3)};
                    for (int u = 0; u < units; ++u) // the environment chain, unit by unit
                        c = TexEnv(chain.env[static_cast<std::size_t>(u)],
                                   AtLambda(prepared[static_cast<std::size_t>(u)], row.live,
                                            lambda[j][u], row.s[u], row.t[u]),
                                   c);
                    if (chain.color_sum) { // color_sum: RGB plus the secondary colour
                        const auto sum = [&](VF v, int k) {
                            const VF t = hn::Add(v, attribute(lay.secondary + k));
                            return ctx.clamp_fragment_color ? Clamp01(df, t) : t;
                        };
                        c.r = sum(c.r, 0);
                        c.g = sum(c.g, 1);
                        c.b = sum(c.b, 2);
                    }
                    if (chain.fog != SpanChain::Fog::None) {
                        const VF coord = Attribute(tri, interp, lay.fog, gx, row.gy, row.rw);
                        const VF f = chain.fog == SpanChain::Fog::PerVertex
                                         ? Clamp01(df, coord)
                                         : FogFactor(chain.fog, p.fog, coord);
                        c = ApplyFog(p.fog.color, f, c);
                    }
                    alpha = Unorm8(c.a);
                }
                if (chain.alpha_test) {
                    row.live =
                        hn::And(row.live, DepthPasses(p.alpha.func, alpha, hn::Set(di, alpha_ref)));
                    if (hn::AllFalse(di, row.live)) continue;
                }
                if (chain.stencil) {
                    row.live = StencilDepthStep(
                        p.stencil.face(tri.front_facing), tri, row.zy, fx_lo, fx_hi, p, row.live,
                        ctx.target->stencil_row(row.y) + start,
                        p.depth_on ? ctx.target->depth_row(row.y) + start : nullptr);
                    if (hn::AllFalse(di, row.live)) continue;
                }
                if (chain.late_depth) {
                    row.live =
                        DepthStep(tri, row.zy, fx_lo, fx_hi, depth_max, p.depth_func, p.depth_write,
                                  row.live, ctx.target->depth_row(row.y) + start);
                    if (hn::AllFalse(di, row.live)) continue;
                }
                if (chain.count) // the occlusion query's count: the lanes every test kept
                    q.samples_passed += static_cast<std::uint64_t>(hn::CountTrue(di, row.live));
                if (!chain.store) continue;
                if (chain.rgba32f) {
                    StoreRgba32f(c, chain.clamp, row.live,
                                 ctx.target->color_row_bytes(row.y) + 16 * start);
                    continue;
                }
                if (chain.rgb565) {
                    // dither_threshold(dither, x, y) of each lane, prepared with the program.
                    const float* thresholds =
                        (*chain.thresholds)[static_cast<std::size_t>(row.y & 3)].data() +
                        (start & 3);
                    StoreRgb565(c, hn::LoadU(df, thresholds), row.live,
                                ctx.target->color_row_bytes(row.y) + 2 * start);
                    continue;
                }
                Rgba8* pixels_at = ctx.target->color_row(row.y) + start;
                Codes src{{Unorm8(c.r), Unorm8(c.g), Unorm8(c.b), alpha}};
                const bool masked = chain.write_mask != ~0u;
                const VI dst =
                    chain.blend || masked
                        ? hn::BitCast(di, hn::LoadU(DU(), reinterpret_cast<const std::uint32_t*>(
                                                              pixels_at)))
                        : hn::Zero(di);
                if (chain.blend) src = BlendFixed(p.blend, p.blend_constant8, src, Unpack(dst));
                VI pixels = PackRgba8(src.c[0], src.c[1], src.c[2], src.c[3]);
                if (masked) { // the colour mask keeps the stored bytes it masks
                    const VI keep = hn::Set(di, static_cast<std::int32_t>(chain.write_mask));
                    pixels = hn::Or(hn::And(pixels, keep), hn::AndNot(keep, dst));
                }
                StorePixels(pixels, row.live, pixels_at);
            }
        }
    }
}
#endif

} // namespace HWY_NAMESPACE
} // namespace candela::pipeline
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace candela::pipeline {

HWY_EXPORT(RasterChainImpl);

void raster_triangle_span_chain(const TriangleSetup& t, const PixelRect& tile,
                                const DrawContext& ctx, FragmentQuad& q, TriangleFn reference) {
    HWY_DYNAMIC_DISPATCH(RasterChainImpl)(t, tile, ctx, q, reference);
}

void raster_triangle_chain(const TriangleSetup& t, const PixelRect& tile, const DrawContext& ctx,
                           FragmentQuad& q) {
    constexpr TriangleFn reference = &raster_triangle<&process_chain>;
    if (ctx.program && ctx.program->span_chain.on && !ctx.polygon_stipple)
        return raster_triangle_span_chain(t, tile, ctx, q, reference);
    reference(t, tile, ctx, q);
}

} // namespace candela::pipeline
#endif
