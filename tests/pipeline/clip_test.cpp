// Clipping: user planes, the near plane with a vertex behind the eye, attributes across the clip
// boundary, and hostile coordinates (NaN, infinities, huge values, w <= 0) that must never crash,
// hang or write outside the framebuffer.
#include "pipeline/clipper.hpp"
#include "pipeline_test_util.hpp"

#include "every_simd_target.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

namespace candela {
namespace {

using namespace test;

constexpr Rgba8 kBlack{0, 0, 0, 0};

void full_quad(Mesh& m, float w, float h, Rgba c0, Rgba c1) {
    m.vertex(0, 0, 0, c0);
    m.vertex(w, 0, 0, c1);
    m.vertex(w, h, 0, c1);
    m.vertex(0, h, 0, c0);
}

TEST(Clip, UserPlaneCutsAtThePlaneExactly) {
    Renderer r(RendererOptions{1});
    Framebuffer fb(64, 64);
    fb.clear_color({0, 0, 0, 0});
    RenderState s = window_state(64, 64);
    // Eye space equals window space here. Keep x <= 20 and y >= 9: -x + 20 >= 0, y - 9 >= 0.
    s.transform.clip_planes[2] = {-1, 0, 0, 20};
    s.transform.clip_planes[5] = {0, 1, 0, -9};
    s.transform.clip_planes_enabled = (1u << 2) | (1u << 5);
    Mesh m;
    full_quad(m, 64, 64, {1, 0.5f, 0, 1}, {1, 0.5f, 0, 1});
    r.draw(s, PrimitiveType::Quads, m.stream(), fb);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            ASSERT_EQ(fb.pixel(x, y) != kBlack, x < 20 && y >= 9) << x << "," << y;
}

TEST(Clip, AttributesAreInterpolatedAcrossTheClipBoundary) {
    Renderer r(RendererOptions{1});
    Framebuffer clipped(64, 16), whole(64, 16);
    clipped.clear_color({0, 0, 0, 0});
    whole.clear_color({0, 0, 0, 0});
    RenderState s = window_state(64, 16);
    Mesh m;
    full_quad(m, 64, 16, {0, 1, 0.25f, 1}, {1, 0, 0.75f, 1});
    r.draw(s, PrimitiveType::Triangles, m.stream(), whole); // one triangle: no quad split issue
    s.transform.clip_planes[0] = {-1, 0, 0, 40.25f};
    s.transform.clip_planes_enabled = 1;
    r.draw(s, PrimitiveType::Triangles, m.stream(), clipped);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 64; ++x) {
            const Rgba8 a = clipped.pixel(x, y), b = whole.pixel(x, y);
            if (x < 40 && b != kBlack) {
                EXPECT_NEAR(a.r, b.r, 1) << x << "," << y;
                EXPECT_NEAR(a.g, b.g, 1);
                EXPECT_NEAR(a.b, b.b, 1);
            } else if (x >= 40) {
                EXPECT_EQ(a, kBlack);
            }
        }
}

// A triangle with one vertex behind the eye, drawn through the perspective clipper, against the
// same triangle clipped to the near plane by hand in eye space (double precision).
TEST(Clip, VertexBehindTheEyeMatchesTheHandClippedPolygon) {
    Renderer r(RendererOptions{1});
    const float n = 1, f = 10;
    RenderState s;
    s.transform.projection = frustum(-1, 1, -1, 1, n, f);
    const Vec3 a{-2, -1, -3}, b{2, -1.5f, -4}, c{0.5f, 2, 1}; // c is behind the eye (z > 0)
    Mesh m;
    m.vertex(a.x, a.y, a.z, Rgba{1, 0, 0, 1});
    m.vertex(b.x, b.y, b.z, Rgba{1, 0, 0, 1});
    m.vertex(c.x, c.y, c.z, Rgba{1, 0, 0, 1});
    Framebuffer got(64, 64);
    got.clear_color({0, 0, 0, 0});
    r.draw(s, PrimitiveType::Triangles, m.stream(), got);

    // Hand clip against z_eye = -n: keep a, b; cut a-c and b-c.
    auto cut = [&](Vec3 p, Vec3 q) {
        const double t = (-n - p.z) / static_cast<double>(q.z - p.z);
        return Vec3{static_cast<float>(p.x + t * (q.x - p.x)),
                    static_cast<float>(p.y + t * (q.y - p.y)), -n};
    };
    const Vec3 ac = cut(a, c), bc = cut(b, c);
    Mesh h;
    for (Vec3 v : {a, b, bc, ac}) h.vertex(v.x, v.y, v.z, Rgba{1, 0, 0, 1});
    Framebuffer want(64, 64);
    want.clear_color({0, 0, 0, 0});
    r.draw(s, PrimitiveType::Polygon, h.stream(), want);
    save(got, "clip_behind_eye");
    int differ = 0, drawn = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            differ += got.pixel(x, y) != want.pixel(x, y);
            drawn += want.pixel(x, y) != kBlack;
        }
    EXPECT_GT(drawn, 500);
    EXPECT_LE(differ, 3); // only pixel centres within rounding of an edge may differ
}

TEST(Clip, NearPlaneClipsAndFarPlaneClips) {
    Renderer r(RendererOptions{1});
    RenderState s = window_state(32, 32); // z_obj in [-1, 1] is inside
    Framebuffer fb(32, 32);
    fb.clear_color({0, 0, 0, 0});
    Mesh m;
    // A quad sloping in z from -3 at x = 0 to +3 at x = 32: only |z| <= 1, x in [10.67, 21.33].
    m.vertex(0, 0, -3, Rgba{1, 1, 1, 1});
    m.vertex(32, 0, 3, Rgba{1, 1, 1, 1});
    m.vertex(32, 32, 3, Rgba{1, 1, 1, 1});
    m.vertex(0, 32, -3, Rgba{1, 1, 1, 1});
    r.draw(s, PrimitiveType::Quads, m.stream(), fb);
    for (int x = 0; x < 32; ++x) {
        const bool inside = x + 0.5 >= 32.0 / 3 && x + 0.5 <= 64.0 / 3;
        EXPECT_EQ(fb.pixel(x, 16) != kBlack, inside) << x;
    }
}

TEST(Clip, HostileCoordinatesNeverCrashOrEscapeTheFramebuffer) {
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float values[] = {0,      1,     -1,     0.5f, 1e-30f, -1e-30f, 1e10f, -1e10f, 1e30f,
                            -1e30f, 3e38f, -3e38f, inf,  -inf,   nan,     17,    -23,    1e-45f};
    std::mt19937 rng(7);
    std::uniform_int_distribution<std::size_t> pick(0, std::size(values) - 1);
    std::uniform_real_distribution<float> plain(-80, 80);
    Renderer r(RendererOptions{2});
    const PrimitiveType types[] = {PrimitiveType::Points,      PrimitiveType::Lines,
                                   PrimitiveType::LineLoop,    PrimitiveType::Triangles,
                                   PrimitiveType::TriangleFan, PrimitiveType::Quads,
                                   PrimitiveType::Polygon};
    for (int round = 0; round < 60; ++round) {
        Mesh m;
        for (int i = 0; i < 24; ++i) {
            auto v = [&] { return rng() % 3 ? plain(rng) : values[pick(rng)]; };
            const float x = v(), y = v(), z = v(), w = rng() % 4 ? 1.0f : values[pick(rng)];
            m.pos.insert(m.pos.end(), {x, y, z, w});
            m.color.insert(m.color.end(), {v(), v(), v(), v()});
        }
        RenderState s;
        s.transform.projection =
            round % 2 ? frustum(-1, 1, -1, 1, 1, 100) : ortho(-40, 40, -40, 40, -50, 50);
        s.raster.point_size = round % 3 ? 1.0f : 1e9f;
        s.raster.line_width = round % 5 ? 1.0f : 300.0f;
        s.raster.front_mode = round % 4 == 1 ? PolygonMode::Line : PolygonMode::Fill;
        s.raster.shade_model = round % 2 ? ShadeModel::Flat : ShadeModel::Smooth;
        s.depth.test_enabled = round % 3 == 0;
        s.transform.clip_planes[0] = {values[pick(rng)], 1, 0, 2};
        s.transform.clip_planes_enabled = round % 7 == 0 ? 1 : 0;
        Framebuffer fb(37, 29); // odd sizes: partial quads and tiles
        fb.clear_color({0, 0, 0, 0});
        EXPECT_NO_THROW(
            r.draw(s, types[static_cast<std::size_t>(round) % std::size(types)], m.stream(), fb));
    }
}

TEST(Clip, ZeroAndNegativeWDrawNothingWithoutDividingByZero) {
    Renderer r(RendererOptions{1});
    Framebuffer fb(16, 16);
    fb.clear_color({0, 0, 0, 0});
    RenderState s; // identity matrices: clip = object coordinates
    Mesh m;
    m.pos = {0,  0,  0, 0,  0.5f, 0,  0, 0,  0, 0.5f, 0, 0,   // all w = 0
             -1, -1, 0, -1, 1,    -1, 0, -1, 0, 1,    0, -1}; // all w = -1 (outside)
    r.draw(s, PrimitiveType::Triangles, m.stream(), fb);
    r.draw(s, PrimitiveType::Points, m.stream(), fb);
    r.draw(s, PrimitiveType::LineLoop, m.stream(), fb);
    EXPECT_EQ(count_not(fb, kBlack), 0);
}

TEST(Clip, StoredClipCodesAreTheOutcodeAndTheFiniteCheckOfEachVertex) {
    // store_clip_codes (once a vertex, in the vertex stage, in SIMD) against outcode and
    // finite_vertex on the gathered vertex, with user planes and hostile values in every slot,
    // on every compiled Highway target.
    pipeline::VertexLayout L;
    L.count = 12;
    L.clip_dist = 9;
    L.user_planes = 3;
    const std::size_t n = 517;
    pipeline::VertexBuffer vb;
    vb.reset(n, L.count);
    std::mt19937 rng(31);
    std::uniform_real_distribution<float> u(-2.0f, 2.0f);
    const float specials[] = {
        std::numeric_limits<float>::quiet_NaN(), INFINITY, -INFINITY, -0.0f, 0.0f, 1e38f};
    for (int s = 0; s < L.count; ++s)
        for (std::size_t i = 0; i < n; ++i)
            vb.slot(s)[i] = rng() % 40 == 0 ? specials[rng() % 6] : u(rng);
    int outside = 0, nonfinite = 0;
    const auto tried = test::on_every_simd_target([&] {
        std::fill(vb.codes(), vb.codes() + n, 0xDEADu);
        pipeline::store_clip_codes(vb, L, 0, 300);
        pipeline::store_clip_codes(vb, L, 300, n - 300);
        outside = nonfinite = 0;
        for (std::size_t i = 0; i < n; ++i) {
            pipeline::ClipVertex v{};
            for (int s = 0; s < L.count; ++s) v[static_cast<std::size_t>(s)] = vb.get(s, i);
            std::uint32_t want = pipeline::outcode(v.data(), L);
            if (!pipeline::finite_vertex(v.data(), L.count)) want |= pipeline::kNonFiniteCode;
            ASSERT_EQ(vb.codes()[i], want) << "vertex " << i;
            outside += (want & ~pipeline::kNonFiniteCode) != 0;
            nonfinite += (want & pipeline::kNonFiniteCode) != 0;
        }
    });
    RecordProperty("targets", test::target_names(tried));
    EXPECT_GT(outside, 100);
    EXPECT_GT(nonfinite, 50);
}

} // namespace
} // namespace candela
