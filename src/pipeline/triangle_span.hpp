#pragma once
// A triangle's covered pixels on one row, solved exactly from its edge functions: the row's
// pixel centres px satisfy E_k(px) = C_k - D_k * px > 0 for all three edges (setup.hpp), and each
// inequality is a half line of integers found by floor division. The result is the same set of
// pixels the per-pixel test selects (tests/pipeline/span_kernel_test.cpp), so a span rasterizer
// never evaluates an edge per pixel.

#include "setup.hpp"

#include <algorithm>
#include <cstdint>

namespace candela::pipeline {

/// Pixels [x0, x1) of one row; empty when x0 >= x1.
struct PixelSpan {
    int x0 = 0, x1 = 0;
    bool empty() const { return x0 >= x1; }
};

/// The pixels of row y in [x0, x1) whose centres lie inside triangle t (the left-bottom fill
/// convention is in t.bias). The products are those of the per-pixel test, so no overflow can
/// happen that it avoids: setup clamps window coordinates to kCoordLimit.
inline PixelSpan triangle_row_span(const TriangleSetup& t, int y, int x0, int x1) {
    constexpr std::int64_t S = kSubpixel;
    const std::int64_t py = static_cast<std::int64_t>(y) * S + S / 2;
    std::int64_t lo = x0, hi = x1;
    for (int k = 0; k < 3; ++k) {
        // E(px) = dx (py - ay) - dy (px S + S/2 - ax) + bias = c - d px.
        const std::int64_t c = t.dx[k] * (py - t.ay[k]) - t.dy[k] * (S / 2 - t.ax[k]) + t.bias[k];
        const std::int64_t d = t.dy[k] * S;
        if (d == 0) {
            if (c <= 0) return {};
        } else if (d > 0) { // px < c / d, that is px <= floor((c - 1) / d)
            hi = std::min(hi, floor_div(c - 1, d) + 1);
        } else { // px > c / d = -c / |d|, that is px >= ceil((1 - c) / |d|)
            lo = std::max(lo, -floor_div(c - 1, -d));
        }
    }
    if (lo >= hi) return {};
    return {static_cast<int>(lo), static_cast<int>(hi)};
}

} // namespace candela::pipeline
