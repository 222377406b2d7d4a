// NEAREST and LINEAR filtering with every wrap mode and the border colour, on a 4x2 image with
// distinct texels; expected texels and weights computed by hand from spec 3.8.8.

#include "texture/texture_helpers.hpp"

#include <cmath>
#include <limits>

namespace candela {
namespace {

using test::expect_rgba_near;
using test::mix;
using test::texel_4x2;

const Rgba kBorder{0.9f, 0.7f, 0.5f, 0.3f};

Rgba nearest(float s, float t, WrapMode ws, WrapMode wt = WrapMode::Repeat) {
    static const TextureImage img = test::image_4x2();
    return sample_nearest(img, 2, s, t, ws, wt, kBorder);
}

Rgba linear(float s, float t, WrapMode ws, WrapMode wt = WrapMode::Repeat) {
    static const TextureImage img = test::image_4x2();
    return sample_linear(img, 2, s, t, ws, wt, kBorder);
}

TEST(TextureFilter, NearestPicksTheTexelContainingUV) {
    // u = 0.3*4 = 1.2 -> i = 1; v = 0.6*2 = 1.2 -> j = 1.
    EXPECT_EQ(nearest(0.3f, 0.6f, WrapMode::Repeat), texel_4x2(1, 1));
    // u = 3.96 -> 3; v = 0.1 -> 0
    EXPECT_EQ(nearest(0.99f, 0.05f, WrapMode::Repeat), texel_4x2(3, 0));
    // s and t are not swapped: (0.05, 0.99) -> (0, 1)
    EXPECT_EQ(nearest(0.05f, 0.99f, WrapMode::Repeat), texel_4x2(0, 1));
}

TEST(TextureFilter, LinearWeightsFromUMinusHalf) {
    // u - 1/2 = 0.7 -> i0 = 0, alpha = 0.7; v - 1/2 = 0.7 -> j0 = 0, beta = 0.7.
    const Rgba want = mix(mix(texel_4x2(0, 0), texel_4x2(1, 0), 0.7f),
                          mix(texel_4x2(0, 1), texel_4x2(1, 1), 0.7f), 0.7f);
    expect_rgba_near(linear(0.3f, 0.6f, WrapMode::ClampToEdge, WrapMode::ClampToEdge), want);
    // u - 1/2 = 2.1 (s = 0.65), v - 1/2 = 0.1 (t = 0.3): i0 = 2, alpha 0.1; j0 = 0, beta 0.1.
    const Rgba want2 = mix(mix(texel_4x2(2, 0), texel_4x2(3, 0), 0.1f),
                           mix(texel_4x2(2, 1), texel_4x2(3, 1), 0.1f), 0.1f);
    expect_rgba_near(linear(0.65f, 0.3f, WrapMode::ClampToEdge, WrapMode::ClampToEdge), want2);
    // Texel centres return the texel exactly.
    EXPECT_EQ(linear(0.625f, 0.25f, WrapMode::Repeat), texel_4x2(2, 0));
}

TEST(TextureFilter, RepeatWrapsBothWays) {
    EXPECT_EQ(nearest(1.3f, 0.25f, WrapMode::Repeat), texel_4x2(1, 0));  // u 5.2 -> 5 mod 4
    EXPECT_EQ(nearest(-0.1f, 0.25f, WrapMode::Repeat), texel_4x2(3, 0)); // u -0.4 -> -1 mod 4
    EXPECT_EQ(nearest(0.25f, -0.3f, WrapMode::Repeat, WrapMode::Repeat), texel_4x2(1, 1));
    // LINEAR at s = 0: u - 1/2 = -0.5 -> i0 = -1 -> 3, i1 = 0, alpha 0.5.
    expect_rgba_near(linear(0.0f, 0.25f, WrapMode::Repeat, WrapMode::ClampToEdge),
                     mix(texel_4x2(3, 0), texel_4x2(0, 0), 0.5f));
}

TEST(TextureFilter, MirroredRepeatReflectsEveryOtherPeriod) {
    EXPECT_EQ(nearest(1.3f, 0.25f, WrapMode::MirroredRepeat), texel_4x2(2, 0));  // 5 -> 7-5
    EXPECT_EQ(nearest(-0.1f, 0.25f, WrapMode::MirroredRepeat), texel_4x2(0, 0)); // -1 -> 0
    EXPECT_EQ(nearest(-0.3f, 0.25f, WrapMode::MirroredRepeat), texel_4x2(1, 0)); // -2 -> 1
    EXPECT_EQ(nearest(2.1f, 0.25f, WrapMode::MirroredRepeat), texel_4x2(0, 0));  // 8 -> 0
    // LINEAR just outside 0: i0 = -1 mirrors to 0, i1 = 0: the edge texel, no border.
    EXPECT_EQ(linear(-0.05f, 0.25f, WrapMode::MirroredRepeat), texel_4x2(0, 0));
    // LINEAR just outside 1: u - 1/2 = 3.7 -> i0 = 3, i1 = 4 mirrors to 3.
    EXPECT_EQ(linear(1.05f, 0.25f, WrapMode::MirroredRepeat), texel_4x2(3, 0));
    // In the mirrored period the order reverses: s = 1.2 -> u - 1/2 = 4.3 -> texels 4, 5 = 3, 2.
    expect_rgba_near(linear(1.2f, 0.25f, WrapMode::MirroredRepeat),
                     mix(texel_4x2(3, 0), texel_4x2(2, 0), 0.3f), 2e-6f);
}

TEST(TextureFilter, ClampToEdgeNeverReadsTheBorder) {
    EXPECT_EQ(nearest(1.3f, 0.25f, WrapMode::ClampToEdge), texel_4x2(3, 0));
    EXPECT_EQ(nearest(-0.1f, 0.25f, WrapMode::ClampToEdge), texel_4x2(0, 0));
    EXPECT_EQ(linear(1.0f, 0.25f, WrapMode::ClampToEdge), texel_4x2(3, 0));
    EXPECT_EQ(linear(-3.0f, 0.75f, WrapMode::ClampToEdge, WrapMode::ClampToEdge), texel_4x2(0, 1));
}

TEST(TextureFilter, ClampToBorderReadsTheBorderColour) {
    EXPECT_EQ(nearest(1.3f, 0.25f, WrapMode::ClampToBorder), kBorder);
    EXPECT_EQ(nearest(-0.1f, 0.25f, WrapMode::ClampToBorder), kBorder);
    EXPECT_EQ(nearest(0.99f, 0.25f, WrapMode::ClampToBorder), texel_4x2(3, 0));
    // u - 1/2 = 3.9 at s = 1.1: 0.1 of texel 3 and 0.9 of the border.
    expect_rgba_near(linear(1.1f, 0.25f, WrapMode::ClampToBorder),
                     mix(texel_4x2(3, 0), kBorder, 0.9f), 2e-6f);
    // Far outside: both taps are border.
    EXPECT_EQ(linear(1.2f, 0.25f, WrapMode::ClampToBorder), kBorder);
    // Only t outside: the row below is border.
    expect_rgba_near(linear(0.625f, -0.1f, WrapMode::Repeat, WrapMode::ClampToBorder),
                     mix(kBorder, texel_4x2(2, 0), 0.3f), 2e-6f); // v - 1/2 = -0.7: j0 = -1
}

TEST(TextureFilter, GlClampBlendsHalfTheBorderAtTheEdgeForLinear) {
    // s clamped to [0, 1]; at s = 1: u - 1/2 = 3.5 -> half texel 3, half border.
    expect_rgba_near(linear(1.0f, 0.25f, WrapMode::Clamp), mix(texel_4x2(3, 0), kBorder, 0.5f));
    expect_rgba_near(linear(7.0f, 0.25f, WrapMode::Clamp), mix(texel_4x2(3, 0), kBorder, 0.5f));
    expect_rgba_near(linear(-2.0f, 0.25f, WrapMode::Clamp), mix(kBorder, texel_4x2(0, 0), 0.5f));
    // NEAREST with CLAMP is the edge texel.
    EXPECT_EQ(nearest(1.3f, 0.25f, WrapMode::Clamp), texel_4x2(3, 0));
    EXPECT_EQ(nearest(1.0f, 0.25f, WrapMode::Clamp), texel_4x2(3, 0));
    EXPECT_EQ(nearest(-0.5f, 0.25f, WrapMode::Clamp), texel_4x2(0, 0));
}

TEST(TextureFilter, OneDimensionalIgnoresT) {
    std::vector<Rgba> row;
    for (int i = 0; i < 4; ++i) row.push_back(texel_4x2(i, 0));
    const TextureImage img(4, 1, test::kRgba32F, row);
    EXPECT_EQ(
        sample_nearest(img, 1, 0.3f, 55.0f, WrapMode::Repeat, WrapMode::ClampToBorder, kBorder),
        texel_4x2(1, 0));
    expect_rgba_near(
        sample_linear(img, 1, 0.3f, -9.0f, WrapMode::Repeat, WrapMode::ClampToBorder, kBorder),
        mix(texel_4x2(0, 0), texel_4x2(1, 0), 0.7f));
}

TEST(TextureFilter, NonFiniteAndHugeCoordinatesAreSafe) {
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_EQ(nearest(std::nanf(""), 0.25f, WrapMode::Repeat), texel_4x2(0, 0)); // NaN as 0
    EXPECT_EQ(nearest(inf, 0.25f, WrapMode::ClampToBorder), texel_4x2(0, 0));
    // 1e9 is an integer: u = 4e9 -> texel 0 under REPEAT.
    EXPECT_EQ(nearest(1e9f, 0.25f, WrapMode::Repeat), texel_4x2(0, 0));
    EXPECT_EQ(nearest(-1e30f, 0.25f, WrapMode::MirroredRepeat), texel_4x2(0, 0));
    EXPECT_EQ(nearest(1e30f, 0.25f, WrapMode::ClampToEdge), texel_4x2(3, 0));
}

TEST(TextureFilter, WrapIndexTable) {
    EXPECT_EQ(wrap_texel_index(-5, 4, WrapMode::Repeat, false), 3);
    EXPECT_EQ(wrap_texel_index(9, 4, WrapMode::MirroredRepeat, false), 1);  // 9 mod 8 = 1
    EXPECT_EQ(wrap_texel_index(-9, 4, WrapMode::MirroredRepeat, false), 0); // -9 mod 8 = 7 -> 0
    EXPECT_EQ(wrap_texel_index(4, 4, WrapMode::ClampToBorder, true), 4);    // the border
    EXPECT_EQ(wrap_texel_index(-7, 4, WrapMode::ClampToBorder, false), -1);
    EXPECT_EQ(wrap_texel_index(4, 4, WrapMode::Clamp, false), 3);
    EXPECT_EQ(wrap_texel_index(4, 4, WrapMode::Clamp, true), 4);
}

TEST(TextureFilter, RepeatIndexEqualsTheFmodDefinition) {
    // The integer fast path against the definition (fmod), across the switch to fmod at 9e15.
    const double values[] = {0,
                             1,
                             -1,
                             5,
                             -5,
                             255,
                             -256,
                             1e6 + 3,
                             -1e6 - 7,
                             4294967301.0,
                             -4294967301.0,
                             8.99e15,
                             -8.99e15,
                             9.1e15,
                             -9.1e15,
                             1e300,
                             -1e300};
    for (int size : {1, 3, 4, 7, 64, 1000}) {
        for (double i : values) {
            double m = std::fmod(i, size);
            if (m < 0) m += size;
            EXPECT_EQ(wrap_texel_index(i, size, WrapMode::Repeat, false), static_cast<int>(m))
                << i << " mod " << size;
            double m2 = std::fmod(i, 2.0 * size);
            if (m2 < 0) m2 += 2.0 * size;
            const int k = static_cast<int>(m2);
            EXPECT_EQ(wrap_texel_index(i, size, WrapMode::MirroredRepeat, false),
                      k < size ? k : 2 * size - 1 - k)
                << i << " mirrored " << size;
        }
    }
}

TEST(TextureBorder, BorderColourTakesTheBaseFormat) {
    SamplerParams p;
    p.min_filter = MinFilter::Nearest;
    p.mag_filter = MagFilter::Nearest;
    p.wrap_s = WrapMode::ClampToBorder;
    p.border_color = {0.2f, 0.4f, 0.6f, 0.8f};
    const struct {
        BaseFormat base;
        Rgba want;
    } cases[] = {{BaseFormat::Alpha, {0, 0, 0, 0.8f}},
                 {BaseFormat::Luminance, {0.2f, 0.2f, 0.2f, 1}},
                 {BaseFormat::LuminanceAlpha, {0.2f, 0.2f, 0.2f, 0.8f}},
                 {BaseFormat::Intensity, {0.2f, 0.2f, 0.2f, 0.2f}},
                 {BaseFormat::Rgb, {0.2f, 0.4f, 0.6f, 1}},
                 {BaseFormat::Rgba, {0.2f, 0.4f, 0.6f, 0.8f}}};
    for (const auto& c : cases) {
        Texture tex(TextureTarget::Texture2D);
        tex.set_image(0,
                      TextureImage::filled(2, 2, {c.base, TexelPrecision::Float32}, {1, 1, 1, 1}));
        tex.set_params(p);
        EXPECT_EQ(sample(tex, {1.5f, 0.5f, 0}, 0.0f), c.want) << static_cast<int>(c.base);
    }
}

TEST(TextureBorder, BorderColourIsClampedWhenSet) {
    Texture tex(TextureTarget::Texture2D);
    SamplerParams p;
    p.border_color = {1.5f, -1.0f, 0.25f, 2.0f};
    tex.set_params(p);
    EXPECT_EQ(tex.params().border_color, (Rgba{1, 0, 0.25f, 1}));
}

} // namespace
} // namespace candela
