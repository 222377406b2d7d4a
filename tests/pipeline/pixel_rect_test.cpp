// Pixel rectangles in the pipeline (pixel_rect.hpp): the zoom's pixel mapping, the fragments
// through the fragment stages compared with the per-stage pure functions, thread independence,
// and the raster position against the matrix arithmetic done by hand.
#include "pipeline/pixel_rect.hpp"

#include "candela/blend.hpp"
#include "candela/fog.hpp"
#include "candela/fragment_tests.hpp"
#include "candela/pipeline.hpp"
#include "candela/transforms.hpp"

#include <gtest/gtest.h>

#include <random>

namespace candela {
namespace {

TEST(ZoomAxis, PositiveZoomReplicatesGroupsFromTheLeftEdge) {
    const pipeline::ZoomAxis a = pipeline::zoom_axis(1.0, 2.0f, 3, 0, 100);
    EXPECT_EQ(a.first, 1);
    EXPECT_EQ(a.source, (std::vector<int>{0, 0, 1, 1, 2, 2}));
}

TEST(ZoomAxis, NegativeZoomRunsLeftwardsAndFractionsFollowPixelCentres) {
    const pipeline::ZoomAxis m = pipeline::zoom_axis(6.0, -2.0f, 3, 0, 100);
    EXPECT_EQ(m.first, 0);
    EXPECT_EQ(m.source, (std::vector<int>{2, 2, 1, 1, 0, 0}));
    // Centre 0.5 lies in [0.3, 1.3): pixel 0 is group 0; centre 1.5 in [1.3, 2.3): group 1.
    const pipeline::ZoomAxis f = pipeline::zoom_axis(0.3, 1.0f, 2, 0, 100);
    EXPECT_EQ(f.first, 0);
    EXPECT_EQ(f.source, (std::vector<int>{0, 1}));
    // Zoom 0.5: groups 0 and 1 share pixel 0's interval [0, 1); the later group wins.
    const pipeline::ZoomAxis h = pipeline::zoom_axis(0.0, 0.5f, 4, 0, 100);
    EXPECT_EQ(h.source, (std::vector<int>{1, 3}));
}

TEST(ZoomAxis, IsClippedAndRejectsNonFiniteInput) {
    const pipeline::ZoomAxis c = pipeline::zoom_axis(-2.0, 3.0f, 2, 0, 3);
    EXPECT_EQ(c.first, 0);
    EXPECT_EQ(c.source, (std::vector<int>{0, 1, 1}));
    EXPECT_TRUE(pipeline::zoom_axis(std::nan(""), 1.0f, 4, 0, 10).source.empty());
    EXPECT_TRUE(pipeline::zoom_axis(0.0, INFINITY, 4, 0, 10).source.empty());
    EXPECT_TRUE(pipeline::zoom_axis(0.0, 0.0f, 4, 0, 10).source.empty());
}

Rgba8 at(const Framebuffer& fb, int x, int y) {
    return fb.pixel(x, y);
}

TEST(DrawPixels, MatchesThePerStageFunctions) {
    // Fog (linear by the raster distance), alpha test, float blending, a colour mask, over a
    // prefilled buffer; every pixel against fog -> alpha test -> blend -> mask -> round.
    constexpr int W = 7, H = 5;
    FramebufferConfig cfg;
    cfg.width = W, cfg.height = H;
    Framebuffer fb(cfg);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<Rgba> dst(W * H), img(W * H);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            dst[y * W + x] = {u(rng), u(rng), u(rng), u(rng)};
            fb.store_color(x, y, dst[y * W + x]);
            dst[y * W + x] = fb.read_color(x, y); // what the buffer holds
            img[y * W + x] = {u(rng), u(rng), u(rng), u(rng)};
        }
    RenderState s;
    s.fragment.dither = false;
    s.fragment.fog.enabled = true;
    s.fragment.fog.mode = FogMode::Linear;
    s.fragment.fog.start = 0.5f, s.fragment.fog.end = 3.0f;
    s.fragment.fog.set_color({0.1f, 0.7f, 0.3f, 0.9f});
    s.fragment.alpha_test.enabled = true;
    s.fragment.alpha_test.func = CompareFunc::Greater;
    s.fragment.alpha_test.set_ref(0.3f);
    s.fragment.blend.enabled = true;
    s.fragment.blend.src_rgb = BlendFactor::SrcAlpha,
    s.fragment.blend.dst_rgb = BlendFactor::OneMinusSrcAlpha;
    s.fragment.blend.src_alpha = BlendFactor::One, s.fragment.blend.dst_alpha = BlendFactor::Zero;
    s.fragment.color_mask.b = false;
    PixelRectangle r;
    r.width = W, r.height = H;
    r.colors = img.data();
    r.fog_coord = 1.25f;
    RendererOptions opt;
    opt.threads = 1;
    opt.fixed_point_blend = false;
    Renderer renderer(opt);
    renderer.draw_pixels(s, r, fb);
    const float f = fog_factor(s.fragment.fog, 1.25f);
    int drawn = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const Rgba fogged = apply_fog(s.fragment.fog.color, f, img[y * W + x]);
            Rgba want = dst[y * W + x];
            if (alpha_test_fixed(s.fragment.alpha_test, fogged.a, 8)) {
                want = apply_color_mask(s.fragment.color_mask,
                                        blend(s.fragment.blend, fogged, dst[y * W + x]), want);
                ++drawn;
            }
            const Rgba8 got = at(fb, x, y);
            EXPECT_EQ(got.r, to_unorm8(want.r)) << x << "," << y;
            EXPECT_EQ(got.g, to_unorm8(want.g)) << x << "," << y;
            EXPECT_EQ(got.b, to_unorm8(want.b)) << x << "," << y;
            EXPECT_EQ(got.a, to_unorm8(want.a)) << x << "," << y;
        }
    EXPECT_GT(drawn, 5);
    EXPECT_LT(drawn, W * H); // the alpha test both passed and failed
}

TEST(DrawPixels, DepthTestUsesTheRectangleDepthAndBitmapCoverage) {
    FramebufferConfig cfg;
    cfg.width = 4, cfg.height = 2, cfg.depth_bits = 24;
    Framebuffer fb(cfg);
    fb.clear_depth(0.5);
    RenderState s;
    s.fragment.dither = false;
    s.depth.test_enabled = true;
    s.depth.func = CompareFunc::Less;
    const std::uint8_t coverage[4] = {1, 0, 1, 1};
    const float depths[4] = {0.25f, 0.25f, 0.75f, 0.4f};
    PixelRectangle r;
    r.width = 4, r.height = 1;
    r.coverage = coverage;
    r.depths = depths;
    r.color = {1.0f, 0.5f, 0.0f, 1.0f};
    Renderer renderer(RendererOptions{1, true});
    renderer.draw_pixels(s, r, fb);
    EXPECT_EQ(at(fb, 0, 0).r, 255); // covered, 0.25 < 0.5
    EXPECT_EQ(at(fb, 1, 0).r, 0);   // not covered
    EXPECT_EQ(at(fb, 2, 0).r, 0);   // 0.75 fails
    EXPECT_EQ(at(fb, 3, 0).g, 128); // 0.4 passes
    EXPECT_EQ(fb.depth(0, 0), depth_to_fixed(0.25));
    EXPECT_EQ(fb.depth(2, 0), depth_to_fixed(0.5));
    EXPECT_EQ(at(fb, 0, 1).r, 0); // row 1 untouched
}

TEST(DrawPixels, TheImageDoesNotDependOnTheThreadCount) {
    constexpr int W = 300, H = 170;
    std::vector<Rgba> img(57 * 41);
    for (std::size_t i = 0; i < img.size(); ++i)
        img[i] = {float(i % 57) / 56.0f, float(i / 57) / 40.0f, float(i % 7) / 6.0f, 0.6f};
    RenderState s;
    s.fragment.blend.enabled = true;
    s.fragment.blend.src_rgb = BlendFactor::SrcAlpha,
    s.fragment.blend.dst_rgb = BlendFactor::OneMinusSrcAlpha;
    s.scissor.enabled = true;
    s.scissor.rect = {3, 5, 280, 150};
    PixelRectangle r;
    r.width = 57, r.height = 41;
    r.x = 290.5, r.y = 1.25;
    r.zoom_x = -4.5f, r.zoom_y = 3.75f;
    r.colors = img.data();
    FramebufferConfig cfg;
    cfg.width = W, cfg.height = H;
    Framebuffer one(cfg), four(cfg);
    one.clear_color({0.2f, 0.3f, 0.4f, 1.0f});
    four.clear_color({0.2f, 0.3f, 0.4f, 1.0f});
    Renderer r1(RendererOptions{1, true}), r4(RendererOptions{4, true});
    r1.draw_pixels(s, r, one);
    r4.draw_pixels(s, r, four);
    int changed = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            ASSERT_EQ(one.pixel(x, y), four.pixel(x, y)) << x << "," << y;
            changed += one.pixel(x, y).r != 51;
        }
    EXPECT_GT(changed, 20000);
    EXPECT_EQ(one.pixel(2, 50).r, 51); // left of the scissor box
}

TEST(StencilPixels, OnlyTheWriteMaskAndScissorApply) {
    FramebufferConfig cfg;
    cfg.width = 3, cfg.height = 1, cfg.stencil_bits = 8;
    Framebuffer fb(cfg);
    for (int x = 0; x < 3; ++x) fb.set_stencil(x, 0, 0xA5);
    RenderState s;
    s.fragment.stencil.front.write_mask = 0x0F;
    s.scissor.enabled = true;
    s.scissor.rect = {0, 0, 2, 1};
    const std::uint32_t v[3] = {0x3C, 0x01, 0xFF};
    StencilRectangle r{3, 1, 0, 0, 1, 1, v};
    Renderer renderer(RendererOptions{1, true});
    renderer.draw_stencil_pixels(s, r, fb);
    EXPECT_EQ(fb.stencil(0, 0), 0xACu); // high nibble kept
    EXPECT_EQ(fb.stencil(1, 0), 0xA1u);
    EXPECT_EQ(fb.stencil(2, 0), 0xA5u); // scissored
}

TEST(RasterPosition, MatchesTheMatrixArithmetic) {
    RenderState s;
    s.transform.modelview = translation(0.5f, -0.25f, -3.0f);
    s.transform.projection = frustum(-1, 1, -1, 1, 1, 10); // z_c = -11/9 z_e - 20/9, w_c = -z_e
    s.viewport.rect = ViewportRect{10, 20, 200, 100};
    s.viewport.depth_near = 0.25, s.viewport.depth_far = 0.75;
    RasterPosInput in;
    in.position = {0.25f, 0.5f, 0.0f, 1.0f};
    in.color = {0.9f, 1.5f, -0.5f, 0.5f}; // clamped like a vertex colour
    const RasterPosition rp = transform_raster_position(s, in, RasterPosition{}, 300, 300);
    ASSERT_TRUE(rp.valid);
    // eye (0.75, 0.25, -3); clip (0.75, 0.25, 33/9 - 20/9 = 13/9, 3).
    const double xn = 0.75 / 3, yn = 0.25 / 3, zn = (13.0 / 9.0) / 3;
    EXPECT_NEAR(rp.window.x, 10 + (xn + 1) * 100, 1e-4);
    EXPECT_NEAR(rp.window.y, 20 + (yn + 1) * 50, 1e-4);
    EXPECT_NEAR(rp.window.z, 0.5 + zn * 0.25, 1e-6);
    EXPECT_NEAR(rp.window.w, 3.0, 1e-6);
    EXPECT_NEAR(rp.distance, std::sqrt(0.75 * 0.75 + 0.25 * 0.25 + 9.0), 1e-5);
    EXPECT_FLOAT_EQ(rp.color.r, 0.9f);
    EXPECT_FLOAT_EQ(rp.color.g, 1.0f);
    EXPECT_FLOAT_EQ(rp.color.b, 0.0f);
    // Behind the eye: outside the view volume.
    in.position = {0, 0, 5, 1};
    const RasterPosition behind = transform_raster_position(s, in, rp, 300, 300);
    EXPECT_FALSE(behind.valid);
    EXPECT_FLOAT_EQ(behind.window.x, rp.window.x);
}

} // namespace
} // namespace candela

namespace candela {
namespace {

// The row-by-row path of plain RGBA8 pixel rectangles against the quad chain: an alpha test
// that always passes keeps the chain (an extra stage) and changes no pixel, so the two images
// must be identical, over random images, positions, zooms, scissors and bitmaps.
TEST(DrawPixels, TheRowPathDrawsWhatTheChainDraws) {
    std::mt19937 rng(21);
    std::uniform_real_distribution<float> u(-0.2f, 1.2f);
    for (int trial = 0; trial < 200; ++trial) {
        const int W = 1 + static_cast<int>(rng() % 40), H = 1 + static_cast<int>(rng() % 30);
        const int w = 1 + static_cast<int>(rng() % 20), h = 1 + static_cast<int>(rng() % 12);
        std::vector<Rgba> img(static_cast<std::size_t>(w * h));
        for (Rgba& c : img) c = {u(rng), u(rng), u(rng), u(rng)};
        std::vector<std::uint8_t> bits(img.size());
        for (auto& b : bits) b = static_cast<std::uint8_t>(rng() % 4 != 0);
        PixelRectangle r;
        r.width = w, r.height = h;
        r.colors = img.data();
        if (trial % 3 == 0) r.coverage = bits.data();
        r.x = std::uniform_real_distribution<double>(-5.0, W)(rng);
        r.y = std::uniform_real_distribution<double>(-5.0, H)(rng);
        const float zooms[] = {1.0f, 2.0f, -1.0f, 0.5f, 1.5f, -2.5f};
        r.zoom_x = zooms[rng() % 6], r.zoom_y = zooms[rng() % 6];
        RenderState plain;
        plain.fragment.dither = trial % 2 == 0; // changes nothing at 8 bits
        if (trial % 4 == 1) {
            plain.scissor.enabled = true;
            plain.scissor.rect = {static_cast<int>(rng() % 8), static_cast<int>(rng() % 8),
                                  static_cast<int>(rng() % 30), static_cast<int>(rng() % 20)};
        }
        RenderState chained = plain;
        chained.fragment.alpha_test.enabled = true;
        chained.fragment.alpha_test.func = CompareFunc::Always;
        FramebufferConfig cfg;
        cfg.width = W, cfg.height = H;
        Framebuffer a(cfg), b(cfg);
        a.clear_color({0.3f, 0.6f, 0.9f, 0.5f});
        b.clear_color({0.3f, 0.6f, 0.9f, 0.5f});
        RendererOptions opt;
        opt.threads = 1 + trial % 2;
        Renderer renderer(opt);
        renderer.draw_pixels(plain, r, a);
        renderer.draw_pixels(chained, r, b);
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x)
                ASSERT_EQ(a.pixel(x, y), b.pixel(x, y))
                    << "trial " << trial << " at " << x << "," << y;
    }
}

TEST(DrawPixels, Rgba8BytesDrawWhatTheirFloatsDraw) {
    // The same image as RGBA8 codes (rows padded) and as the floats unpacking gives (k / 255 in
    // double, rounded), through the byte copy (a chain that only stores), the general chain
    // (alpha test ALWAYS) and blending: identical buffers, and the copy equals the chain.
    std::mt19937 rng(2112);
    for (int trial = 0; trial < 150; ++trial) {
        const int W = 1 + static_cast<int>(rng() % 40), H = 1 + static_cast<int>(rng() % 30);
        const int w = 1 + static_cast<int>(rng() % 20), h = 1 + static_cast<int>(rng() % 12);
        const int pitch = 4 * w + static_cast<int>(rng() % 3) * 4;
        std::vector<std::uint8_t> bytes(static_cast<std::size_t>(pitch * h));
        for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
        std::vector<Rgba> floats;
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                const std::uint8_t* p = &bytes[static_cast<std::size_t>(j * pitch + 4 * i)];
                floats.push_back(
                    {static_cast<float>(p[0] / 255.0), static_cast<float>(p[1] / 255.0),
                     static_cast<float>(p[2] / 255.0), static_cast<float>(p[3] / 255.0)});
            }
        PixelRectangle as_bytes;
        as_bytes.width = w, as_bytes.height = h;
        as_bytes.x = std::uniform_real_distribution<double>(-5.0, W)(rng);
        as_bytes.y = std::uniform_real_distribution<double>(-5.0, H)(rng);
        const float zooms[] = {1.0f, 1.0f, 2.0f, -1.0f, 0.5f, -2.5f};
        as_bytes.zoom_x = zooms[rng() % 6], as_bytes.zoom_y = zooms[rng() % 6];
        PixelRectangle as_floats = as_bytes;
        as_bytes.rgba8 = bytes.data(), as_bytes.rgba8_row_bytes = pitch;
        as_floats.colors = floats.data();
        RenderState state;
        if (trial % 4 == 1) {
            state.scissor.enabled = true;
            state.scissor.rect = {static_cast<int>(rng() % 8), static_cast<int>(rng() % 8),
                                  static_cast<int>(rng() % 30), static_cast<int>(rng() % 20)};
        }
        if (trial % 3 == 1) {
            state.fragment.alpha_test.enabled = true;
            state.fragment.alpha_test.func = CompareFunc::Always;
        }
        if (trial % 3 == 2) {
            state.fragment.blend.enabled = true;
            state.fragment.blend.src_rgb = BlendFactor::SrcAlpha;
            state.fragment.blend.dst_rgb = BlendFactor::OneMinusSrcAlpha;
        }
        FramebufferConfig cfg;
        cfg.width = W, cfg.height = H;
        Framebuffer a(cfg), b(cfg), c(cfg);
        for (Framebuffer* fb : {&a, &b, &c}) fb->clear_color({0.3f, 0.6f, 0.9f, 0.5f});
        RendererOptions opt;
        opt.threads = 1 + trial % 2;
        Renderer renderer(opt);
        renderer.draw_pixels(state, as_bytes, a);
        renderer.draw_pixels(state, as_floats, b);
        RenderState chained = state; // the bytes through the chain, whatever the state
        chained.fragment.alpha_test.enabled = true;
        chained.fragment.alpha_test.func = CompareFunc::Always;
        renderer.draw_pixels(chained, as_bytes, c);
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                ASSERT_EQ(a.pixel(x, y), b.pixel(x, y))
                    << "trial " << trial << " at " << x << "," << y;
                ASSERT_EQ(a.pixel(x, y), c.pixel(x, y))
                    << "trial " << trial << " at " << x << "," << y;
            }
    }
}

} // namespace
} // namespace candela
