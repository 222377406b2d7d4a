// Texturing in the pipeline: coordinates per fragment, LOD from the quad's derivatives, the
// texture module's sampling, the environment chain (resolved per draw), before the colour sum.
#include "golden_check.hpp"
#include "textured_scene.hpp"

#include "candela/color_sum.hpp"
#include "candela/texture_env.hpp"

#include <gtest/gtest.h>

#include <set>

namespace candela {
namespace {

using namespace test;

TEST(Texturing, NearestAtOneToOneReproducesTheTexelsExactly) {
    const int W = 7, H = 5; // not powers of two, asymmetric
    const auto texels = distinct_texels(W, H);
    RenderState s = window_state(16, 16);
    bind_texture(s, 0, texture_2d(W, H, texels), TexEnvMode::Replace);
    Framebuffer fb(16, 16);
    Renderer r(RendererOptions{1});
    r.draw(s, PrimitiveType::Quads, tex_quad(3, 4, 3 + W, 4 + H, {1, 1, 1, 1}).stream(), fb);
    for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i)
            EXPECT_EQ(fb.pixel(3 + i, 4 + j), to_rgba8(texels[static_cast<std::size_t>(j * W + i)]))
                << i << "," << j;
    EXPECT_EQ(fb.pixel(2, 4), (Rgba8{0, 0, 0, 0})); // outside the quad untouched
}

TEST(Texturing, EnvironmentModesMatchTheFragmentLibrary) {
    const Rgba primary{0.8f, 0.6f, 0.3f, 0.7f};
    const Rgba texel{0.25f, 0.5f, 0.9f, 0.4f};
    const Rgb secondary{0.1f, 0.2f, 0.05f};
    const Rgba env_color{0.3f, 0.9f, 0.6f, 0.2f};
    for (BaseFormat base : {BaseFormat::Rgba, BaseFormat::Rgb, BaseFormat::Alpha,
                            BaseFormat::Luminance, BaseFormat::Intensity}) {
        for (TexEnvMode mode : {TexEnvMode::Modulate, TexEnvMode::Replace, TexEnvMode::Decal,
                                TexEnvMode::Blend, TexEnvMode::Add}) {
            for (bool sum : {false, true}) {
                const TextureFormat tf{base, TexelPrecision::Bits8};
                RenderState s = window_state(8, 8);
                bind_texture(s, 0, texture_2d(1, 1, {texel}, tf), mode);
                s.fragment.tex_env[0].set_color(env_color);
                s.color_sum.enabled = sum;
                Framebuffer fb(8, 8);
                Renderer r(RendererOptions{1});
                TexMesh m = tex_quad(0, 0, 8, 8, primary);
                VertexStream vs = m.stream();
                vs.secondary_color =
                    AttributeArray::value({secondary.r, secondary.g, secondary.b, 1});
                r.draw(s, PrimitiveType::Quads, vs, fb);
                const ResolvedTexUnit unit = resolve_tex_unit(s.fragment.tex_env[0], true, base);
                const Rgba stored = convert_to_texel(tf, texel);
                Rgba want = apply_texture_env(std::span(&unit, 1), std::span(&stored, 1), primary);
                if (sum) want = color_sum(want, secondary); // after texturing (3.9)
                EXPECT_EQ(fb.pixel(3, 5), to_rgba8(want))
                    << "base " << static_cast<int>(base) << " mode " << static_cast<int>(mode)
                    << " sum " << sum;
            }
        }
    }
}

TEST(Texturing, TwoUnitsChainThroughPrevious) {
    RenderState s = window_state(8, 8);
    const Rgba t0{0.5f, 0.25f, 1.0f, 1}, t1{0.2f, 0.4f, 0.6f, 0.5f};
    bind_texture(s, 0, texture_2d(1, 1, {t0}), TexEnvMode::Modulate);
    bind_texture(s, 1, texture_2d(1, 1, {t1}), TexEnvMode::Add);
    TexMesh m = tex_quad(0, 0, 8, 8, {0.8f, 0.6f, 0.4f, 0.9f});
    VertexStream vs = m.stream();
    vs.tex_coord[1] = vs.tex_coord[0];
    Framebuffer fb(8, 8);
    Renderer(RendererOptions{1}).draw(s, PrimitiveType::Quads, vs, fb);
    // unit 0: (0.4, 0.15, 0.4, 0.9); unit 1 ADD: rgb + t1, alpha * 0.5
    EXPECT_EQ(fb.pixel(4, 4), to_rgba8({0.6f, 0.55f, 1.0f, 0.45f}));
}

TEST(Texturing, EightUnitsWithColourSumAndPhongFitTheRasterAttributes) {
    // The most raster attributes a draw can carry: 8 units of coordinates with the secondary
    // colour (42) or with per-fragment lighting (45). Each unit MODULATEs by a white texel, so the
    // colour comes through unchanged (and unit 7's coordinates reach the fragments).
    for (ShadeModel shade : {ShadeModel::Smooth, ShadeModel::Phong}) {
        RenderState s = window_state(8, 8);
        s.raster.shade_model = shade;
        s.color_sum.enabled = true;
        s.lighting.enabled = shade == ShadeModel::Phong;
        for (int u = 0; u < kMaxTextureUnits; ++u)
            bind_texture(s, u, texture_2d(1, 1, {Rgba{1, 1, 1, 1}}), TexEnvMode::Modulate);
        TexMesh m = tex_quad(0, 0, 8, 8, {0.8f, 0.6f, 0.4f, 0.9f});
        VertexStream vs = m.stream();
        for (int u = 1; u < kMaxTextureUnits; ++u)
            vs.tex_coord[static_cast<std::size_t>(u)] = vs.tex_coord[0];
        Framebuffer fb(8, 8);
        EXPECT_NO_THROW(Renderer(RendererOptions{1}).draw(s, PrimitiveType::Quads, vs, fb));
        if (shade == ShadeModel::Smooth)
            EXPECT_EQ(fb.pixel(4, 4), to_rgba8({0.8f, 0.6f, 0.4f, 0.9f}));
        else
            EXPECT_NE(fb.pixel(4, 4), (Rgba8{0, 0, 0, 0})); // lit: drawn
    }
}

// A mipmapped texture whose level k is a solid colour with red = 40 k.
std::shared_ptr<Texture> level_coded(int size, MinFilter min) {
    auto t = std::make_shared<Texture>(TextureTarget::Texture2D);
    for (int k = 0, n = size; n >= 1; ++k, n /= 2)
        t->set_image(k, TextureImage::filled(n, n, kTexRgba8, {40 * k / 255.0f, 0.5f, 0.25f, 1}));
    SamplerParams p;
    p.min_filter = min;
    p.mag_filter = MagFilter::Nearest;
    t->set_params(p);
    return t;
}
int level_of(Rgba8 p) {
    return (p.r + 20) / 40;
}

TEST(Texturing, MinificationSelectsTheLevelFromTheDerivatives) {
    // A 64x64 texture over 16x16 pixels: rho = 4, lambda = 2 -> level 2 (NEAREST_MIPMAP_NEAREST).
    RenderState s = window_state(32, 32);
    bind_texture(s, 0, level_coded(64, MinFilter::NearestMipmapNearest), TexEnvMode::Replace);
    Framebuffer fb(32, 32);
    Renderer(RendererOptions{1})
        .draw(s, PrimitiveType::Quads, tex_quad(8, 8, 24, 24, {1, 1, 1, 1}).stream(), fb);
    for (int y = 8; y < 24; ++y)
        for (int x = 8; x < 24; ++x) ASSERT_EQ(level_of(fb.pixel(x, y)), 2) << x << "," << y;
    // Anisotropic scale: 64 texels over 8 pixels in x, 32 in y: rho = max = 8 -> level 3.
    Framebuffer fb2(32, 32);
    Renderer(RendererOptions{1})
        .draw(s, PrimitiveType::Quads, tex_quad(8, 0, 16, 32, {1, 1, 1, 1}, 0, 0, 1, 0.5f).stream(),
              fb2);
    EXPECT_EQ(level_of(fb2.pixel(12, 16)), 3);
}

TEST(Texturing, RecedingPlaneUsesCoarserLevelsFarAway) {
    RenderState s;
    s.fragment.dither = false;
    s.transform.projection = frustum(-1, 1, -1, 1, 1, 20);
    bind_texture(s, 0, level_coded(128, MinFilter::NearestMipmapNearest), TexEnvMode::Replace);
    TexMesh m; // the floor y = -1 from z = -1 to z = -20, texture repeated 8 times
    const Rgba w{1, 1, 1, 1};
    m.vertex(-4, -1, -1.01f, w, {0, 0, 0, 1});
    m.vertex(4, -1, -1.01f, w, {8, 0, 0, 1});
    m.vertex(4, -1, -20, w, {8, 8, 0, 1});
    m.vertex(-4, -1, -20, w, {0, 8, 0, 1});
    Framebuffer fb(64, 64);
    Renderer(RendererOptions{2}).draw(s, PrimitiveType::Quads, m.stream(), fb);
    save(fb, "texturing_receding");
    const int near = level_of(fb.pixel(32, 1)), far = level_of(fb.pixel(32, 29));
    EXPECT_GE(far, near + 2) << "near level " << near << ", far level " << far;
    // Monotonic along the centre column.
    int prev = 0;
    for (int y = 0; y < 30; ++y) {
        const int l = level_of(fb.pixel(32, y));
        EXPECT_GE(l, prev) << "row " << y;
        prev = l;
    }
}

std::shared_ptr<Texture> coloured_cube() {
    auto t = std::make_shared<Texture>(TextureTarget::CubeMap);
    for (int f = 0; f < 6; ++f)
        t->set_face_image(static_cast<CubeFace>(f), 0,
                          TextureImage::filled(4, 4, kTexRgba8,
                                               {(f & 1) ? 1.0f : 0.2f, f / 2 * 0.4f, 0.1f * f, 1}));
    SamplerParams p;
    p.min_filter = MinFilter::Nearest;
    p.mag_filter = MagFilter::Nearest;
    t->set_params(p);
    return t;
}
Rgba8 face_colour(CubeFace f) {
    const int i = static_cast<int>(f);
    return to_rgba8({(i & 1) ? 1.0f : 0.2f, i / 2 * 0.4f, 0.1f * i, 1});
}

TEST(Texturing, CubeMapFollowsTheMajorAxisRule) {
    // Directions (x, y, 1) with x, y in [-3, 3] across the quad: +Z in the middle, the x faces at
    // the left and right edges, the y faces at the top and bottom.
    RenderState s = window_state(60, 60);
    bind_texture(s, 0, coloured_cube(), TexEnvMode::Replace);
    TexMesh m;
    const Rgba w{1, 1, 1, 1};
    m.vertex(0, 0, 0, w, {-3, -3, 1, 1});
    m.vertex(60, 0, 0, w, {3, -3, 1, 1});
    m.vertex(60, 60, 0, w, {3, 3, 1, 1});
    m.vertex(0, 60, 0, w, {-3, 3, 1, 1});
    Framebuffer fb(60, 60);
    Renderer(RendererOptions{1}).draw(s, PrimitiveType::Quads, m.stream(), fb);
    save(fb, "texturing_cube_faces");
    EXPECT_EQ(fb.pixel(30, 30), face_colour(CubeFace::PositiveZ));
    EXPECT_EQ(fb.pixel(2, 30), face_colour(CubeFace::NegativeX));
    EXPECT_EQ(fb.pixel(57, 30), face_colour(CubeFace::PositiveX));
    EXPECT_EQ(fb.pixel(30, 57), face_colour(CubeFace::PositiveY));
    EXPECT_EQ(fb.pixel(30, 2), face_colour(CubeFace::NegativeY));
}

TEST(Texturing, ReflectionMappedQuadShowsOnlyCubeFaces) {
    // Smoke test: texgen REFLECTION_MAP on a tilted quad under perspective; every covered pixel
    // is one of the six face colours and more than one face is seen.
    RenderState s;
    s.fragment.dither = false;
    s.transform.projection = frustum(-1, 1, -1, 1, 1, 10);
    bind_texture(s, 0, coloured_cube(), TexEnvMode::Replace);
    for (auto& g : s.texture_units[0].gen) {
        g.enabled = true;
        g.mode = TexGenMode::ReflectionMap;
    }
    s.texture_units[0].gen[3].enabled = false;
    Mesh m;
    m.vertex(-2, -2, -3, Rgba{1, 1, 1, 1});
    m.vertex(2, -2, -2, Rgba{1, 1, 1, 1});
    m.vertex(2, 2, -3, Rgba{1, 1, 1, 1});
    m.vertex(-2, 2, -4, Rgba{1, 1, 1, 1});
    for (int i = 0; i < 4; ++i) m.normal.insert(m.normal.end(), {0.3f, -0.2f, 1});
    Framebuffer fb(48, 48);
    fb.clear_color({0, 0, 0, 0});
    Renderer(RendererOptions{1}).draw(s, PrimitiveType::Quads, m.stream(), fb);
    save(fb, "texturing_reflection");
    std::set<int> faces;
    int covered = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
            const Rgba8 p = fb.pixel(x, y);
            if (p == Rgba8{0, 0, 0, 0}) continue;
            ++covered;
            int face = -1;
            for (int f = 0; f < 6; ++f)
                if (p == face_colour(static_cast<CubeFace>(f))) face = f;
            ASSERT_GE(face, 0) << "pixel " << x << "," << y << " is no face colour";
            faces.insert(face);
        }
    EXPECT_GT(covered, 500);
    EXPECT_GE(faces.size(), 2u);
}

TEST(Texturing, LinesTakeTheirLodAlongTheLine) {
    // A horizontal line across 16 pixels with s over [0, 4] of a 64-texel texture: rho = 16 ->
    // level 4 (NEAREST_MIPMAP_NEAREST).
    RenderState s = window_state(32, 8);
    bind_texture(s, 0, level_coded(64, MinFilter::NearestMipmapNearest), TexEnvMode::Replace);
    TexMesh m;
    m.vertex(4, 3.5f, 0, {1, 1, 1, 1}, {0, 0.5f, 0, 1});
    m.vertex(20, 3.5f, 0, {1, 1, 1, 1}, {4, 0.5f, 0, 1});
    Framebuffer fb(32, 8);
    Renderer(RendererOptions{1}).draw(s, PrimitiveType::Lines, m.stream(), fb);
    EXPECT_EQ(level_of(fb.pixel(10, 3)), 4);
    EXPECT_EQ(level_of(fb.pixel(11, 3)), 4);
}

TEST(Texturing, IncompleteTextureDisablesTheUnit) {
    RenderState s = window_state(8, 8);
    auto t = std::make_shared<Texture>(TextureTarget::Texture2D); // default min filter needs mips
    t->set_image(0, TextureImage::filled(4, 4, kTexRgba8, {1, 0, 0, 1}));
    ASSERT_FALSE(t->complete());
    bind_texture(s, 0, t, TexEnvMode::Replace);
    Framebuffer fb(8, 8);
    Renderer(RendererOptions{1})
        .draw(s, PrimitiveType::Quads, tex_quad(0, 0, 8, 8, {0.2f, 0.4f, 0.6f, 1}).stream(), fb);
    EXPECT_EQ(fb.pixel(4, 4), to_rgba8({0.2f, 0.4f, 0.6f, 1}));
}

TEST(Texturing, GoldenModulatedCheckerOnAPerspectivePlane) {
    std::vector<Rgba> checker;
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i)
            checker.push_back((i + j) % 2 ? Rgba{1, 1, 1, 1} : Rgba{0.2f, 0.3f, 0.9f, 1});
    auto tex = std::make_shared<Texture>(TextureTarget::Texture2D);
    tex->set_image(0, TextureImage(8, 8, kTexRgba8, checker));
    tex->generate_mipmaps();
    SamplerParams p;
    p.min_filter = MinFilter::LinearMipmapLinear;
    p.mag_filter = MagFilter::Linear;
    tex->set_params(p);
    RenderState s;
    s.transform.projection = frustum(-1, 1, -1, 1, 1, 20);
    bind_texture(s, 0, tex, TexEnvMode::Modulate);
    TexMesh m;
    m.vertex(-3, -1, -1.2f, {1, 0.3f, 0.3f, 1}, {0, 0, 0, 1});
    m.vertex(3, -1, -1.2f, {0.3f, 1, 0.3f, 1}, {4, 0, 0, 1});
    m.vertex(3, -1, -15, {0.3f, 0.3f, 1, 1}, {4, 8, 0, 1});
    m.vertex(-3, -1, -15, {1, 1, 0.3f, 1}, {0, 8, 0, 1});
    Framebuffer fb(80, 80);
    fb.clear_color({0.1f, 0.1f, 0.15f, 1});
    Renderer(RendererOptions{2}).draw(s, PrimitiveType::Quads, m.stream(), fb);
    check_golden(fb, "textured_plane");
}

} // namespace
} // namespace candela
