// convert_to_texel prepared for one format (include/candela/texel_converter.hpp).
#include "candela/texel_converter.hpp"

#include <stdexcept>
#include <string>

namespace candela {

namespace {

/// Table 3.15 (which components the base format keeps) composed with Table 3.20 (how they
/// expand): L and I are kept in R and spread from there.
std::array<int, 4> texel_sources(BaseFormat base) {
    switch (base) {
    case BaseFormat::Alpha:
        return {-1, -1, -1, 3};
    case BaseFormat::Luminance:
        return {0, 0, 0, -1};
    case BaseFormat::LuminanceAlpha:
        return {0, 0, 0, 3};
    case BaseFormat::Intensity:
        return {0, 0, 0, 0};
    case BaseFormat::Rgb:
        return {0, 1, 2, -1};
    case BaseFormat::Rgba:
        return {0, 1, 2, 3};
    }
    throw std::invalid_argument("TexelConverter: unknown BaseFormat");
}

} // namespace

TexelConverter::TexelConverter(TextureFormat format)
    : format_(format), convert_(is_valid(format) ? texel_convert_function(format) : nullptr) {
    if (!is_valid(format))
        throw std::invalid_argument("TexelConverter: invalid texture format (base " +
                                    std::to_string(static_cast<int>(format.base)) + ", precision " +
                                    std::to_string(static_cast<int>(format.precision)) + ")");
    source_ = texel_sources(format.base);
    // Each stored channel depends on one incoming channel only, so a colour whose every channel
    // is k / 255 gives every channel's value for code k at once.
    for (int k = 0; k < 256; ++k) {
        // Table 2.9's k / 255, in double as the unpacking computes it (gl/conversions.hpp).
        const auto v = static_cast<float>(static_cast<double>(k) / 255.0);
        const Rgba t = convert_valid_texel(format, Rgba{v, v, v, v});
        unorm8_[static_cast<std::size_t>(k)] = {t.r, t.g, t.b, t.a};
    }
}

} // namespace candela
