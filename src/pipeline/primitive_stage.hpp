#pragma once
// From assembled primitives to binned set-ups: gather the vertices, clip, divide by w and map to
// the viewport, find the facing from the signed area (eq. 2.6), cull, choose front or back colours
// and the face's polygon mode, and set up triangles, lines or points. It is the assembly's sink.

#include "candela/render_state.hpp"
#include "clipper.hpp"
#include "fragment.hpp"
#include "function_ref.hpp"
#include "layout.hpp"
#include "setup.hpp"
#include "tiles.hpp"
#include "vertex_buffer.hpp"

namespace candela::pipeline {

class PrimitiveStage {
  public:
    /// `flush` is called when the batch is full; it must rasterize and clear the batch and bins.
    PrimitiveStage(const RenderState& state, const VertexBuffer& vertices, const Layouts& layouts,
                   const DrawContext& ctx, const ViewportTransform& viewport, PrimitiveBatch& batch,
                   TileBins& bins, FunctionRef<void()> flush);

    void point(std::uint32_t v);
    void line(std::uint32_t a, std::uint32_t b, std::uint32_t provoking);
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t provoking,
                  unsigned edges);
    /// Assembly calls it at each independent line and at each strip or loop start: the line
    /// stipple counter restarts (spec 3.4.2).
    void begin_line_run() { stipple_counter_ = 0; }

    static constexpr std::size_t kBatchLimit = 2048;

  private:
    void gather(std::uint32_t v, ClipVertex& out) const;
    void emit_point(const WindowVertex& v, int face, bool front, const float* provoking);
    void emit_line(const WindowVertex& a, const WindowVertex& b, int face, bool front,
                   const float* provoking);
    void emit_triangle(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c,
                       int face, bool front, const float* provoking);
    void maybe_flush();
    // Rasterization controls (raster_ops.hpp).
    double polygon_offset(const WindowVertex& a, const WindowVertex& b,
                          const WindowVertex& c) const;
    float point_size(const WindowVertex& v) const;

    const RenderState& state_;
    const VertexBuffer& vb_;
    const VertexLayout& vl_;
    const RasterLayout& rl_;
    const DrawContext& ctx_;
    ViewportTransform vp_;
    PrimitiveBatch& batch_;
    TileBins& bins_;
    FunctionRef<void()> flush_;
    bool two_sided_;
    bool filled_; // both polygon modes FILL: triangles skip the float window positions
    // Rasterization controls: the stipple counter of the current line run, the depth offset
    // added to what emit_* sets up (a polygon's offset while its edges or vertices are drawn),
    // the depth buffer's minimum resolvable difference, the inverse projection (eye distance of
    // attenuated points).
    std::int64_t stipple_counter_ = 0;
    double z_offset_ = 0;
    double mrd_;
    Mat4 inv_projection_;
    // Scratch, reused for every primitive.
    ClipPolygon poly_, scratch_;
    ClipVertex va_, vb2_, vp2_;
    std::array<WindowVertex, kMaxClipPolygon> win_;
};

} // namespace candela::pipeline
