// The accumulation buffer: signed 16-bit channels over [-1, 1], ops per GL 2.1 4.2.4, negative
// values and asymmetric channels.

#include "candela/accum_buffer.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace candela {
namespace {

constexpr float kStep = 1.0f / 32767.0f;

void expect_near(Rgba got, Rgba want, float tol = kStep) {
    EXPECT_NEAR(got.r, want.r, tol);
    EXPECT_NEAR(got.g, want.g, tol);
    EXPECT_NEAR(got.b, want.b, tol);
    EXPECT_NEAR(got.a, want.a, tol);
}

TEST(AccumBuffer, RepresentationIsSymmetricSigned16) {
    EXPECT_EQ(AccumBuffer::encode(1.0f), 32767);
    EXPECT_EQ(AccumBuffer::encode(-1.0f), -32767);
    EXPECT_EQ(AccumBuffer::encode(0.0f), 0);
    EXPECT_EQ(AccumBuffer::encode(-0.5f), -16383); // -16383.5 rounds up (toward +inf)
    EXPECT_EQ(AccumBuffer::encode(0.5f), 16384);   // 16383.5 -> 16384
    EXPECT_EQ(AccumBuffer::encode(-3.0f), -32767); // saturates
    EXPECT_EQ(AccumBuffer::encode(std::nanf("")), 0);
    EXPECT_EQ(AccumBuffer::decode(-32767), -1.0f);
    for (int c = -32767; c <= 32767; ++c)
        ASSERT_EQ(AccumBuffer::encode(AccumBuffer::decode(static_cast<std::int16_t>(c))), c);
}

// The spec's rule in double with libm, the reference encode() must equal on every input.
std::int16_t encode_reference(float v) {
    if (std::isnan(v)) return 0;
    const double c = std::fmin(std::fmax(static_cast<double>(v), -1.0), 1.0) * 32767.0;
    return static_cast<std::int16_t>(std::floor(c + 0.5));
}

TEST(AccumBuffer, EncodeIsTheRoundingRuleOnEveryKindOfFloat) {
    std::uint32_t state = 1;
    for (int n = 0; n < 4'000'000; ++n) {
        state = state * 1664525u + 1013904223u;
        // Half the inputs from all bit patterns (NaN, Inf, denormals, huge), half near [-1, 1]
        // on the codes' half-way points, where the rounding is decided.
        float v = std::bit_cast<float>(state);
        if (n & 1)
            v = (static_cast<float>(static_cast<int>(state >> 8) % 65536) - 32767.5f) / 32767.0f;
        ASSERT_EQ(AccumBuffer::encode(v), encode_reference(v)) << v;
    }
    for (const float v : {-0.0f, 1.0f, -1.0f, 16383.5f / 32767.0f, -16383.5f / 32767.0f,
                          std::nextafter(1.0f, 2.0f), -3e38f})
        EXPECT_EQ(AccumBuffer::encode(v), encode_reference(v)) << v;
}

TEST(AccumBuffer, LoadAccumWithNegativeValueAndAsymmetricChannels) {
    AccumBuffer acc(2, 1);
    const std::vector<Rgba> first = {{0.2f, 0.4f, 0.6f, 0.8f}, {1.0f, 0.0f, 0.5f, 0.25f}};
    const std::vector<Rgba> second = {{0.9f, 0.1f, 0.3f, 0.0f}, {0.0f, 1.0f, 0.75f, 0.5f}};
    acc.load(0.5f, first, acc.full());
    acc.accum(-0.75f, second, acc.full());
    // 0.5*first - 0.75*second
    expect_near(acc.value_at(0, 0), {0.1f - 0.675f, 0.2f - 0.075f, 0.3f - 0.225f, 0.4f});
    expect_near(acc.value_at(1, 0), {0.5f, -0.75f, 0.25f - 0.5625f, 0.125f - 0.375f});
    EXPECT_LT(acc.value_at(0, 0).r, 0.0f); // the negative survives storage
}

TEST(AccumBuffer, AddMultAndReturn) {
    AccumBuffer acc(1, 1);
    acc.clear({-0.5f, 0.25f, 0.75f, -1.0f});
    acc.add(0.125f, acc.full());
    expect_near(acc.value_at(0, 0), {-0.375f, 0.375f, 0.875f, -0.875f});
    acc.mult(-2.0f, acc.full()); // 0.75, -0.75, -1.75 -> saturates at -1, 1.75 -> 1
    // Each store rounds by up to half a step; MULT by -2 doubles the earlier rounding.
    expect_near(acc.value_at(0, 0), {0.75f, -0.75f, -1.0f, 1.0f}, 2 * kStep);
    // RETURN: clamp(value * acc) to [0, 1]
    const std::vector<Rgba> out = acc.return_colors(1.2f, acc.full());
    ASSERT_EQ(out.size(), 1u);
    expect_near(out[0], {0.9f, 0.0f, 0.0f, 1.0f}, 3 * kStep);
    const std::vector<Rgba> neg = acc.return_colors(-0.5f, acc.full());
    expect_near(neg[0], {0.0f, 0.375f, 0.5f, 0.0f}, 2 * kStep);
}

TEST(AccumBuffer, MotionBlurAverageOfEightFramesWithin8BitPrecision) {
    // The classic use: accumulate n frames with 1/n, return with 1.0. The 16-bit store error over
    // 8 steps stays far below one 8-bit step.
    AccumBuffer acc(1, 1);
    double want = 0;
    acc.clear({0, 0, 0, 0});
    for (int i = 0; i < 8; ++i) {
        const float v = static_cast<float>(i * 31 % 256) / 255.0f;
        acc.accum(1.0f / 8.0f, std::vector<Rgba>{{v, 1.0f - v, v * 0.5f, 1.0f}}, acc.full());
        want += v / 8.0;
    }
    const Rgba r = acc.return_colors(1.0f, acc.full())[0];
    EXPECT_NEAR(r.r, want, 8 * 0.5 / 32767 + 1e-6);
    EXPECT_NEAR(r.a, 1.0, 8 * 0.5 / 32767 + 1e-6);
}

TEST(AccumBuffer, OperationsStayInsideTheRectangle) {
    AccumBuffer acc(3, 2);
    acc.clear({0.1f, 0.2f, 0.3f, 0.4f});
    const PixelRect r{1, 1, 2, 1};
    acc.add(-0.5f, r);
    expect_near(acc.value_at(0, 1), {0.1f, 0.2f, 0.3f, 0.4f});
    expect_near(acc.value_at(1, 0), {0.1f, 0.2f, 0.3f, 0.4f});
    expect_near(acc.value_at(2, 1), {-0.4f, -0.3f, -0.2f, -0.1f});
    acc.load(1.0f, std::vector<Rgba>{{1, 0, 0, 0}, {0, 0, 1, 1}}, r);
    expect_near(acc.value_at(1, 1), {1, 0, 0, 0}); // row-major from the lower left
    expect_near(acc.value_at(2, 1), {0, 0, 1, 1});
    const std::vector<Rgba> out = acc.return_colors(1.0f, r);
    ASSERT_EQ(out.size(), 2u);
    expect_near(out[1], {0, 0, 1, 1});
}

TEST(AccumBuffer, BadArgumentsAreReported) {
    AccumBuffer acc(2, 2);
    EXPECT_THROW(acc.add(1, {1, 1, 2, 1}), std::out_of_range);
    EXPECT_THROW(acc.add(1, {-1, 0, 1, 1}), std::out_of_range);
    EXPECT_THROW(acc.accum(1, std::vector<Rgba>(3), acc.full()), std::invalid_argument);
    EXPECT_THROW(acc.apply(AccumOp::Return, 1, {}, acc.full()), std::invalid_argument);
    EXPECT_THROW(AccumBuffer(-1, 1), std::invalid_argument);
    acc.apply(AccumOp::Add, 0.25f, {}, acc.full());
    expect_near(acc.value_at(1, 1), {0.25f, 0.25f, 0.25f, 0.25f});
}

} // namespace
} // namespace candela
