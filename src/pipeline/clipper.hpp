#pragma once
// Clipping in homogeneous clip space (spec 2.12) against the six frustum planes and the enabled
// user planes. A ClipVertex is one vertex in VertexLayout slots; every slot is interpolated, from
// the inside vertex towards the outside one, so an edge shared by two primitives is cut at the same
// point whichever primitive cuts it (watertight after clipping). Colours of the provoking vertex
// are kept separately by the caller (flat shading happens before clipping in GL's order).

#include "layout.hpp"
#include "vertex_buffer.hpp"

#include <array>
#include <cstddef>
#include <cstdint>

namespace candela::pipeline {

using ClipVertex = std::array<float, kMaxSlots>;

inline constexpr int kFrustumPlanes = 6;
inline constexpr int kMaxClipPolygon = 3 + kFrustumPlanes + kMaxClipPlanes + 1;

/// Signed distance of `v` to plane p (0..5 frustum: w+x, w-x, w+y, w-y, w+z, w-z; 6.. user).
inline float plane_distance(const float* v, int p, const VertexLayout& L) {
    switch (p) {
    case 0:
        return v[3] + v[0];
    case 1:
        return v[3] - v[0];
    case 2:
        return v[3] + v[1];
    case 3:
        return v[3] - v[1];
    case 4:
        return v[3] + v[2];
    case 5:
        return v[3] - v[2];
    default:
        return v[L.clip_dist + p - kFrustumPlanes];
    }
}

/// Bit p set when the vertex is outside plane p (NaN counts as outside).
unsigned outcode(const float* v, const VertexLayout& L);

/// The clip code bit of a vertex with a slot that is not finite (NaN or infinite).
inline constexpr std::uint32_t kNonFiniteCode = 1u << 31;

/// Vertex i's clip code for i in [begin, begin + n): outcode(v) | (kNonFiniteCode unless
/// finite_vertex(v, L.count)), from the buffer's slots, into vb.codes(). Once a vertex in the
/// vertex stage, so primitives sharing it (strips, fans, indexed draws) do not recompute it.
void store_clip_codes(VertexBuffer& vb, const VertexLayout& L, std::size_t begin, std::size_t n);

/// True when every slot the primitive uses is finite (NaN or infinite input: the primitive is
/// discarded, a documented choice; GL leaves the result unspecified).
bool finite_vertex(const float* v, int slots);

/// A polygon being clipped: vertices and, per vertex, the edge flag of the edge starting there.
struct ClipPolygon {
    int count = 0;
    std::array<ClipVertex, kMaxClipPolygon> v;
    std::array<std::uint8_t, kMaxClipPolygon> edge;
};

/// Clips `poly` against the planes in `planes` (bit mask of outcode bits). Returns false when
/// nothing remains. Edges created along a clip plane get edge flag 0 (not drawn in LINE mode).
bool clip_polygon(ClipPolygon& poly, unsigned planes, const VertexLayout& L, ClipPolygon& scratch);

/// A triangle whose three vertices are in poly.v[0..2]: sets the count and the edge flags (bit i
/// of `edges` for the edge starting at vertex i), then clips it. False when nothing remains: a
/// non-finite vertex, all three outside one plane, or clipped away.
bool clip_triangle(ClipPolygon& poly, unsigned edges, const VertexLayout& L, ClipPolygon& scratch);
/// The same for a triangle whose vertices' clip codes are known, finite (no kNonFiniteCode)
/// and not all outside one plane: `any` is their union. Clips only when `any` is not zero.
bool clip_coded_triangle(ClipPolygon& poly, unsigned edges, unsigned any, const VertexLayout& L,
                         ClipPolygon& scratch);

/// Clips the segment a-b; false when nothing remains.
bool clip_line(ClipVertex& a, ClipVertex& b, unsigned planes, const VertexLayout& L);

} // namespace candela::pipeline
