// The SIMD span kernel against the quad reference: the same random triangles (any size, any
// winding, random depth planes, colours beyond [0, 1] and NaN), drawn in random tiles into
// buffers of random contents with a random fast-path key each, must leave memcmp-identical
// colour and depth planes, on every Highway target the build compiles. triangle_row_span is
// checked against the per-pixel edge test it replaces.
#include "every_simd_target.hpp"
#include "pipeline/setup.hpp"
#include "pipeline/span_kernel.hpp"
#include "pipeline/triangle_span.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace candela::pipeline {
namespace {

struct RoutinePair {
    TriangleFn fast = nullptr, reference = nullptr;
};

template <ShadeModel S, DepthMode D, CompareFunc F, bool Sum>
RoutinePair pair_of() {
    return {&raster_triangle_fast<S, D, F, Sum>, &raster_triangle<&process_quad<S, D, F, Sum>>};
}

template <ShadeModel S, DepthMode D, bool Sum>
RoutinePair by_func(CompareFunc f) {
    switch (f) {
    case CompareFunc::Never:
        return pair_of<S, D, CompareFunc::Never, Sum>();
    case CompareFunc::Less:
        return pair_of<S, D, CompareFunc::Less, Sum>();
    case CompareFunc::Equal:
        return pair_of<S, D, CompareFunc::Equal, Sum>();
    case CompareFunc::LessEqual:
        return pair_of<S, D, CompareFunc::LessEqual, Sum>();
    case CompareFunc::Greater:
        return pair_of<S, D, CompareFunc::Greater, Sum>();
    case CompareFunc::NotEqual:
        return pair_of<S, D, CompareFunc::NotEqual, Sum>();
    case CompareFunc::GreaterEqual:
        return pair_of<S, D, CompareFunc::GreaterEqual, Sum>();
    case CompareFunc::Always:
        break;
    }
    return pair_of<S, D, CompareFunc::Always, Sum>();
}

template <bool Sum>
RoutinePair routines_for(DepthMode d, CompareFunc f) {
    switch (d) {
    case DepthMode::Off:
        return pair_of<ShadeModel::Smooth, DepthMode::Off, CompareFunc::Always, Sum>();
    case DepthMode::TestOnly:
        return by_func<ShadeModel::Smooth, DepthMode::TestOnly, Sum>(f);
    case DepthMode::TestAndWrite:
        break;
    }
    return by_func<ShadeModel::Smooth, DepthMode::TestAndWrite, Sum>(f);
}

constexpr int kSlots = 4 + 8; // clip position, primary rgba, secondary rgba

// The raster layout of a draw: colours interpolated, flat, or primary interpolated and the
// secondary flat.
RasterLayout layout_of(int kind) {
    RasterLayout r;
    r.primary = 0;
    r.secondary = 4;
    r.interp = kind == 0 ? 8 : (kind == 1 ? 0 : 4);
    r.flat = 8 - r.interp;
    for (int k = 0; k < 8; ++k)
        r.src[0][static_cast<std::size_t>(k)] = r.src[1][static_cast<std::size_t>(k)] =
            static_cast<std::uint8_t>(4 + k);
    return r;
}

struct Scene {
    std::mt19937 rng;
    explicit Scene(unsigned seed) : rng(seed) {}
    float uniform(float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); }
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }
    float color() {
        const int k = pick(40);
        if (k == 0) return std::numeric_limits<float>::quiet_NaN();
        if (k == 1) return std::numeric_limits<float>::infinity();
        if (k == 2) return 0.5f / 255.0f * static_cast<float>(pick(511)); // near ties
        return uniform(-0.3f, 1.3f);
    }
};

void fill_random(Framebuffer& fb, std::mt19937& rng) {
    for (int y = 0; y < fb.height(); ++y) {
        auto* c = reinterpret_cast<std::uint8_t*>(fb.color_row(y));
        for (int i = 0; i < fb.width() * 4; ++i) c[i] = static_cast<std::uint8_t>(rng());
        std::uint32_t* d = fb.depth_row(y);
        for (int x = 0; x < fb.width(); ++x)
            d[x] = x % 7 == 0 ? kDepthMax / 2 : static_cast<std::uint32_t>(rng() % (kDepthMax + 1));
    }
}

bool planes_equal(const Framebuffer& a, const Framebuffer& b, std::string& where) {
    for (int y = 0; y < a.height(); ++y) {
        const std::size_t w = static_cast<std::size_t>(a.width());
        if (std::memcmp(a.color_row(y), b.color_row(y), w * 4) != 0) {
            for (std::size_t x = 0; x < w; ++x) {
                const Rgba8 p = a.color_row(y)[x], q = b.color_row(y)[x];
                if (std::memcmp(&p, &q, 4) == 0) continue;
                where = "colour at " + std::to_string(x) + "," + std::to_string(y) + ": " +
                        std::to_string(p.r) + " " + std::to_string(p.g) + " " +
                        std::to_string(p.b) + " " + std::to_string(p.a) + " vs " +
                        std::to_string(q.r) + " " + std::to_string(q.g) + " " +
                        std::to_string(q.b) + " " + std::to_string(q.a);
                break;
            }
            return false;
        }
        if (std::memcmp(const_cast<Framebuffer&>(a).depth_row(y),
                        const_cast<Framebuffer&>(b).depth_row(y), w * 4) != 0) {
            where = "depth row " + std::to_string(y);
            return false;
        }
    }
    return true;
}

// One seed: a buffer, a run of random triangles with random keys, drawn by both routines in
// tiles of a random size (some narrower than a vector, some with a scissor-like offset).
void run(unsigned seed) {
    Scene s(seed);
    const int w = 17 + s.pick(100), h = 9 + s.pick(60);
    FramebufferConfig cfg;
    cfg.width = w;
    cfg.height = h;
    Framebuffer fast(cfg);
    fill_random(fast, s.rng);
    Framebuffer ref(fast);
    const int tile = std::array<int, 4>{3, 8, 16, 64}[static_cast<std::size_t>(s.pick(4))];
    const PixelRect bounds{s.pick(3), s.pick(3), w - s.pick(3), h - s.pick(3)};
    for (int n = 0; n < 12; ++n) {
        const int kind = s.pick(3);
        const RasterLayout lay = layout_of(kind);
        DrawContext ctx;
        ctx.bounds = bounds;
        ctx.raster = lay;
        ctx.clamp_vertex_color = s.pick(2) == 0;
        ctx.clamp_fragment_color = true;
        const bool sum = s.pick(2) == 0;
        const auto depth = static_cast<DepthMode>(s.pick(3));
        const auto func = static_cast<CompareFunc>(s.pick(8));
        const RoutinePair p =
            sum ? routines_for<true>(depth, func) : routines_for<false>(depth, func);
        float slots[3][kSlots];
        WindowVertex v[3];
        const float span = s.pick(4) == 0 ? 4.0f : 1.5f; // some much larger than the buffer
        for (int i = 0; i < 3; ++i) {
            for (int k = 0; k < 4; ++k) slots[i][k] = 0;
            slots[i][3] = 1;
            for (int k = 4; k < kSlots; ++k) slots[i][k] = s.color();
            v[i].x = s.uniform(-0.25f, span) * static_cast<float>(w);
            v[i].y = s.uniform(-0.25f, span) * static_cast<float>(h);
            v[i].z = s.uniform(-0.1f, 1.1f);
            if (n > 0 && s.pick(4) == 0) v[i].z = 0.5; // a plane equal to earlier ones
            v[i].inv_w = s.uniform(0.2f, 2.0f);
            v[i].slots = slots[i];
        }
        TriangleSetup t;
        if (!setup_triangle(v[0], v[1], v[2], lay, 0, true, slots[2], bounds, t)) continue;
        FragmentQuad qf, qr;
        for (int ty = 0; ty < h; ty += tile)
            for (int tx = 0; tx < w; tx += tile) {
                const PixelRect rect = clip_rect({tx, ty, tx + tile, ty + tile}, bounds);
                if (rect.empty()) continue;
                ctx.target = &fast;
                p.fast(t, rect, ctx, qf);
                ctx.target = &ref;
                p.reference(t, rect, ctx, qr);
            }
        std::string where;
        ASSERT_TRUE(planes_equal(fast, ref, where))
            << "seed " << seed << " triangle " << n << ": " << where << " (kind " << kind
            << ", depth " << static_cast<int>(depth) << ", func " << static_cast<int>(func)
            << ", sum " << sum << ", tile " << tile << ")";
    }
}

TEST(SpanKernel, RowSpansMatchThePerPixelEdgeTest) {
    Scene s(7);
    int compared = 0;
    for (int n = 0; n < 400; ++n) {
        const float slots[4] = {0, 0, 0, 1};
        WindowVertex v[3];
        const float scale = n % 10 == 0 ? 4000.0f : 40.0f;
        for (auto& x : v) x = {s.uniform(-scale, scale), s.uniform(-scale, scale), 0.5, 1, slots};
        TriangleSetup t;
        const PixelRect bounds{-64, -64, 64, 64};
        if (!setup_triangle(v[0], v[1], v[2], RasterLayout{}, 0, true, slots, bounds, t)) continue;
        for (int y = t.box.y0; y < t.box.y1; ++y) {
            const PixelSpan sp = triangle_row_span(t, y, t.box.x0, t.box.x1);
            for (int x = t.box.x0; x < t.box.x1; ++x) {
                const std::int64_t px = x * kSubpixel + kSubpixel / 2,
                                   py = y * kSubpixel + kSubpixel / 2;
                bool in = true;
                for (int k = 0; k < 3; ++k)
                    in &= t.dx[k] * (py - t.ay[k]) - t.dy[k] * (px - t.ax[k]) + t.bias[k] > 0;
                ASSERT_EQ(in, x >= sp.x0 && x < sp.x1)
                    << "triangle " << n << " at " << x << "," << y;
                ++compared;
            }
        }
    }
    EXPECT_GT(compared, 10000);
}

TEST(SpanKernel, FloorDivisionRoundsDown) {
    EXPECT_EQ(floor_div(7, 2), 3);
    EXPECT_EQ(floor_div(-7, 2), -4);
    EXPECT_EQ(floor_div(-8, 2), -4);
    EXPECT_EQ(floor_div(0, 5), 0);
    EXPECT_EQ(floor_div(7, -2), -4); // a negative divisor, as the line rasterizer passes
    EXPECT_EQ(floor_div(-7, -2), 3);
}

TEST(SpanKernel, MatchesTheQuadReference) {
    for (unsigned seed = 1; seed <= 150; ++seed) run(seed);
}

TEST(SpanKernel, MatchesTheQuadReferenceOnEveryCompiledTarget) {
    const auto tried = test::on_every_simd_target([] {
        for (unsigned seed = 1000; seed < 1040; ++seed) run(seed);
    });
    EXPECT_GE(tried.size(), 2u); // at least one SIMD target and the fallback
    RecordProperty("targets", test::target_names(tried));
}

} // namespace
} // namespace candela::pipeline
