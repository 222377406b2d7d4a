// Threads: the same draws give bit-identical colour and depth for 1, 2 and 4 worker threads, and
// CANDELA_THREADS is read when no count is given.
#include "pipeline_test_util.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <utility>
#include <vector>

namespace candela {
namespace {

using namespace test;

void scene(Renderer& r, Framebuffer& fb) {
    fb.clear_color({0.1f, 0.1f, 0.1f, 1});
    fb.clear_depth(1.0);
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> pos(-20, 220), z(-1, 1), c(0, 1);
    RenderState s = window_state(200, 150);
    s.depth.test_enabled = true;
    s.depth.func = CompareFunc::LessEqual;
    const PrimitiveType types[] = {PrimitiveType::Triangles, PrimitiveType::Lines,
                                   PrimitiveType::Points, PrimitiveType::TriangleStrip};
    for (int d = 0; d < 12; ++d) {
        Mesh m;
        for (int i = 0; i < 3000; ++i)
            m.vertex(pos(rng), pos(rng), z(rng), Rgba{c(rng), c(rng), c(rng), 1});
        s.raster.shade_model = d % 3 ? ShadeModel::Smooth : ShadeModel::Flat;
        s.raster.point_size = static_cast<float>(1 + d % 4);
        s.raster.line_width = static_cast<float>(1 + d % 3);
        s.depth.test_enabled = d % 5 != 0; // draws without the test overwrite in order
        r.draw(s, types[d % 4], m.stream(), fb);
    }
}

TEST(Threads, ImageIsBitIdenticalFor124Threads) {
    Framebuffer one(200, 150), two(200, 150), four(200, 150);
    Renderer r1(RendererOptions{1}), r2(RendererOptions{2}), r4(RendererOptions{4});
    EXPECT_EQ(r4.thread_count(), 4);
    scene(r1, one);
    scene(r2, two);
    scene(r4, four);
    save(one, "threads_scene");
    int diff2 = 0, diff4 = 0;
    for (int y = 0; y < 150; ++y)
        for (int x = 0; x < 200; ++x) {
            diff2 += one.pixel(x, y) != two.pixel(x, y) || one.depth(x, y) != two.depth(x, y);
            diff4 += one.pixel(x, y) != four.pixel(x, y) || one.depth(x, y) != four.depth(x, y);
        }
    EXPECT_EQ(diff2, 0);
    EXPECT_EQ(diff4, 0);
}

// Draws large enough to be set up in parallel (Renderer::draw splits the primitives of
// splittable types into consecutive ranges): every such type, unordered blending without a
// depth test (any change of order shows), flat shading, polygon mode LINE with a stipple,
// polygon offset and clipped geometry; the same image, depth and sample count at 1, 2 and 3
// threads. `indexed`: each draw through indices 0..n-1; `quads` false leaves the quads out
// (indexed quads are cut along the other diagonal, as in Mesa).
void large_scene(Renderer& r, Framebuffer& fb, bool indexed = false, bool quads = true) {
    fb.clear_color({0.1f, 0.1f, 0.1f, 1});
    fb.clear_depth(1.0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> pos(-30, 230), z(-1.3f, 1.3f), c(0, 1);
    const PrimitiveType types[] = {PrimitiveType::Triangles,   PrimitiveType::TriangleStrip,
                                   PrimitiveType::TriangleFan, PrimitiveType::Quads,
                                   PrimitiveType::QuadStrip,   PrimitiveType::Points,
                                   PrimitiveType::Lines};
    for (int d = 0; d < 10; ++d) {
        RenderState s = window_state(200, 150);
        s.depth.test_enabled = d % 2 == 0;
        s.fragment.blend.enabled = d % 2 == 1;
        s.fragment.blend.src_rgb = BlendFactor::SrcAlpha;
        s.fragment.blend.dst_rgb = BlendFactor::OneMinusSrcAlpha;
        s.raster.shade_model = d % 3 == 0 ? ShadeModel::Flat : ShadeModel::Smooth;
        if (d % 4 == 3) {
            s.raster.front_mode = s.raster.back_mode = PolygonMode::Line;
            s.raster_ops.line_stipple.enabled = true;
            s.raster_ops.line_stipple.pattern = 0x3F17;
        }
        if (d % 5 == 1) {
            s.raster_ops.offset.fill = true;
            s.raster_ops.offset.factor = 1.5f;
            s.raster_ops.offset.units = 2.0f;
        }
        Mesh m;
        for (int i = 0; i < 13000; ++i) {
            m.vertex(pos(rng), pos(rng), z(rng), Rgba{c(rng), c(rng), c(rng), 0.6f});
            if (indexed) m.indices.push_back(static_cast<std::uint32_t>(i));
        }
        if (quads || types[d % 7] != PrimitiveType::Quads) r.draw(s, types[d % 7], m.stream(), fb);
    }
}

TEST(Threads, LargeDrawsSetUpInParallelGiveTheSameImage) {
    Framebuffer one(200, 150), two(200, 150), three(200, 150);
    Renderer r1(RendererOptions{1}), r2(RendererOptions{2}), r3(RendererOptions{3});
    large_scene(r1, one);
    large_scene(r2, two);
    large_scene(r3, three);
    EXPECT_EQ(r1.samples_passed(), r2.samples_passed());
    EXPECT_EQ(r1.samples_passed(), r3.samples_passed());
    int diff2 = 0, diff3 = 0, drawn = 0;
    for (int y = 0; y < 150; ++y)
        for (int x = 0; x < 200; ++x) {
            diff2 += one.pixel(x, y) != two.pixel(x, y) || one.depth(x, y) != two.depth(x, y);
            diff3 += one.pixel(x, y) != three.pixel(x, y) || one.depth(x, y) != three.depth(x, y);
            drawn += one.pixel(x, y) != Rgba8{26, 26, 26, 255};
        }
    EXPECT_EQ(diff2, 0);
    EXPECT_EQ(diff3, 0);
    EXPECT_GT(drawn, 25000);
}

TEST(Threads, VertexStageByRoundsDrawsWhatTheWholeStreamDraws) {
    // Large unindexed draws of independent primitives run the vertex stage a round of
    // primitives at a time (renderer.cpp); the same draws through indices 0..n-1 transform every
    // vertex first. Colour, depth and samples must agree, at 1 and 2 threads.
    for (const int threads : {1, 2}) {
        Framebuffer rounds(200, 150), whole(200, 150);
        Renderer a(RendererOptions{threads}), b(RendererOptions{threads});
        large_scene(a, rounds, false, false);
        large_scene(b, whole, true, false);
        EXPECT_EQ(a.samples_passed(), b.samples_passed());
        int diff = 0;
        for (int y = 0; y < 150; ++y)
            for (int x = 0; x < 200; ++x)
                diff += rounds.pixel(x, y) != whole.pixel(x, y) ||
                        rounds.depth(x, y) != whole.depth(x, y);
        EXPECT_EQ(diff, 0) << threads << " threads";
    }
}

// One renderer drawing into targets of other sizes in turn (its tile bins change grid and keep
// only the list of tiles they touched): each image is the one a fresh renderer draws.
TEST(Threads, ARendererMovingBetweenTargetSizesDrawsWhatAFreshOneDraws) {
    Renderer shared(RendererOptions{2});
    for (const auto& [w, h] :
         {std::pair{200, 150}, std::pair{64, 64}, std::pair{130, 300}, std::pair{200, 150}}) {
        Framebuffer a(w, h), b(w, h);
        Renderer fresh(RendererOptions{2});
        for (Renderer* r : {&shared, &fresh}) {
            Framebuffer& fb = r == &shared ? a : b;
            fb.clear_color({0.1f, 0.1f, 0.1f, 1});
            fb.clear_depth(1.0);
            RenderState s = window_state(w, h);
            s.depth.test_enabled = true;
            std::mt19937 rng(static_cast<unsigned>(w * h));
            std::uniform_real_distribution<float> px(-10.0f, static_cast<float>(w + 10)),
                py(-10.0f, static_cast<float>(h + 10)), z(-1, 1), c(0, 1);
            for (int d = 0; d < 3; ++d) {
                Mesh m;
                for (int i = 0; i < 600 * (d + 1); ++i)
                    m.vertex(px(rng), py(rng), z(rng), Rgba{c(rng), c(rng), c(rng), 1});
                r->draw(s, d == 1 ? PrimitiveType::Lines : PrimitiveType::Triangles, m.stream(),
                        fb);
            }
        }
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                ASSERT_EQ(a.pixel(x, y), b.pixel(x, y)) << w << "x" << h << " at " << x << "," << y;
    }
}

// Progress (RendererOptions::on_tile_row): the tiles drawn a row at a time, reported after each
// row, give the same image.
TEST(Threads, TileRowProgressReportsEveryRowAndKeepsTheImage) {
    Framebuffer plain(200, 150), reported(200, 150);
    Renderer r1(RendererOptions{1});
    std::vector<std::pair<int, int>> calls;
    RendererOptions options;
    options.threads = 2;
    options.on_tile_row = [&](int done, int rows) { calls.emplace_back(done, rows); };
    Renderer r2(std::move(options));
    scene(r1, plain);
    scene(r2, reported);
    int diff = 0;
    for (int y = 0; y < 150; ++y)
        for (int x = 0; x < 200; ++x)
            diff += plain.pixel(x, y) != reported.pixel(x, y) ||
                    plain.depth(x, y) != reported.depth(x, y);
    EXPECT_EQ(diff, 0);
    // 150 rows of pixels are 3 rows of 64-pixel tiles; each of the 12 draws flushes at least
    // once, and every flush reports rows 1, 2, 3 in order.
    ASSERT_GE(calls.size(), 12u * 3u);
    ASSERT_EQ(calls.size() % 3, 0u);
    for (std::size_t i = 0; i < calls.size(); ++i) {
        EXPECT_EQ(calls[i].first, static_cast<int>(i % 3) + 1) << i;
        EXPECT_EQ(calls[i].second, 3) << i;
    }
}

TEST(Threads, EnvironmentVariableSetsTheDefaultCount) {
    ::setenv("CANDELA_THREADS", "3", 1);
    EXPECT_EQ(Renderer().thread_count(), 3);
    EXPECT_EQ(Renderer(RendererOptions{2}).thread_count(), 2); // explicit wins
    ::setenv("CANDELA_THREADS", "lots", 1);
    EXPECT_THROW(Renderer(), DrawError);
    ::unsetenv("CANDELA_THREADS");
    EXPECT_EQ(Renderer().thread_count(), 1);
    EXPECT_THROW(Renderer(RendererOptions{-1}), DrawError);
}

} // namespace
} // namespace candela
