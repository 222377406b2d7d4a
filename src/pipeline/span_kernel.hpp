#pragma once
// The SIMD span kernel: the fast path's triangles (flat or smooth colour, optional colour sum,
// any depth test, into RGBA8 with 24-bit or no depth; fragment_pipeline.hpp) drawn a row span at
// a time, as many pixels per step as the widest vector the CPU has (Highway's run-time dispatch:
// 16 on AVX-512, 8 on AVX2, 4 on SSE4 and the portable fallback). Spans come exactly from the
// edge functions (triangle_span.hpp), so no edge is tested per pixel. Depth, 1/w, colours and the
// unorm8 rounding repeat the quad reference's IEEE operations in its order (no FMA, no
// approximate reciprocal), so the pixels are bit-identical to raster_triangle<process_quad>;
// tests/pipeline/span_kernel_test.cpp compares the two on random triangles, states and buffers on
// every compiled target.

#include "fragment_pipeline.hpp"
#include "raster.hpp"

namespace candela::pipeline {

struct SpanKernelKey {
    DepthMode depth = DepthMode::Off;
    CompareFunc func = CompareFunc::Always;
    bool color_sum = false;
};

/// Draws t inside tile with the span kernel. Pixels of a row that no full vector step inside the
/// tile can reach (tiles narrower than a vector) go to `reference` on a one-row rectangle.
void raster_triangle_spans(const TriangleSetup& t, const PixelRect& tile, const DrawContext& ctx,
                           FragmentQuad& q, SpanKernelKey key, TriangleFn reference);

/// The fast path's triangle routine for one key: the span kernel, or the quad reference under
/// polygon stipple (a per-pixel pattern) and per-fragment lighting.
template <ShadeModel S, DepthMode D, CompareFunc F, bool Sum>
void raster_triangle_fast(const TriangleSetup& t, const PixelRect& tile, const DrawContext& ctx,
                          FragmentQuad& q) {
    constexpr TriangleFn reference = &raster_triangle<&process_quad<S, D, F, Sum>>;
    if (S == ShadeModel::Phong || ctx.polygon_stipple) return reference(t, tile, ctx, q);
    raster_triangle_spans(t, tile, ctx, q, {D, F, Sum}, reference);
}

} // namespace candela::pipeline
