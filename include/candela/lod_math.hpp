#pragma once
// The level-of-detail arithmetic (spec 3.8.8) in operations a SIMD lane repeats exactly: the
// length of a derivative vector as sqrt of its summed squares (IEEE sqrt, no hypot), and log2
// from the exponent bits plus a fixed odd polynomial in z = (m - 1) / (m + 1) (no libm), all in
// double, with no FMA. The texture reference (lod_from_derivatives), FastSampler and the textured
// span kernel share them, so every path computes the same lambda bit for bit. lod_log2 is within
// 1e-15 of log2 (tests/texture/lod_math_test.cpp); the spec lets rho be approximated, and the
// lambda that results differs from a libm one only in a float's last bit, rarely.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>

namespace candela {

/// |(a, b)| and |(a, b, c)|: sqrt((a a + b b) + c c). No overflow for texture derivatives (at
/// most float max times 2^15 per component, squared well inside double range).
inline double lod_length(double a, double b) {
    return __builtin_sqrt(a * a + b * b);
}
inline double lod_length(double a, double b, double c) {
    return __builtin_sqrt((a * a + b * b) + c * c);
}

namespace lod_detail {
inline constexpr double kSqrt2 = std::numbers::sqrt2;
inline constexpr int kTerms = 9; // odd k = 1 .. 17: |z| <= 0.1716, so z^19 / 19 < 1e-15 z
/// kSeries[i] = 2 / (k ln 2) for k = 2 i + 1: log2(m) = (2 / ln 2) atanh(z) = sum z^k kSeries.
inline constexpr std::array<double, kTerms> kSeries = [] {
    std::array<double, kTerms> c{};
    for (int i = 0; i < kTerms; ++i)
        c[static_cast<std::size_t>(i)] = 2.0 / ((2 * i + 1) * std::numbers::ln2);
    return c;
}();
} // namespace lod_detail

/// log2(x): -Inf at 0, +Inf at +Inf, NaN below 0 or at NaN. Otherwise x = m 2^e with m in
/// [sqrt(1/2), sqrt(2)) (subnormals scaled by 2^54 first), z = (m - 1) / (m + 1) (m - 1 is
/// exact), and e + z p(z^2), Horner from the highest term.
inline double lod_log2(double x) {
    if (!(x > 0.0))
        return x == 0.0 ? -std::numeric_limits<double>::infinity()
                        : std::numeric_limits<double>::quiet_NaN();
    if (x == std::numeric_limits<double>::infinity()) return x;
    double adjust = 0.0;
    if (x < 0x1p-1022) {
        x *= 0x1p54;
        adjust = -54.0;
    }
    const auto bits = std::bit_cast<std::uint64_t>(x);
    double e = static_cast<double>(static_cast<int>((bits >> 52) & 0x7FF) - 1023);
    double m = std::bit_cast<double>((bits & 0xFFFFFFFFFFFFFull) | 0x3FF0000000000000ull);
    if (m > lod_detail::kSqrt2) {
        m *= 0.5;
        e += 1.0;
    }
    const double z = (m - 1.0) / (m + 1.0);
    const double z2 = z * z;
    const auto& c = lod_detail::kSeries;
    double p = c[lod_detail::kTerms - 1];
    for (int i = lod_detail::kTerms - 2; i >= 0; --i) p = p * z2 + c[static_cast<std::size_t>(i)];
    return (e + adjust) + z * p;
}

} // namespace candela
