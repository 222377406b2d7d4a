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

// unorm_to_float(unorm_from_float(v, bits), bits) for a fixed bit count without branches or
// run-time checks, so the mipmap and upload loops vectorize: NaN and v <= 0 give code 0, v >= 1
// the largest, else floor(v * max + 0.5) with the product and the sum exact in double
// (24 + 24 bits), which is the fixed module's round-half-up (docs/numerics.md).
template <int Bits>
float unorm(float v) {
    static_assert(Bits >= 1 && Bits <= 24);
    constexpr double max = static_cast<double>((1u << Bits) - 1u);
    const float c = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
    const auto code = static_cast<std::uint32_t>(static_cast<double>(c) * max + 0.5);
    return static_cast<float>(code) / static_cast<float>(max);
}

// Quantize the four components as the precision stores them (.r also carries L and I).
inline Rgba quantize(TexelPrecision p, Rgba c) {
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

namespace {

/// Table 3.15: the components of the RGBA colour base format B keeps (L and I in .r).
template <BaseFormat B>
Rgba kept_components(Rgba color) {
    if constexpr (B == BaseFormat::Alpha) return {0, 0, 0, color.a};
    if constexpr (B == BaseFormat::Luminance || B == BaseFormat::Intensity)
        return {color.r, 0, 0, 1};
    if constexpr (B == BaseFormat::LuminanceAlpha) return {color.r, 0, 0, color.a};
    if constexpr (B == BaseFormat::Rgb) return {color.r, color.g, color.b, 1};
    return color;
}

/// The conversion for one format, its switches resolved at compile time.
template <BaseFormat B, TexelPrecision P>
Rgba convert_as(Rgba color) {
    return expand_base_format(B, quantize(P, kept_components<B>(color)));
}

template <BaseFormat B>
TexelConvertFn for_precision(TexelPrecision p) {
    switch (p) {
    case TexelPrecision::Bits4:
        return &convert_as<B, TexelPrecision::Bits4>;
    case TexelPrecision::Bits565:
        return &convert_as<B, TexelPrecision::Bits565>;
    case TexelPrecision::Bits5551:
        return &convert_as<B, TexelPrecision::Bits5551>;
    case TexelPrecision::Bits8:
        return &convert_as<B, TexelPrecision::Bits8>;
    case TexelPrecision::Srgb8:
        return &convert_as<B, TexelPrecision::Srgb8>;
    case TexelPrecision::Half16:
        return &convert_as<B, TexelPrecision::Half16>;
    case TexelPrecision::Float32:
        return &convert_as<B, TexelPrecision::Float32>;
    case TexelPrecision::Depth16:
        return &convert_as<B, TexelPrecision::Depth16>;
    case TexelPrecision::Depth24:
        return &convert_as<B, TexelPrecision::Depth24>;
    case TexelPrecision::Depth32:
        return &convert_as<B, TexelPrecision::Depth32>;
    }
    throw std::invalid_argument("texel_convert_function: unknown TexelPrecision");
}

} // namespace

TexelConvertFn texel_convert_function(TextureFormat f) {
    switch (f.base) {
    case BaseFormat::Alpha:
        return for_precision<BaseFormat::Alpha>(f.precision);
    case BaseFormat::Luminance:
        return for_precision<BaseFormat::Luminance>(f.precision);
    case BaseFormat::LuminanceAlpha:
        return for_precision<BaseFormat::LuminanceAlpha>(f.precision);
    case BaseFormat::Intensity:
        return for_precision<BaseFormat::Intensity>(f.precision);
    case BaseFormat::Rgb:
        return for_precision<BaseFormat::Rgb>(f.precision);
    case BaseFormat::Rgba:
        return for_precision<BaseFormat::Rgba>(f.precision);
    }
    throw std::invalid_argument("texel_convert_function: unknown BaseFormat");
}

Rgba convert_valid_texel(TextureFormat f, Rgba color) {
    return texel_convert_function(f)(color);
}

} // namespace candela
