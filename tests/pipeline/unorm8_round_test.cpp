// unorm8_round (fragment_pipeline.hpp), the branch-free store conversion of the RGBA8 fast path,
// against to_unorm8 (Unorm<8>::from_float): every float in [0, 1], and random bit patterns
// (NaN, infinities, negatives, denormals, huge values).
#include "pipeline/fragment_pipeline.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>

namespace candela::pipeline {
namespace {

TEST(Unorm8Round, EqualsToUnorm8OnEveryFloatOfTheUnitInterval) {
    // Every float from +0 to 1.0f in order of their bits: about 1.07e9 of them.
    const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
    std::uint32_t mismatches = 0;
    for (std::uint32_t b = 0; b <= one; b += 1)
        mismatches += unorm8_round(std::bit_cast<float>(b)) != to_unorm8(std::bit_cast<float>(b));
    EXPECT_EQ(mismatches, 0u);
}

TEST(Unorm8Round, EqualsToUnorm8OnRandomBitPatterns) {
    std::uint32_t state = 7;
    for (int n = 0; n < 20'000'000; ++n) {
        state = state * 1664525u + 1013904223u;
        const float f = std::bit_cast<float>(state);
        ASSERT_EQ(unorm8_round(f), to_unorm8(f)) << f;
    }
    for (const float f :
         {std::numeric_limits<float>::quiet_NaN(), -0.0f, std::numeric_limits<float>::infinity(),
          -std::numeric_limits<float>::infinity(), 0.5f / 255.0f, 254.5f / 255.0f})
        EXPECT_EQ(unorm8_round(f), to_unorm8(f)) << f;
}

} // namespace
} // namespace candela::pipeline
