#pragma once
// The assembly sink of Renderer::feedback: the same clipping, facing, culling and polygon mode
// as PrimitiveStage, but each surviving primitive is appended to a FeedbackOutput in window
// coordinates with its face's colour, index and unit-0 texture coordinates.

#include "candela/feedback.hpp"
#include "candela/render_state.hpp"
#include "clipper.hpp"
#include "layout.hpp"
#include "setup.hpp"
#include "vertex_buffer.hpp"

namespace candela::pipeline {

class FeedbackStage {
  public:
    FeedbackStage(const RenderState& state, PrimitiveType type, const VertexBuffer& vertices,
                  const VertexLayout& layout, const ViewportTransform& viewport, bool two_sided,
                  FeedbackOutput& out);

    void point(std::uint32_t v);
    void line(std::uint32_t a, std::uint32_t b, std::uint32_t provoking);
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t provoking,
                  unsigned edges);

  private:
    void gather(std::uint32_t v, ClipVertex& out) const;
    /// One output vertex from clip-space slots; colour and index from `colors` (the vertex
    /// itself, or the provoking vertex under flat shading).
    void add_vertex(const WindowVertex& w, const float* colors, int face);
    void emit(FeedbackKind kind, std::size_t first);
    const float* colour_source(const float* own, const float* provoking) const {
        return flat_ ? provoking : own;
    }

    const RenderState& state_;
    PrimitiveType type_;
    const VertexBuffer& vb_;
    const VertexLayout& vl_;
    ViewportTransform vp_;
    bool two_sided_, flat_;
    bool reset_pending_ = true; // the stipple counter is reset at Begin
    std::size_t triangles_seen_ = 0;
    FeedbackOutput& out_;
    ClipPolygon poly_, scratch_;
    ClipVertex va_, vb2_, vp2_;
    std::array<WindowVertex, kMaxClipPolygon> win_;
};

} // namespace candela::pipeline
