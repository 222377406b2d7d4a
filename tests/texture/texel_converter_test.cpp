// TexelConverter against convert_to_texel, bit for bit: the prepared conversion on random
// colours (NaN, -0, out of range included) and the 8-bit table on every code, for every valid
// internal format; and Texture::generate_mipmaps over a changed region against generating the
// whole chain again.
#include "candela/fixed/unorm_runtime.hpp"
#include "candela/texel_converter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace candela {
namespace {

std::vector<TextureFormat> colour_formats() {
    std::vector<TextureFormat> out;
    for (int b = 0; b < 6; ++b)
        for (TexelPrecision p :
             {TexelPrecision::Bits4, TexelPrecision::Bits565, TexelPrecision::Bits5551,
              TexelPrecision::Bits8, TexelPrecision::Srgb8, TexelPrecision::Half16,
              TexelPrecision::Float32}) {
            const TextureFormat f{static_cast<BaseFormat>(b), p};
            if (is_valid(f)) out.push_back(f);
        }
    return out;
}

bool same_bits(Rgba a, Rgba b) {
    return std::memcmp(&a, &b, sizeof(Rgba)) == 0;
}

float random_component(std::mt19937& rng) {
    std::uniform_int_distribution<int> kind(0, 9);
    std::uniform_real_distribution<float> unit(-0.25f, 1.25f);
    switch (kind(rng)) {
    case 0:
        return std::numeric_limits<float>::quiet_NaN();
    case 1:
        return -0.0f;
    case 2:
        return static_cast<float>(std::uniform_int_distribution<int>(0, 255)(rng)) / 255.0f;
    case 3:
        return 1e30f;
    default:
        return unit(rng);
    }
}

TEST(TexelConverter, ConvertsAsConvertToTexelForEveryFormat) {
    std::mt19937 rng(11);
    for (const TextureFormat f : colour_formats()) {
        const TexelConverter convert(f);
        for (int n = 0; n < 2000; ++n) {
            const Rgba c{random_component(rng), random_component(rng), random_component(rng),
                         random_component(rng)};
            ASSERT_TRUE(same_bits(convert(c), convert_to_texel(f, c)))
                << texture_format_name(f) << " " << c.r << " " << c.g << " " << c.b << " " << c.a;
        }
    }
}

// The fixed module's conversion rule, which the formats' quantization inlines.
float through_unorm(float v, int bits) {
    return unorm_to_float(unorm_from_float(v, bits), bits);
}

TEST(TexelConverter, QuantizesAsTheFixedModuleRule) {
    std::mt19937 rng(2);
    const TextureFormat rgba8{BaseFormat::Rgba, TexelPrecision::Bits8};
    const TextureFormat rgba4{BaseFormat::Rgba, TexelPrecision::Bits4};
    const TextureFormat rgb565{BaseFormat::Rgb, TexelPrecision::Bits565};
    const TextureFormat rgb5a1{BaseFormat::Rgba, TexelPrecision::Bits5551};
    const TextureFormat depth24{BaseFormat::Luminance, TexelPrecision::Depth24};
    const TextureFormat depth16{BaseFormat::Luminance, TexelPrecision::Depth16};
    for (int n = 0; n < 200000; ++n) {
        const Rgba c{random_component(rng), random_component(rng), random_component(rng),
                     random_component(rng)};
        const auto same = [](float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; };
        const Rgba t8 = convert_to_texel(rgba8, c), t4 = convert_to_texel(rgba4, c);
        ASSERT_TRUE(same(t8.r, through_unorm(c.r, 8)) && same(t8.a, through_unorm(c.a, 8)));
        ASSERT_TRUE(same(t4.g, through_unorm(c.g, 4)));
        const Rgba t565 = convert_to_texel(rgb565, c), t5551 = convert_to_texel(rgb5a1, c);
        ASSERT_TRUE(same(t565.r, through_unorm(c.r, 5)) && same(t565.g, through_unorm(c.g, 6)));
        ASSERT_TRUE(same(t5551.b, through_unorm(c.b, 5)) && same(t5551.a, through_unorm(c.a, 1)));
        ASSERT_TRUE(same(convert_to_texel(depth24, c).r, through_unorm(c.r, 24)));
        ASSERT_TRUE(same(convert_to_texel(depth16, c).r, through_unorm(c.r, 16)));
    }
}

TEST(TexelConverter, QuantizesAsTheFixedModuleRuleAroundEveryHalfwayPoint) {
    // Channel c of `format` has `bits` bits: floats a few ulps either side of (k + 1/2) / max.
    struct Case {
        TextureFormat format;
        int channel, bits;
    };
    const Case cases[] = {{{BaseFormat::Rgba, TexelPrecision::Bits8}, 0, 8},
                          {{BaseFormat::Rgba, TexelPrecision::Bits4}, 2, 4},
                          {{BaseFormat::Rgb, TexelPrecision::Bits565}, 1, 6},
                          {{BaseFormat::Rgba, TexelPrecision::Bits5551}, 0, 5},
                          {{BaseFormat::Rgba, TexelPrecision::Bits5551}, 3, 1},
                          {{BaseFormat::Luminance, TexelPrecision::Depth16}, 0, 16},
                          {{BaseFormat::Luminance, TexelPrecision::Depth24}, 0, 24}};
    for (const Case& t : cases) {
        const std::uint32_t max = (1u << t.bits) - 1u;
        const std::uint32_t step = t.bits > 16 ? 251 : 1;
        for (std::uint32_t k = 0; k < max; k += step) {
            float v = static_cast<float>((k + 0.5) / max);
            for (int i = 0; i < 4; ++i) v = std::nextafter(v, 0.0f);
            for (int i = 0; i < 9; ++i, v = std::nextafter(v, 2.0f)) {
                float in[4] = {0, 0, 0, 0};
                in[t.channel] = v;
                const Rgba out = convert_to_texel(t.format, Rgba{in[0], in[1], in[2], in[3]});
                const float got[4] = {out.r, out.g, out.b, out.a};
                const float want = through_unorm(v, t.bits);
                ASSERT_EQ(std::memcmp(&got[t.channel], &want, sizeof want), 0)
                    << t.bits << " bits, v = " << v;
            }
        }
    }
}

TEST(TexelConverter, TheByteTableIsEveryCodeThroughTheReference) {
    for (const TextureFormat f : colour_formats()) {
        const TexelConverter convert(f);
        for (int k = 0; k < 256; ++k) {
            const auto v = static_cast<float>(static_cast<double>(k) / 255.0);
            // A texel whose source channels hold code k (the others anything: use code 0).
            for (int t = 0; t < 4; ++t) {
                float in[4] = {0, 0, 0, 0};
                const int c = convert.source_channel(t);
                if (c >= 0) in[c] = v;
                const Rgba ref = convert_to_texel(f, Rgba{in[0], in[1], in[2], in[3]});
                const float want[4] = {ref.r, ref.g, ref.b, ref.a};
                const float got = c >= 0 ? convert.from_unorm8(t, k) : convert.from_unorm8(t, 0);
                ASSERT_EQ(std::memcmp(&got, &want[t], sizeof(float)), 0)
                    << texture_format_name(f) << " channel " << t << " code " << k;
            }
        }
    }
}

TEST(TexelConverter, SourceChannelsFollowTables315And320) {
    const TexelConverter luminance({BaseFormat::Luminance, TexelPrecision::Bits8});
    EXPECT_EQ(luminance.source_channel(1), 0);  // G from L, kept in R
    EXPECT_EQ(luminance.source_channel(3), -1); // A = 1
    const TexelConverter alpha({BaseFormat::Alpha, TexelPrecision::Bits8});
    EXPECT_EQ(alpha.source_channel(0), -1);
    EXPECT_EQ(alpha.source_channel(3), 3);
    EXPECT_EQ(alpha.from_unorm8(0, 200), 0.0f);
    const TexelConverter intensity({BaseFormat::Intensity, TexelPrecision::Bits4});
    EXPECT_EQ(intensity.source_channel(3), 0); // I everywhere
    EXPECT_EQ(intensity.from_unorm8(3, 255), 1.0f);
    EXPECT_THROW(TexelConverter({BaseFormat::Alpha, TexelPrecision::Bits565}),
                 std::invalid_argument);
}

TextureImage random_image(std::mt19937& rng, int w, int h, TextureFormat f) {
    std::vector<Rgba> texels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    for (Rgba& c : texels)
        c = {random_component(rng), random_component(rng), random_component(rng),
             random_component(rng)};
    return TextureImage(w, h, f, texels);
}

bool same_levels(const Texture& a, const Texture& b, CubeFace face) {
    for (int k = 0; k < Texture::kMaxLevels; ++k) {
        const TextureImage &x = a.image(k, face), &y = b.image(k, face);
        if (x.width() != y.width() || x.height() != y.height()) return false;
        for (int j = 0; j < x.height(); ++j)
            for (int i = 0; i < x.width(); ++i)
                if (!same_bits(x.texel(i, j), y.texel(i, j))) return false;
    }
    return true;
}

TEST(GenerateMipmapsRegion, GivesWhatGeneratingEverythingGives) {
    std::mt19937 rng(5);
    const std::vector<TextureFormat> formats = colour_formats();
    for (int trial = 0; trial < 150; ++trial) {
        const bool cube = trial % 5 == 4;
        const bool one_d = trial % 7 == 3 && !cube;
        const int w = std::uniform_int_distribution<int>(1, 40)(rng);
        const int h = cube ? w : one_d ? 1 : std::uniform_int_distribution<int>(1, 40)(rng);
        const TextureFormat f = formats[rng() % formats.size()];
        const TextureTarget target = cube    ? TextureTarget::CubeMap
                                     : one_d ? TextureTarget::Texture1D
                                             : TextureTarget::Texture2D;
        Texture region(target), whole(target);
        const CubeFace face = cube ? static_cast<CubeFace>(rng() % 6) : CubeFace::PositiveX;
        for (int fc = 0; fc < (cube ? 6 : 1); ++fc) {
            const TextureImage img = random_image(rng, w, h, f);
            if (cube) {
                region.set_face_image(static_cast<CubeFace>(fc), 0, img);
                whole.set_face_image(static_cast<CubeFace>(fc), 0, img);
            } else {
                region.set_image(0, img);
                whole.set_image(0, img);
            }
        }
        region.generate_mipmaps();
        // A box of new texels, written into both, then the two ways of bringing levels along.
        const int x0 = std::uniform_int_distribution<int>(0, w - 1)(rng);
        const int y0 = std::uniform_int_distribution<int>(0, h - 1)(rng);
        const int bw = std::uniform_int_distribution<int>(1, w - x0)(rng);
        const int bh = std::uniform_int_distribution<int>(1, h - y0)(rng);
        const TextureImage patch = random_image(rng, bw, bh, f);
        std::vector<Rgba> box;
        for (int j = 0; j < bh; ++j)
            for (int i = 0; i < bw; ++i) box.push_back(patch.texel(i, j));
        region.replace_stored(0, face, x0, y0, 0, bw, bh, 1, box);
        whole.replace_stored(0, face, x0, y0, 0, bw, bh, 1, box);
        region.generate_mipmaps(face, x0, y0, x0 + bw, y0 + bh);
        whole.generate_mipmaps();
        ASSERT_TRUE(same_levels(region, whole, face))
            << "trial " << trial << " " << w << "x" << h << " box " << x0 << "," << y0 << " " << bw
            << "x" << bh << " " << texture_format_name(f);
        EXPECT_EQ(region.complete(), whole.complete());
    }
}

TEST(GenerateMipmapsRegion, ALevelSetByHandIsReplacedWhole) {
    std::mt19937 rng(9);
    const TextureFormat f{BaseFormat::Rgba, TexelPrecision::Bits8};
    Texture region(TextureTarget::Texture2D), whole(TextureTarget::Texture2D);
    const TextureImage base = random_image(rng, 16, 8, f);
    region.set_image(0, base);
    whole.set_image(0, base);
    region.generate_mipmaps();
    region.set_image(1, random_image(rng, 8, 4, f)); // GENERATE_MIPMAP must overwrite it all
    region.generate_mipmaps(CubeFace::PositiveX, 0, 0, 1, 1);
    whole.generate_mipmaps();
    EXPECT_TRUE(same_levels(region, whole, CubeFace::PositiveX));
}

} // namespace
} // namespace candela
