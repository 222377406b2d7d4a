#pragma once
// Polygon facing and culling (spec 2.14.1 eq. 2.6, 3.5.1), shared by rasterization
// (PrimitiveStage) and feedback/selection (FeedbackStage) so both report the same polygons.

#include "candela/render_state.hpp"
#include "setup.hpp"

namespace candela::pipeline {

/// Front-facing by the sign of the polygon's signed area in window coordinates.
inline bool is_front_facing(const WindowVertex* w, int n, FrontFace front_face) {
    double area = 0;
    for (int i = 0; i < n; ++i) {
        const WindowVertex& p = w[i];
        const WindowVertex& q = w[(i + 1) % n];
        area += p.x * q.y - q.x * p.y;
    }
    return front_face == FrontFace::CCW ? area > 0 : area < 0;
}

/// Whether CULL_FACE discards a polygon of this facing.
inline bool is_culled(bool front, const RasterState& raster) {
    if (!raster.cull_enabled) return false;
    if (raster.cull_face == CullFaceMode::FrontAndBack) return true;
    return front == (raster.cull_face == CullFaceMode::Front);
}

} // namespace candela::pipeline
