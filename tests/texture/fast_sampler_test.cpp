// The per-draw fast paths of texturing against their scalar references, on random inputs:
// FastSampler vs sample(), FastTexEnv vs apply_texture_env(). Results must be bit-identical.

#include "candela/texture_env.hpp"
#include "pipeline/fragment/fast_texture_env.hpp"
#include "pipeline/texture/fast_sampler.hpp"
#include "texture/texture_helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace candela::test {
namespace {

bool same_bits(const Rgba& a, const Rgba& b) {
    return std::memcmp(&a, &b, sizeof(Rgba)) == 0;
}

std::string text(const Rgba& c) {
    std::ostringstream out;
    out.precision(9);
    out << '(' << c.r << ", " << c.g << ", " << c.b << ", " << c.a << ')';
    return out.str();
}

template <class T>
T pick(std::mt19937& rng, std::initializer_list<T> v) {
    std::uniform_int_distribution<std::size_t> d(0, v.size() - 1);
    return *(v.begin() + static_cast<std::ptrdiff_t>(d(rng)));
}

float uniform(std::mt19937& rng, float lo, float hi) {
    return std::uniform_real_distribution<float>(lo, hi)(rng);
}

// A coordinate: ordinary, on a texel edge, near an integer, huge, or not finite.
float coordinate(std::mt19937& rng, int size) {
    switch (std::uniform_int_distribution<int>(0, 9)(rng)) {
    case 0:
        return static_cast<float>(std::uniform_int_distribution<int>(-3 * size, 3 * size)(rng)) /
               static_cast<float>(size);
    case 1:
        return static_cast<float>(std::uniform_int_distribution<int>(-40, 40)(rng)) +
               pick(rng, {0.0f, 1e-7f, -1e-7f, 0.5f});
    case 2:
        return pick(rng, {1e8f, -1e8f, 3e15f, -3e15f, 1.5e16f, -2e20f, 3.4e38f, -3.4e38f});
    case 3:
        return pick(rng, {std::numeric_limits<float>::quiet_NaN(),
                          std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity(), -0.0f, 0.0f, 1.0f});
    case 4:
        return uniform(rng, -1e5f, 1e5f);
    default:
        return uniform(rng, -3.0f, 3.0f);
    }
}

// A quad's offset between lanes: none, tiny, ordinary, large or NaN (random derivatives).
Vec3 offset(std::mt19937& rng) {
    const float k = pick(rng, {0.0f, 1e-6f, 1e-3f, 0.01f, 0.05f, 0.3f, 2.0f, 1e4f});
    Vec3 o{uniform(rng, -k, k), uniform(rng, -k, k), uniform(rng, -k, k)};
    if (std::uniform_int_distribution<int>(0, 40)(rng) == 0)
        o.x = std::numeric_limits<float>::quiet_NaN();
    return o;
}

TextureFormat random_format(std::mt19937& rng) {
    return pick(rng, {TextureFormat{BaseFormat::Rgba, TexelPrecision::Bits8},
                      TextureFormat{BaseFormat::Rgba, TexelPrecision::Float32},
                      TextureFormat{BaseFormat::Rgb, TexelPrecision::Bits565},
                      TextureFormat{BaseFormat::Luminance, TexelPrecision::Bits4},
                      TextureFormat{BaseFormat::LuminanceAlpha, TexelPrecision::Half16},
                      TextureFormat{BaseFormat::Intensity, TexelPrecision::Bits8},
                      TextureFormat{BaseFormat::Alpha, TexelPrecision::Float32}});
}

Texture random_texture(std::mt19937& rng, bool one_d) {
    const bool pot = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
    const auto size = [&] {
        return pot ? 1 << std::uniform_int_distribution<int>(0, 6)(rng)
                   : std::uniform_int_distribution<int>(1, 13)(rng);
    };
    const int w = size(), h = one_d ? 1 : size();
    const TextureFormat format = random_format(rng);
    std::vector<Rgba> texels;
    for (int i = 0; i < w * h; ++i)
        texels.push_back({uniform(rng, -0.5f, 1.5f), uniform(rng, 0, 1), uniform(rng, 0, 1),
                          uniform(rng, 0, 1)});
    Texture tex(one_d ? TextureTarget::Texture1D : TextureTarget::Texture2D);
    tex.set_image(0, TextureImage(w, h, format, texels));
    tex.generate_mipmaps();
    SamplerParams p;
    p.min_filter = pick(rng, {MinFilter::Nearest, MinFilter::Linear,
                              MinFilter::NearestMipmapNearest, MinFilter::LinearMipmapNearest,
                              MinFilter::NearestMipmapLinear, MinFilter::LinearMipmapLinear});
    p.mag_filter = pick(rng, {MagFilter::Nearest, MagFilter::Linear});
    // Mostly the covered wrap modes; the others check the fall-back.
    const auto wrap = [&] {
        return std::uniform_int_distribution<int>(0, 4)(rng) == 0
                   ? pick(rng, {WrapMode::Clamp, WrapMode::ClampToBorder, WrapMode::MirroredRepeat})
                   : pick(rng, {WrapMode::Repeat, WrapMode::ClampToEdge});
    };
    p.wrap_s = wrap();
    p.wrap_t = wrap();
    p.border_color = {0.9f, 0.1f, 0.4f, 0.7f};
    const int levels = static_cast<int>(std::log2(std::max(w, h)));
    p.base_level = std::uniform_int_distribution<int>(0, 1)(rng) == 0
                       ? 0
                       : std::uniform_int_distribution<int>(0, levels)(rng);
    p.max_level = pick(rng, {1000, p.base_level, p.base_level + 1, p.base_level + 2});
    if (std::uniform_int_distribution<int>(0, 2)(rng) == 0) {
        p.min_lod = uniform(rng, -2, 2);
        p.max_lod = p.min_lod + uniform(rng, 0, 4);
    }
    p.lod_bias = pick(rng, {0.0f, 0.0f, 0.5f, -1.25f, 30.0f});
    tex.set_params(p);
    return tex;
}

TEST(FastSampler, MatchesTheReferenceOnRandomInputs) {
    std::mt19937 rng(20261213);
    int prepared = 0, fragments = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        const bool one_d = std::uniform_int_distribution<int>(0, 15)(rng) == 0;
        const Texture tex = random_texture(rng, one_d);
        ASSERT_TRUE(tex.complete()) << tex.incomplete_reason();
        const float unit_bias =
            pick(rng, {0.0f, 0.0f, 0.75f, -3.0f, 100.0f, std::numeric_limits<float>::quiet_NaN()});
        const FastSampler sampler(tex, unit_bias);
        if (sampler.prepared()) ++prepared;
        const int w = tex.image(tex.params().base_level).width();
        for (int quad = 0; quad < 20; ++quad) {
            const Vec3 base{coordinate(rng, w), coordinate(rng, w), uniform(rng, -1, 1)};
            const Vec3 ox = offset(rng), oy = offset(rng);
            const Vec3 str[4] = {base, base + ox, base + oy, base + ox + oy};
            const auto mask = static_cast<unsigned>(std::uniform_int_distribution<int>(1, 15)(rng));
            const Rgba untouched{-7, -7, -7, -7};
            Rgba got[4] = {untouched, untouched, untouched, untouched};
            sampler.sample_quad(str, mask, got);
            for (int l = 0; l < 4; ++l) {
                if (!((mask >> l) & 1u)) {
                    EXPECT_TRUE(same_bits(got[l], untouched)) << "lane " << l << " written";
                    continue;
                }
                const Vec3 dx = str[l | 1] - str[l & ~1], dy = str[l | 2] - str[l & ~2];
                const Rgba want = sample(tex, str[l], TexCoordDerivatives{dx, dy}, unit_bias);
                ++fragments;
                ASSERT_TRUE(same_bits(got[l], want))
                    << "trial " << trial << " lane " << l << ": got " << text(got[l])
                    << ", reference " << text(want) << " at s=" << str[l].x << " t=" << str[l].y;
            }
        }
    }
    // The fast path must actually have been taken (most trials are 2D REPEAT / CLAMP_TO_EDGE).
    EXPECT_GT(prepared, 1500);
    EXPECT_GT(fragments, 50000);
}

TEST(FastSampler, FallsBackForWhatItDoesNotCover) {
    Texture cube(TextureTarget::CubeMap);
    EXPECT_FALSE(FastSampler(cube, 0).prepared()); // incomplete: the reference throws
    Texture tex(TextureTarget::Texture2D);
    tex.set_image(0, image_4x2());
    SamplerParams p;
    p.min_filter = MinFilter::Linear;
    p.wrap_s = WrapMode::MirroredRepeat;
    tex.set_params(p);
    EXPECT_FALSE(FastSampler(tex, 0).prepared());
    p.wrap_s = WrapMode::ClampToEdge;
    tex.set_params(p);
    EXPECT_TRUE(FastSampler(tex, 0).prepared());
    const Vec3 str[4] = {{0.3f, 0.6f, 0}, {0.3f, 0.6f, 0}, {0.3f, 0.6f, 0}, {0.3f, 0.6f, 0}};
    Rgba got[4];
    FastSampler(tex, 0).sample_quad(str, 1u, got);
    // u = 0.3 * 4 - 0.5 = 0.7, v = 0.6 * 2 - 0.5 = 0.7: texels (0..1, 0..1).
    const Rgba bottom = mix(texel_4x2(0, 0), texel_4x2(1, 0), 0.7f);
    const Rgba top = mix(texel_4x2(0, 1), texel_4x2(1, 1), 0.7f);
    expect_rgba_near(got[0], mix(bottom, top, 0.7f));
}

ResolvedTexUnit random_unit(std::mt19937& rng) {
    ResolvedTexUnit u;
    u.enabled = std::uniform_int_distribution<int>(0, 5)(rng) != 0;
    u.color = {0.2f, 0.4f, 0.6f, 0.8f};
    const auto format =
        pick(rng, {BaseFormat::Alpha, BaseFormat::Luminance, BaseFormat::LuminanceAlpha,
                   BaseFormat::Intensity, BaseFormat::Rgb, BaseFormat::Rgba});
    if (std::uniform_int_distribution<int>(0, 3)(rng) != 0) {
        u.combiner =
            reduce_legacy(pick(rng, {TexEnvMode::Replace, TexEnvMode::Modulate, TexEnvMode::Replace,
                                     TexEnvMode::Modulate, TexEnvMode::Decal, TexEnvMode::Blend,
                                     TexEnvMode::Add}),
                          format);
        return u;
    }
    CombinerSetup& s = u.combiner; // a random COMBINE around the simple forms
    s.rgb_func = pick(rng, {CombineFunc::Replace, CombineFunc::Modulate, CombineFunc::Add});
    s.alpha_func = pick(rng, {CombineAlphaFunc::Replace, CombineAlphaFunc::Modulate});
    for (std::size_t i = 0; i < 3; ++i) {
        s.rgb_src[i] = {pick(rng, {CombineSource::Texture, CombineSource::Previous,
                                   CombineSource::Constant, CombineSource::PrimaryColor})};
        s.alpha_src[i] = {pick(
            rng, {CombineSource::Texture, CombineSource::Previous, CombineSource::PrimaryColor})};
        s.rgb_operand[i] = pick(rng, {OperandRgb::SrcColor, OperandRgb::SrcColor,
                                      OperandRgb::OneMinusSrcColor, OperandRgb::SrcAlpha});
        s.alpha_operand[i] = pick(rng, {OperandAlpha::SrcAlpha, OperandAlpha::OneMinusSrcAlpha});
    }
    s.rgb_scale = pick(rng, {CombineScale::One, CombineScale::One, CombineScale::Two});
    s.alpha_scale = pick(rng, {CombineScale::One, CombineScale::One, CombineScale::Four});
    return u;
}

Rgba random_color(std::mt19937& rng) {
    if (std::uniform_int_distribution<int>(0, 30)(rng) == 0)
        return {std::numeric_limits<float>::quiet_NaN(), -0.0f, 2.5f, -1.0f};
    return {uniform(rng, -0.2f, 1.2f), uniform(rng, 0, 1), uniform(rng, 0, 1), uniform(rng, 0, 1)};
}

TEST(FastTexEnv, MatchesApplyTextureEnvOnRandomChains) {
    std::mt19937 rng(1213);
    int prepared = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const int n = std::uniform_int_distribution<int>(1, kMaxTextureUnits)(rng);
        std::vector<ResolvedTexUnit> units;
        for (int i = 0; i < n; ++i) units.push_back(random_unit(rng));
        const FastTexEnv env(units);
        if (!env.prepared()) continue;
        ++prepared;
        Rgba texels[kMaxTextureUnits];
        for (int i = 0; i < n; ++i) texels[i] = random_color(rng);
        const Rgba primary = random_color(rng);
        const Rgba want = apply_texture_env(
            units, std::span<const Rgba>(texels, static_cast<std::size_t>(n)), primary);
        const Rgba got = env.apply(texels, primary);
        ASSERT_TRUE(same_bits(got, want))
            << "trial " << trial << ": got " << text(got) << ", reference " << text(want);
    }
    EXPECT_GT(prepared, 2000);
}

TEST(FastTexEnv, PreparesTheLegacyReplaceModulateAddAndDecalOnly) {
    for (BaseFormat f : {BaseFormat::Alpha, BaseFormat::Luminance, BaseFormat::LuminanceAlpha,
                         BaseFormat::Intensity, BaseFormat::Rgb, BaseFormat::Rgba}) {
        for (TexEnvMode m :
             {TexEnvMode::Replace, TexEnvMode::Modulate, TexEnvMode::Add, TexEnvMode::Decal}) {
            const ResolvedTexUnit u{true, reduce_legacy(m, f), {}};
            EXPECT_TRUE(FastTexEnv(std::span<const ResolvedTexUnit>(&u, 1)).prepared());
        }
    }
    const ResolvedTexUnit blend{true, reduce_legacy(TexEnvMode::Blend, BaseFormat::Rgba), {}};
    EXPECT_FALSE(FastTexEnv(std::span<const ResolvedTexUnit>(&blend, 1)).prepared());
    // MODULATE of texel (0.5, 2, -1, 0.25) with (0.5, 0.25, 0.75, 1): clamped products.
    const ResolvedTexUnit mod{true, reduce_legacy(TexEnvMode::Modulate, BaseFormat::Rgba), {}};
    const FastTexEnv env(std::span<const ResolvedTexUnit>(&mod, 1));
    const Rgba texel{0.5f, 2.0f, -1.0f, 0.25f};
    const Rgba got = env.apply(&texel, {0.5f, 0.25f, 0.75f, 1.0f});
    EXPECT_EQ(got, (Rgba{0.25f, 0.5f, 0.0f, 0.25f}));
}

} // namespace
} // namespace candela::test
