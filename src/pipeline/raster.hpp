#pragma once
// Rasterizers: each draws one set-up primitive restricted to one tile (a PixelRect), calling the
// key's quad pipeline. Triangles sample pixel centres against fixed-point edge functions with the
// left-bottom fill convention; lines follow GL's x-major / y-major column rule (half-open: the last
// pixel is not drawn); points are squares of rounded size. Every attribute is perspective-correct.

#include "fragment.hpp"
#include "setup.hpp"

#include <algorithm>

namespace candela::pipeline {

using TriangleFn = void (*)(const TriangleSetup&, const PixelRect&, const DrawContext&,
                            FragmentQuad&);
using LineFn = void (*)(const LineSetup&, const PixelRect&, const DrawContext&, FragmentQuad&);
using PointFn = void (*)(const PointSetup&, const PixelRect&, const DrawContext&, FragmentQuad&);

void raster_line(const LineSetup& l, const PixelRect& tile, const DrawContext& ctx,
                 FragmentQuad& q);
void raster_point(const PointSetup& p, const PixelRect& tile, const DrawContext& ctx,
                  FragmentQuad& q);
// Antialiased forms (raster_smooth.cpp), chosen by raster_line / raster_point when the draw's
// LINE_SMOOTH / POINT_SMOOTH is on: every pixel the shape touches, its coverage in q.coverage.
void raster_line_smooth(const LineSetup& l, const PixelRect& tile, const DrawContext& ctx,
                        FragmentQuad& q);
void raster_point_smooth(const PointSetup& p, const PixelRect& tile, const DrawContext& ctx,
                         FragmentQuad& q);
/// The fraction of pixel (px, py) inside the disc of radius r centred at (cx, cy), from 16 x 16
/// stratified samples (spec 3.3.2: the area of the intersection).
float disc_coverage(int px, int py, double cx, double cy, double r);
/// The fraction of pixel (px, py) inside the rectangle of half width hw around the segment
/// (x0, y0) - (x1, y1), without end caps (spec 3.4.3): exact (polygon clipping).
float segment_coverage(int px, int py, double x0, double y0, double x1, double y1, double hw);
/// Line stipple (spec 3.4.2): whether fragment number s of a line is drawn.
inline bool line_stipple_passes(const LineStippleState& st, std::int64_t s) {
    return (st.pattern >> ((s / st.factor) & 15)) & 1u;
}
/// The polygon stipple's mask for the quad whose lower-left pixel is (x, y) (bit l: lane l).
inline unsigned polygon_stipple_mask(const PolygonStippleState& st, int x, int y) {
    unsigned m = 0;
    for (int l = 0; l < 4; ++l)
        m |= static_cast<unsigned>(st.passes(x + (l & 1), y + (l >> 1))) << l;
    return m;
}

inline PixelRect clip_rect(const PixelRect& a, const PixelRect& b) {
    return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

template <QuadFn Process>
void raster_triangle(const TriangleSetup& t, const PixelRect& tile, const DrawContext& ctx,
                     FragmentQuad& q) {
    const PixelRect r = clip_rect(t.box, tile);
    if (r.empty()) return;
    const RasterLayout& lay = ctx.raster;
    const int interp = lay.interp, total = lay.total();
    q.front_facing = t.front_facing;
    for (int k = interp; k < total; ++k)
        for (int l = 0; l < 4; ++l) q.attr[k][l] = t.flat[k];

    constexpr std::int64_t S = kSubpixel;
    for (int y = r.y0 & ~1; y < r.y1; y += 2) {
        // Edge values at the centre of the row's first quad's lower-left pixel, then stepped.
        const std::int64_t py = static_cast<std::int64_t>(y) * S + S / 2;
        const int xs = r.x0 & ~1;
        const std::int64_t px = static_cast<std::int64_t>(xs) * S + S / 2;
        std::int64_t e[3];
        for (int k = 0; k < 3; ++k)
            e[k] = t.dx[k] * (py - t.ay[k]) - t.dy[k] * (px - t.ax[k]) + t.bias[k];
        unsigned row_mask = 0xF;
        if (y < r.y0) row_mask &= ~3u;
        if (y + 1 >= r.y1) row_mask &= ~12u;
        for (int x = xs; x < r.x1; x += 2) {
            unsigned mask = 0;
            for (int l = 0; l < 4; ++l) {
                const std::int64_t ox = l & 1, oy = l >> 1;
                bool in = true;
                for (int k = 0; k < 3; ++k) in &= e[k] + t.dx[k] * oy * S - t.dy[k] * ox * S > 0;
                mask |= static_cast<unsigned>(in) << l;
            }
            for (int k = 0; k < 3; ++k) e[k] -= t.dy[k] * 2 * S;
            mask &= row_mask;
            if (x < r.x0) mask &= ~5u;
            if (x + 1 >= r.x1) mask &= ~10u;
            if (ctx.polygon_stipple) mask &= polygon_stipple_mask(*ctx.polygon_stipple, x, y);
            if (!mask) continue;
            q.x = x;
            q.y = y;
            q.mask = mask;
            float gx[4], gy[4], rw[4];
            for (int l = 0; l < 4; ++l) {
                const double fx = x + (l & 1) + 0.5 - t.ox, fy = y + (l >> 1) + 0.5 - t.oy;
                q.z[l] = t.z0 + t.dzdx * fx + t.dzdy * fy;
                gx[l] = static_cast<float>(fx);
                gy[l] = static_cast<float>(fy);
                rw[l] = 1.0f / (t.w0 + t.dwdx * gx[l] + t.dwdy * gy[l]);
            }
            for (int k = 0; k < interp; ++k) // lanes innermost: one SIMD operation per attribute
                for (int l = 0; l < 4; ++l)
                    q.attr[k][l] =
                        (t.plane[k][0] + t.plane[k][1] * gx[l] + t.plane[k][2] * gy[l]) * rw[l];
            Process(q, ctx);
        }
    }
}

} // namespace candela::pipeline
