#pragma once
// Primitive assembly (spec 2.6.1, provoking vertex per GL 2.1 Table 2.12 and EXT_provoking_vertex):
// decomposes the ten primitive types into points, line segments and triangles, each with its
// provoking vertex, and for triangles the edge flags of their three edges (bit 0: v0->v1, bit 1:
// v1->v2, bit 2: v2->v0) so that polygon mode LINE and POINT draw the original polygon outline:
// quads cut along one diagonal (QuadCut) with it hidden, polygons as a fan from v0.
// Vertex numbers passed to the sink are array indices (after the optional index list).
// Two more bits tell polygon mode LINE how the outline's edges continue the line stipple
// (3.5.2: a polygon's boundary edges are connected segments; Mesa is the oracle for the order).

#include "candela/render_state.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace candela::pipeline {

/// The triangle is not the first of its polygon (second half of a quad, later fan triangles of
/// GL_POLYGON): its edges continue the previous triangle's stipple run instead of restarting it.
inline constexpr unsigned kEdgeContinuesRun = 8u;
/// Draw the edges in the order v0->v1, v1->v2, v2->v0 (GL_POLYGON's fan, so the outline runs
/// from v0 around the polygon); otherwise v2->v0 first, then v0->v1, v1->v2, as Mesa's draw
/// module does for the other primitives.
inline constexpr unsigned kEdgesInPolygonOrder = 16u;

/// Which diagonal GL_QUADS are cut along: the implementation's choice, made as Mesa 22's
/// llvmpipe makes it (measured; docs/rasterization.md, "Quads"). Its draw module cuts
/// (v0,v1,v3), (v1,v2,v3) in both conventions; its direct path, which some draws take
/// (quad_cut.hpp says which), cuts (v0,v1,v2), (v0,v2,v3) under the last-vertex convention and
/// as the draw module under the first.
enum class QuadCut { AlongV1V3, AlongV0V2UnderLast };

struct AssemblyInput {
    PrimitiveType type;
    std::size_t count;              // vertices walked
    const std::uint32_t* indices;   // null: vertex i is array vertex i
    const std::uint8_t* edge_flags; // per array vertex; null: `edge_flag` for all
    bool edge_flag = true;
    ProvokingVertex provoking = ProvokingVertex::Last;
    bool quads_follow = false;
    QuadCut quad_cut = QuadCut::AlongV1V3;
    /// Primitives [first_primitive, primitive_end) only, for the types splittable_assembly
    /// accepts (numbered as primitive_count counts them); the others are always assembled whole.
    std::size_t first_primitive = 0;
    std::size_t primitive_end = static_cast<std::size_t>(-1);
};

/// Whether `type`'s primitives are independent of one another once assembled, so that ranges of
/// them can be set up apart (in parallel) and binned in order: not line strips and loops (their
/// stipple runs through every segment) nor polygons (one primitive).
constexpr bool splittable_assembly(PrimitiveType type) {
    return type != PrimitiveType::LineStrip && type != PrimitiveType::LineLoop &&
           type != PrimitiveType::Polygon;
}

/// The primitives of `vertices` vertices of `type` as assembly numbers them: points, segments,
/// triangles (strips and fans), quads (GL_QUADS and quad strips); 1 for the others.
constexpr std::size_t primitive_count(PrimitiveType type, std::size_t vertices) {
    switch (type) {
    case PrimitiveType::Points:
        return vertices;
    case PrimitiveType::Lines:
        return vertices / 2;
    case PrimitiveType::Triangles:
        return vertices / 3;
    case PrimitiveType::TriangleStrip:
    case PrimitiveType::TriangleFan:
        return vertices >= 3 ? vertices - 2 : 0;
    case PrimitiveType::Quads:
        return vertices / 4;
    case PrimitiveType::QuadStrip:
        return vertices >= 4 ? (vertices - 2) / 2 : 0;
    default:
        return 1;
    }
}

/// The vertices the first `primitives` primitives of a splittable type read: a prefix of the
/// stream (a fan's first vertex included), so primitive_count(type, vertices_used(type, p)) = p.
constexpr std::size_t vertices_used(PrimitiveType type, std::size_t primitives) {
    const std::size_t p = primitives;
    switch (type) {
    case PrimitiveType::Points:
        return p;
    case PrimitiveType::Lines:
        return 2 * p;
    case PrimitiveType::Triangles:
        return 3 * p;
    case PrimitiveType::TriangleStrip:
    case PrimitiveType::TriangleFan:
        return p ? p + 2 : 0;
    case PrimitiveType::Quads:
        return 4 * p;
    case PrimitiveType::QuadStrip:
        return p ? 2 * p + 2 : 0;
    default:
        return static_cast<std::size_t>(-1); // the whole stream
    }
}

/// Sink: point(v), line(a, b, provoking), triangle(a, b, c, provoking, edge_bits).
template <class Sink>
void assemble(const AssemblyInput& in, Sink& sink) {
    const std::size_t n = in.count;
    auto V = [&](std::size_t i) -> std::uint32_t {
        return in.indices ? in.indices[i] : static_cast<std::uint32_t>(i);
    };
    auto F = [&](std::uint32_t v) -> unsigned {
        return in.edge_flags ? (in.edge_flags[v] ? 1u : 0u) : (in.edge_flag ? 1u : 0u);
    };
    const bool first = in.provoking == ProvokingVertex::First;
    // The primitive range of a splittable type, [k0, k1).
    const std::size_t k0 = in.first_primitive;
    const std::size_t k1 = std::min(in.primitive_end, primitive_count(in.type, n));
    // Line stipple: a sink that counts fragments along lines is told where a run restarts.
    auto restart = [&] {
        if constexpr (requires { sink.begin_line_run(); }) sink.begin_line_run();
    };
    switch (in.type) {
    case PrimitiveType::Points:
        for (std::size_t i = k0; i < k1; ++i) sink.point(V(i));
        break;
    case PrimitiveType::Lines:
        for (std::size_t i = 2 * k0; i < 2 * k1; i += 2) {
            restart();
            sink.line(V(i), V(i + 1), first ? V(i) : V(i + 1));
        }
        break;
    case PrimitiveType::LineStrip:
        restart();
        for (std::size_t i = 0; i + 1 < n; ++i) sink.line(V(i), V(i + 1), first ? V(i) : V(i + 1));
        break;
    case PrimitiveType::LineLoop:
        if (n < 2) break;
        restart();
        for (std::size_t i = 0; i + 1 < n; ++i) sink.line(V(i), V(i + 1), first ? V(i) : V(i + 1));
        sink.line(V(n - 1), V(0), first ? V(n - 1) : V(0));
        break;
    case PrimitiveType::Triangles:
        for (std::size_t i = 3 * k0; i < 3 * k1; i += 3) {
            const std::uint32_t a = V(i), b = V(i + 1), c = V(i + 2);
            sink.triangle(a, b, c, first ? a : c, F(a) | F(b) << 1 | F(c) << 2);
        }
        break;
    case PrimitiveType::TriangleStrip:
        for (std::size_t i = k0; i < k1; ++i) {
            const std::uint32_t p = first ? V(i) : V(i + 2);
            if (i % 2 == 0)
                sink.triangle(V(i), V(i + 1), V(i + 2), p, 7u);
            else
                sink.triangle(V(i + 1), V(i), V(i + 2), p, 7u);
        }
        break;
    case PrimitiveType::TriangleFan:
        for (std::size_t i = k0; i < k1; ++i)
            sink.triangle(V(0), V(i + 1), V(i + 2), first ? V(i + 1) : V(i + 2), 7u);
        break;
    case PrimitiveType::Quads:
        for (std::size_t i = 4 * k0; i < 4 * k1; i += 4) {
            const std::uint32_t q0 = V(i), q1 = V(i + 1), q2 = V(i + 2), q3 = V(i + 3);
            const std::uint32_t p = first && in.quads_follow ? q0 : q3;
            if (in.quad_cut == QuadCut::AlongV0V2UnderLast && !first) {
                sink.triangle(q0, q1, q2, p, F(q0) | F(q1) << 1);
                sink.triangle(q0, q2, q3, p, F(q2) << 1 | F(q3) << 2 | kEdgeContinuesRun);
            } else {
                sink.triangle(q0, q1, q3, p, F(q0) | F(q3) << 2);
                sink.triangle(q1, q2, q3, p, F(q1) | F(q2) << 1 | kEdgeContinuesRun);
            }
        }
        break;
    case PrimitiveType::QuadStrip:
        for (std::size_t i = 2 * k0; i < 2 * k1; i += 2) {
            // Polygon order of quad i: 2i, 2i+1, 2i+3, 2i+2.
            const std::uint32_t q0 = V(i), q1 = V(i + 1), q2 = V(i + 3), q3 = V(i + 2);
            const std::uint32_t p = first && in.quads_follow ? q0 : q2;
            // Cut along q0-q2 (vertices 2i and 2i+3), as Mesa's draw module does in both
            // conventions: GLU's quad-strip spheres then shade exactly like Mesa's.
            sink.triangle(q3, q0, q2, p, 1u | 4u);
            sink.triangle(q0, q1, q2, p, 1u | 2u | kEdgeContinuesRun);
        }
        break;
    case PrimitiveType::Polygon:
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const std::uint32_t a = V(0), b = V(i), c = V(i + 1);
            const unsigned e0 = i == 1 ? F(a) : 0u, e2 = i + 2 == n ? F(c) : 0u;
            const unsigned run = (i == 1 ? 0u : kEdgeContinuesRun) | kEdgesInPolygonOrder;
            sink.triangle(a, b, c, a, e0 | F(b) << 1 | e2 << 2 | run);
        }
        break;
    }
}

} // namespace candela::pipeline
