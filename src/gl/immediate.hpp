#pragma once
// The Begin/End accumulator of immediate mode (spec 2.6): every glVertex copies the current
// attributes into structure-of-arrays buffers; glEnd hands them to the pipeline as one stream.

#include "candela/lighting.hpp"
#include "candela/pipeline_lighting.hpp"
#include "candela/render_state.hpp"
#include "candela/vertex_stream.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

namespace candela::gl {

struct CurrentAttributes;

/// One attribute of the vertices between Begin and End: held as one constant while every
/// vertex brings the same value (bit for bit, all four floats: callers pass an attribute of
/// fewer components with fixed values in the rest), and as one value a vertex from the first
/// vertex that differs. Most programs change two or three of the thirteen per vertex.
class ImmediateAttribute {
  public:
    /// `fill`: the components a vertex does not give (add_given).
    explicit ImmediateAttribute(int components = 4, Vec4 fill = {0, 0, 0, 1})
        : components_(components), fill_(fill) {}
    void clear() {
        values_.clear();
        varies_ = false;
    }
    /// The value of vertex `vertex` (vertices 0 .. vertex - 1 were added before).
    void add(std::size_t vertex, Vec4 v) {
        if (varies_) {
            values_.push_back(v);
        } else if (vertex == 0) {
            first_ = v;
        } else if (std::memcmp(&v, &first_, sizeof(Vec4)) != 0) { // -0 and NaN bits count
            make_array(vertex);
            values_.push_back(v);
        }
    }
    /// add() of the value whose first `bytes` bytes are those at `given` and whose other
    /// components are the fill, compared where it lies: building the Vec4 on the stack first
    /// and reading it back costs a stalled load a vertex (store forwarding).
    template <std::size_t bytes> // a constant, so that the copies and the compare inline
    void add_given(std::size_t vertex, const void* given) {
        if (varies_) {
            std::memcpy(static_cast<void*>(&values_.emplace_back(fill_)), given, bytes);
        } else if (vertex == 0) {
            first_ = fill_;
            std::memcpy(static_cast<void*>(&first_), given, bytes);
        } else if (std::memcmp(given, &first_, bytes) != 0) { // -0 and NaN bits count
            make_array(vertex);
            std::memcpy(static_cast<void*>(&values_.emplace_back(fill_)), given, bytes);
        }
    }
    /// add_given when a call touched the attribute since the previous vertex or it already
    /// varies; otherwise the vertex has the value the attribute holds already.
    template <std::size_t bytes>
    void add_if_touched(bool touched, std::size_t vertex, const void* given) {
        if (touched || varies_) add_given<bytes>(vertex, given);
    }
    /// The value of vertex i.
    const Vec4& value(std::size_t i) const { return varies_ ? values_[i] : first_; }
    /// One value a vertex from now on, whatever the values: the `vertices` added so far as an
    /// array of the first value.
    void make_array(std::size_t vertices);
    bool varies() const { return varies_; }
    /// The stream's view: an array while the values vary, else the constant.
    AttributeArray stream() const;
    /// What stream() gives when every vertex brought the value at `given` (add_given's bytes).
    template <std::size_t bytes>
    AttributeArray constant_of(const void* given) const {
        Vec4 v = fill_;
        std::memcpy(static_cast<void*>(&v), given, bytes);
        return constant(v);
    }

  private:
    AttributeArray constant(const Vec4& first) const;
    int components_;
    bool varies_ = false;
    Vec4 fill_;
    Vec4 first_;
    std::vector<Vec4> values_; // four floats a vertex, whatever components_
};

class Immediate {
  public:
    bool active() const { return active_; }
    PrimitiveType mode() const { return mode_; }
    std::size_t size() const { return edge_flags_.size(); }

    void begin(PrimitiveType mode);
    /// Which current attributes a call may have changed since the last vertex (touch): only
    /// those, and those that already vary, are looked at by the next add_vertex.
    static constexpr unsigned kColor = 1, kSecondaryColor = 2, kNormal = 4, kFogCoord = 8,
                              kIndex = 16, kTexCoord0 = 32; // unit u: kTexCoord0 << u
    static constexpr unsigned kAllAttributes = ~0u;
    void touch(unsigned attributes) { touched_ |= attributes; }
    /// Appends one vertex at object position `p` with the current attributes. Attributes not
    /// touched since the previous vertex are taken to be unchanged: callers passing attributes
    /// other than the context's current ones touch kAllAttributes first.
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
    /// Ends the primitive without making its stream (it is appended elsewhere).
    void finish() { active_ = false; }
    /// What end() would say: per-vertex material, and colours as arrays (given inside
    /// Begin/End, or varying).
    bool has_lighting_changes() const { return !segments_.empty(); }
    bool color_array() const { return color_given_ || color_.varies(); }
    bool secondary_color_array() const { return secondary_given_ || secondary_.varies(); }
    /// Appends the first `vertices` vertices of `ended` (an ended primitive without per-vertex
    /// material) with their attributes, as add_vertex had given them here.
    void append(const Immediate& ended, std::size_t vertices);
    /// Sets the streams of `attributes` (touch bits) in `s` to what end() gives when no call
    /// touched them between Begin and End: every vertex with the value current in `c`.
    void current_constants(unsigned attributes, const CurrentAttributes& c, VertexStream& s) const;

  private:
    bool active_ = false, color_given_ = false, secondary_given_ = false;
    bool tex_varies_ = false; // some unit's coordinates vary (add_vertex looks at the units)
    unsigned touched_ = kAllAttributes;
    PrimitiveType mode_ = PrimitiveType::Points;
    std::vector<Vec4> position_;
    ImmediateAttribute color_{4}, secondary_{4}, normal_{4, {0, 0, 0, 0}}, fog_{1}, index_{1};
    std::array<ImmediateAttribute, kMaxTextureUnits> tex_; // four components each
    std::vector<std::uint8_t> edge_flags_;
    // Per-vertex material: segments_[i].lighting is lighting_[i].get().
    std::vector<LightingSegment> segments_;
    std::vector<std::shared_ptr<const PreparedLighting>> lighting_;
    void push_segment(std::size_t first, const LightingParams& params);
};

} // namespace candela::gl
