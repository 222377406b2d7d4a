// Fog factor and the colour-index fog blend.

#include "candela/fog.hpp"
#include "candela/palette.hpp"

#include "candela/fragment_error.hpp"
#include "candela/saturate.hpp"

#include <cmath>
#include <string>

namespace candela {

void FogState::set_density(float d) {
    if (!(d >= 0)) throw FragmentStateError("fog density must be >= 0, got " + std::to_string(d));
    density = d;
}

float fog_factor(const FogState& fog, float c) {
    float f = 0;
    switch (fog.mode) {
    case FogMode::Linear:
        if (fog.end == fog.start)
            f = c < fog.end ? 1.0f : 0.0f;
        else
            f = (fog.end - c) / (fog.end - fog.start);
        break;
    case FogMode::Exp:
        f = std::exp(-fog.density * c);
        break;
    case FogMode::Exp2: {
        const float dc = fog.density * c;
        f = std::exp(-(dc * dc));
        break;
    }
    }
    return saturate(f); // clamp01 maps NaN to 0
}

float apply_fog_index(float fog_index, float f, float index, int index_bits) {
    if (index_bits < 1 || index_bits > 16)
        throw FragmentStateError("colour-index fog: index bits must be in [1, 16], got " +
                                 std::to_string(index_bits));
    // The library's one masking rule (palette.hpp): integer part AND 2^n - 1, fraction kept.
    const double fi = mask_color_index(fog_index, index_bits);
    const double sum = static_cast<double>(index) + (1.0 - static_cast<double>(f)) * fi;
    return static_cast<float>(mask_color_index(sum, index_bits));
}

void fog_span(const FogState& fog, std::span<const float> coords, std::span<Rgba> colors) {
    if (coords.size() != colors.size())
        throw FragmentStateError("fog_span: " + std::to_string(coords.size()) +
                                 " coordinates for " + std::to_string(colors.size()) + " colours");
    for (std::size_t i = 0; i < colors.size(); ++i)
        colors[i] = apply_fog(fog.color, fog_factor(fog, coords[i]), colors[i]);
}

} // namespace candela
