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
#include <cstring>

#include "candela/texture.hpp"
#include "pipeline/span_simd-inl.h" // Unorm8: the span kernels' to_unorm8 of every lane

HWY_BEFORE_NAMESPACE();
namespace candela::mipmap_kernel {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The scalar form, for the tail: box_2x2's mean, then the 8-bit format's own conversion.
void scalar_texel(const float* a, const float* b, const float* c, const float* d, float* out) {
    static const TexelConvertFn convert =
        texel_convert_function({BaseFormat::Rgba, TexelPrecision::Bits8});
    const Rgba t =
        convert({(a[0] + b[0] + c[0] + d[0]) * 0.25f, (a[1] + b[1] + c[1] + d[1]) * 0.25f,
                 (a[2] + b[2] + c[2] + d[2]) * 0.25f, (a[3] + b[3] + c[3] + d[3]) * 0.25f});
    std::memcpy(out, &t, sizeof t);
}

#if HWY_TARGET != HWY_SCALAR
using pipeline::HWY_NAMESPACE::DF;
using pipeline::HWY_NAMESPACE::VF;

// unorm<8> of texture_format.cpp a lane: the code (to_unorm8's, span_simd-inl.h) over 255.
HWY_INLINE VF Unorm8(VF v) {
    const DF df;
    return hn::Div(hn::ConvertTo(df, pipeline::HWY_NAMESPACE::Unorm8(v)), hn::Set(df, 255.0f));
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
