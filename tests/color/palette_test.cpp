#include "candela/palette.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace candela {
namespace {

TEST(ColorIndexMask, IntegerPartIsMaskedAndFractionKept) {
    EXPECT_DOUBLE_EQ(mask_color_index(257.25, 8), 1.25);
    EXPECT_DOUBLE_EQ(mask_color_index(511.75, 8), 255.75);
    EXPECT_DOUBLE_EQ(mask_color_index(3.5, 8), 3.5);
    EXPECT_DOUBLE_EQ(mask_color_index(5.0, 2), 1.0);
    EXPECT_DOUBLE_EQ(mask_color_index(65536.0 + 7.125, 16), 7.125);
}

TEST(ColorIndexMask, NegativeIndicesMaskAsTwosComplement) {
    EXPECT_DOUBLE_EQ(mask_color_index(-1.0, 8), 255.0);   // -1 & 255
    EXPECT_DOUBLE_EQ(mask_color_index(-256.0, 8), 0.0);   // -256 & 255
    EXPECT_DOUBLE_EQ(mask_color_index(-1.25, 8), 254.75); // integer part -2, fraction .75
    EXPECT_DOUBLE_EQ(mask_color_index(-3.0, 1), 1.0);     // -3 & 1
    // A negative index too small to show after the subtraction is index 0, not 2^n.
    EXPECT_DOUBLE_EQ(mask_color_index(-1e-30, 8), 0.0);
}

TEST(ColorIndexMask, LookupRoundsToNearestThenMasks) {
    EXPECT_EQ(color_index_entry(2.49, 8), 2u);
    EXPECT_EQ(color_index_entry(2.5, 8), 3u); // halves go up
    EXPECT_EQ(color_index_entry(255.49, 8), 255u);
    EXPECT_EQ(color_index_entry(255.5, 8), 0u); // rounds to 256, which masks to 0
    EXPECT_EQ(color_index_entry(-0.5, 8), 0u);
    EXPECT_EQ(color_index_entry(-0.51, 8), 255u);
    EXPECT_EQ(color_index_entry(-1.0, 8), 255u);
    EXPECT_EQ(color_index_entry(1000.0, 4), 1000u & 15u);
    EXPECT_EQ(color_index_entry(3.0, 1), 1u);
}

TEST(ColorIndexMask, NonFiniteIndexIsZeroAndBadBitsThrow) {
    EXPECT_EQ(color_index_entry(std::numeric_limits<double>::quiet_NaN(), 8), 0u);
    EXPECT_EQ(color_index_entry(std::numeric_limits<double>::infinity(), 8), 0u);
    EXPECT_EQ(color_index_entry(-std::numeric_limits<double>::infinity(), 8), 0u);
    EXPECT_EQ(color_index_entry(1e30, 8), 0u); // a huge float has no low integer bits
    EXPECT_THROW(mask_color_index(1.0, 0), std::invalid_argument);
    EXPECT_THROW(color_index_entry(1.0, 17), std::invalid_argument);
}

TEST(Palette, HasTwoToTheNEntriesStartingOpaqueBlack) {
    for (int bits : {1, 4, 8, 16}) {
        const Palette p(bits);
        EXPECT_EQ(p.bits(), bits);
        EXPECT_EQ(p.size(), 1u << bits);
        EXPECT_EQ(p.at(p.size() - 1), (Rgba{0, 0, 0, 1}));
    }
    EXPECT_THROW(Palette(0), std::invalid_argument);
    EXPECT_THROW(Palette(17), std::invalid_argument);
}

TEST(Palette, LookupAppliesTheMaskingRule) {
    Palette p(4);
    for (std::uint32_t i = 0; i < p.size(); ++i)
        p.set(i, {i / 15.0f, (15 - i) / 15.0f, 0.5f, i / 30.0f});
    EXPECT_EQ(p.lookup(3.0), p.at(3));
    EXPECT_EQ(p.lookup(3.4), p.at(3));
    EXPECT_EQ(p.lookup(3.6), p.at(4));
    EXPECT_EQ(p.lookup(19.0), p.at(3)); // 19 & 15
    EXPECT_EQ(p.lookup(-1.0), p.at(15));
    EXPECT_EQ(p.lookup(15.5), p.at(0)); // rounds to 16 -> 0
    EXPECT_EQ(p.at(5), (Rgba{5 / 15.0f, 10 / 15.0f, 0.5f, 5 / 30.0f}));
    EXPECT_NE(p.lookup(1.0), p.lookup(2.0));
}

TEST(Palette, CheckedAccessNamesTheEntry) {
    Palette p(2);
    EXPECT_THROW(p.at(4), std::out_of_range);
    try {
        p.set(9, {});
        FAIL() << "expected std::out_of_range";
    } catch (const std::out_of_range& e) {
        EXPECT_NE(std::string(e.what()).find("9"), std::string::npos);
    }
}

} // namespace
} // namespace candela

namespace candela {
namespace {

TEST(ColorIndexMask, FractionBitsRoundTheFixedPointFirst) {
    // -1.25 with one fraction bit: -2.5 rounds away from zero to -3 -> -1.5 -> 254.5; exact it
    // is 254.75.
    EXPECT_DOUBLE_EQ(mask_color_index(-1.25, 8, 1), 254.5);
    EXPECT_DOUBLE_EQ(mask_color_index(-1.25, 8), 254.75);
    EXPECT_DOUBLE_EQ(mask_color_index(3.999, 2, 4), 0.0); // 4.0 after rounding, masked to 0
    EXPECT_DOUBLE_EQ(mask_color_index(4100.3, 12, 2), 4.25);
    EXPECT_THROW(mask_color_index(1.0, 31), std::invalid_argument);
    EXPECT_THROW(mask_color_index(1.0, 8, 17), std::invalid_argument);
}

} // namespace
} // namespace candela
