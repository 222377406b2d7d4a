// Colour-index pixel transfer in colour-index mode (index_pixels.hpp).
#include "gl/index_pixels.hpp"

#include "candela/palette.hpp"

#include <algorithm>
#include <cmath>

namespace candela::gl {

float transfer_color_index(const PixelTransfer& t, const PixelMaps& maps, std::int64_t index,
                           int index_bits) {
    // Shifts beyond 62 bits move every bit out of (or past) the buffer's bits either way.
    const int shift = std::clamp(t.index_shift, -62, 62);
    double v = std::ldexp(static_cast<double>(index), shift) + t.index_offset;
    if (t.map_color) {
        const std::vector<float>& map = maps[PixelMapId::IToI];
        // The integer part in two's complement; fmod keeps it inside int64 whatever the shift.
        const auto whole = static_cast<std::int64_t>(std::fmod(std::floor(v), 9.0e18));
        v = map[static_cast<std::size_t>(whole & static_cast<std::int64_t>(map.size() - 1))];
    }
    return static_cast<float>(mask_color_index(v, index_bits));
}

} // namespace candela::gl
