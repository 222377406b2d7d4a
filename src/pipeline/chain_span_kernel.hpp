#pragma once
// The span chain kernel: the general path's common chains in SIMD. It covers every chain of the
// form (FragmentProgram::span_chain says when)
//   [early depth] -> flat or smooth shading [+ secondary colour] -> [2D textures on any units,
//   each through a REPLACE / MODULATE / ADD / DECAL environment] -> [colour sum] -> [fog] -> [alpha
//   test]
//   -> [stencil test with the depth test, 8-bit stencil, or late depth] -> the store (RGBA8
//   replacing or blending in exact 8-bit arithmetic, RGB565 replacing with or without the
//   ordered dither, RGBA32F replacing, or none with every colour masked off),
// each texture one FastSampler prepares (REPEAT on power-of-two levels or CLAMP_TO_EDGE, every
// filter, all levels). It draws a quad row (two pixel rows) at a time, a vector of pixels per
// row per step, so a step holds whole 2x2 quads and the LOD's derivatives are lane differences,
// as the reference takes them from its quads. Every lane repeats the reference's operations in
// order (raster.hpp's planes, fast_sampler.cpp's levels, wraps and lerps, FastTexEnv, fog_factor
// and apply_fog, alpha_test_fixed, blend_fixed<8>, store_rgba8's rounding, the LOD's lod_length
// and lod_log2 of lod_math.hpp; EXP and EXP2 fog call std::exp per lane as the reference does),
// so images are bit-identical (tests/pipeline/chain_span_kernel_test.cpp, every compiled target).

#include "raster.hpp"

namespace candela::pipeline {

/// Draws t inside tile with the span chain kernel; a step that cannot run as one (outside the
/// tile, or texture coordinates too large for 32-bit texel indices) goes to `reference` on its
/// rectangle.
void raster_triangle_span_chain(const TriangleSetup& t, const PixelRect& tile,
                                const DrawContext& ctx, FragmentQuad& q, TriangleFn reference);

/// The general path's triangle routine: the span chain kernel when the draw's program is one it
/// covers and no polygon stipple applies, the quad chain otherwise.
void raster_triangle_chain(const TriangleSetup& t, const PixelRect& tile, const DrawContext& ctx,
                           FragmentQuad& q);

} // namespace candela::pipeline
