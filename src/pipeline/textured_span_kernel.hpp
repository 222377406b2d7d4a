#pragma once
// The textured span kernel: the general path's commonest draw, one 2D texture modulating the
// flat or smooth colour (FastSampler's prepared cases: REPEAT on power-of-two levels or
// CLAMP_TO_EDGE, every filter, all levels) with an optional depth test, stored into RGBA8 without
// fog, tests, blending or masks (FragmentProgram::textured_span says when). It draws a quad row
// (two pixel rows) at a time, a vector of pixels per row per step, so a step holds whole 2x2
// quads and the LOD's derivatives are lane differences, as the reference takes them from its
// quads. Every lane repeats the reference's operations in order (raster.hpp's planes,
// fast_sampler.cpp's levels, wraps and lerps in the same precision, FastTexEnv's product,
// store_rgba8's rounding, the LOD's lod_length and lod_log2 of lod_math.hpp), so images are
// bit-identical (tests/pipeline/textured_span_kernel_test.cpp, every compiled target).

#include "raster.hpp"

namespace candela::pipeline {

/// Draws t inside tile with the textured span kernel; a step that cannot run as one (outside
/// the tile, or coordinates too large for 32-bit texel indices) goes to `reference` on its
/// rectangle.
void raster_triangle_textured(const TriangleSetup& t, const PixelRect& tile, const DrawContext& ctx,
                              FragmentQuad& q, TriangleFn reference);

/// The general path's triangle routine: the textured span kernel when the draw's program is
/// one it covers and no polygon stipple applies, the quad chain otherwise.
void raster_triangle_chain(const TriangleSetup& t, const PixelRect& tile, const DrawContext& ctx,
                           FragmentQuad& q);

} // namespace candela::pipeline
