#include "clipper.hpp"

#include <cmath>
#include <utility>

namespace candela::pipeline {

namespace {

int plane_count(const VertexLayout& L) {
    return kFrustumPlanes + L.user_planes;
}

// Point on the edge from inside vertex `in` (distance di >= 0) to outside `out` (do_ < 0).
void intersect(const ClipVertex& in, float di, const ClipVertex& out, float do_, int slots,
               ClipVertex& dst) {
    const float t = di / (di - do_);
    for (int s = 0; s < slots; ++s) {
        const auto k = static_cast<std::size_t>(s);
        dst[k] = in[k] + t * (out[k] - in[k]);
    }
}

} // namespace

unsigned outcode(const float* v, const VertexLayout& L) {
    unsigned code = 0;
    for (int p = 0; p < plane_count(L); ++p)
        if (!(plane_distance(v, p, L) >= 0.0f)) code |= 1u << p;
    return code;
}

bool finite_vertex(const float* v, int slots) {
    for (int s = 0; s < slots; ++s)
        if (!std::isfinite(v[s])) return false;
    return true;
}

bool clip_coded_triangle(ClipPolygon& poly, unsigned edges, unsigned any, const VertexLayout& L,
                         ClipPolygon& scratch) {
    poly.count = 3;
    for (int i = 0; i < 3; ++i)
        poly.edge[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>((edges >> i) & 1u);
    return !any || clip_polygon(poly, any, L, scratch);
}

bool clip_triangle(ClipPolygon& poly, unsigned edges, const VertexLayout& L, ClipPolygon& scratch) {
    poly.count = 3;
    unsigned all = ~0u, any = 0;
    for (int i = 0; i < 3; ++i) {
        const float* v = poly.v[static_cast<std::size_t>(i)].data();
        if (!finite_vertex(v, L.count)) return false;
        const unsigned code = outcode(v, L);
        all &= code;
        any |= code;
        poly.edge[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>((edges >> i) & 1u);
    }
    if (all) return false; // entirely outside one plane
    return !any || clip_polygon(poly, any, L, scratch);
}

bool clip_polygon(ClipPolygon& poly, unsigned planes, const VertexLayout& L, ClipPolygon& scratch) {
    ClipPolygon* src = &poly;
    ClipPolygon* dst = &scratch;
    const int slots = L.count;
    for (int p = 0; p < plane_count(L); ++p) {
        if (!(planes & (1u << p))) continue;
        dst->count = 0;
        const int n = src->count;
        for (int i = 0; i < n; ++i) {
            const ClipVertex& a = src->v[static_cast<std::size_t>(i)];
            const ClipVertex& b = src->v[static_cast<std::size_t>((i + 1) % n)];
            const std::uint8_t flag = src->edge[static_cast<std::size_t>(i)];
            const float da = plane_distance(a.data(), p, L);
            const float db = plane_distance(b.data(), p, L);
            const bool ain = da >= 0.0f, bin = db >= 0.0f;
            auto emit = [&](std::uint8_t f) -> ClipVertex& {
                const auto k = static_cast<std::size_t>(dst->count++);
                dst->edge[k] = f;
                return dst->v[k];
            };
            if (ain) {
                emit(flag) = a;
                if (!bin) intersect(a, da, b, db, slots, emit(0));
            } else if (bin) {
                intersect(b, db, a, da, slots, emit(flag));
            }
            if (dst->count > kMaxClipPolygon - 2) break; // cannot happen for convex input
        }
        std::swap(src, dst);
        if (src->count < 3) return false;
    }
    if (src != &poly) poly = *src;
    return true;
}

bool clip_line(ClipVertex& a, ClipVertex& b, unsigned planes, const VertexLayout& L) {
    const int slots = L.count;
    for (int p = 0; p < plane_count(L); ++p) {
        if (!(planes & (1u << p))) continue;
        const float da = plane_distance(a.data(), p, L);
        const float db = plane_distance(b.data(), p, L);
        const bool ain = da >= 0.0f, bin = db >= 0.0f;
        if (!ain && !bin) return false;
        if (ain && !bin) {
            intersect(a, da, b, db, slots, b);
        } else if (!ain && bin) {
            intersect(b, db, a, da, slots, a);
        }
    }
    return true;
}

} // namespace candela::pipeline
