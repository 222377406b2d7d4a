#pragma once
// Which diagonal a draw's GL_QUADS are cut along (assembly.hpp, QuadCut), decided as Mesa 22's
// llvmpipe decides it (measured case by case; docs/rasterization.md, "Quads"). llvmpipe hands a
// draw to its draw module's pipeline, which cuts (v0,v1,v3), (v1,v2,v3), whenever the draw is
// indexed (or a display list, which Mesa replays as one), a polygon mode is not FILL, polygon
// stipple is on, some vertex lies outside the clip volume, or flat shading meets colours that
// vary per vertex (lighting, a colour array or glColor between glBegin and glEnd, a varying
// secondary colour summed in). Otherwise its direct path cuts along v0-v2 under the last-vertex
// convention.

#include "assembly.hpp"
#include "clipper.hpp"
#include "vertex_buffer.hpp"

#include "candela/render_state.hpp"
#include "candela/vertex_stream.hpp"

namespace candela::pipeline {

inline bool colours_vary_per_vertex(const RenderState& s, bool color_array, bool secondary_array) {
    return s.lighting.enabled || color_array || (s.color_sum.enabled && secondary_array);
}

/// Whether a vertex in [first, end) of the (transformed) buffer is outside a frustum or enabled
/// user plane.
inline bool any_vertex_clipped(const VertexBuffer& vb, std::size_t first, std::size_t end) {
    for (std::size_t i = first; i < end; ++i)
        if (vb.codes()[i] & ~kNonFiniteCode) return true;
    return false;
}

/// The cut of the draw made of vertices [first, end) whose colours were arrays or not.
inline QuadCut quad_cut(const RenderState& s, const VertexStream& v, const VertexBuffer& vb,
                        std::size_t first, std::size_t end, bool color_array,
                        bool secondary_array) {
    const RasterState& r = s.raster;
    const bool pipeline = !v.indices.empty() || v.quads_cut_as_indexed ||
                          r.front_mode != PolygonMode::Fill || r.back_mode != PolygonMode::Fill ||
                          s.raster_ops.polygon_stipple.enabled ||
                          (r.shade_model == ShadeModel::Flat &&
                           colours_vary_per_vertex(s, color_array, secondary_array)) ||
                          any_vertex_clipped(vb, first, end);
    return pipeline ? QuadCut::AlongV1V3 : QuadCut::AlongV0V2UnderLast;
}

inline QuadCut quad_cut(const RenderState& s, const VertexStream& v, const VertexBuffer& vb) {
    return quad_cut(s, v, vb, 0, vb.count(), v.color.data != nullptr,
                    v.secondary_color.data != nullptr);
}

} // namespace candela::pipeline
