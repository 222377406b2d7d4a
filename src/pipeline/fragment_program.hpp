#pragma once
// The general fragment path: a chain of stage routines chosen once per draw from the
// FragmentState (and the target's format), run on each 2x2 quad in spec order with an exit as
// soon as the coverage mask empties. Each stage is a separate function (templated where a
// feature changes its inner loop: depth function, shading, blend path, format class), so no
// stage switches on render state per pixel; what a stage needs is resolved here, at draw time
// (combiners per unit, fog constants, stencil faces, the blend constant as codes).
//
// The order (spec 3.8 - 4.1.10):
//   [early depth: only when neither the alpha test nor the stencil test can discard]
//   shading -> texturing + texture environment -> colour sum -> fog -> alpha test
//   -> stencil test + depth test (late) -> blend | logic op -> dither -> colour mask -> store

#include "candela/fragment_fixed.hpp"
#include "candela/framebuffer.hpp"
#include "candela/render_state.hpp"
#include "fragment.hpp"
#include "pipeline/fragment/fast_texture_env.hpp"
#include "pipeline/texture/fast_sampler.hpp"

#include <array>
#include <optional>

namespace candela::pipeline {

struct ActiveTexture {
    const Texture* texture = nullptr;
    int unit = 0;
    int attr = -1; // first raster attribute of the unit's (s, t, r, q)
    float lod_bias = 0.0f;
    FastSampler sampler; // texturing fast path: prepared per draw (reference when not covered)
};

/// A chain the span chain kernel covers (chain_span_kernel.hpp), stage by stage.
/// dither_threshold(dither, x, y) for rows y = 0..3 and x = 0..67, made once: a span step of
/// up to 64 lanes starting at x reads its thresholds from [y & 3][x & 3] on.
using DitherThresholds = std::array<std::array<float, 68>, 4>;
const DitherThresholds& dither_thresholds(bool dither);

struct SpanChain {
    enum class Fog { None, PerVertex, Linear, Exp, Exp2 };
    bool on = false;
    bool early_depth = false, late_depth = false;
    int units = 0; // texture units sampled (the program's active ones, in order)
    std::array<FastTexEnv::Unit, kMaxTextureUnits>
        env{};              // each one's REPLACE / MODULATE / ADD / DECAL
    bool color_sum = false; // the secondary colour is added after texturing
    Fog fog = Fog::None;
    bool alpha_test = false; // in 8-bit fixed point (alpha_test_fixed)
    bool stencil = false;    // the stencil test with the depth test (when on), 8-bit buffer
    bool store = true;       // false: colour writes are masked off entirely
    bool blend = false;      // blend_fixed<8>, else the colour replaces the pixel
    bool rgb565 = false;     // the target is RGB565 (replace only), dithered when `dither`
    bool dither = false;
    // dither_threshold(dither, x, y) at x = k for row y & 3, k < 68: a step starting at x reads
    // its lanes' thresholds from [y & 3][x & 3] on (the pattern repeats every 4 pixels).
    const DitherThresholds* thresholds = &dither_thresholds(false);
    bool rgba32f = false; // the target is RGBA32F (replace only), clamped when `clamp`
    bool clamp = true;
    std::uint32_t write_mask = ~0u; // RGBA8: the bytes the colour mask writes
    bool count = false;             // ARB_occlusion_query: the surviving lanes are counted
};

inline constexpr int kMaxFragmentStages = 11; // 9 at most with the occlusion count; spare

struct FragmentProgram {
    // Texturing.
    int active_count = 0; // enabled units, in unit order
    // Only the first active_count are made: a draw without texturing builds no sampler.
    std::array<std::optional<ActiveTexture>, kMaxTextureUnits> active{};
    int unit_count = 0; // the environment chain runs over units [0, unit_count)
    std::array<ResolvedTexUnit, kMaxTextureUnits> units{};
    FastTexEnv fast_env; // texturing fast path: the chain specialized (apply_texture_env if not)
    // Fog, alpha test.
    FogState fog;
    AlphaTestState alpha;
    int alpha_bits = 0; // the buffer's alpha bits for the fixed-point comparison, 0: float
    // Stencil and depth.
    StencilState stencil;
    bool stencil_on = false;
    bool depth_on = false;
    CompareFunc depth_func = CompareFunc::Less;
    bool depth_write = true;
    std::uint32_t depth_max = kDepthMax;
    // Blending, logic op, masks, dither, store.
    BlendState blend;
    BlendClamp blend_clamp = BlendClamp::Clamp;
    CodeRgba blend_constant8; // BLEND_COLOR as 8-bit codes (fixed path)
    LogicOp logic_op = LogicOp::Copy;
    ChannelBits channel_bits;
    ColorMask mask;
    bool dither = false;
    bool clamp = true; // fragment colour clamping (always for unorm formats)
    const PixelFormatInfo* format = nullptr;
    // Colour-index mode (fragment_index.cpp).
    int index_bits = 0; // the target's index bits; 0 in RGBA mode
    bool index_logic = false;
    std::uint32_t index_write_mask = ~0u;

    int stage_count = 0;
    std::array<QuadFn, kMaxFragmentStages> stages{};
    // The chain as the span chain kernel runs it (chain_span_kernel.hpp); on: it draws the
    // draw's triangles.
    SpanChain span_chain;
};

struct FragmentOptions {
    bool fixed_point_blend = true; // RGBA8 blending in exact integers when dithering is off
};

/// The program for one draw. `key` is the draw's key (depth fields already reflect whether the
/// target has a depth buffer).
FragmentProgram make_fragment_program(const RenderState& state, const StateKey& key,
                                      const RasterLayout& raster, const Framebuffer& target,
                                      FragmentOptions options);

/// Whether the program is smooth shading and the RGBA8 store alone (no texturing, colour sum,
/// fog, tests, blending, logic op, masking, dithering or counting): each fragment's colour is
/// then clamped and rounded into its pixel, which pixel rectangles do row by row.
bool stores_rgba8_unchanged(const FragmentProgram& p);

/// The quad routine of the general path: runs ctx.program's stages.
void process_chain(FragmentQuad& q, const DrawContext& ctx);

// Shared with the colour-index chain (fragment_index.cpp).
void push_stage(FragmentProgram& p, QuadFn f);
/// The depth test stage alone (early or late), and the stencil test with the depth test.
QuadFn depth_stage_fn(CompareFunc f, bool write);
QuadFn stencil_depth_stage_fn(bool depth);
/// Colour-index mode: the stages of a colour-index draw into `p` (spec order: shade the index,
/// fog with FOG_INDEX, stencil and depth, then dither, logic op, IndexMask and store).
void make_index_stages(FragmentProgram& p, const RenderState& state, const StateKey& key,
                       const Framebuffer& target);

} // namespace candela::pipeline
