// Renderer::clear splits a clear into the workers' column strips; the result must be the
// framebuffer's own clear, byte for byte: every plane, with scissor boxes that cut strips,
// colour masks, dithered few-bit formats, depth and stencil masks and the accumulation buffer.
#include "candela/pipeline.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace candela {
namespace {

bool same_planes(const Framebuffer& a, const Framebuffer& b) {
    const auto row_bytes = static_cast<std::size_t>(a.width() * a.format_info().bytes_per_pixel);
    for (int y = 0; y < a.height(); ++y) {
        if (std::memcmp(a.color_row_bytes(y), b.color_row_bytes(y), row_bytes) != 0) return false;
        for (int x = 0; x < a.width(); ++x) {
            if (a.depth(x, y) != b.depth(x, y) || a.stencil(x, y) != b.stencil(x, y)) return false;
            if (a.has_accum() && a.accum_buffer().raw_at(x, y) != b.accum_buffer().raw_at(x, y))
                return false;
        }
    }
    return true;
}

TEST(ClearStrips, EqualsTheWholeClear) {
    std::mt19937 rng(11);
    auto uniform = [&](float lo, float hi) {
        return std::uniform_real_distribution<float>(lo, hi)(rng);
    };
    for (int threads : {2, 3}) {
        Renderer r(RendererOptions{threads});
        for (const PixelFormat format :
             {PixelFormat::Rgba8, PixelFormat::Rgb565, PixelFormat::Rgba16F}) {
            for (int n = 0; n < 12; ++n) {
                FramebufferConfig c{300 + n * 7, 260, format};
                c.stencil_bits = 8;
                c.accum_bits = format == PixelFormat::Rgba8 ? 16 : 0;
                Framebuffer strips(c);
                ClearRequest q;
                q.color = q.depth = q.stencil = true;
                q.accum = c.accum_bits > 0;
                q.color_value = {uniform(0, 1), uniform(0, 1), uniform(0, 1), uniform(0, 1)};
                q.depth_value = uniform(0, 1);
                q.stencil_value = static_cast<int>(rng() % 256);
                q.stencil_mask = rng() % 2 ? ~0u : 0x5Au;
                q.accum_value = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
                q.dither = n % 2 == 0;
                if (n % 3 == 1) q.color_mask = {true, false, true, n % 2 == 0};
                q.depth_mask = n % 4 != 3;
                if (n % 3 != 0) // boxes that cut strips, and one hanging over the edges
                    q.scissor = ViewportRect{
                        static_cast<int>(rng() % 200) - 20, static_cast<int>(rng() % 100),
                        static_cast<int>(rng() % 400), static_cast<int>(rng() % 300)};
                ClearRequest first = q; // some content for the masks to keep
                first.scissor.reset();
                first.color_mask = {};
                first.depth_mask = true;
                first.stencil_mask = ~0u;
                first.color_value = {0.3f, 0.6f, 0.9f, 0.5f};
                first.stencil_value = 0xC3;
                first.depth_value = 0.25;
                strips.clear(first);
                Framebuffer whole(strips);
                r.clear(q, strips);
                whole.clear(q);
                EXPECT_TRUE(same_planes(strips, whole))
                    << threads << " threads, format " << static_cast<int>(format) << ", case " << n;
            }
        }
    }
}

} // namespace
} // namespace candela
