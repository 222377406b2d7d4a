// Triangle coverage: pixel centres against the edges with the left-bottom fill convention. The
// setup and rasterizer are driven directly with a quad routine that COUNTS fragments per pixel, so
// a pixel drawn twice or never is visible.
#include "pipeline/raster.hpp"
#include "pipeline/setup.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace candela::pipeline {
namespace {

constexpr int W = 64, H = 64;

struct Counter {
    std::vector<int> hits = std::vector<int>(W * H, 0);
};

// The counting "fragment pipeline": the framebuffer pointer carries the counter.
void count_quad(FragmentQuad& q, const DrawContext& ctx) {
    auto* c = reinterpret_cast<Counter*>(ctx.target);
    for (int l = 0; l < 4; ++l)
        if (q.mask & (1u << l))
            ++c->hits[static_cast<std::size_t>((q.y + l / 2) * W + q.x + l % 2)];
}

DrawContext counting_context(Counter& c) {
    DrawContext ctx;
    ctx.target = reinterpret_cast<Framebuffer*>(&c);
    ctx.bounds = {0, 0, W, H};
    ctx.process = &count_quad;
    return ctx;
}

void draw(Counter& c, Vec2 a, Vec2 b, Vec2 v) {
    const DrawContext ctx = counting_context(c);
    const float slots[4] = {0, 0, 0, 1};
    const WindowVertex wa{a.x, a.y, 0.5, 1, slots}, wb{b.x, b.y, 0.5, 1, slots},
        wc{v.x, v.y, 0.5, 1, slots};
    TriangleSetup t;
    if (!setup_triangle(wa, wb, wc, ctx.raster, 0, true, slots, ctx.bounds, t)) return;
    FragmentQuad q;
    // Draw tile by tile like the renderer does, with a tile size that cuts the triangles.
    for (int ty = 0; ty < H; ty += 16)
        for (int tx = 0; tx < W; tx += 16)
            raster_triangle<&count_quad>(t, {tx, ty, tx + 16, ty + 16}, ctx, q);
}

// Reference: exact rational edge test on the 1/256 grid with the left-bottom convention (window
// y up; for a counter-clockwise triangle left edges run down, bottom edges run right).
bool covers(Vec2 a, Vec2 b, Vec2 c, double px, double py) {
    auto snap = [](float v) { return std::llround(static_cast<double>(v) * 256.0); };
    long long X[3] = {snap(a.x), snap(b.x), snap(c.x)}, Y[3] = {snap(a.y), snap(b.y), snap(c.y)};
    long long area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    if (area == 0) return false;
    if (area < 0) {
        std::swap(X[1], X[2]);
        std::swap(Y[1], Y[2]);
    }
    const long long PX = std::llround(px * 256), PY = std::llround(py * 256);
    for (int k = 0; k < 3; ++k) {
        const int n = (k + 1) % 3;
        const long long dx = X[n] - X[k], dy = Y[n] - Y[k];
        const long long e = dx * (PY - Y[k]) - dy * (PX - X[k]);
        const bool owns = dy < 0 || (dy == 0 && dx > 0);
        if (e < 0 || (e == 0 && !owns)) return false;
    }
    return true;
}

TEST(FillRule, RightTriangleOnPixelCentresHandCounted) {
    // Vertices on pixel centres; edges pass through centres. Bottom edge (y = 0.5) and left edge
    // (x = 0.5) included, hypotenuse (x + y = 5) excluded: x >= 0, y >= 0, x + y <= 3 - the
    // 4 + 3 + 2 + 1 pixels Mesa (llvmpipe and softpipe) draws for this triangle.
    Counter c;
    draw(c, {0.5f, 0.5f}, {4.5f, 0.5f}, {0.5f, 4.5f});
    int total = 0;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const int want = x + y <= 3 ? 1 : 0;
            EXPECT_EQ(c.hits[static_cast<std::size_t>(y * W + x)], want) << x << "," << y;
            total += c.hits[static_cast<std::size_t>(y * W + x)];
        }
    EXPECT_EQ(total, 10);
}

TEST(FillRule, WindingDoesNotChangeCoverage) {
    Counter ccw, cw;
    draw(ccw, {0.5f, 0.5f}, {4.5f, 0.5f}, {0.5f, 4.5f});
    draw(cw, {0.5f, 0.5f}, {0.5f, 4.5f}, {4.5f, 0.5f});
    EXPECT_EQ(ccw.hits, cw.hits);
}

TEST(FillRule, BottomEdgeIncludedTopEdgeExcluded) {
    // A 4x2 rectangle whose bottom and top edges run through pixel centres (y = 2.5, 4.5):
    // row 2 (bottom edge, centres on it) is inside, row 4 (top edge) is not - as Mesa draws it.
    Counter c;
    draw(c, {1, 2.5f}, {5, 2.5f}, {5, 4.5f});
    draw(c, {1, 2.5f}, {5, 4.5f}, {1, 4.5f});
    for (int x = 0; x < 8; ++x) {
        const int in = x >= 1 && x < 5 ? 1 : 0;
        EXPECT_EQ(c.hits[static_cast<std::size_t>(1 * W + x)], 0);
        EXPECT_EQ(c.hits[static_cast<std::size_t>(2 * W + x)], in);
        EXPECT_EQ(c.hits[static_cast<std::size_t>(3 * W + x)], in);
        EXPECT_EQ(c.hits[static_cast<std::size_t>(4 * W + x)], 0);
    }
}

TEST(FillRule, RandomTrianglesMatchTheExactReference) {
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> d(-8.0f, 72.0f);
    std::uniform_int_distribution<int> grid(0, 64 * 2);
    for (int i = 0; i < 200; ++i) {
        Vec2 v[3];
        for (auto& p : v) {
            // Half the triangles on the half-pixel grid, so many centres fall exactly on edges.
            if (i % 2) {
                p = {grid(rng) * 0.5f, grid(rng) * 0.5f};
            } else {
                p = {d(rng), d(rng)};
            }
        }
        Counter c;
        draw(c, v[0], v[1], v[2]);
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x)
                ASSERT_EQ(c.hits[static_cast<std::size_t>(y * W + x)],
                          covers(v[0], v[1], v[2], x + 0.5, y + 0.5) ? 1 : 0)
                    << "triangle " << i << " pixel " << x << "," << y;
    }
}

TEST(FillRule, WatertightMeshCoversEveryPixelExactlyOnce) {
    // A jittered grid over a region larger than the screen (so edges cross the screen border and
    // tile borders), each cell split along alternating diagonals, vertices on the half-pixel
    // grid and off it.
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> jitter(-3.0f, 3.0f);
    constexpr int N = 9;
    Vec2 g[N + 1][N + 1];
    for (int j = 0; j <= N; ++j)
        for (int i = 0; i <= N; ++i) {
            const bool border = i == 0 || j == 0 || i == N || j == N;
            g[j][i] = {-4.0f + i * 9.0f + (border ? 0 : jitter(rng)),
                       -4.0f + j * 9.0f + (border ? 0 : jitter(rng))};
            if ((i + j) % 3 == 0 && !border)
                g[j][i] = {std::round(g[j][i].x * 2) / 2, std::round(g[j][i].y * 2) / 2};
        }
    Counter c;
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) {
            if ((i + j) % 2) {
                draw(c, g[j][i], g[j][i + 1], g[j + 1][i + 1]);
                draw(c, g[j][i], g[j + 1][i + 1], g[j + 1][i]);
            } else {
                draw(c, g[j][i], g[j][i + 1], g[j + 1][i]);
                draw(c, g[j][i + 1], g[j + 1][i + 1], g[j + 1][i]);
            }
        }
    // A fan around a shared centre as well (many edges meeting in one point).
    Counter fan;
    const Vec2 centre{31.5f, 32.5f};
    constexpr int K = 17;
    for (int k = 0; k < K; ++k) {
        const double a0 = 2 * 3.14159265358979 * k / K, a1 = 2 * 3.14159265358979 * (k + 1) / K;
        draw(fan, centre,
             {centre.x + 100 * static_cast<float>(std::cos(a0)),
              centre.y + 100 * static_cast<float>(std::sin(a0))},
             {centre.x + 100 * static_cast<float>(std::cos(a1)),
              centre.y + 100 * static_cast<float>(std::sin(a1))});
    }
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            ASSERT_EQ(c.hits[static_cast<std::size_t>(y * W + x)], 1)
                << "grid pixel " << x << "," << y;
            ASSERT_EQ(fan.hits[static_cast<std::size_t>(y * W + x)], 1)
                << "fan pixel " << x << "," << y;
        }
}

TEST(FillRule, HugeCoordinatesAreBoundedAndDegenerateTrianglesDrawNothing) {
    Counter c;
    draw(c, {-1e30f, -1e30f}, {1e30f, -1e30f}, {0, 1e30f}); // clamped to the coordinate limit
    draw(c, {5, 5}, {5, 5}, {5, 5});
    draw(c, {1, 1}, {10, 10}, {20, 20}); // collinear
    for (int v : c.hits) ASSERT_EQ(v, 1);
}

TEST(Snap, RoundHalfAwayIsLlroundOnEveryKindOfDouble) {
    // Set-up snaps window coordinates with round_half_away instead of a libm call: the same
    // integers on halfway values, values one ulp either side of them, and random values.
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-3e8, 3e8);
    std::vector<double> xs = {0.0,
                              -0.0,
                              0.5,
                              -0.5,
                              1.5,
                              -1.5,
                              2.5,
                              -2.5,
                              0.49999999999999994,
                              -0.49999999999999994,
                              268435456.5,
                              -268435456.5};
    for (int i = 0; i < 20000; ++i) {
        const double h = std::floor(u(rng)) + 0.5;
        xs.push_back(h);
        xs.push_back(std::nextafter(h, 0.0));
        xs.push_back(std::nextafter(h, h * 2));
        xs.push_back(u(rng));
        xs.push_back(u(rng) * 1e-6);
    }
    for (const double x : xs)
        ASSERT_EQ(pipeline::round_half_away(x), std::llround(x)) << std::hexfloat << x;
}

} // namespace
} // namespace candela::pipeline
