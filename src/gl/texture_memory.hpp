#pragma once
// The largest texture image Candela accepts, by Mesa's llvmpipe rule: an image whose texels take
// more than 1 GiB at its internal format's size is refused with OUT_OF_MEMORY at once, before
// anything is allocated (measured with Mesa 22.3: an 8192x8192 RGBA32F or a 16384x16384 RGBA8
// image is accepted, a 16384x8192 RGBA32F or 16384x16384 RGBA16 one is refused, and its proxy
// reports width 0). Candela stores texels as floats, so an accepted image can still cost several
// times that; a failing allocation is OUT_OF_MEMORY too (issue 16).

#include "candela/texture.hpp"

#include <cstdint>

namespace candela::gl {

inline constexpr std::uint64_t kMaxTextureImageBytes = std::uint64_t{1} << 30;

/// Bits one texel of the format takes in its nominal layout (what llvmpipe would store).
constexpr int nominal_texel_bits(TextureFormat f) {
    switch (f.precision) {
    case TexelPrecision::Bits565:
    case TexelPrecision::Bits5551:
    case TexelPrecision::Depth16:
        return 16;
    case TexelPrecision::Depth24:
    case TexelPrecision::Depth32:
        return 32;
    default:
        break;
    }
    const int components = f.base == BaseFormat::Rgba             ? 4
                           : f.base == BaseFormat::Rgb            ? 3
                           : f.base == BaseFormat::LuminanceAlpha ? 2
                                                                  : 1;
    const int bits = f.precision == TexelPrecision::Bits4     ? 4
                     : f.precision == TexelPrecision::Half16  ? 16
                     : f.precision == TexelPrecision::Float32 ? 32
                                                              : 8;
    return components * bits;
}

/// Whether a w x h x d image (border included) of the format is within the limit.
constexpr bool fits_texture_memory(TextureFormat f, std::int64_t w, std::int64_t h,
                                   std::int64_t d) {
    const auto texels = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h) *
                        static_cast<std::uint64_t>(d);
    return texels * static_cast<std::uint64_t>(nominal_texel_bits(f)) <= kMaxTextureImageBytes * 8;
}

} // namespace candela::gl
