// Texture internal formats: validity, names, Table 3.15 component selection, quantization and the
// Table 3.20 expansion (include/candela/texture.hpp).

#include "candela/texture.hpp"

#include "candela/half.hpp"
#include "candela/pixel_format.hpp"

#include <algorithm>
#include <stdexcept>

namespace candela {

bool is_valid(TextureFormat f) {
    if (static_cast<int>(f.base) < 0 || static_cast<int>(f.base) > 5) return false;
    switch (f.precision) {
    case TexelPrecision::Bits565:
        return f.base == BaseFormat::Rgb;
    case TexelPrecision::Bits5551:
        return f.base == BaseFormat::Rgba;
    case TexelPrecision::Srgb8:
        return f.base == BaseFormat::Luminance || f.base == BaseFormat::LuminanceAlpha ||
               f.base == BaseFormat::Rgb || f.base == BaseFormat::Rgba;
    case TexelPrecision::Bits4:
    case TexelPrecision::Bits8:
    case TexelPrecision::Half16:
    case TexelPrecision::Float32:
        return true;
    case TexelPrecision::Depth16: // ARB_depth_texture: the depth rides in .r as luminance
    case TexelPrecision::Depth24:
    case TexelPrecision::Depth32:
        return f.base == BaseFormat::Luminance;
    }
    return false;
}

std::string texture_format_name(TextureFormat f) {
    if (!is_valid(f))
        throw std::invalid_argument(
            "texture_format_name: base format " + std::to_string(static_cast<int>(f.base)) +
            " cannot have precision " + std::to_string(static_cast<int>(f.precision)));
    if (f.precision == TexelPrecision::Bits565) return "RGB565";
    if (f.precision == TexelPrecision::Bits5551) return "RGB5_A1";
    if (f.precision == TexelPrecision::Depth16) return "DEPTH_COMPONENT16"; // ARB_depth_texture
    if (f.precision == TexelPrecision::Depth24) return "DEPTH_COMPONENT24";
    if (f.precision == TexelPrecision::Depth32) return "DEPTH_COMPONENT32";
    const bool srgb = f.precision == TexelPrecision::Srgb8;
    std::string bits;
    switch (f.precision) {
    case TexelPrecision::Bits4:
        bits = "4";
        break;
    case TexelPrecision::Half16:
        bits = "16F";
        break;
    case TexelPrecision::Float32:
        bits = "32F";
        break;
    default:
        bits = "8";
        break;
    }
    switch (f.base) {
    case BaseFormat::Alpha:
        return "ALPHA" + bits;
    case BaseFormat::Luminance:
        return (srgb ? "SLUMINANCE" : "LUMINANCE") + bits;
    case BaseFormat::LuminanceAlpha:
        return srgb ? "SLUMINANCE8_ALPHA8" : "LUMINANCE" + bits + "_ALPHA" + bits;
    case BaseFormat::Intensity:
        return "INTENSITY" + bits;
    case BaseFormat::Rgb:
        return (srgb ? "SRGB" : "RGB") + bits;
    case BaseFormat::Rgba:
        return srgb ? "SRGB8_ALPHA8" : "RGBA" + bits;
    }
    return "?";
}

Rgba expand_base_format(BaseFormat base, Rgba c) {
    switch (base) {
    case BaseFormat::Alpha:
        return {0, 0, 0, c.a};
    case BaseFormat::Luminance:
        return {c.r, c.r, c.r, 1};
    case BaseFormat::LuminanceAlpha:
        return {c.r, c.r, c.r, c.a};
    case BaseFormat::Intensity:
        return {c.r, c.r, c.r, c.r};
    case BaseFormat::Rgb:
        return {c.r, c.g, c.b, 1};
    case BaseFormat::Rgba:
        return c;
    }
    throw std::invalid_argument("expand_base_format: unknown BaseFormat");
}

namespace {

// unorm_to_float(unorm_from_float(v, bits), bits) for a fixed bit count, with the same
// arithmetic in the same order (the fixed module's rule, docs/numerics.md) but no run-time
// checks of the bit count, so the mipmap and upload loops inline it.
template <int Bits>
float unorm(float v) {
    static_assert(Bits >= 1 && Bits <= 24);
    constexpr std::uint32_t max = (1u << Bits) - 1u;
    std::uint32_t code = max;
    if (!(v > 0.0f)) {
        code = 0;
    } else if (v < 1.0f) {
        const double x = static_cast<double>(v) * static_cast<double>(max);
        const auto k = static_cast<std::uint32_t>(x);
        code = k + (x - k >= 0.5 ? 1u : 0u);
    }
    return static_cast<float>(code) / static_cast<float>(max);
}

// Quantize the four components as the precision stores them (.r also carries L and I).
Rgba quantize(TexelPrecision p, Rgba c) {
    switch (p) {
    case TexelPrecision::Bits4:
        return {unorm<4>(c.r), unorm<4>(c.g), unorm<4>(c.b), unorm<4>(c.a)};
    case TexelPrecision::Bits565:
        return {unorm<5>(c.r), unorm<6>(c.g), unorm<5>(c.b), 1};
    case TexelPrecision::Bits5551:
        return {unorm<5>(c.r), unorm<5>(c.g), unorm<5>(c.b), unorm<1>(c.a)};
    case TexelPrecision::Bits8:
        return {unorm<8>(c.r), unorm<8>(c.g), unorm<8>(c.b), unorm<8>(c.a)};
    case TexelPrecision::Srgb8:
        return {srgb8_decode(srgb8_encode(c.r)), srgb8_decode(srgb8_encode(c.g)),
                srgb8_decode(srgb8_encode(c.b)), unorm<8>(c.a)};
    case TexelPrecision::Half16:
        return {round_to_half(c.r), round_to_half(c.g), round_to_half(c.b), round_to_half(c.a)};
    case TexelPrecision::Float32:
        return c;
    // ARB_depth_texture: depths are clamped to [0, 1] (NaN to 0) and kept at the format's bits.
    case TexelPrecision::Depth16:
        return {unorm<16>(c.r), 0, 0, 1};
    case TexelPrecision::Depth24:
        return {unorm<24>(c.r), 0, 0, 1};
    case TexelPrecision::Depth32:
        return {c.r >= 0.0f ? std::min(c.r, 1.0f) : 0.0f, 0, 0, 1};
    }
    throw std::invalid_argument("quantize: unknown TexelPrecision");
}

} // namespace

Rgba convert_to_texel(TextureFormat f, Rgba color) {
    if (!is_valid(f))
        throw std::invalid_argument("convert_to_texel: invalid texture format (base " +
                                    std::to_string(static_cast<int>(f.base)) + ", precision " +
                                    std::to_string(static_cast<int>(f.precision)) + ")");
    return convert_valid_texel(f, color);
}

Rgba convert_valid_texel(TextureFormat f, Rgba color) {
    // Table 3.15: which components of the RGBA colour the base format keeps.
    Rgba kept = color;
    switch (f.base) {
    case BaseFormat::Alpha:
        kept = {0, 0, 0, color.a};
        break;
    case BaseFormat::Luminance:
    case BaseFormat::Intensity:
        kept = {color.r, 0, 0, 1};
        break;
    case BaseFormat::LuminanceAlpha:
        kept = {color.r, 0, 0, color.a};
        break;
    case BaseFormat::Rgb:
        kept = {color.r, color.g, color.b, 1};
        break;
    case BaseFormat::Rgba:
        break;
    }
    return expand_base_format(f.base, quantize(f.precision, kept));
}

} // namespace candela
