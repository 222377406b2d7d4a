#pragma once
// Where each attribute lives, decided once per draw from the state.
//
// VertexLayout: the vertex stage's output slots (one float each, structure of arrays), also the
// layout of a ClipVertex. Slots 0..3 are the clip-space position.
// RasterLayout: what a fragment receives, after facing chose front or back colours: `interp`
// values interpolated perspective-correctly, then `flat` values copied from the provoking vertex.

#include "candela/render_state.hpp"

#include <array>
#include <cstdint>

namespace candela::pipeline {

inline constexpr int kMaxSlots = 64;

/// An array of slot indices, all -1 (unused), whatever its size.
template <int N>
constexpr std::array<int, N> unused_slots() {
    std::array<int, N> a{};
    a.fill(-1);
    return a;
}
// The most a draw needs: smooth two-sided colour sum 4 + 4, index 1, fog 1, 8 units x 4 = 42;
// Phong 4 + 3 + 4 + 1 + 1 + 32 = 45 (RasterBuilder checks it).
inline constexpr int kMaxRasterAttrs = 48;

struct VertexLayout {
    int count = 4;               // slots including the position
    int primary[2] = {-1, -1};   // [front, back] rgba; back == front unless two-sided
    int secondary[2] = {-1, -1}; // rgba
    int index[2] = {-1, -1};     // colour index
    int fog = -1;                // fog coordinate
    std::array<int, kMaxTextureUnits> tex = unused_slots<kMaxTextureUnits>(); // strq
    int eye_pos = -1;                                                         // xyzw (Phong)
    int eye_normal = -1;                                                      // xyz (Phong)
    int current_color = -1; // rgba before lighting (Phong with colour material)
    int clip_dist = -1;     // one slot per enabled user clip plane
    int user_planes = 0;
    std::array<int, kMaxClipPlanes> user_plane_index{}; // which CLIP_PLANEi each distance is
};

struct RasterLayout {
    int interp = 0, flat = 0;
    // Source vertex slot of raster attribute k, for a front- and a back-facing primitive.
    std::array<std::array<std::uint8_t, kMaxRasterAttrs>, 2> src{};
    // Raster attribute indices (-1 if absent).
    int primary = -1, secondary = -1, index = -1, fog = -1;
    std::array<int, kMaxTextureUnits> tex = unused_slots<kMaxTextureUnits>();
    int eye_pos = -1, eye_normal = -1, current_color = -1;
    int total() const { return interp + flat; }
};

struct Layouts {
    VertexLayout vertex;
    RasterLayout raster;
};

/// Layouts for a state and its key (shade model in the key is the effective one).
Layouts make_layouts(const RenderState& state, const StateKey& key);

} // namespace candela::pipeline
