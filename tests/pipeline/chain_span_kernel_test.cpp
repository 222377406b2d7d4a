// The span chain kernel against the quad chain it replaces: random mipmapped textures (power of
// two to repeat, any size to clamp, GL_CLAMP's border colour), every filter pair, LOD bias and
// clamps, one or two units, every environment mode (the kernel takes all but BLEND, which checks
// the routing), random perspective triangles with texture coordinates from tiny to beyond the
// kernel's 32-bit range (those steps take the reference), colour sum, every fog mode per fragment
// and per vertex, the alpha test, every blend factor and equation, two-sided stencil with every
// function and operation and masks (with colour writes off too), depth tests early and late on 16-
// and 24-bit buffers of random contents, flat and smooth colours, untextured draws, RGBA8 and
// RGB565 (dithered or not) and RGBA32F (clamped or not) targets. Colour, depth and stencil planes
// must be identical, on every compiled Highway target.
#include "every_simd_target.hpp"
#include "pipeline/chain_span_kernel.hpp"
#include "pipeline/fragment_program.hpp"
#include "pipeline/setup.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace candela::pipeline {
namespace {

constexpr TextureFormat kRgba8{BaseFormat::Rgba, TexelPrecision::Bits8};

struct Random {
    std::mt19937 rng;
    explicit Random(unsigned seed) : rng(seed) {}
    float uniform(float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); }
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }
};

std::shared_ptr<Texture> random_texture(Random& r, bool pot) {
    const int w = pot ? 1 << r.pick(8) : 1 + r.pick(70);
    const int h = pot ? 1 << r.pick(8) : 1 + r.pick(70);
    std::vector<Rgba> texels;
    for (int i = 0; i < w * h; ++i)
        texels.push_back(
            {static_cast<float>(r.pick(256)) / 255.0f, static_cast<float>(r.pick(256)) / 255.0f,
             static_cast<float>(r.pick(256)) / 255.0f, static_cast<float>(r.pick(256)) / 255.0f});
    auto t = std::make_shared<Texture>(TextureTarget::Texture2D);
    t->set_image(0, TextureImage(w, h, kRgba8, texels));
    t->generate_mipmaps();
    SamplerParams p;
    p.min_filter = static_cast<MinFilter>(r.pick(6));
    p.mag_filter = r.pick(2) ? MagFilter::Linear : MagFilter::Nearest;
    // REPEAT (power-of-two sizes), CLAMP_TO_EDGE, GL_CLAMP; MIRRORED_REPEAT and CLAMP_TO_BORDER
    // now and then (the quad chain's: they check the routing).
    const WrapMode wraps[5] = {WrapMode::Repeat, WrapMode::ClampToEdge, WrapMode::Clamp,
                               WrapMode::MirroredRepeat, WrapMode::ClampToBorder};
    const auto wrap = [&] { return wraps[pot ? r.pick(r.pick(6) == 0 ? 5 : 3) : 1 + r.pick(2)]; };
    p.wrap_s = wrap();
    p.wrap_t = wrap();
    if (r.pick(2) == 0) p.border_color = {r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1), 1};
    if (r.pick(3) == 0) p.lod_bias = r.uniform(-2, 2);
    if (r.pick(4) == 0) {
        p.min_lod = r.uniform(-1, 2);
        p.max_lod = p.min_lod + r.uniform(0, 4);
    }
    t->set_params(p);
    return t;
}

float coordinate(Random& r, float range) {
    const int k = r.pick(60);
    if (k == 0) return std::numeric_limits<float>::quiet_NaN();
    if (k == 1) return r.uniform(-1, 1) * 200000.0f; // beyond the kernel's range: reference
    return r.uniform(-range, range);
}

void fill_random(Framebuffer& fb, std::mt19937& rng) {
    const std::uint32_t max = fb.depth_max();
    for (int y = 0; y < fb.height(); ++y) {
        auto* c = reinterpret_cast<std::uint8_t*>(fb.color_row_bytes(y));
        for (int i = 0; i < fb.width() * fb.format_info().bytes_per_pixel; ++i)
            c[i] = static_cast<std::uint8_t>(rng());
        std::uint32_t* d = fb.depth_row(y);
        for (int x = 0; x < fb.width(); ++x) d[x] = static_cast<std::uint32_t>(rng() % (max + 1));
        std::uint8_t* st = fb.stencil_row(y);
        for (int x = 0; x < fb.width(); ++x) // mostly a few values, so tests hit equality
            st[x] = static_cast<std::uint8_t>(rng() % 4 ? rng() % 3 : rng());
    }
}

std::string first_difference(const Framebuffer& a, const Framebuffer& b) {
    const int bpp = a.format_info().bytes_per_pixel;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const auto* p = reinterpret_cast<const std::uint8_t*>(a.color_row_bytes(y)) + x * bpp;
            const auto* q = reinterpret_cast<const std::uint8_t*>(b.color_row_bytes(y)) + x * bpp;
            if (std::memcmp(p, q, static_cast<std::size_t>(bpp)) != 0) {
                std::ostringstream out;
                out << "colour at " << x << "," << y << ":";
                for (int k = 0; k < bpp; ++k) out << " " << int{p[k]};
                out << " vs";
                for (int k = 0; k < bpp; ++k) out << " " << int{q[k]};
                return out.str();
            }
            if (a.depth(x, y) != b.depth(x, y))
                return "depth at " + std::to_string(x) + "," + std::to_string(y);
            if (a.stencil(x, y) != b.stencil(x, y))
                return "stencil at " + std::to_string(x) + "," + std::to_string(y);
        }
    return "";
}

void random_fragment_ops(Random& r, RenderState& state) {
    FragmentState& f = state.fragment;
    if (r.pick(3) == 0) {
        f.fog.enabled = true;
        f.fog.mode = static_cast<FogMode>(r.pick(3));
        f.fog.start = r.uniform(-1, 1);
        f.fog.end = r.pick(8) == 0 ? f.fog.start : f.fog.start + r.uniform(0.1f, 3.0f);
        f.fog.set_density(r.uniform(0, 3));
        f.fog.set_color({r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1)});
        f.fog.hint = r.pick(3) == 0 ? FogHint::Fastest : FogHint::Nicest;
    }
    if (r.pick(3) == 0) {
        f.alpha_test.enabled = true;
        f.alpha_test.func = static_cast<CompareFunc>(r.pick(8));
        f.alpha_test.set_ref(r.pick(4) == 0 ? static_cast<float>(r.pick(256)) / 255.0f
                                            : r.uniform(0, 1));
    }
    if (r.pick(2) == 0) {
        f.blend.enabled = true;
        const auto factor = [&r](bool dst) {
            return static_cast<BlendFactor>(r.pick(dst ? 14 : 15)); // no SRC_ALPHA_SATURATE dst
        };
        f.blend.set_func(factor(false), factor(true), factor(false), factor(true));
        f.blend.rgb_equation = static_cast<BlendEquation>(r.pick(5));
        f.blend.alpha_equation = static_cast<BlendEquation>(r.pick(5));
        f.blend.set_color({r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1), r.uniform(0, 1)});
    }
    state.color_sum.enabled = r.pick(3) == 0;
    if (r.pick(3) == 0) {
        f.stencil.enabled = true;
        for (StencilFace* face : {&f.stencil.front, &f.stencil.back}) {
            face->func = static_cast<CompareFunc>(r.pick(8));
            face->ref = r.pick(300) - 20;
            face->value_mask = r.pick(2) ? ~0u : static_cast<std::uint32_t>(r.pick(256));
            face->write_mask = r.pick(2) ? ~0u : static_cast<std::uint32_t>(r.pick(256));
            face->fail = static_cast<StencilOp>(r.pick(8));
            face->depth_fail = static_cast<StencilOp>(r.pick(8));
            face->depth_pass = static_cast<StencilOp>(r.pick(8));
        }
        if (r.pick(2) == 0) f.color_mask = {false, false, false, false}; // a stencil pass
    }
    if (r.pick(5) == 0) // a partial colour mask
        f.color_mask = {r.pick(2) == 0, r.pick(2) == 0, r.pick(2) == 0, r.pick(2) == 0};
    state.count_samples = r.pick(5) == 0; // an occlusion query counts
}

// One seed: a texture and state, a buffer, triangles drawn by both routines tile by tile.
// Returns how many draws the kernel covered.
// A target format every draw of a run uses, or (Any) one chosen at random.
enum class Target { Any, Rgb565Dithered, Rgba32f };

int run(unsigned seed, Target target = Target::Any) {
    Random r(seed);
    const bool pot = r.pick(3) != 0;
    RenderState state;
    const bool textured = r.pick(5) != 0;
    if (textured) {
        state.texture_units[0].enabled = true;
        state.fragment.textures[0].texture = random_texture(r, pot);
        const TexEnvMode modes[5] = {TexEnvMode::Modulate, TexEnvMode::Replace, TexEnvMode::Decal,
                                     TexEnvMode::Blend, TexEnvMode::Add};
        state.fragment.tex_env[0].mode = r.pick(3) ? TexEnvMode::Modulate : modes[r.pick(5)];
    }
    const bool two_units = textured && r.pick(3) == 0;
    if (two_units) { // a second unit, REPLACE or MODULATE mostly (ADD checks the routing)
        state.texture_units[1].enabled = true;
        state.fragment.textures[1].texture = random_texture(r, r.pick(3) != 0);
        const TexEnvMode modes[3] = {TexEnvMode::Modulate, TexEnvMode::Replace, TexEnvMode::Add};
        state.fragment.tex_env[1].mode = modes[r.pick(3)];
    }
    random_fragment_ops(r, state);
    if (target != Target::Any) { // what these targets' kernel path takes: no blending, no
        state.fragment.blend.enabled = false; // alpha test (it is 8-bit fixed point)
        state.fragment.alpha_test.enabled = false;
    }
    if (r.pick(4) == 0) state.fragment.textures[0].lod_bias = r.uniform(-1, 1);
    state.depth.test_enabled = r.pick(3) != 0;
    state.depth.func = static_cast<CompareFunc>(r.pick(8));
    state.depth.write_mask = r.pick(4) != 0;
    const bool flat = r.pick(3) == 0;
    state.raster.shade_model = flat ? ShadeModel::Flat : ShadeModel::Smooth;
    state.clamp_vertex_color = r.pick(4) != 0;
    const StateKey key = state.key();

    // Raster attributes: two units' strq and the fog coordinate interpolated, the colours
    // interpolated or flat.
    RasterLayout lay;
    lay.tex[0] = textured ? 0 : -1;
    lay.tex[1] = two_units ? 4 : -1;
    lay.fog = 8;
    lay.primary = 9;
    lay.secondary = 13;
    lay.interp = flat ? 9 : 17;
    lay.flat = flat ? 8 : 0;
    for (std::size_t k = 0; k < 17; ++k)
        lay.src[0][k] = lay.src[1][k] = static_cast<std::uint8_t>(4 + k);

    const int w = 20 + r.pick(90), h = 10 + r.pick(50);
    // RGBA8 mostly; RGB565 (dithered or not) and RGBA32F (clamped or not) now and then.
    const int kind = r.pick(6);
    const bool rgb565 = target == Target::Any ? kind == 0 : target == Target::Rgb565Dithered;
    const bool rgba32f = target == Target::Any ? kind == 1 : target == Target::Rgba32f;
    FramebufferConfig cfg{w, h,
                          rgb565    ? PixelFormat::Rgb565
                          : rgba32f ? PixelFormat::Rgba32F
                                    : PixelFormat::Rgba8};
    if (rgb565) state.fragment.dither = target == Target::Rgb565Dithered || r.pick(3) != 0;
    if (rgba32f) state.fragment.clamp_fragment_color = r.pick(2) == 0;
    cfg.depth_bits = r.pick(3) == 0 ? 16 : 24;
    cfg.stencil_bits = 8;
    Framebuffer fast(cfg);
    fill_random(fast, r.rng);
    Framebuffer ref(fast);
    const FragmentProgram program = make_fragment_program(state, key, lay, fast, FragmentOptions{});
    DrawContext ctx;
    ctx.bounds = {r.pick(3), r.pick(3), w - r.pick(3), h - r.pick(3)};
    ctx.raster = lay;
    ctx.program = &program;
    ctx.clamp_vertex_color = state.clamp_vertex_color;
    ctx.clamp_fragment_color = program.clamp; // as the renderer sets it
    const int tile = std::array<int, 4>{5, 8, 16, 64}[static_cast<std::size_t>(r.pick(4))];
    const float range = std::array<float, 3>{1.5f, 8, 300}[static_cast<std::size_t>(r.pick(3))];
    for (int n = 0; n < 8; ++n) {
        float slots[3][21];
        WindowVertex v[3];
        for (int i = 0; i < 3; ++i) {
            slots[i][0] = slots[i][1] = slots[i][2] = 0;
            slots[i][3] = 1;
            const float inv_w = r.uniform(0.2f, 2.0f);
            // a / w as the vertex stage hands them over: strq, then rgba.
            for (int u = 0; u < 2; ++u) {
                float* strq = slots[i] + 4 + 4 * u;
                strq[0] = coordinate(r, range) * inv_w;
                strq[1] = coordinate(r, range) * inv_w;
                strq[2] = 0;
                strq[3] = (r.pick(3) == 0 ? r.uniform(0.5f, 2.0f) : 1.0f) * inv_w;
            }
            slots[i][12] = r.uniform(-1.0f, 3.0f) * inv_w; // fog coordinate
            for (int k = 13; k < 21; ++k) slots[i][k] = r.uniform(-0.2f, 1.2f);
            v[i].x = r.uniform(-0.3f, 1.3f) * static_cast<float>(w);
            v[i].y = r.uniform(-0.3f, 1.3f) * static_cast<float>(h);
            v[i].z = r.uniform(-0.05f, 1.05f);
            v[i].inv_w = inv_w;
            v[i].slots = slots[i];
        }
        TriangleSetup t;
        const bool front = r.pick(3) != 0; // the stencil faces
        if (!setup_triangle(v[0], v[1], v[2], lay, 0, front, slots[2], ctx.bounds, t)) continue;
        FragmentQuad qf, qr;
        for (int ty = 0; ty < h; ty += tile)
            for (int tx = 0; tx < w; tx += tile) {
                const PixelRect rect = clip_rect({tx, ty, tx + tile, ty + tile}, ctx.bounds);
                if (rect.empty()) continue;
                ctx.target = &fast;
                raster_triangle_chain(t, rect, ctx, qf);
                ctx.target = &ref;
                raster_triangle<&process_chain>(t, rect, ctx, qr);
            }
        std::string d = first_difference(fast, ref);
        if (d.empty() && qf.samples_passed != qr.samples_passed)
            d = "samples passed " + std::to_string(qf.samples_passed) + " vs " +
                std::to_string(qr.samples_passed);
        EXPECT_EQ(d, "") << "seed " << seed << " triangle " << n << " (kernel "
                         << program.span_chain.on << ", tile " << tile << ", range " << range
                         << ")";
        if (!d.empty()) return 0;
    }
    return program.span_chain.on ? 1 : 0;
}

TEST(ChainSpanKernel, MatchesTheQuadChain) {
    int covered = 0;
    for (unsigned seed = 1; seed <= 400; ++seed) covered += run(seed);
    EXPECT_GT(covered, 200); // most random states are the kernel's (the rest check the routing)
}

TEST(ChainSpanKernel, MatchesTheQuadChainIntoDitheredRgb565AndFloatBuffers) {
    // Every draw into one of these formats, so the dither's per-pixel threshold and the float
    // store are compared on many pixels (a threshold one pixel off fails here).
    int covered = 0;
    for (unsigned seed = 5000; seed < 5100; ++seed) {
        covered += run(seed, Target::Rgb565Dithered);
        covered += run(seed + 1000, Target::Rgba32f);
    }
    EXPECT_GT(covered, 100);
}

TEST(ChainSpanKernel, MatchesTheQuadChainOnEveryCompiledTarget) {
    const auto tried = test::on_every_simd_target([] {
        for (unsigned seed = 3000; seed < 3080; ++seed) run(seed);
    });
    EXPECT_GE(tried.size(), 2u);
    RecordProperty("targets", test::target_names(tried));
}

TEST(ChainSpanKernel, ReadsEveryTexelCodeAsItsValueOnEveryTarget) {
    // NEAREST and REPLACE into an unclamped float buffer: each pixel is its texel's value, so the
    // kernel's decode of every RGBA8 code (a product and one correction with a fused multiply-add,
    // a division without) must give k / 255 exactly, in every channel.
    const auto tried = test::on_every_simd_target([] {
        const auto code = [](int x, int c) {
            return std::array<int, 4>{x, 255 - x, (x * 7) & 255,
                                      (x * 13 + 5) & 255}[static_cast<std::size_t>(c)];
        };
        std::vector<Rgba> texels;
        for (int x = 0; x < 256; ++x)
            texels.push_back(
                {static_cast<float>(code(x, 0)) / 255.0f, static_cast<float>(code(x, 1)) / 255.0f,
                 static_cast<float>(code(x, 2)) / 255.0f, static_cast<float>(code(x, 3)) / 255.0f});
        auto texture = std::make_shared<Texture>(TextureTarget::Texture2D);
        texture->set_image(0, TextureImage(256, 1, kRgba8, texels));
        ASSERT_EQ(texture->image(0).codes().size(), 256u); // kept as code words
        SamplerParams p;
        p.min_filter = MinFilter::Nearest;
        p.mag_filter = MagFilter::Nearest;
        p.wrap_s = p.wrap_t = WrapMode::ClampToEdge;
        texture->set_params(p);
        RenderState state;
        state.texture_units[0].enabled = true;
        state.fragment.textures[0].texture = texture;
        state.fragment.tex_env[0].mode = TexEnvMode::Replace;
        state.fragment.clamp_fragment_color = false;
        RasterLayout lay;
        lay.tex[0] = 0;
        lay.primary = 4;
        lay.interp = 8;
        for (std::size_t k = 0; k < 8; ++k)
            lay.src[0][k] = lay.src[1][k] = static_cast<std::uint8_t>(k);
        Framebuffer fb(FramebufferConfig{256, 2, PixelFormat::Rgba32F});
        const FragmentProgram program =
            make_fragment_program(state, state.key(), lay, fb, FragmentOptions{});
        ASSERT_TRUE(program.span_chain.on);
        DrawContext ctx;
        ctx.bounds = {0, 0, 256, 2};
        ctx.raster = lay;
        ctx.program = &program;
        ctx.clamp_fragment_color = program.clamp;
        ctx.target = &fb;
        // s = x / 256 across the buffer (texel x at pixel x), t = 1 / 2, colour white.
        float slots[4][8];
        WindowVertex v[4];
        for (int i = 0; i < 4; ++i) {
            const float x = (i & 1) ? 256.0f : 0.0f, y = (i & 2) ? 2.0f : 0.0f;
            const float a[8] = {x / 256.0f, 0.5f, 0, 1, 1, 1, 1, 1};
            std::copy(a, a + 8, slots[i]);
            v[i].x = x;
            v[i].y = y;
            v[i].z = 0.5f;
            v[i].inv_w = 1;
            v[i].slots = slots[i];
        }
        FragmentQuad q;
        for (const auto& [a, b, c] : {std::array{0, 1, 2}, std::array{1, 3, 2}}) {
            TriangleSetup t;
            ASSERT_TRUE(setup_triangle(v[a], v[b], v[c], lay, 0, true, slots[c], ctx.bounds, t));
            raster_triangle_chain(t, PixelRect{0, 0, 256, 2}, ctx, q);
        }
        for (int y = 0; y < 2; ++y) {
            const auto* row = reinterpret_cast<const float*>(fb.color_row_bytes(y));
            for (int x = 0; x < 256; ++x)
                for (int c = 0; c < 4; ++c)
                    ASSERT_EQ(row[4 * x + c],
                              kUnorm8Values.of[static_cast<std::size_t>(code(x, c))])
                        << "pixel " << x << "," << y << " channel " << c;
        }
    });
    EXPECT_GE(tried.size(), 2u);
    RecordProperty("targets", test::target_names(tried));
}

TEST(ChainSpanKernel, CoversOnlyTheChainsItImplements) {
    RenderState state;
    state.texture_units[0].enabled = true;
    Random r(5);
    state.fragment.textures[0].texture = random_texture(r, true);
    state.fragment.tex_env[0].mode = TexEnvMode::Modulate;
    RasterLayout lay;
    lay.tex[0] = 0;
    lay.primary = 4;
    lay.interp = 8;
    const Framebuffer fb(16, 16);
    auto covers = [&](const RenderState& s) {
        return make_fragment_program(s, s.key(), lay, fb, FragmentOptions{}).span_chain.on;
    };
    EXPECT_TRUE(covers(state));
    RenderState blended = state;
    blended.fragment.blend.enabled = true;
    EXPECT_TRUE(covers(blended));
    RenderState decal = state;
    decal.fragment.tex_env[0].mode = TexEnvMode::Decal;
    EXPECT_TRUE(covers(decal));
    RenderState tex_blend = state; // BLEND reads the environment colour: the quad chain
    tex_blend.fragment.tex_env[0].mode = TexEnvMode::Blend;
    EXPECT_FALSE(covers(tex_blend));
    RenderState stencil = state;
    stencil.fragment.stencil.enabled = true;
    FramebufferConfig with_stencil{16, 16, PixelFormat::Rgba8};
    with_stencil.stencil_bits = 8;
    EXPECT_TRUE(make_fragment_program(stencil, stencil.key(), lay, Framebuffer(with_stencil),
                                      FragmentOptions{})
                    .span_chain.on);
    RenderState masked = state; // RGBA8 keeps the masked bytes in the kernel
    masked.fragment.color_mask = {true, false, true, true};
    EXPECT_TRUE(covers(masked));
    RenderState logic = state;
    logic.fragment.logic_op_enabled = true;
    EXPECT_FALSE(covers(logic));
}

} // namespace
} // namespace candela::pipeline
