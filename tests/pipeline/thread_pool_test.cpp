// The worker pool runs every index exactly once and carries a job's exception back to the
// caller; a Renderer's steady-state draws allocate nothing (counted by a replaced operator new,
// which only counts while a test asks it to; not in sanitizer builds, which own operator new).
#include "pipeline/thread_pool.hpp"
#include "pipeline_test_util.hpp"
#include "textured_scene.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <stdexcept>

#ifndef __SANITIZE_ADDRESS__
#define CANDELA_COUNT_ALLOCATIONS 1
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
} // namespace

void* operator new(std::size_t n) {
    if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
#endif

namespace candela {
namespace {

using namespace test;

TEST(ThreadPoolTest, RunsEveryIndexOnceOnEveryPoolSize) {
    for (int threads : {1, 2, 4}) {
        pipeline::ThreadPool pool(threads);
        for (int round = 0; round < 20; ++round) {
            std::vector<std::atomic<int>> hits(1000);
            pool.run(hits.size(), [&](std::size_t i, int worker) {
                ASSERT_LT(worker, threads);
                hits[i].fetch_add(1);
            });
            for (auto& h : hits) ASSERT_EQ(h.load(), 1);
        }
    }
}

TEST(ThreadPoolTest, AJobsExceptionReachesTheCaller) {
    pipeline::ThreadPool pool(3);
    EXPECT_THROW(pool.run(100,
                          [](std::size_t i, int) {
                              if (i == 37) throw std::runtime_error("job 37");
                          }),
                 std::runtime_error);
    std::atomic<int> n{0}; // the pool still works afterwards
    pool.run(10, [&](std::size_t, int) { n.fetch_add(1); });
    EXPECT_EQ(n.load(), 10);
}

TEST(ThreadPoolTest, OwnedPartsRunEveryIndexOnceAndStartWithTheirWorker) {
    for (int threads : {1, 2, 3}) {
        pipeline::ThreadPool pool(threads);
        for (int round = 0; round < 20; ++round) {
            // Uneven parts, one empty: the others must take over what a busy worker has left.
            std::vector<std::size_t> parts{0};
            for (int w = 0; w < threads; ++w)
                parts.push_back(parts.back() +
                                (w == 1 ? 0 : 200u * (static_cast<unsigned>(w) + 1)));
            std::vector<std::atomic<int>> hits(parts.back());
            std::vector<std::atomic<int>> first_by(static_cast<std::size_t>(threads));
            for (auto& f : first_by) f = -1;
            pool.run_owned(parts, [&](std::size_t i, int worker) {
                ASSERT_LT(worker, threads);
                hits[i].fetch_add(1);
                int none = -1; // the first item each worker takes
                first_by[static_cast<std::size_t>(worker)].compare_exchange_strong(
                    none, static_cast<int>(i));
            });
            for (auto& h : hits) ASSERT_EQ(h.load(), 1);
            // A worker with a part of its own starts at the front of it.
            for (int w = 0; w < threads; ++w) {
                const int f = first_by[static_cast<std::size_t>(w)].load();
                const auto own = static_cast<std::size_t>(w);
                if (f >= 0 && parts[own] < parts[own + 1]) {
                    EXPECT_EQ(static_cast<std::size_t>(f), parts[own]) << "worker " << w;
                }
            }
        }
    }
}

TEST(ThreadPoolTest, OwnedPartsAreChecked) {
    pipeline::ThreadPool pool(2);
    const auto nothing = [](std::size_t, int) {};
    const std::vector<std::size_t> too_few{0, 4}, decreasing{0, 5, 3}, offset{1, 2, 3};
    EXPECT_THROW(pool.run_owned(too_few, nothing), std::invalid_argument);
    EXPECT_THROW(pool.run_owned(decreasing, nothing), std::invalid_argument);
    EXPECT_THROW(pool.run_owned(offset, nothing), std::invalid_argument);
    const std::vector<std::size_t> parts{0, 50, 100};
    EXPECT_THROW(pool.run_owned(parts,
                                [](std::size_t i, int) {
                                    if (i == 70) throw std::runtime_error("job 70");
                                }),
                 std::runtime_error);
    std::atomic<int> n{0};
    pool.run_owned(parts, [&](std::size_t, int) { n.fetch_add(1); });
    EXPECT_EQ(n.load(), 100);
}

#ifdef CANDELA_COUNT_ALLOCATIONS
TEST(SteadyState, RepeatedDrawsAllocateNothing) {
    Renderer r(RendererOptions{2});
    Framebuffer fb(130, 70);
    RenderState s = window_state(130, 70);
    s.depth.test_enabled = true;
    Mesh m;
    for (int i = 0; i < 3000; ++i)
        m.vertex(static_cast<float>((i * 37) % 140), static_cast<float>((i * 11) % 80), 0,
                 Rgba{1, 0.5f, 0.25f, 1});
    const VertexStream v = m.stream();
    r.draw(s, PrimitiveType::Triangles, v, fb); // warm-up: buffers grow, routines are cached
    r.draw(s, PrimitiveType::Lines, v, fb);
    g_allocations = 0;
    g_counting = true;
    for (int i = 0; i < 3; ++i) {
        r.draw(s, PrimitiveType::Triangles, v, fb);
        r.draw(s, PrimitiveType::Lines, v, fb);
    }
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0);
}

TEST(SteadyState, FragmentChainDrawsAllocateNothing) {
    // Texturing, fog, alpha test, stencil, blending into RGB565: the general stage chain.
    Renderer r(RendererOptions{2});
    FramebufferConfig c{130, 70, PixelFormat::Rgb565};
    c.stencil_bits = 8;
    Framebuffer fb(c);
    RenderState s = window_state(130, 70);
    bind_texture(s, 0, texture_2d(4, 4, distinct_texels(4, 4), kTexRgba8, MinFilter::Linear));
    s.fragment.fog.enabled = true;
    s.fragment.alpha_test.enabled = true;
    s.fragment.stencil.enabled = true;
    s.fragment.stencil.front.depth_pass = StencilOp::Incr;
    s.fragment.blend.enabled = true;
    s.depth.test_enabled = true;
    TexMesh m;
    for (int i = 0; i < 3000; ++i)
        m.vertex(static_cast<float>((i * 37) % 140), static_cast<float>((i * 11) % 80), 0,
                 Rgba{1, 0.5f, 0.25f, 1}, {i * 0.01f, i * 0.02f, 0, 1});
    const VertexStream v = m.stream();
    r.draw(s, PrimitiveType::Triangles, v, fb);
    g_allocations = 0;
    g_counting = true;
    for (int i = 0; i < 3; ++i) r.draw(s, PrimitiveType::Triangles, v, fb);
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0);
}
#endif

} // namespace
} // namespace candela
