#include "gl/pixel_transfer.hpp"

#include <algorithm>
#include <cmath>

namespace candela::gl {

namespace {

float lookup_color(const std::vector<float>& map, float c) {
    const float k =
        (std::isnan(c) ? 0.0f : std::clamp(c, 0.0f, 1.0f)) * static_cast<float>(map.size() - 1);
    return map[static_cast<std::size_t>(std::lround(k))];
}

float lookup_index(const std::vector<float>& map, std::int64_t i) {
    return map[static_cast<std::size_t>(i & static_cast<std::int64_t>(map.size() - 1))];
}

} // namespace

Rgba transfer_color(const PixelTransfer& t, const PixelMaps& maps, Rgba c) {
    float v[4] = {c.r, c.g, c.b, c.a};
    for (std::size_t k = 0; k < 4; ++k) v[k] = v[k] * t.scale[k] + t.bias[k];
    if (t.map_color)
        for (std::size_t k = 0; k < 4; ++k)
            v[k] = lookup_color(maps.maps[static_cast<std::size_t>(PixelMapId::RToR) + k], v[k]);
    return {v[0], v[1], v[2], v[3]};
}

std::int64_t shift_index(const PixelTransfer& t, std::int64_t index) {
    const int s = std::clamp(t.index_shift, -62, 62);
    // Two's complement arithmetic (wrapping, never undefined): only the low bits are used.
    const auto u = static_cast<std::uint64_t>(index);
    const std::uint64_t shifted =
        s >= 0 ? u << s : static_cast<std::uint64_t>(index >> (-s)); // arithmetic right shift
    return static_cast<std::int64_t>(shifted + static_cast<std::uint64_t>(t.index_offset));
}

Rgba index_to_rgba(const PixelTransfer& t, const PixelMaps& maps, std::int64_t index) {
    const std::int64_t i = shift_index(t, index);
    return {lookup_index(maps[PixelMapId::IToR], i), lookup_index(maps[PixelMapId::IToG], i),
            lookup_index(maps[PixelMapId::IToB], i), lookup_index(maps[PixelMapId::IToA], i)};
}

std::uint32_t transfer_stencil(const PixelTransfer& t, const PixelMaps& maps, std::int64_t index) {
    std::int64_t i = shift_index(t, index);
    if (t.map_stencil) i = static_cast<std::int64_t>(lookup_index(maps[PixelMapId::SToS], i));
    return static_cast<std::uint32_t>(i); // two's complement: the low bits are what is kept
}

float transfer_depth(const PixelTransfer& t, float d) {
    const float v = d * t.depth_scale + t.depth_bias;
    return std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
}

bool color_transfer_is_identity(const PixelTransfer& t) {
    return !t.map_color && t.scale == std::array<float, 4>{1, 1, 1, 1} &&
           t.bias == std::array<float, 4>{0, 0, 0, 0};
}

} // namespace candela::gl
