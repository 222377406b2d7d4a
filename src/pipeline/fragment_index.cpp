// The colour-index fragment chain (fragment_program.hpp, make_index_stages). The fragment's index
// travels in colour channel 0 as a float with its fraction (masked to the buffer's bits by the
// vertex stage, 2.14.6). What applies in colour-index mode (GL 2.1 chapters 3 and 4):
//   texturing, colour sum          RGBA only (3.8.16 "in color index mode texturing is
//                                  disabled", 3.9 "no effect in color index mode")
//   fog                            I = i + (1 - f) * FOG_INDEX (3.10)
//   scissor, stencil, depth        as in RGBA mode (the scissor is the raster bound)
//   alpha test, blending           RGBA only (4.1.4, 4.1.8: bypassed)
//   dither                         the index is rounded up or down by the ordered threshold
//   logic op                       INDEX_LOGIC_OP (4.1.10) on the integer index
//   IndexMask                      the bits that change (4.2.2)
#include "candela/dither.hpp"
#include "candela/fog.hpp"
#include "candela/logic_op.hpp"
#include "fragment_program.hpp"

namespace candela::pipeline {

namespace {

bool alive(const FragmentQuad& q, int l) {
    return (q.mask >> l) & 1u;
}

// Flat or smooth: the index attribute (flat ones already copied from the provoking vertex).
void index_shade_stage(FragmentQuad& q, const DrawContext& ctx) {
    const int a = ctx.raster.index;
    for (int l = 0; l < 4; ++l) q.color[0][l] = q.attr[a][l];
}

template <bool PerVertex>
void index_fog_stage(FragmentQuad& q, const DrawContext& ctx) {
    const FragmentProgram& p = *ctx.program;
    const int a = ctx.raster.fog;
    for (int l = 0; l < 4; ++l) {
        if (!alive(q, l)) continue;
        const float f = PerVertex ? saturate(q.attr[a][l]) : fog_factor(p.fog, q.attr[a][l]);
        q.color[0][l] = apply_fog_index(p.fog.index, f, q.color[0][l], p.index_bits);
    }
}

// Dither (or round to nearest), the logic op against the stored index, IndexMask, store.
template <bool Logic>
void index_store_stage(FragmentQuad& q, const DrawContext& ctx) {
    const FragmentProgram& p = *ctx.program;
    IndexPlane& plane = ctx.target->index_plane();
    for (int l = 0; l < 4; ++l) {
        if (!alive(q, l)) continue;
        const int x = q.x + (l & 1), y = q.y + (l >> 1);
        std::uint32_t v = quantize_index(q.color[0][l], p.index_bits, p.dither, x, y);
        if constexpr (Logic) v = logic_op_bits(p.logic_op, v, plane.load(x, y), p.index_bits);
        plane.write(x, y, v, p.index_write_mask);
    }
}

} // namespace

void make_index_stages(FragmentProgram& p, const RenderState& state, const StateKey& key,
                       const Framebuffer& target) {
    const FragmentState& f = state.fragment;
    p.index_bits = target.index_bits();
    p.index_logic = f.index.logic_op_enabled;
    p.index_write_mask = f.index.write_mask & ((1u << p.index_bits) - 1u);
    p.active_count = 0; // texturing has no effect in colour-index mode
    p.unit_count = 0;

    // No alpha test in index mode: only the stencil test can discard before the depth test.
    if (p.depth_on && !p.stencil_on) push_stage(p, depth_stage_fn(p.depth_func, p.depth_write));
    push_stage(p, &index_shade_stage);
    if (f.fog.enabled)
        push_stage(p, key.fog_per_vertex ? &index_fog_stage<true> : &index_fog_stage<false>);
    if (p.stencil_on) push_stage(p, stencil_depth_stage_fn(p.depth_on));
    if (p.index_write_mask != 0)
        push_stage(p, p.index_logic ? &index_store_stage<true> : &index_store_stage<false>);
}

} // namespace candela::pipeline
