#pragma once
// The current values of the vertex attributes (spec 2.7): what glColor, glNormal, glTexCoord...
// set and every vertex takes.

#include "candela/limits.hpp" // kMaxTextureUnits
#include "candela/math.hpp"

#include <array>

namespace candela::gl {

/// (0, 0, 0, 1) for every unit: the initial current texture coordinates.
inline std::array<Vec4, kMaxTextureUnits> initial_tex_coords() {
    std::array<Vec4, kMaxTextureUnits> t;
    t.fill(Vec4{0, 0, 0, 1});
    return t;
}

/// The current values of the vertex attributes (spec 2.7, Table 6.5 initial values).
struct CurrentAttributes {
    Vec4 color{1, 1, 1, 1};
    Vec4 secondary_color{0, 0, 0, 1};
    Vec3 normal{0, 0, 1};
    std::array<Vec4, kMaxTextureUnits> tex_coord = initial_tex_coords();
    float fog_coord = 0;
    float index = 1;
    bool edge_flag = true;
};

} // namespace candela::gl
