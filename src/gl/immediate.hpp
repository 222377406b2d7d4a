#pragma once
// The Begin/End accumulator of immediate mode (spec 2.6): every glVertex copies the current
// attributes into structure-of-arrays buffers; glEnd hands them to the pipeline as one stream.

#include "candela/lighting.hpp"
#include "candela/pipeline_lighting.hpp"
#include "candela/render_state.hpp"
#include "candela/vertex_stream.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace candela::gl {

struct CurrentAttributes;

class Immediate {
  public:
    bool active() const { return active_; }
    PrimitiveType mode() const { return mode_; }
    std::size_t size() const { return edge_flags_.size(); }

    void begin(PrimitiveType mode);
    /// Appends one vertex at object position `p` with the current attributes.
    void add_vertex(Vec4 p, const CurrentAttributes& current);
    /// glMaterial between Begin and End (spec 2.14.3: material is current state per vertex): the
    /// vertices given so far keep `before`, the next ones are lit with `after`. Throws
    /// std::invalid_argument if a parameter set is invalid (the GL validates them first).
    void lighting_changed(const LightingParams& before, const LightingParams& after);
    /// glColor / glSecondaryColor between Begin and End: the stream then carries that colour per
    /// vertex (so it does when the vertices' colours differ); otherwise every vertex has the
    /// current one and the stream says so with a constant (which is how Mesa tells whether flat
    /// quads need its draw pipeline: pipeline/quad_cut.hpp).
    void color_given() { color_given_ = true; }
    void secondary_color_given() { secondary_given_ = true; }
    /// Ends the primitive; the stream views this object's buffers until the next begin().
    VertexStream end();

  private:
    bool active_ = false, color_given_ = false, secondary_given_ = false;
    PrimitiveType mode_ = PrimitiveType::Points;
    std::vector<float> position_, color_, secondary_, normal_, fog_, index_;
    std::array<std::vector<float>, kMaxTextureUnits> tex_;
    std::vector<std::uint8_t> edge_flags_;
    // Per-vertex material: segments_[i].lighting is lighting_[i].get().
    std::vector<LightingSegment> segments_;
    std::vector<std::shared_ptr<const PreparedLighting>> lighting_;
    void push_segment(std::size_t first, const LightingParams& params);
};

} // namespace candela::gl
