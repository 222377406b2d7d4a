// The accumulation buffer's SIMD runs (accum_kernel.hpp). Every lane repeats AccumBuffer's scalar
// arithmetic operation for operation: IEEE division for the decodes, separate multiply and add
// (the build never contracts them), and the encode's round in double, where v * 32767 + 0.5 is
// exact.
#include "framebuffer/accum_kernel.hpp"

#include "candela/accum_buffer.hpp"
#include "candela/framebuffer.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "framebuffer/accum_kernel.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace candela::accum_kernel {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Full float vectors; the encodes round each half in doubles. The scalar target has no halves
// and runs the scalar loops (the tails below) throughout.
using DF = hn::ScalableTag<float>;
using VF = hn::Vec<DF>;
using DI = hn::RebindToSigned<DF>;
using DS = hn::Rebind<std::int16_t, DF>;
using DB = hn::Rebind<std::uint8_t, DF>;
#if HWY_TARGET == HWY_SCALAR
constexpr bool kSimd = false;
#else
constexpr bool kSimd = true;
using DH = hn::Half<DF>;
using DD = hn::Rebind<double, DH>; // as many doubles as the half has floats
using DIH = hn::Rebind<std::int32_t, DD>;
#endif

HWY_INLINE VF Decode(const std::int16_t* cells) {
    const DF df;
    return hn::Div(hn::ConvertTo(df, hn::PromoteTo(DI(), hn::LoadU(DS(), cells))),
                   hn::Set(df, static_cast<float>(AccumBuffer::kOne)));
}

HWY_INLINE VF ColorOf(const std::uint8_t* colors) {
    const DF df;
    return hn::Div(hn::ConvertTo(df, hn::PromoteTo(DI(), hn::LoadU(DB(), colors))),
                   hn::Set(df, 255.0f));
}

#if HWY_TARGET != HWY_SCALAR
// floor(v * scale + 0.5) of every lane, computed in double (exact there), as int32.
HWY_INLINE hn::Vec<DI> RoundScaled(VF v, double scale) {
    const DD dd;
    const auto k = hn::Set(dd, scale), half = hn::Set(dd, 0.5);
    const auto lo = hn::Floor(hn::Add(hn::Mul(hn::PromoteTo(dd, hn::LowerHalf(DH(), v)), k), half));
    const auto hi = hn::Floor(hn::Add(hn::Mul(hn::PromoteTo(dd, hn::UpperHalf(DH(), v)), k), half));
    return hn::Combine(DI(), hn::DemoteTo(DIH(), hi), hn::DemoteTo(DIH(), lo));
}

// AccumBuffer::encode: NaN -> 0, clamp to [-1, 1], floor(v * 32767 + 0.5).
HWY_INLINE void Encode(VF v, std::int16_t* cells) {
    const DF df;
    v = hn::IfThenElseZero(hn::Eq(v, v), v);
    v = hn::Min(hn::Max(v, hn::Set(df, -1.0f)), hn::Set(df, 1.0f));
    hn::StoreU(hn::DemoteTo(DS(), RoundScaled(v, AccumBuffer::kOne)), DS(), cells);
}

// to_unorm8: round(clamp(v, 0, 1) * 255) ties up, NaN -> 0.
HWY_INLINE void StoreUnorm8(VF v, std::uint8_t* out) {
    const DF df;
    v = hn::IfThenElse(hn::Gt(v, hn::Zero(df)), hn::Min(v, hn::Set(df, 1.0f)), hn::Zero(df));
    hn::StoreU(hn::DemoteTo(DB(), RoundScaled(v, 255.0)), DB(), out);
}
#else
HWY_INLINE void Encode(VF, std::int16_t*) {}
HWY_INLINE void StoreUnorm8(VF, std::uint8_t*) {}
#endif

void AccumulateUnorm8(std::int16_t* cells, const std::uint8_t* colors, std::size_t count,
                      float value, bool load) {
    const DF df;
    const std::size_t n = hn::Lanes(df);
    const VF k = hn::Set(df, value);
    std::size_t i = 0;
    for (; kSimd && i + n <= count; i += n) {
        const VF c = hn::Mul(k, ColorOf(colors + i));
        Encode(load ? c : hn::Add(Decode(cells + i), c), cells + i);
    }
    for (; i < count; ++i) { // the tail, as AccumBuffer::accum / load
        const float c = value * (static_cast<float>(colors[i]) / 255.0f);
        cells[i] = AccumBuffer::encode(load ? c : AccumBuffer::decode(cells[i]) + c);
    }
}

void AddOrMult(std::int16_t* cells, std::size_t count, float value, bool mult) {
    const DF df;
    const std::size_t n = hn::Lanes(df);
    const VF k = hn::Set(df, value);
    std::size_t i = 0;
    for (; kSimd && i + n <= count; i += n) {
        const VF a = Decode(cells + i);
        Encode(mult ? hn::Mul(a, k) : hn::Add(a, k), cells + i);
    }
    for (; i < count; ++i) {
        const float a = AccumBuffer::decode(cells[i]);
        cells[i] = AccumBuffer::encode(mult ? a * value : a + value);
    }
}

void ReturnUnorm8(const std::int16_t* cells, std::uint8_t* out, std::size_t count, float value) {
    const DF df;
    const std::size_t n = hn::Lanes(df);
    const VF k = hn::Set(df, value);
    std::size_t i = 0;
    for (; kSimd && i + n <= count; i += n) StoreUnorm8(hn::Mul(k, Decode(cells + i)), out + i);
    for (; i < count; ++i) out[i] = to_unorm8(value * AccumBuffer::decode(cells[i]));
}

} // namespace HWY_NAMESPACE
} // namespace candela::accum_kernel
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace candela::accum_kernel {

HWY_EXPORT(AccumulateUnorm8);
HWY_EXPORT(AddOrMult);
HWY_EXPORT(ReturnUnorm8);

void accumulate_unorm8(std::int16_t* cells, const std::uint8_t* colors, std::size_t count,
                       float value, bool load) {
    HWY_DYNAMIC_DISPATCH(AccumulateUnorm8)(cells, colors, count, value, load);
}
void add_or_mult(std::int16_t* cells, std::size_t count, float value, bool mult) {
    HWY_DYNAMIC_DISPATCH(AddOrMult)(cells, count, value, mult);
}
void return_unorm8(const std::int16_t* cells, std::uint8_t* out, std::size_t count, float value) {
    HWY_DYNAMIC_DISPATCH(ReturnUnorm8)(cells, out, count, value);
}

} // namespace candela::accum_kernel
#endif
