// store_clip_codes (clipper.hpp) in SIMD (Highway, run-time dispatch): a lane a vertex, the
// exponent test of every slot and plane_distance's sums compared with >= 0 as outcode does (NaN
// outside); the tail vertices from a padded copy of their slots.
#include "clipper.hpp"

#include <algorithm>
#include <cstring>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "pipeline/clip_codes.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace candela::pipeline {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The scalar target's codes: the reference itself, outcode and finite_vertex on the gathered
// vertex.
std::uint32_t scalar_code(const VertexBuffer& vb, const VertexLayout& L, std::size_t i) {
    ClipVertex v;
    for (int s = 0; s < L.count; ++s) v[static_cast<std::size_t>(s)] = vb.get(s, i);
    return outcode(v.data(), L) | (finite_vertex(v.data(), L.count) ? 0u : kNonFiniteCode);
}

void StoreClipCodes(VertexBuffer& vb, const VertexLayout& L, std::size_t begin, std::size_t n) {
    std::uint32_t* code = vb.codes();
    std::size_t i = begin;
    const std::size_t end = begin + n;
#if HWY_TARGET != HWY_SCALAR
    const hn::ScalableTag<float> df;
    const hn::RebindToUnsigned<decltype(df)> du;
    const std::size_t lanes = hn::Lanes(df);
    const auto exponent = hn::Set(du, 0x7F800000u);
    const auto zero = hn::Zero(df);
    // Bit `bit` in the lanes whose distance d is not >= 0 (NaN included).
    const auto outside = [&](hn::Vec<decltype(df)> d, std::uint32_t bit) {
        return hn::IfThenZeroElse(hn::RebindMask(du, hn::Ge(d, zero)), hn::Set(du, bit));
    };
    // The codes of `lanes` vertices whose slot s starts at row(s).
    const auto codes_of = [&](auto row) {
        auto c = hn::Zero(du);
        for (int s = 0; s < L.count; ++s) {
            const auto bits = hn::BitCast(du, hn::LoadU(df, row(s)));
            c = hn::Or(c, hn::IfThenElseZero(hn::Eq(hn::And(bits, exponent), exponent),
                                             hn::Set(du, kNonFiniteCode)));
        }
        const auto x = hn::LoadU(df, row(0)), y = hn::LoadU(df, row(1));
        const auto z = hn::LoadU(df, row(2)), w = hn::LoadU(df, row(3));
        c = hn::Or(c, hn::Or(outside(hn::Add(w, x), 1u), outside(hn::Sub(w, x), 2u)));
        c = hn::Or(c, hn::Or(outside(hn::Add(w, y), 4u), outside(hn::Sub(w, y), 8u)));
        c = hn::Or(c, hn::Or(outside(hn::Add(w, z), 16u), outside(hn::Sub(w, z), 32u)));
        for (int p = 0; p < L.user_planes; ++p)
            c = hn::Or(c, outside(hn::LoadU(df, row(L.clip_dist + p)), 1u << (kFrustumPlanes + p)));
        return c;
    };
    for (; i + lanes <= end; i += lanes)
        hn::StoreU(codes_of([&](int s) { return vb.slot(s) + i; }), du, code + i);
    if (i < end) {
        // The last few vertices (a small draw has only these): copied into a vector's worth
        // of every slot, zeros after them, so no load reaches past what this call owns.
        constexpr std::size_t kMaxLanes = HWY_MAX_BYTES / sizeof(float);
        alignas(64) float rows[kMaxSlots][kMaxLanes]; // only the layout's slots are read
        const std::size_t r = end - i;
        for (int s = 0; s < L.count; ++s) {
            std::memcpy(rows[s], vb.slot(s) + i, r * sizeof(float));
            std::fill(rows[s] + r, rows[s] + lanes, 0.0f);
        }
        alignas(64) std::uint32_t out[kMaxLanes];
        hn::StoreU(codes_of([&](int s) { return &rows[s][0]; }), du, out);
        std::memcpy(code + i, out, r * sizeof(std::uint32_t));
        i = end;
    }
#endif
    for (; i < end; ++i) code[i] = scalar_code(vb, L, i);
}

} // namespace HWY_NAMESPACE
} // namespace candela::pipeline
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace candela::pipeline {

HWY_EXPORT(StoreClipCodes);

void store_clip_codes(VertexBuffer& vb, const VertexLayout& L, std::size_t begin, std::size_t n) {
    HWY_DYNAMIC_DISPATCH(StoreClipCodes)(vb, L, begin, n);
}

} // namespace candela::pipeline
#endif
