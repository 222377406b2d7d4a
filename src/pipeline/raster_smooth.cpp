// Antialiased points and lines (spec 3.3.2, 3.4.3): every pixel the disc or the line's rectangle
// touches becomes a fragment whose coverage, the area of the pixel inside the shape, multiplies
// alpha after fog (fragment_program.cpp, coverage_stage). A line's area is exact (the rectangle
// clipped to the pixel square); a disc's is estimated from 16 x 16 stratified samples.
// docs/rasterization.md compares the result with Mesa's llvmpipe.
#include "raster.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace candela::pipeline {

namespace {

constexpr int kGrid = 16; // disc samples per axis

// The samples' offsets inside a pixel: (k + 1/2) / kGrid.
constexpr double sample_offset(int k) {
    return (k + 0.5) / kGrid;
}

} // namespace

float disc_coverage(int px, int py, double cx, double cy, double r) {
    const double r2 = r * r;
    int inside = 0;
    for (int j = 0; j < kGrid; ++j) {
        const double dy = py + sample_offset(j) - cy;
        for (int i = 0; i < kGrid; ++i) {
            const double dx = px + sample_offset(i) - cx;
            inside += dx * dx + dy * dy <= r2;
        }
    }
    return static_cast<float>(inside) / (kGrid * kGrid);
}

float segment_coverage(int px, int py, double x0, double y0, double x1, double y1, double hw) {
    const double ex = x1 - x0, ey = y1 - y0;
    const double len = std::sqrt(ex * ex + ey * ey);
    if (!(len > 0) || !(hw > 0)) return 0.0f;
    const double nx = -ey / len * hw, ny = ex / len * hw; // half-width normal
    // The rectangle, counter-clockwise or clockwise (the area's sign is dropped at the end),
    // clipped against the pixel square's four sides (Sutherland-Hodgman), then its area.
    std::array<double, 2> poly[12] = {
        {x0 + nx, y0 + ny}, {x1 + nx, y1 + ny}, {x1 - nx, y1 - ny}, {x0 - nx, y0 - ny}};
    int n = 4;
    const double lo[2] = {static_cast<double>(px), static_cast<double>(py)};
    for (int side = 0; side < 4 && n > 0; ++side) {
        const int axis = side & 1;
        const bool upper = side >= 2;
        const double bound = lo[axis] + (upper ? 1.0 : 0.0);
        auto inside = [&](const std::array<double, 2>& p) {
            return upper ? p[axis] <= bound : p[axis] >= bound;
        };
        std::array<double, 2> out[12];
        int m = 0;
        for (int i = 0; i < n; ++i) {
            const auto& a = poly[i];
            const auto& b = poly[(i + 1) % n];
            const bool ia = inside(a), ib = inside(b);
            if (ia) out[m++] = a;
            if (ia != ib) {
                const double t = (bound - a[axis]) / (b[axis] - a[axis]);
                out[m++] = {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])};
            }
        }
        n = m;
        for (int i = 0; i < n; ++i) poly[i] = out[i];
    }
    double area = 0;
    for (int i = 0; i < n; ++i) {
        const auto& a = poly[i];
        const auto& b = poly[(i + 1) % n];
        area += a[0] * b[1] - b[0] * a[1];
    }
    return static_cast<float>(std::min(1.0, std::fabs(area) * 0.5));
}

void raster_point_smooth(const PointSetup& p, const PixelRect& tile, const DrawContext& ctx,
                         FragmentQuad& q) {
    const PixelRect r = clip_rect(p.box, tile);
    if (r.empty()) return;
    const int total = ctx.raster.total();
    const double radius = p.size * 0.5;
    q.front_facing = p.front_facing;
    q.has_coverage = true;
    for (int y = r.y0 & ~1; y < r.y1; y += 2)
        for (int x = r.x0 & ~1; x < r.x1; x += 2) {
            unsigned mask = 0;
            for (int l = 0; l < 4; ++l) {
                const int px = x + (l & 1), py = y + (l >> 1);
                q.coverage[l] = 0.0f;
                if (px < r.x0 || px >= r.x1 || py < r.y0 || py >= r.y1) continue;
                q.coverage[l] = disc_coverage(px, py, p.cx, p.cy, radius);
                if (q.coverage[l] > 0.0f) mask |= 1u << l;
            }
            if (!mask) continue;
            q.x = x;
            q.y = y;
            q.mask = mask;
            for (int l = 0; l < 4; ++l) {
                q.z[l] = p.z;
                for (int k = 0; k < total; ++k) q.attr[k][l] = p.attr[k];
            }
            ctx.process(q, ctx);
        }
    q.has_coverage = false;
}

void raster_line_smooth(const LineSetup& ls, const PixelRect& tile, const DrawContext& ctx,
                        FragmentQuad& q) {
    const PixelRect r = clip_rect(ls.box, tile);
    if (r.empty()) return;
    constexpr double S = static_cast<double>(kSubpixel);
    const double x0 = static_cast<double>(ls.x0) / S, y0 = static_cast<double>(ls.y0) / S;
    const double x1 = static_cast<double>(ls.x1) / S, y1 = static_cast<double>(ls.y1) / S;
    const double ex = x1 - x0, ey = y1 - y0, len2 = ex * ex + ey * ey;
    const double hw = ls.smooth_width * 0.5;
    const double reach = hw + 0.75; // a pixel whose centre is farther cannot touch the rectangle
    const LineStippleState* stipple = ctx.line_stipple;
    const bool forward = (ls.x_major ? ex : ey) > 0;
    const RasterLayout& lay = ctx.raster;
    const int interp = lay.interp, total = lay.total();
    q.front_facing = ls.front_facing;
    q.has_coverage = true;
    for (int k = interp; k < total; ++k)
        for (int l = 0; l < 4; ++l) q.attr[k][l] = ls.flat[k];
    const double len = std::sqrt(len2);
    for (int y = r.y0 & ~1; y < r.y1; y += 2)
        for (int x = r.x0 & ~1; x < r.x1; x += 2) {
            unsigned mask = 0;
            float t[4];
            for (int l = 0; l < 4; ++l) {
                const int px = x + (l & 1), py = y + (l >> 1);
                const double cx = px + 0.5 - x0, cy = py + 0.5 - y0;
                t[l] = static_cast<float>(std::clamp((cx * ex + cy * ey) / len2, 0.0, 1.0));
                q.coverage[l] = 0.0f;
                if (px < r.x0 || px >= r.x1 || py < r.y0 || py >= r.y1) continue;
                if (std::fabs(cy * ex - cx * ey) / len > reach) continue;
                if (stipple) {
                    const std::int64_t i = ls.x_major ? px : py;
                    const std::int64_t s =
                        std::max<std::int64_t>(0, forward ? i - ls.first : ls.last - i);
                    if (!line_stipple_passes(*stipple, ls.stipple_start + s)) continue;
                }
                q.coverage[l] = segment_coverage(px, py, x0, y0, x1, y1, hw);
                if (q.coverage[l] > 0.0f) mask |= 1u << l;
            }
            if (!mask) continue;
            q.x = x;
            q.y = y;
            q.mask = mask;
            for (int l = 0; l < 4; ++l) {
                q.z[l] = ls.z0 + (ls.z1 - ls.z0) * static_cast<double>(t[l]);
                const float rw = 1.0f / ((1.0f - t[l]) * ls.w0 + t[l] * ls.w1);
                for (int k = 0; k < interp; ++k)
                    q.attr[k][l] = ((1.0f - t[l]) * ls.a0[k] + t[l] * ls.a1[k]) * rw;
            }
            ctx.process(q, ctx);
        }
    q.has_coverage = false;
}

} // namespace candela::pipeline
