// Line rasterization (spec 3.4). The covered pixels come from line_quad (llvmpipe's rectangle
// with the diamond-exit end rule): in each major-axis column between the ends, the few pixels
// around the line's minor coordinate at the column centre that the rectangle covers. The
// attributes are interpolated along the major axis.
#include "raster.hpp"

#include <cstdlib>

namespace candela::pipeline {

void raster_line(const LineSetup& ls, const PixelRect& tile, const DrawContext& ctx,
                 FragmentQuad& q) {
    if (ctx.line_smooth) return raster_line_smooth(ls, tile, ctx, q);
    const PixelRect r = clip_rect(ls.box, tile);
    if (r.empty()) return;
    const LineStippleState* stipple = ctx.line_stipple;
    const bool forward = (ls.x_major ? ls.x1 - ls.x0 : ls.y1 - ls.y0) > 0;
    constexpr std::int64_t S = kSubpixel;
    // Major axis a, minor axis b.
    const std::int64_t a0 = ls.x_major ? ls.x0 : ls.y0, a1 = ls.x_major ? ls.x1 : ls.y1;
    const std::int64_t b0 = ls.x_major ? ls.y0 : ls.x0, b1 = ls.x_major ? ls.y1 : ls.x1;
    const int ra0 = ls.x_major ? r.x0 : r.y0, ra1 = ls.x_major ? r.x1 : r.y1;
    const int rb0 = ls.x_major ? r.y0 : r.x0, rb1 = ls.x_major ? r.y1 : r.x1;
    const std::int64_t den = a1 - a0; // non-zero: the major extent
    const std::int64_t first = std::max<std::int64_t>(ls.first, ra0);
    const std::int64_t last = std::min<std::int64_t>(ls.last, ra1 - 1);
    const RasterLayout& lay = ctx.raster;
    const int interp = lay.interp, total = lay.total();
    q.front_facing = ls.front_facing;
    const std::int64_t w = ls.width;
    for (std::int64_t i = first; i <= last; ++i) {
        // Stipple (3.4.2): the counter advances once per column from the start point; every
        // fragment of a wide line's column shares its bit.
        if (stipple && !line_stipple_passes(*stipple, ls.stipple_start +
                                                          (forward ? i - ls.first : ls.last - i)))
            continue;
        const std::int64_t c = i * S + S / 2;
        const std::int64_t num = c - a0;
        // Minor coordinate at the centre, offset by -(w-1)/2; the covered rows (columns) lie
        // within one pixel of [base, base + w).
        const std::int64_t n = b0 * den + num * (b1 - b0) - (w - 1) * (S / 2) * den;
        const std::int64_t base = floor_div(n, S * den);
        const float t = std::clamp(
            static_cast<float>(static_cast<double>(num) / static_cast<double>(den)), 0.0f, 1.0f);
        const double z = ls.z0 + (ls.z1 - ls.z0) * static_cast<double>(t);
        const float rw = 1.0f / ((1.0f - t) * ls.w0 + t * ls.w1);
        for (std::int64_t j = std::max<std::int64_t>(base - 1, rb0);
             j < std::min<std::int64_t>(base + w + 1, rb1); ++j) {
            const int px = static_cast<int>(ls.x_major ? i : j);
            const int py = static_cast<int>(ls.x_major ? j : i);
            if (!ls.quad.covers_between_ends(px, py)) continue;
            const int lane = (px & 1) | (py & 1) << 1;
            q.x = px & ~1;
            q.y = py & ~1;
            q.mask = 1u << lane;
            q.z[lane] = z;
            for (int k = 0; k < interp; ++k)
                q.attr[k][lane] = ((1.0f - t) * ls.a0[k] + t * ls.a1[k]) * rw;
            for (int k = interp; k < total; ++k) q.attr[k][lane] = ls.flat[k];
            // The other lanes hold the line's attributes at their own major-axis position (the
            // same along the minor axis), so texturing takes its derivatives along the line.
            for (int o = 0; o < 4; ++o) {
                if (o == lane) continue;
                const std::int64_t major = ls.x_major ? q.x + (o & 1) : q.y + (o >> 1);
                const float to = static_cast<float>(static_cast<double>(major * S + S / 2 - a0) /
                                                    static_cast<double>(den));
                const float rwo = 1.0f / ((1.0f - to) * ls.w0 + to * ls.w1);
                for (int k = 0; k < interp; ++k)
                    q.attr[k][o] = ((1.0f - to) * ls.a0[k] + to * ls.a1[k]) * rwo;
                for (int k = interp; k < total; ++k) q.attr[k][o] = ls.flat[k];
            }
            ctx.process(q, ctx);
        }
    }
}

} // namespace candela::pipeline
