// Pixel rectangles (pixel_rect.hpp): window fragments of glBitmap / glDrawPixels /
// glCopyPixels through the general fragment chain (fragment_program.hpp), in 2x2 quads whose
// lanes all carry the rectangle's constant attributes (so texture derivatives are zero: the
// magnification filter, as for any constant coordinate). When the chain would only clamp and
// round into RGBA8 (stores_rgba8_unchanged), the colours are stored row by row instead.
#include "pixel_rect.hpp"

#include "candela/dither.hpp"
#include "candela/pipeline.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>

namespace candela::pipeline {

namespace {

constexpr int kBandRows = 32; // rows per job (even, so quads never straddle two jobs)

PixelRect drawable_bounds(const RenderState& state, const Framebuffer& target) {
    PixelRect b{0, 0, target.width(), target.height()};
    if (state.scissor.enabled) {
        const ViewportRect& s = state.scissor.rect;
        b.x0 = std::max(b.x0, s.x), b.y0 = std::max(b.y0, s.y);
        b.x1 = std::min(b.x1, s.x + s.width), b.y1 = std::min(b.y1, s.y + s.height);
    }
    return b;
}

// Code k of an RGBA8 rectangle as the float nearest k / 255, as unpacking computes it.
constexpr std::array<float, 256> kUnorm8Floats = [] {
    std::array<float, 256> t{};
    for (int k = 0; k < 256; ++k) t[static_cast<std::size_t>(k)] = static_cast<float>(k / 255.0);
    return t;
}();

Rgba rgba8_color(const PixelRectangle& rect, std::size_t i, std::size_t j) {
    const std::uint8_t* p =
        rect.rgba8 + static_cast<std::ptrdiff_t>(j) * rect.rgba8_row_bytes + 4 * i;
    return {kUnorm8Floats[p[0]], kUnorm8Floats[p[1]], kUnorm8Floats[p[2]], kUnorm8Floats[p[3]]};
}

// Whether the columns' source groups are consecutive (zoom 1): rows then copy in one go.
bool consecutive(const std::vector<int>& source) {
    for (std::size_t k = 0; k < source.size(); ++k)
        if (source[k] != source[0] + static_cast<int>(k)) return false;
    return !source.empty() && source[0] >= 0;
}

/// The first pixel whose centre is at or right of `edge`: ceil(edge - 0.5), kept in int range.
int first_pixel_at(double edge) {
    const double c = std::ceil(edge - 0.5);
    return static_cast<int>(std::clamp(c, -1073741824.0, 1073741824.0));
}

} // namespace

ZoomAxis zoom_axis(double origin, float zoom, int count, int lo, int hi) {
    ZoomAxis axis;
    if (hi <= lo || count <= 0 || !std::isfinite(origin) || !std::isfinite(zoom) || zoom == 0.0f)
        return axis;
    const double z = zoom;
    const double a = origin, b = origin + z * count;
    const int p0 = std::max(lo, first_pixel_at(std::min(a, b)));
    const int p1 = std::min(hi, first_pixel_at(std::max(a, b)));
    if (p1 <= p0) return axis;
    axis.first = p0;
    axis.source.assign(static_cast<std::size_t>(p1 - p0), -1);
    // Each group's pixels, from its own interval (so neighbouring groups never overlap).
    for (int i = 0; i < count; ++i) {
        const double e0 = origin + z * i, e1 = origin + z * (i + 1);
        const int c0 = std::max(p0, first_pixel_at(std::min(e0, e1)));
        const int c1 = std::min(p1, first_pixel_at(std::max(e0, e1)));
        for (int c = c0; c < c1; ++c) axis.source[static_cast<std::size_t>(c - p0)] = i;
    }
    return axis;
}

std::uint64_t draw_pixel_rectangle(ThreadPool& pool, const FragmentOptions& options,
                                   const RenderState& state, const PixelRectangle& rect,
                                   Framebuffer& target) {
    if (rect.width < 0 || rect.height < 0)
        throw DrawError("draw_pixels: negative size " + std::to_string(rect.width) + "x" +
                        std::to_string(rect.height));
    const PixelRect bounds = drawable_bounds(state, target);
    const ZoomAxis cols = zoom_axis(rect.x, rect.zoom_x, rect.width, bounds.x0, bounds.x1);
    const ZoomAxis rows = zoom_axis(rect.y, rect.zoom_y, rect.height, bounds.y0, bounds.y1);
    if (cols.source.empty() || rows.source.empty()) return 0;

    // The key of a pixel rectangle: attributes instead of shading (Phong has nothing to light),
    // the fog coordinate per fragment, no depth test without a depth buffer (4.1.6).
    StateKey key = state.key();
    key.shade = static_cast<std::uint64_t>(ShadeModel::Smooth);
    key.fog_per_vertex = 0;
    if (!target.has_depth()) key.depth_test = 0, key.depth_func = 0, key.depth_write = 0;

    RasterLayout raster;
    int next = 0;
    raster.primary = next, next += 4;
    if (key.index_mode) raster.index = next++; // the index chain reads it (fragment_index.cpp)
    if (key.color_sum) raster.secondary = next, next += 4;
    raster.fog = next++;
    for (std::size_t u = 0; u < kMaxTextureUnits; ++u) {
        if (!state.samples_texture(u)) continue;
        if (next + 4 > kMaxRasterAttrs)
            throw DrawError("draw_pixels: too many textured units with colour sum and fog");
        raster.tex[u] = next, next += 4;
    }
    raster.interp = next;
    const FragmentProgram program = make_fragment_program(state, key, raster, target, options);

    DrawContext ctx;
    ctx.target = &target;
    ctx.bounds = bounds;
    ctx.raster = raster;
    ctx.color_sum = key.color_sum;
    ctx.process = &process_chain;
    ctx.program = &program;

    const int x0 = cols.first, x1 = cols.first + static_cast<int>(cols.source.size());
    const int y0 = rows.first, y1 = rows.first + static_cast<int>(rows.source.size());
    const auto w = static_cast<std::size_t>(rect.width);
    const bool copies_rows = consecutive(cols.source);
    if (rect.rgba8 && !rect.coverage && !rect.indices && stores_rgba8_unchanged(program)) {
        // Byte for byte: the chain's clamp and round give every code back unchanged.
        const auto n = static_cast<std::size_t>(y1 - y0);
        const std::size_t count = cols.source.size();
        pool.run((n + kBandRows - 1) / kBandRows, [&](std::size_t band, int) {
            const std::size_t r0 = band * kBandRows, r1 = std::min(n, r0 + kBandRows);
            for (std::size_t r = r0; r < r1; ++r) {
                const int j = rows.source[r];
                if (j < 0) continue;
                auto* dst = reinterpret_cast<std::uint8_t*>(
                    target.color_row(y0 + static_cast<int>(r)) + x0);
                const std::uint8_t* src = rect.rgba8 + j * rect.rgba8_row_bytes;
                if (copies_rows) {
                    std::memcpy(dst, src + 4 * static_cast<std::size_t>(cols.source[0]), 4 * count);
                    continue;
                }
                for (std::size_t k = 0; k < count; ++k)
                    if (const int i = cols.source[k]; i >= 0)
                        std::memcpy(dst + 4 * k, src + 4 * static_cast<std::size_t>(i), 4);
            }
        });
        return 0;
    }
    if (rect.colors && !rect.indices && stores_rgba8_unchanged(program)) {
        // What the chain would do, a row at a time: clamp, round (store_rgba8's rule), store.
        const auto n = static_cast<std::size_t>(y1 - y0);
        pool.run((n + kBandRows - 1) / kBandRows, [&](std::size_t band, int) {
            const std::size_t r0 = band * kBandRows, r1 = std::min(n, r0 + kBandRows);
            for (std::size_t r = r0; r < r1; ++r) {
                const int j = rows.source[r];
                if (j < 0) continue;
                const int py = y0 + static_cast<int>(r);
                Rgba8* row = target.color_row(py);
                for (std::size_t k = 0; k < cols.source.size(); ++k) {
                    const int i = cols.source[k];
                    if (i < 0) continue;
                    const std::size_t g =
                        static_cast<std::size_t>(j) * w + static_cast<std::size_t>(i);
                    if (rect.coverage && !rect.coverage[g]) continue;
                    const int px = x0 + static_cast<int>(k);
                    const Rgba c = clamp01(rect.colors[g]);
                    const float t = dither_threshold(false, px, py);
                    row[px] = {static_cast<std::uint8_t>(quantize_unorm(c.r, 8, t)),
                               static_cast<std::uint8_t>(quantize_unorm(c.g, 8, t)),
                               static_cast<std::uint8_t>(quantize_unorm(c.b, 8, t)),
                               static_cast<std::uint8_t>(quantize_unorm(c.a, 8, t))};
                }
            }
        });
        return 0;
    }
    const int band0 = y0 & ~1;
    const auto bands = static_cast<std::size_t>((y1 - band0 + kBandRows - 1) / kBandRows);

    std::vector<std::uint64_t> band_samples(bands, 0); // ARB_occlusion_query, summed below
    pool.run(bands, [&](std::size_t band, int) {
        FragmentQuad q;
        q.front_facing = true;
        for (int l = 0; l < 4; ++l) {
            if (raster.secondary >= 0) {
                q.attr[raster.secondary][l] = rect.secondary.r;
                q.attr[raster.secondary + 1][l] = rect.secondary.g;
                q.attr[raster.secondary + 2][l] = rect.secondary.b;
                q.attr[raster.secondary + 3][l] = rect.secondary.a;
            }
            q.attr[raster.fog][l] = rect.fog_coord;
            for (std::size_t u = 0; u < kMaxTextureUnits; ++u) {
                if (raster.tex[u] < 0) continue;
                const Vec4& t = rect.tex_coord[u];
                q.attr[raster.tex[u]][l] = t.x, q.attr[raster.tex[u] + 1][l] = t.y;
                q.attr[raster.tex[u] + 2][l] = t.z, q.attr[raster.tex[u] + 3][l] = t.w;
            }
        }
        const int by0 = band0 + static_cast<int>(band) * kBandRows;
        const int by1 = std::min(y1, by0 + kBandRows);
        for (int qy = by0; qy < by1; qy += 2) {
            for (int qx = x0 & ~1; qx < x1; qx += 2) {
                q.x = qx, q.y = qy;
                q.mask = 0;
                for (int l = 0; l < 4; ++l) {
                    const int px = qx + (l & 1), py = qy + (l >> 1);
                    Rgba c = rect.color;
                    float index = rect.index;
                    double z = rect.z;
                    if (px >= x0 && px < x1 && py >= y0 && py < y1) {
                        const int i = cols.source[static_cast<std::size_t>(px - x0)];
                        const int j = rows.source[static_cast<std::size_t>(py - y0)];
                        if (i >= 0 && j >= 0) {
                            const std::size_t g =
                                static_cast<std::size_t>(j) * w + static_cast<std::size_t>(i);
                            if (!rect.coverage || rect.coverage[g]) q.mask |= 1u << l;
                            if (rect.colors) c = rect.colors[g];
                            if (rect.rgba8)
                                c = rgba8_color(rect, static_cast<std::size_t>(i),
                                                static_cast<std::size_t>(j));
                            if (rect.indices) index = rect.indices[g];
                            if (rect.depths) z = rect.depths[g];
                        }
                    }
                    q.z[l] = z;
                    q.attr[raster.primary][l] = c.r, q.attr[raster.primary + 1][l] = c.g;
                    q.attr[raster.primary + 2][l] = c.b, q.attr[raster.primary + 3][l] = c.a;
                    if (raster.index >= 0) q.attr[raster.index][l] = index;
                }
                if (q.mask) process_chain(q, ctx);
            }
        }
        band_samples[band] = q.samples_passed;
    });
    std::uint64_t samples = 0;
    for (const std::uint64_t n : band_samples) samples += n;
    return samples;
}

void draw_stencil_rectangle(ThreadPool& pool, const RenderState& state,
                            const StencilRectangle& rect, Framebuffer& target) {
    if (rect.width < 0 || rect.height < 0) throw DrawError("draw_stencil_pixels: negative size");
    if (!target.has_stencil() || !rect.values) return;
    const PixelRect bounds = drawable_bounds(state, target);
    const ZoomAxis cols = zoom_axis(rect.x, rect.zoom_x, rect.width, bounds.x0, bounds.x1);
    const ZoomAxis rows = zoom_axis(rect.y, rect.zoom_y, rect.height, bounds.y0, bounds.y1);
    if (cols.source.empty() || rows.source.empty()) return;
    const std::uint32_t mask = state.fragment.stencil.front.write_mask & 0xFFu;
    const auto w = static_cast<std::size_t>(rect.width);
    const std::size_t n = rows.source.size();
    const std::size_t bands = (n + kBandRows - 1) / kBandRows;
    pool.run(bands, [&](std::size_t band, int) {
        const std::size_t r0 = band * kBandRows, r1 = std::min(n, r0 + kBandRows);
        for (std::size_t r = r0; r < r1; ++r) {
            const int j = rows.source[r];
            if (j < 0) continue;
            std::uint8_t* row = target.stencil_row(rows.first + static_cast<int>(r));
            for (std::size_t k = 0; k < cols.source.size(); ++k) {
                const int i = cols.source[k];
                if (i < 0) continue;
                const std::uint32_t v =
                    rect.values[static_cast<std::size_t>(j) * w + static_cast<std::size_t>(i)];
                std::uint8_t& s = row[static_cast<std::size_t>(cols.first) + k];
                s = static_cast<std::uint8_t>((s & ~mask) | (v & mask));
            }
        }
    });
}

} // namespace candela::pipeline
