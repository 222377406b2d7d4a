// The 8-bit mipmap box in SIMD (mipmap_kernel.hpp). Texels are loaded as channel vectors
// (LoadInterleaved4), even and odd texels split with ConcatEven / ConcatOdd, and every lane runs
// the scalar arithmetic: the same additions in the same order, IEEE division, the rounding in
// double where v * 255 + 0.5 is exact.
#include "pipeline/texture/mipmap_kernel.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "pipeline/texture/mipmap_kernel.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep
#include <hwy/highway.h>

#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace candela::mipmap_kernel {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The scalar form: box_2x2's mean, then unorm<8> of texture_format.cpp on each channel.
float unorm8(float v) {
    const float c = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
    const auto code = static_cast<std::uint32_t>(static_cast<double>(c) * 255.0 + 0.5);
    return static_cast<float>(code) / 255.0f;
}

void scalar_texel(const float* a, const float* b, const float* c, const float* d, float* out) {
    for (int k = 0; k < 4; ++k) out[k] = unorm8((a[k] + b[k] + c[k] + d[k]) * 0.25f);
}

#if HWY_TARGET != HWY_SCALAR
using DF = hn::ScalableTag<float>;
using VF = hn::Vec<DF>;
using DH = hn::Half<DF>;
using DD = hn::Rebind<double, DH>;
using DI = hn::RebindToSigned<DF>;
using DIH = hn::Rebind<std::int32_t, DD>;

HWY_INLINE VF Unorm8(VF v) {
    const DF df;
    const DD dd;
    v = hn::IfThenElse(hn::Gt(v, hn::Zero(df)), hn::Min(v, hn::Set(df, 1.0f)), hn::Zero(df));
    const auto k = hn::Set(dd, 255.0), half = hn::Set(dd, 0.5);
    const auto lo = hn::Add(hn::Mul(hn::PromoteTo(dd, hn::LowerHalf(DH(), v)), k), half);
    const auto hi = hn::Add(hn::Mul(hn::PromoteTo(dd, hn::UpperHalf(DH(), v)), k), half);
    const auto codes = hn::Combine(DI(), hn::DemoteTo(DIH(), hi), hn::DemoteTo(DIH(), lo));
    return hn::Div(hn::ConvertTo(df, codes), hn::Set(df, 255.0f));
}

// Channel vectors of texels 2i (even) and 2i + 1 (odd), i = first .. first + lanes - 1.
struct Pairs {
    VF even[4], odd[4];
};
HWY_INLINE Pairs LoadPairs(const float* row) {
    const DF df;
    const std::size_t n = hn::Lanes(df);
    VF lo[4], hi[4];
    hn::LoadInterleaved4(df, row, lo[0], lo[1], lo[2], lo[3]);
    hn::LoadInterleaved4(df, row + 4 * n, hi[0], hi[1], hi[2], hi[3]);
    Pairs p;
    for (int k = 0; k < 4; ++k) {
        p.even[k] = hn::ConcatEven(df, hi[k], lo[k]);
        p.odd[k] = hn::ConcatOdd(df, hi[k], lo[k]);
    }
    return p;
}
#endif

void BoxRowUnorm8(const Rgba* row0, const Rgba* row1, Rgba* out, std::size_t count) {
    const auto* r0 = reinterpret_cast<const float*>(row0);
    const auto* r1 = reinterpret_cast<const float*>(row1);
    auto* o = reinterpret_cast<float*>(out);
    std::size_t i = 0;
#if HWY_TARGET != HWY_SCALAR
    const DF df;
    const std::size_t n = hn::Lanes(df);
    const VF quarter = hn::Set(df, 0.25f);
    for (; i + n <= count; i += n) {
        const Pairs top = LoadPairs(r0 + 8 * i), bottom = LoadPairs(r1 + 8 * i);
        VF c[4];
        for (int k = 0; k < 4; ++k) {
            const VF sum =
                hn::Add(hn::Add(hn::Add(top.even[k], top.odd[k]), bottom.even[k]), bottom.odd[k]);
            c[k] = Unorm8(hn::Mul(sum, quarter));
        }
        hn::StoreInterleaved4(c[0], c[1], c[2], c[3], df, o + 4 * i);
    }
#endif
    for (; i < count; ++i)
        scalar_texel(r0 + 8 * i, r0 + 8 * i + 4, r1 + 8 * i, r1 + 8 * i + 4, o + 4 * i);
}

} // namespace HWY_NAMESPACE
} // namespace candela::mipmap_kernel
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace candela::mipmap_kernel {

HWY_EXPORT(BoxRowUnorm8);

void box_row_unorm8(const Rgba* row0, const Rgba* row1, Rgba* out, std::size_t count) {
    HWY_DYNAMIC_DISPATCH(BoxRowUnorm8)(row0, row1, out, count);
}

} // namespace candela::mipmap_kernel
#endif
