#pragma once
// The vertex stage (spec 2.11 - 2.14): object to eye to clip coordinates, eye normals, lighting or
// the clamped vertex colours, the fog coordinate, texture coordinates (texgen and the texture
// matrix), user clip distances, and for Phong the eye position and normal. Works on
// structure-of-arrays batches; the feature choice is made per batch, never per vertex.

#include "candela/render_state.hpp"
#include "candela/vertex_stream.hpp"
#include "layout.hpp"
#include "vertex_buffer.hpp"

namespace candela::pipeline {

/// Matrices and constants derived once per draw.
struct VertexTransforms {
    Mat4 modelview, projection, normal;
    float rescale = 1.0f; // RESCALE_NORMAL factor (spec 2.11.3)
    std::array<Mat4, kMaxTextureUnits> texture;
};
/// `normals`: whether the draw transforms normals (StateKey::normals); without them the normal
/// matrix (an inverse) and the rescale factor are not computed and stay identity and 1.
VertexTransforms make_vertex_transforms(const RenderState& state, bool normals = true);

struct VertexStageInput {
    const RenderState& state;
    const StateKey& key;
    const VertexLayout& layout;
    const VertexTransforms& transforms;
    const VertexStream& stream;
    /// Colour-index mode: the target's index bits, for the masking of 2.14.6 (0: RGBA mode).
    int index_bits = 0;
    /// Whether lighting also computes the colour index (colour-index targets, feedback, the
    /// raster position). An RGBA draw never reads the index, so it carries the vertex's own.
    bool lit_index = true;
};

inline constexpr std::size_t kVertexBatch = 64;

/// Processes array vertices [begin, end) into `out` (already reset to the layout's slots).
void run_vertex_stage(const VertexStageInput& in, VertexBuffer& out, std::size_t begin,
                      std::size_t end);

} // namespace candela::pipeline
