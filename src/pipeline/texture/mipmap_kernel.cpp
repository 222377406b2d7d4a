// The 8-bit mipmap box in SIMD (mipmap_kernel.hpp). Code words are loaded two vectors at a time,
// even and odd texels split with ConcatEven / ConcatOdd, each channel decoded to its value, and
// every lane runs the scalar arithmetic: the same additions in the same order, the rounding in
// double where v * 255 + 0.5 is exact.
#include "pipeline/texture/mipmap_kernel.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "pipeline/texture/mipmap_kernel.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep
#include <hwy/highway.h>

#include "candela/texture.hpp"
#include "pipeline/span_simd-inl.h" // Unorm8, DecodeUnorm8, Rgba8Channel, PackRgba8

HWY_BEFORE_NAMESPACE();
namespace candela::mipmap_kernel {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The scalar form, for the tail: box_2x2's mean of the decoded texels, then the 8-bit format's
// own conversion.
std::uint32_t ScalarCode(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    static const TexelConvertFn convert =
        texel_convert_function({BaseFormat::Rgba, TexelPrecision::Bits8});
    const Rgba x = decode_unorm8_texel(a), y = decode_unorm8_texel(b);
    const Rgba z = decode_unorm8_texel(c), w = decode_unorm8_texel(d);
    return encode_unorm8_texel(
        convert({(x.r + y.r + z.r + w.r) * 0.25f, (x.g + y.g + z.g + w.g) * 0.25f,
                 (x.b + y.b + z.b + w.b) * 0.25f, (x.a + y.a + z.a + w.a) * 0.25f}));
}

#if HWY_TARGET != HWY_SCALAR
using pipeline::HWY_NAMESPACE::DF;
using pipeline::HWY_NAMESPACE::DI;
using pipeline::HWY_NAMESPACE::VF;
using pipeline::HWY_NAMESPACE::VI;

// Channel C's values of texels 2i (even) and 2i + 1 (odd), i = first .. first + lanes - 1.
template <int C>
HWY_INLINE VF Channel(VI words) {
    return pipeline::HWY_NAMESPACE::DecodeUnorm8(pipeline::HWY_NAMESPACE::Rgba8Channel<C>(words));
}

template <int C>
HWY_INLINE VI BoxChannel(VI top_even, VI top_odd, VI bottom_even, VI bottom_odd) {
    const DF df;
    const VF sum = hn::Add(
        hn::Add(hn::Add(Channel<C>(top_even), Channel<C>(top_odd)), Channel<C>(bottom_even)),
        Channel<C>(bottom_odd));
    return pipeline::HWY_NAMESPACE::Unorm8(hn::Mul(sum, hn::Set(df, 0.25f)));
}
#endif

void BoxRowCodes(const std::uint32_t* row0, const std::uint32_t* row1, std::uint32_t* out,
                 std::size_t count) {
    std::size_t i = 0;
#if HWY_TARGET != HWY_SCALAR
    const DI di;
    const std::size_t n = hn::Lanes(di);
    const auto load = [&di](const std::uint32_t* p) {
        return hn::LoadU(di, reinterpret_cast<const std::int32_t*>(p));
    };
    for (; i + n <= count; i += n) {
        const VI t_lo = load(row0 + 2 * i), t_hi = load(row0 + 2 * i + n);
        const VI b_lo = load(row1 + 2 * i), b_hi = load(row1 + 2 * i + n);
        const VI te = hn::ConcatEven(di, t_hi, t_lo), to = hn::ConcatOdd(di, t_hi, t_lo);
        const VI be = hn::ConcatEven(di, b_hi, b_lo), bo = hn::ConcatOdd(di, b_hi, b_lo);
        const VI words = pipeline::HWY_NAMESPACE::PackRgba8(
            BoxChannel<0>(te, to, be, bo), BoxChannel<1>(te, to, be, bo),
            BoxChannel<2>(te, to, be, bo), BoxChannel<3>(te, to, be, bo));
        hn::StoreU(words, di, reinterpret_cast<std::int32_t*>(out + i));
    }
#endif
    for (; i < count; ++i)
        out[i] = ScalarCode(row0[2 * i], row0[2 * i + 1], row1[2 * i], row1[2 * i + 1]);
}

} // namespace HWY_NAMESPACE
} // namespace candela::mipmap_kernel
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace candela::mipmap_kernel {

HWY_EXPORT(BoxRowCodes);

void box_row_codes(const std::uint32_t* row0, const std::uint32_t* row1, std::uint32_t* out,
                   std::size_t count) {
    HWY_DYNAMIC_DISPATCH(BoxRowCodes)(row0, row1, out, count);
}

} // namespace candela::mipmap_kernel
#endif
