// The two forms of texel storage (texture.hpp): the 8-bit unorm formats keep RGBA8 code words,
// every other format floats, and either way a texel reads as the value convert_to_texel gives.
// Code words decode to k / 255 exactly and encode back; each entry point that takes stored
// texels (from_stored, replace_stored, the constructors) packs them for the 8-bit formats, and
// the ones that take code words refuse the other formats.
#include "candela/fixed/unorm_runtime.hpp"
#include "candela/texture.hpp"
#include "colour_texture_formats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

namespace candela {
namespace {

bool same_bits(const Rgba& a, const Rgba& b) {
    return std::memcmp(&a, &b, sizeof(Rgba)) == 0;
}

TEST(TexelStorage, EveryCodeDecodesToItsQuotientAndEncodesBack) {
    for (std::uint32_t k = 0; k < 256; ++k) {
        const float want = static_cast<float>(static_cast<double>(k) / 255.0);
        EXPECT_EQ(kUnorm8Values.of[k], want) << k;
        EXPECT_EQ(kUnorm8Values.of[k], unorm_to_float(k, 8)) << k; // the fixed module's rule
        const std::uint32_t word = k | (255 - k) << 8 | ((k * 7) & 255) << 16 | (k ^ 0x5A) << 24;
        EXPECT_EQ(encode_unorm8_texel(decode_unorm8_texel(word)), word) << k;
    }
    // What is not a stored value still gives a code: clamped, NaN as 0.
    EXPECT_EQ(encode_unorm8_texel({NAN, -1, 2, 0.5f}), 0u | 0u << 8 | 255u << 16 | 128u << 24);
}

TEST(TexelStorage, EightBitFormatsKeepCodeWordsAndReadAsTheirConvertedValues) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> u(-0.2f, 1.2f);
    for (const TextureFormat f : test::colour_texture_formats()) {
        std::vector<Rgba> colours(35);
        for (Rgba& c : colours) c = {u(rng), u(rng), u(rng), u(rng)};
        const TextureImage img(7, 5, f, colours);
        const bool codes = f.precision == TexelPrecision::Bits8;
        EXPECT_EQ(stores_unorm8(f), codes) << texture_format_name(f);
        EXPECT_EQ(img.codes().size(), codes ? 35u : 0u) << texture_format_name(f);
        EXPECT_EQ(img.floats().size(), codes ? 0u : 35u) << texture_format_name(f);
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 7; ++i)
                ASSERT_TRUE(
                    same_bits(img.texel(i, j),
                              convert_to_texel(f, colours[static_cast<std::size_t>(j * 7 + i)])))
                    << texture_format_name(f) << " at " << i << "," << j;
    }
}

TEST(TexelStorage, StoredTexelsArePackedAndCodeWordsGoOnlyTo8BitFormats) {
    const TextureFormat rgba8{BaseFormat::Rgba, TexelPrecision::Bits8};
    const TextureFormat la8{BaseFormat::LuminanceAlpha, TexelPrecision::Bits8};
    const TextureFormat rgba16f{BaseFormat::Rgba, TexelPrecision::Half16};
    const Rgba a = convert_to_texel(la8, {0.3f, 0.9f, 0.1f, 0.6f});
    const Rgba b = convert_to_texel(la8, {0.7f, 0, 0, 0.2f});
    const TextureImage img = TextureImage::from_stored(0, 2, 1, 1, la8, {a, b});
    ASSERT_EQ(img.codes().size(), 2u);
    EXPECT_EQ(img.codes()[0], encode_unorm8_texel(a));
    EXPECT_TRUE(same_bits(img.texel(1, 0), b));

    TextureImage words = TextureImage::from_codes(0, 2, 2, 1, rgba8, {1, 2, 3, 0xFF00FF00u});
    EXPECT_TRUE(same_bits(words.texel(1, 1), {0, 1, 0, 1}));
    words.replace_codes(1, 0, 0, 1, 2, 1, std::vector<std::uint32_t>{0xFFu, 0xFF00u});
    EXPECT_EQ(words.codes()[1], 0xFFu);
    EXPECT_EQ(words.codes()[3], 0xFF00u);
    words.replace_stored(0, 0, 0, 1, 1, 1, std::vector<Rgba>{{1, 0, 0, 1}});
    EXPECT_EQ(words.codes()[0], 0xFF0000FFu);
    EXPECT_THROW(words.replace_codes(1, 1, 0, 2, 1, 1, std::vector<std::uint32_t>{0, 0}),
                 std::out_of_range);
    EXPECT_THROW(TextureImage::from_codes(0, 1, 1, 1, rgba16f, {0}), std::invalid_argument);
    EXPECT_THROW(TextureImage::from_codes(0, 2, 1, 1, rgba8, {0}), std::invalid_argument);
    TextureImage floats = TextureImage::filled(2, 2, rgba16f, {0.5f, 0.5f, 0.5f, 1});
    EXPECT_THROW(floats.replace_codes(0, 0, 0, 1, 1, 1, std::vector<std::uint32_t>{0}),
                 std::invalid_argument);

    Texture t(TextureTarget::Texture2D);
    t.set_image(0, TextureImage::filled(2, 2, rgba8, {0, 0, 0, 0}));
    t.set_image(1, TextureImage::filled(1, 1, rgba16f, {0, 0, 0, 0}));
    EXPECT_EQ(t.overwrite_codes(0, CubeFace::PositiveX).size(), 4u);
    EXPECT_THROW(t.overwrite_stored(0, CubeFace::PositiveX), std::invalid_argument);
    EXPECT_EQ(t.overwrite_stored(1, CubeFace::PositiveX).size(), 1u);
    EXPECT_THROW(t.overwrite_codes(1, CubeFace::PositiveX), std::invalid_argument);
    t.replace_codes(0, CubeFace::PositiveX, 0, 1, 0, 1, 1, 1, std::vector<std::uint32_t>{0xFFu});
    EXPECT_TRUE(same_bits(t.image(0).texel(0, 1), {1, 0, 0, 0}));
}

} // namespace
} // namespace candela
