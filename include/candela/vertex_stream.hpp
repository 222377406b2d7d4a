#pragma once
// The vertices of one draw. Each attribute is either an array (`data` non-null: `size` floats per
// vertex, `stride` floats apart) or one constant "current value" used for every vertex, so the GL
// layer can hand over immediate mode and vertex arrays alike. Missing components of an array with
// size < 4 take (0, 0, 0, 1) like GL.

#include "candela/color.hpp"
#include "candela/math.hpp"
#include "candela/render_state.hpp"

#include <cstddef>
#include <cstdint>
#include <span>

namespace candela {

struct PreparedLighting;

/// Per-vertex material (spec 2.14.3: a glMaterial between Begin and End applies from the next
/// vertex on): the array vertices from `first_vertex` up to the next segment's are lit with
/// `lighting` instead of the state's. Immediate mode keeps the prepared lighting alive.
struct LightingSegment {
    std::size_t first_vertex = 0;
    const PreparedLighting* lighting = nullptr;
};

struct AttributeArray {
    const float* data = nullptr; // null: every vertex uses `constant`
    int size = 4;                // components per vertex in the array, 1..4
    std::size_t stride = 0;      // floats between consecutive vertices; 0 means `size`
    Vec4 constant{0, 0, 0, 1};

    static AttributeArray array(const float* p, int components, std::size_t stride_floats = 0) {
        AttributeArray a;
        a.data = p;
        a.size = components;
        a.stride = stride_floats;
        return a;
    }
    static AttributeArray value(Vec4 v) {
        AttributeArray a;
        a.constant = v;
        return a;
    }
};

/// One of several draws merged into one stream (the GL layer merges consecutive glBegin/glEnd
/// primitives): where its vertices start, and whether its colours came per vertex, which is
/// what decides its quads' cut (pipeline/quad_cut.hpp).
struct DrawRun {
    std::size_t first_vertex = 0;
    bool color_array = false;           // its primary colour was an array
    bool secondary_color_array = false; // its secondary colour was an array
};

struct VertexStream {
    std::size_t vertex_count = 0; // vertices in the arrays (the range indices may refer to)
    AttributeArray position = AttributeArray::value({0, 0, 0, 1});
    AttributeArray normal = AttributeArray::value({0, 0, 1, 0}); // xyz used
    AttributeArray color = AttributeArray::value({1, 1, 1, 1});  // primary colour
    AttributeArray secondary_color = AttributeArray::value({0, 0, 0, 1});
    AttributeArray fog_coord = AttributeArray::value({0, 0, 0, 1});   // x used
    AttributeArray color_index = AttributeArray::value({1, 0, 0, 1}); // x used
    std::array<AttributeArray, kMaxTextureUnits> tex_coord{
        AttributeArray::value({0, 0, 0, 1}), AttributeArray::value({0, 0, 0, 1}),
        AttributeArray::value({0, 0, 0, 1}), AttributeArray::value({0, 0, 0, 1})};
    const std::uint8_t* edge_flags = nullptr; // one per vertex; null: `edge_flag` for all
    bool edge_flag = true;
    /// Optional indices into the arrays; when non-empty they define the primitive order.
    std::span<const std::uint32_t> indices;
    /// Cut GL_QUADS as those of an indexed draw even without indices: Mesa replays display
    /// lists as indexed draws (pipeline/assembly.hpp, QuadCut).
    bool quads_cut_as_indexed = false;
    /// Lighting changes inside the stream, sorted by first_vertex; the array vertices before
    /// the first segment (all of them when empty) use the state's lighting.
    std::span<const LightingSegment> lighting_segments;
    /// Unindexed GL_QUADS of several draws merged (ascending, the first at vertex 0, each a
    /// whole number of quads): each run's quads are cut as that draw's would be. Empty: one
    /// draw.
    std::span<const DrawRun> draw_runs;

    /// Number of vertices the primitive assembly walks.
    std::size_t draw_count() const { return indices.empty() ? vertex_count : indices.size(); }
};

} // namespace candela
