// Primitive assembly: the provoking vertex of every primitive type under both conventions, checked
// against the spec's table written with 1-based vertex and primitive numbers (GL 2.1 Table 2.12,
// EXT_provoking_vertex), and the decomposition with its edge flags.
#include "pipeline/assembly.hpp"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace candela::pipeline {
namespace {

struct Recorder {
    struct Prim {
        std::vector<std::uint32_t> v;
        std::uint32_t provoking;
        unsigned edges;
    };
    std::vector<Prim> prims;
    void point(std::uint32_t a) { prims.push_back({{a}, a, 0}); }
    void line(std::uint32_t a, std::uint32_t b, std::uint32_t p) {
        prims.push_back({{a, b}, p, 0});
    }
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t p, unsigned e) {
        prims.push_back({{a, b, c}, p, e});
    }
};

Recorder run(PrimitiveType t, std::size_t n, ProvokingVertex pv, bool follow = true) {
    AssemblyInput in{t, n, nullptr, nullptr, true, pv, follow};
    Recorder r;
    assemble(in, r);
    return r;
}

// The spec table, 1-based: provoking vertex of primitive i (1..) for n vertices.
std::uint32_t spec_provoking(PrimitiveType t, std::uint32_t i, std::uint32_t n, bool first,
                             bool follow) {
    switch (t) {
    case PrimitiveType::Points:
        return i;
    case PrimitiveType::Lines:
        return first ? 2 * i - 1 : 2 * i;
    case PrimitiveType::LineLoop:
        return first ? i : (i < n ? i + 1 : 1);
    case PrimitiveType::LineStrip:
        return first ? i : i + 1;
    case PrimitiveType::Triangles:
        return first ? 3 * i - 2 : 3 * i;
    case PrimitiveType::TriangleStrip:
        return first ? i : i + 2;
    case PrimitiveType::TriangleFan:
        return first ? i + 1 : i + 2;
    case PrimitiveType::Quads:
        return first && follow ? 4 * i - 3 : 4 * i;
    case PrimitiveType::QuadStrip:
        return first && follow ? 2 * i - 1 : 2 * i + 2;
    case PrimitiveType::Polygon:
        return 1;
    }
    return 0;
}

// Primitives per the spec for n vertices (polygons and quads count once even though they are
// split into triangles).
std::uint32_t spec_count(PrimitiveType t, std::uint32_t n) {
    switch (t) {
    case PrimitiveType::Points:
        return n;
    case PrimitiveType::Lines:
        return n / 2;
    case PrimitiveType::LineLoop:
        return n >= 2 ? n : 0;
    case PrimitiveType::LineStrip:
        return n >= 2 ? n - 1 : 0;
    case PrimitiveType::Triangles:
        return n / 3;
    case PrimitiveType::TriangleStrip:
    case PrimitiveType::TriangleFan:
        return n >= 3 ? n - 2 : 0;
    case PrimitiveType::Quads:
        return n / 4;
    case PrimitiveType::QuadStrip:
        return n >= 4 ? (n - 2) / 2 : 0;
    case PrimitiveType::Polygon:
        return n >= 3 ? 1 : 0;
    }
    return 0;
}

TEST(Assembly, ProvokingVertexMatchesSpecTableForEveryTypeAndConvention) {
    const PrimitiveType types[] = {PrimitiveType::Points,      PrimitiveType::Lines,
                                   PrimitiveType::LineLoop,    PrimitiveType::LineStrip,
                                   PrimitiveType::Triangles,   PrimitiveType::TriangleStrip,
                                   PrimitiveType::TriangleFan, PrimitiveType::Quads,
                                   PrimitiveType::QuadStrip,   PrimitiveType::Polygon};
    for (PrimitiveType t : types)
        for (int conv = 0; conv < 2; ++conv)
            for (int follow = 0; follow < 2; ++follow) {
                const std::uint32_t n = 13; // leaves incomplete primitives for most types
                const bool first = conv == 0;
                const Recorder r =
                    run(t, n, first ? ProvokingVertex::First : ProvokingVertex::Last, follow == 1);
                const bool split = t == PrimitiveType::Quads || t == PrimitiveType::QuadStrip;
                const std::uint32_t per = split ? 2 : 1;
                const std::uint32_t count = spec_count(t, n);
                if (t == PrimitiveType::Polygon) {
                    ASSERT_EQ(r.prims.size(), n - 2u);
                } else {
                    ASSERT_EQ(r.prims.size(), count * per) << static_cast<int>(t);
                }
                for (std::size_t k = 0; k < r.prims.size(); ++k) {
                    const auto i =
                        static_cast<std::uint32_t>(t == PrimitiveType::Polygon ? 1 : k / per + 1);
                    EXPECT_EQ(r.prims[k].provoking + 1, spec_provoking(t, i, n, first, follow == 1))
                        << "type " << static_cast<int>(t) << " first " << first << " follow "
                        << follow << " primitive " << i;
                }
            }
}

TEST(Assembly, RangesOfSplittableTypesAssembleToTheWhole) {
    // The parallel set-up's ranges: primitive_count agrees with the spec's count, and the
    // ranges [0, a), [a, b), [b, end) assembled one after another give the whole draw, primitive
    // for primitive (vertices, provoking vertex, edge bits), for every cut and vertex count.
    const PrimitiveType types[] = {PrimitiveType::Points,      PrimitiveType::Lines,
                                   PrimitiveType::Triangles,   PrimitiveType::TriangleStrip,
                                   PrimitiveType::TriangleFan, PrimitiveType::Quads,
                                   PrimitiveType::QuadStrip};
    for (PrimitiveType t : types)
        for (std::uint32_t n = 0; n <= 14; ++n) {
            ASSERT_TRUE(splittable_assembly(t));
            const std::size_t count = primitive_count(t, n);
            ASSERT_EQ(count, spec_count(t, n)) << static_cast<int>(t) << " n " << n;
            const Recorder whole = run(t, n, ProvokingVertex::Last);
            for (std::size_t a = 0; a <= count; ++a)
                for (std::size_t b = a; b <= count; ++b) {
                    Recorder parts;
                    for (const auto& [p0, p1] :
                         {std::pair{std::size_t{0}, a}, std::pair{a, b}, std::pair{b, count + 5}}) {
                        AssemblyInput in{t, n, nullptr, nullptr, true, ProvokingVertex::Last};
                        in.first_primitive = p0;
                        in.primitive_end = p1;
                        assemble(in, parts);
                    }
                    ASSERT_EQ(parts.prims.size(), whole.prims.size());
                    for (std::size_t k = 0; k < whole.prims.size(); ++k) {
                        EXPECT_EQ(parts.prims[k].v, whole.prims[k].v);
                        EXPECT_EQ(parts.prims[k].provoking, whole.prims[k].provoking);
                        EXPECT_EQ(parts.prims[k].edges, whole.prims[k].edges);
                    }
                }
        }
    EXPECT_FALSE(splittable_assembly(PrimitiveType::LineStrip));
    EXPECT_FALSE(splittable_assembly(PrimitiveType::LineLoop));
    EXPECT_FALSE(splittable_assembly(PrimitiveType::Polygon));
}

TEST(Assembly, TriangleStripAlternatesWindingToKeepOrientation) {
    const Recorder r = run(PrimitiveType::TriangleStrip, 5, ProvokingVertex::Last);
    ASSERT_EQ(r.prims.size(), 3u);
    EXPECT_EQ(r.prims[0].v, (std::vector<std::uint32_t>{0, 1, 2}));
    EXPECT_EQ(r.prims[1].v, (std::vector<std::uint32_t>{2, 1, 3}));
    EXPECT_EQ(r.prims[2].v, (std::vector<std::uint32_t>{2, 3, 4}));
}

TEST(Assembly, QuadsSplitLikeMesaWithTheDiagonalHidden) {
    const Recorder r = run(PrimitiveType::Quads, 4, ProvokingVertex::Last);
    ASSERT_EQ(r.prims.size(), 2u);
    EXPECT_EQ(r.prims[0].v, (std::vector<std::uint32_t>{0, 1, 3}));
    EXPECT_EQ(r.prims[1].v, (std::vector<std::uint32_t>{1, 2, 3}));
    EXPECT_EQ(r.prims[0].edges, 1u | 4u); // 0->1 and 3->0; 1->3 is the diagonal
    // 1->2 and 2->3, continuing the quad's stipple run (3->0, 0->1, 1->2, 2->3 as in Mesa).
    EXPECT_EQ(r.prims[1].edges, 1u | 2u | kEdgeContinuesRun);
}

TEST(Assembly, QuadsOnMesasDirectPathAreCutAlongV0V2UnderTheLastConvention) {
    for (int conv = 0; conv < 2; ++conv) {
        AssemblyInput in{PrimitiveType::Quads,
                         4,
                         nullptr,
                         nullptr,
                         true,
                         conv == 0 ? ProvokingVertex::Last : ProvokingVertex::First};
        in.quad_cut = QuadCut::AlongV0V2UnderLast;
        Recorder r;
        assemble(in, r);
        ASSERT_EQ(r.prims.size(), 2u);
        // Mesa 22 (llvmpipe): quads do not follow the convention; flat quads take v3's colour.
        EXPECT_EQ(r.prims[0].provoking, 3u);
        EXPECT_EQ(r.prims[1].provoking, 3u);
        if (conv == 0) {
            EXPECT_EQ(r.prims[0].v, (std::vector<std::uint32_t>{0, 1, 2}));
            EXPECT_EQ(r.prims[1].v, (std::vector<std::uint32_t>{0, 2, 3}));
            EXPECT_EQ(r.prims[0].edges, 1u | 2u); // 0->1, 1->2; 2->0 is the diagonal
            EXPECT_EQ(r.prims[1].edges, 2u | 4u | kEdgeContinuesRun); // 2->3, 3->0
        } else {
            EXPECT_EQ(r.prims[0].v, (std::vector<std::uint32_t>{0, 1, 3})); // as the pipeline
            EXPECT_EQ(r.prims[1].v, (std::vector<std::uint32_t>{1, 2, 3}));
        }
    }
}

TEST(Assembly, PolygonFanShowsOnlyOutlineEdges) {
    const Recorder r = run(PrimitiveType::Polygon, 5, ProvokingVertex::First);
    ASSERT_EQ(r.prims.size(), 3u);
    // One stipple run around the outline, from v0 in polygon order.
    EXPECT_EQ(r.prims[0].edges, 1u | 2u | kEdgesInPolygonOrder);
    EXPECT_EQ(r.prims[1].edges, 2u | kEdgesInPolygonOrder | kEdgeContinuesRun);
    EXPECT_EQ(r.prims[2].edges, 2u | 4u | kEdgesInPolygonOrder | kEdgeContinuesRun);
}

TEST(Assembly, EdgeFlagsOfIndependentTrianglesComeFromTheEdgesFirstVertex) {
    const std::uint8_t flags[6] = {1, 0, 1, 0, 1, 1};
    AssemblyInput in{PrimitiveType::Triangles, 6,   nullptr, flags, true,
                     ProvokingVertex::Last,    true};
    Recorder r;
    assemble(in, r);
    ASSERT_EQ(r.prims.size(), 2u);
    EXPECT_EQ(r.prims[0].edges, 1u | 4u);
    EXPECT_EQ(r.prims[1].edges, 2u | 4u);
}

TEST(Assembly, IndicesSelectArrayVertices) {
    const std::uint32_t idx[4] = {7, 3, 9, 1};
    AssemblyInput in{PrimitiveType::LineLoop, 4, idx, nullptr, true, ProvokingVertex::Last, true};
    Recorder r;
    assemble(in, r);
    ASSERT_EQ(r.prims.size(), 4u);
    EXPECT_EQ(r.prims[3].v, (std::vector<std::uint32_t>{1, 7}));
    EXPECT_EQ(r.prims[3].provoking, 7u); // closing segment: vertex 1 provokes (last convention)
}

} // namespace
} // namespace candela::pipeline
