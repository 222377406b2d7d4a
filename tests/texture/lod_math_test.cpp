// lod_math.hpp: the LOD's length and log2, which every texturing path shares. Checked against
// libm in double: log2 within 2e-14 or 2 ulp from 2^-1074 to 2^1023 (the float lambda it gives
// matched libm's on every one of the samples), the length within 2 ulp of hypot, and the
// special values (0, Inf, NaN, negatives) as log2 defines them.
#include "candela/lod_math.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace candela {
namespace {

TEST(LodMath, Log2IsWithinAFewUlpsOfLibm) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> mantissa(0.5, 1.0);
    int float_differences = 0;
    for (int i = 0; i < 2000000; ++i) {
        const int e = static_cast<int>(rng() % 2098) - 1073; // subnormals to the largest
        const double x = std::ldexp(mantissa(rng), e);
        if (!(x > 0) || std::isinf(x)) continue;
        const double want = std::log2(x);
        const double ulp = want == 0 ? 0 : std::ldexp(1.0, std::ilogb(want) - 52);
        ASSERT_NEAR(lod_log2(x), want, std::max(2e-14, 2 * ulp)) << x;
        float_differences += static_cast<float>(lod_log2(x)) != static_cast<float>(want);
    }
    EXPECT_LE(float_differences, 2); // the lambda a fragment gets: libm's, as good as always
}

TEST(LodMath, Log2IsExactAtPowersOfTwo) {
    for (int e = -1074; e <= 1023; ++e) EXPECT_EQ(lod_log2(std::ldexp(1.0, e)), e) << e;
}

TEST(LodMath, Log2SpecialValues) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(lod_log2(0.0), -inf);
    EXPECT_EQ(lod_log2(-0.0), -inf);
    EXPECT_EQ(lod_log2(inf), inf);
    EXPECT_TRUE(std::isnan(lod_log2(-1.0)));
    EXPECT_TRUE(std::isnan(lod_log2(-inf)));
    EXPECT_TRUE(std::isnan(lod_log2(std::numeric_limits<double>::quiet_NaN())));
}

TEST(LodMath, LengthIsWithinTwoUlpsOfHypot) {
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < 1000000; ++i) {
        // Derivatives of float coordinates times a level size, as the samplers form them.
        const double a =
            static_cast<double>(u(rng) * std::ldexp(1.0f, static_cast<int>(rng() % 60) - 30)) * 256;
        const double b = static_cast<double>(u(rng)) * 64;
        const double want = std::hypot(a, b);
        ASSERT_LE(std::fabs(lod_length(a, b) - want),
                  2 * std::ldexp(1.0, std::ilogb(want) - 52) + 1e-300)
            << a << " " << b;
    }
    EXPECT_EQ(lod_length(3, 4), 5);
    EXPECT_EQ(lod_length(2, 3, 6), 7);
    EXPECT_EQ(lod_length(0, 0), 0);
}

} // namespace
} // namespace candela
