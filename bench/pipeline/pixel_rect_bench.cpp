// Pixel rectangles: a full 512x512 glDrawPixels-style image per iteration (plain, and blended
// with a zoom of 2 from a 256x256 image), at 1 and 2 threads (the argument). Pixels per second.
#include "candela/pipeline.hpp"

#include <benchmark/benchmark.h>

#include <vector>

namespace candela {
namespace {

constexpr int kSize = 512;

void run(benchmark::State& st, bool blended) {
    const int image = blended ? kSize / 2 : kSize;
    std::vector<Rgba> colors(static_cast<std::size_t>(image) * image);
    for (std::size_t i = 0; i < colors.size(); ++i)
        colors[i] = {float(i % 251) / 250.0f, float(i % 241) / 240.0f, 0.5f, 0.75f};
    RenderState s;
    s.fragment.dither = false;
    s.fragment.blend.enabled = blended;
    s.fragment.blend.src_rgb = BlendFactor::SrcAlpha;
    s.fragment.blend.dst_rgb = BlendFactor::OneMinusSrcAlpha;
    PixelRectangle r;
    r.width = r.height = image;
    r.zoom_x = r.zoom_y = blended ? 2.0f : 1.0f;
    r.colors = colors.data();
    FramebufferConfig cfg;
    cfg.width = cfg.height = kSize;
    Framebuffer fb(cfg);
    Renderer renderer(RendererOptions{static_cast<int>(st.range(0)), true});
    for (auto _ : st) {
        renderer.draw_pixels(s, r, fb);
        benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(st.iterations() * kSize * kSize);
}

void BM_DrawPixelsFullScreen(benchmark::State& st) {
    run(st, false);
}
void BM_DrawPixelsZoomedBlended(benchmark::State& st) {
    run(st, true);
}
BENCHMARK(BM_DrawPixelsFullScreen)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DrawPixelsZoomedBlended)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

} // namespace
} // namespace candela
