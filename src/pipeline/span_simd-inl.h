// The SIMD building blocks of the span kernels (span_kernel.cpp, textured_span_kernel.cpp), once
// per Highway target: included from inside each kernel's foreach_target pass (Highway's
// "-inl.h" convention: the guard toggles per target). Each helper is the vector form of one
// scalar reference function, with its IEEE operations in its order.

#if defined(CANDELA_PIPELINE_SPAN_SIMD_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef CANDELA_PIPELINE_SPAN_SIMD_INL_H_
#undef CANDELA_PIPELINE_SPAN_SIMD_INL_H_
#else
#define CANDELA_PIPELINE_SPAN_SIMD_INL_H_
#endif

#include "candela/compare.hpp"
#include "candela/framebuffer.hpp"
#include "pipeline/setup.hpp"

#include <hwy/highway.h>

#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace candela::pipeline {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_TARGET != HWY_SCALAR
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
using MF = hn::Mask<DF>;

// candela::clamp01 / saturate: NaN and v <= 0 give 0.
HWY_INLINE VF Clamp01(DF d, VF v) {
    return hn::IfThenElse(hn::Gt(v, hn::Zero(d)), hn::Min(v, hn::Set(d, 1.0f)), hn::Zero(d));
}

// Each half's floats to doubles and back (the combined vector's lower half first).
HWY_INLINE VD LowerToDouble(VF v) {
    return hn::PromoteTo(DD(), hn::LowerHalf(DH(), v));
}
HWY_INLINE VD UpperToDouble(VF v) {
    return hn::PromoteTo(DD(), hn::UpperHalf(DH(), v));
}
HWY_INLINE VF ToFloat(VD lo, VD hi) {
    return hn::Combine(DF(), hn::DemoteTo(DH(), hi), hn::DemoteTo(DH(), lo));
}
HWY_INLINE VI ToInt(VD lo, VD hi) { // truncation, as static_cast<int>
    return hn::Combine(DI(), hn::DemoteTo(DIH(), hi), hn::DemoteTo(DIH(), lo));
}

HWY_INLINE VD Unorm8Half(DD dd, VD c) {
    return hn::Add(hn::Mul(c, hn::Set(dd, 255.0)), hn::Set(dd, 0.5));
}

// unorm8_round (quantize_unorm(v, 8, 0.5)) of every lane, as int32 codes 0..255.
HWY_INLINE VI Unorm8(VF v) {
    const DD dd;
    const VF c = Clamp01(DF(), v);
    return ToInt(Unorm8Half(dd, LowerToDouble(c)), Unorm8Half(dd, UpperToDouble(c)));
}

// RGBA8 pixels from the channels' codes: r | g << 8 | b << 16 | a << 24 (the bytes r, g, b, a).
HWY_INLINE VI PackRgba8(VI r, VI g, VI b, VI a) {
    return hn::Or(hn::Or(r, hn::ShiftLeft<8>(g)),
                  hn::Or(hn::ShiftLeft<16>(b), hn::ShiftLeft<24>(a)));
}

// Channel C (0 = r .. 3 = a) of RGBA8 pixels (or texel code words) as int32 codes 0..255.
template <int C>
HWY_INLINE VI Rgba8Channel(VI pixels) {
    return hn::And(hn::ShiftRight<8 * C>(pixels), hn::Set(DI(), 0xFF));
}

// code / 255 as IEEE division rounds it: the value an 8-bit texel's code stands for
// (kUnorm8Values, texture.hpp). With a fused multiply-add, the product by fl(1 / 255) corrected
// once by its exact residual k - q * 255 (correctly rounded for every code, which the tests check
// exhaustively on every target); without one, the division.
HWY_INLINE VF DecodeUnorm8(VI code) {
    const DF df;
    const VF k = hn::ConvertTo(df, code);
#if HWY_NATIVE_FMA
    const VF r = hn::Set(df, 1.0f / 255.0f);
    const VF q = hn::Mul(k, r);
    return hn::MulAdd(hn::NegMulAdd(q, hn::Set(df, 255.0f), k), r, q);
#else
    return hn::Div(k, hn::Set(df, 255.0f));
#endif
}

// The live lanes' RGBA8 pixels into a colour row (from the step's first pixel).
HWY_INLINE void StorePixels(VI pixels, MI live, Rgba8* row) {
    const DU du;
    hn::BlendedStore(hn::BitCast(du, pixels), hn::RebindMask(du, live), du,
                     reinterpret_cast<std::uint32_t*>(row));
}

// depth_to_fixed(z, max) of one half, for integer depth buffers (max < 2^31).
HWY_INLINE VD DepthFixedHalf(DD dd, VD z, double max) {
    const VD m = hn::Set(dd, max);
    const auto inside = hn::And(hn::Gt(z, hn::Zero(dd)), hn::Lt(z, hn::Set(dd, 1.0)));
    const VD fixed = hn::Add(hn::Mul(hn::IfThenElseZero(inside, z), m), hn::Set(dd, 0.5));
    return hn::IfThenElse(hn::Ge(z, hn::Set(dd, 1.0)), m, fixed);
}

// compare(f, z, stored) on integer depths below 2^31 (signed lanes hold them exactly).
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

// Lane numbers, made once per triangle: Iota builds its vector through memory, too slow per
// step. The sums with a step's start are exact, so each lane's px + 0.5 is the reference's.
// (Made by a function: an implicit constructor would not carry the target's instruction set.)
struct LaneNumbers {
    VI index;
    VD offset;
};
HWY_INLINE LaneNumbers MakeLaneNumbers() {
    return {hn::Iota(DI(), 0), hn::Iota(DD(), 0.0)};
}

// A step of lanes from pixel `start`: each lane's x, and fx = (x + 0.5) - ox (raster.hpp) in
// double, the lower half of the lanes in `lo`.
struct StepX {
    VI px;
    VD fx_lo, fx_hi;
};
HWY_INLINE StepX StepAt(const LaneNumbers& n, int start, double ox) {
    const DD dd;
    const int half = static_cast<int>(hn::Lanes(dd));
    return {hn::Add(n.index, hn::Set(DI(), start)),
            hn::Sub(hn::Add(n.offset, hn::Set(dd, start + 0.5)), hn::Set(dd, ox)),
            hn::Sub(hn::Add(n.offset, hn::Set(dd, start + half + 0.5)), hn::Set(dd, ox))};
}

// The lanes' x offsets from the planes' reference point as floats (raster.hpp: gx = float(fx)).
HWY_INLINE VF PlaneX(VD fx_lo, VD fx_hi) {
    return ToFloat(fx_lo, fx_hi);
}

// 1 / w of every lane: 1 / ((w0 + dwdx gx) + dwdy gy).
HWY_INLINE VF InverseW(const TriangleSetup& t, VF gx, float gy) {
    const DF df;
    const VF w = hn::Add(hn::Add(hn::Set(df, t.w0), hn::Mul(hn::Set(df, t.dwdx), gx)),
                         hn::Set(df, t.dwdy * gy));
    return hn::Div(hn::Set(df, 1.0f), w);
}

// Raster attribute k of every lane: ((a0 + dadx gx) + dady gy) / w, or its flat value.
HWY_INLINE VF Attribute(const TriangleSetup& t, int interp, int k, VF gx, float gy, VF rw) {
    const DF df;
    if (k >= interp) return hn::Set(df, t.flat[k]);
    const float* p = t.plane[k];
    const VF base = hn::Add(hn::Set(df, p[0]), hn::Mul(hn::Set(df, p[1]), gx));
    return hn::Mul(hn::Add(base, hn::Set(df, p[2] * gy)), rw);
}

// The depth test of one step on one row (raster.hpp's z plane, then depth_stage): the lanes of
// `live` that pass, with the passing depths stored when `write`.
HWY_INLINE MI DepthStep(const TriangleSetup& t, double fy_term, VD fx_lo, VD fx_hi, double max,
                        CompareFunc func, bool write, MI live, std::uint32_t* row) {
    const DD dd;
    const DI di;
    const DU du;
    const VD z0 = hn::Set(dd, t.z0), dzdx = hn::Set(dd, t.dzdx), zy = hn::Set(dd, fy_term);
    const VD z_lo = hn::Add(hn::Add(z0, hn::Mul(dzdx, fx_lo)), zy);
    const VD z_hi = hn::Add(hn::Add(z0, hn::Mul(dzdx, fx_hi)), zy);
    const VI z = ToInt(DepthFixedHalf(dd, z_lo, max), DepthFixedHalf(dd, z_hi, max));
    const VI stored = hn::BitCast(di, hn::LoadU(du, row));
    live = hn::And(live, DepthPasses(func, z, stored));
    if (write) hn::BlendedStore(hn::BitCast(du, z), hn::RebindMask(du, live), du, row);
    return live;
}
#endif

} // namespace HWY_NAMESPACE
} // namespace candela::pipeline
HWY_AFTER_NAMESPACE();

#endif // CANDELA_PIPELINE_SPAN_SIMD_INL_H_
