// The pipeline's lighting against the lighting library's reference (light_vertex): per vertex
// (Gouraud), per fragment (Phong), two-sided selection by facing, flat shading of lit colours, and
// the chapter's point: a large quad under a spotlight loses the highlight under Gouraud shading
// and keeps it under Phong shading.
#include "candela/transforms.hpp"
#include "lighting_scenes.hpp"
#include "pipeline/vertex_stage.hpp"

#include <gtest/gtest.h>

#include <random>

namespace candela {
namespace {

using namespace test;

LightingParams random_params(std::mt19937& rng) {
    std::uniform_real_distribution<float> c(0, 1), d(-3, 3);
    LightingParams p;
    auto col = [&] { return Rgba{c(rng), c(rng), c(rng), c(rng)}; };
    p.front = {col(), col(), col(), col(), 10 + 50 * c(rng), 0, 1, 1};
    p.back = {col(), col(), col(), col(), 5 + 20 * c(rng), 0, 1, 1};
    p.model.ambient = col();
    p.model.local_viewer = true;
    p.model.two_sided = true;
    p.model.color_control = ColorControl::SeparateSpecular;
    for (int i = 0; i < kMaxLights; ++i) {
        Light& l = p.lights[static_cast<std::size_t>(i)];
        l.enabled = true;
        l.ambient = col();
        l.diffuse = col();
        l.specular = col();
        l.position = {d(rng), d(rng), d(rng), i % 3 ? 1.0f : 0.0f};
        l.spot_direction = {d(rng), d(rng), d(rng)};
        l.spot_cutoff = i % 2 ? 180.0f : 60 + 20 * c(rng);
        l.spot_exponent = 4 * c(rng);
        l.linear_attenuation = 0.2f * c(rng);
    }
    p.color_material.enabled = true;
    p.color_material.mode = ColorMaterialMode::Diffuse;
    return p;
}

TEST(PipelineLighting, VertexStageEqualsTheReferenceForBothFacesWithEightLights) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> d(-2, 2), c(0, 1);
    RenderState s;
    s.transform.modelview = translate(0.3f, -0.2f, -4);
    s.transform.modelview(0, 1) = 0.4f; // a shear, so the normal matrix matters
    s.transform.normalize = true;
    s.lighting.enabled = true;
    s.lighting.prepared = prepare_lighting(random_params(rng));
    const std::size_t n = 200;
    std::vector<float> pos, nrm, col;
    for (std::size_t i = 0; i < n; ++i) {
        pos.insert(pos.end(), {d(rng), d(rng), d(rng), 1});
        nrm.insert(nrm.end(), {d(rng), d(rng), d(rng)});
        col.insert(col.end(), {c(rng), c(rng), c(rng), c(rng)});
    }
    VertexStream v;
    v.vertex_count = n;
    v.position = AttributeArray::array(pos.data(), 4);
    v.normal = AttributeArray::array(nrm.data(), 3);
    v.color = AttributeArray::array(col.data(), 4);
    const StateKey key = s.key();
    EXPECT_EQ(key.light_count, 8u);
    EXPECT_TRUE(key.two_sided);
    const pipeline::Layouts L = pipeline::make_layouts(s, key);
    const pipeline::VertexTransforms t = pipeline::make_vertex_transforms(s);
    pipeline::VertexBuffer out;
    out.reset(n, L.vertex.count);
    pipeline::run_vertex_stage({s, key, L.vertex, t, v}, out, 0, n);
    const LightingSetup& setup = s.lighting.prepared->setup;
    const Mat4 nm = normal_matrix(s.transform.modelview);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec4 e = s.transform.modelview * Vec4{pos[4 * i], pos[4 * i + 1], pos[4 * i + 2], 1};
        const Vec3 nn =
            normalize(transform_direction(nm, {nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]}));
        const Rgba cc{col[4 * i], col[4 * i + 1], col[4 * i + 2], col[4 * i + 3]};
        for (int face = 0; face < 2; ++face) {
            const LitColor ref =
                clamp_lit_color(light_vertex(setup, face ? Face::Back : Face::Front, e, nn, cc));
            const float want[8] = {ref.primary.r,   ref.primary.g,   ref.primary.b,
                                   ref.primary.a,   ref.secondary.r, ref.secondary.g,
                                   ref.secondary.b, ref.secondary.a};
            for (int k = 0; k < 4; ++k) {
                EXPECT_NEAR(out.get(L.vertex.primary[face] + k, i), want[k], 2e-5f) << i;
                EXPECT_NEAR(out.get(L.vertex.secondary[face] + k, i), want[4 + k], 2e-5f) << i;
            }
            EXPECT_NEAR(out.get(L.vertex.index[face], i),
                        light_vertex_index(setup, face ? Face::Back : Face::Front, e, nn), 1e-5f);
        }
    }
}

TEST(PipelineLighting, PhongFragmentsEqualTheReferenceAtThePixelCentre) {
    // Orthographic, identity modelview: the eye position of a pixel centre on the z = 0 quad is
    // exactly (x + 0.5, y + 0.5, 0).
    RenderState s = window_state(48, 48);
    s.raster.shade_model = ShadeModel::Phong;
    LightingParams p;
    p.front.specular = {0.7f, 0.6f, 0.5f, 1};
    p.front.shininess = 30;
    p.lights[0].enabled = true;
    p.lights[0].position = {30, 12, 20, 1};
    p.lights[0].specular = {1, 0.9f, 0.8f, 1};
    p.lights[0].quadratic_attenuation = 0.0005f;
    p.model.local_viewer = true;
    p.model.color_control = ColorControl::SeparateSpecular;
    s.lighting.enabled = true;
    s.lighting.prepared = prepare_lighting(p);
    Mesh m;
    for (Vec2 v : {Vec2{0, 0}, Vec2{48, 0}, Vec2{48, 48}, Vec2{0, 48}}) {
        m.vertex(v.x, v.y, 0);
        m.normal.insert(m.normal.end(), {0, 0, 1});
    }
    Renderer r(RendererOptions{1});
    Framebuffer fb(48, 48);
    r.draw(s, PrimitiveType::Quads, m.stream(), fb);
    for (int y = 1; y < 48; y += 5)
        for (int x = 2; x < 48; x += 5) {
            const LitColor ref = clamp_lit_color(
                light_vertex(s.lighting.prepared->setup, Face::Front,
                             {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, 0, 1},
                             {0, 0, 1}, {1, 1, 1, 1}));
            const Rgba8 want = to_rgba8(
                clamp01(Rgba{ref.primary.r + ref.secondary.r, ref.primary.g + ref.secondary.g,
                             ref.primary.b + ref.secondary.b, ref.primary.a}));
            const Rgba8 got = fb.pixel(x, y);
            EXPECT_NEAR(got.r, want.r, 1) << x << "," << y;
            EXPECT_NEAR(got.g, want.g, 1) << x << "," << y;
            EXPECT_NEAR(got.b, want.b, 1) << x << "," << y;
        }
}

TEST(PipelineLighting, SpotlightHighlightIsLostByGouraudAndKeptByPhong) {
    Renderer r(RendererOptions{1});
    Framebuffer gouraud(64, 64), phong(64, 64);
    r.draw(spotlight_state(ShadeModel::Smooth), PrimitiveType::Triangles, spotlight_quad().stream(),
           gouraud);
    r.draw(spotlight_state(ShadeModel::Phong), PrimitiveType::Triangles, spotlight_quad().stream(),
           phong);
    save(gouraud, "spotlight_gouraud");
    save(phong, "spotlight_phong");
    // Every corner lies outside the 20 degree cone: Gouraud interpolates black everywhere.
    EXPECT_EQ(count_not(gouraud, Rgba8{0, 0, 0, 255}), 0);
    // Phong evaluates the spot at each fragment: a bright disc in the middle, dark corners.
    const Rgba8 c = phong.pixel(32, 32);
    EXPECT_GT(c.r, 200);
    EXPECT_GT(c.g, 180);
    EXPECT_EQ(phong.pixel(2, 2), (Rgba8{0, 0, 0, 255}));
    // The lit disc's radius matches the cone: tan(20 deg) * 2 / 2 * 32 px = 11.6 px from the
    // centre, so 8 px away is lit and 14 px away is not.
    EXPECT_GT(phong.pixel(40, 32).r, 20);
    EXPECT_EQ(phong.pixel(46, 32).r, 0);
}

TEST(PipelineLighting, TwoSidedLightingSelectsColoursByFacing) {
    LightingParams p;
    p.front.diffuse = {0.9f, 0.1f, 0.1f, 1};
    p.back.diffuse = {0.1f, 0.1f, 0.9f, 1};
    p.front.ambient = p.back.ambient = {0, 0, 0, 1};
    p.model.ambient = {0, 0, 0, 1};
    p.lights[0].enabled = true;
    p.lights[0].position = {0, 0, 1, 0};
    for (ShadeModel shade : {ShadeModel::Smooth, ShadeModel::Phong})
        for (int two = 0; two < 2; ++two)
            for (int ccw = 0; ccw < 2; ++ccw) {
                p.model.two_sided = two == 1;
                RenderState s = window_state(16, 16);
                s.raster.shade_model = shade; // Phong picks the face per fragment
                s.lighting.enabled = true;
                s.lighting.prepared = prepare_lighting(p);
                Mesh m;
                const Vec2 pts[3] = {{1, 1}, {15, 1}, {1, 15}};
                for (int i = 0; i < 3; ++i) {
                    const Vec2 v = pts[ccw ? i : (3 - i) % 3];
                    m.vertex(v.x, v.y, 0);
                    // The back-facing triangle's normal points away: two-sided lights it with -n.
                    m.normal.insert(m.normal.end(), {0, 0, ccw ? 1.0f : -1.0f});
                }
                Renderer r(RendererOptions{1});
                Framebuffer fb(16, 16);
                r.draw(s, PrimitiveType::Triangles, m.stream(), fb);
                const Rgba8 got = fb.pixel(4, 4);
                SCOPED_TRACE(shade == ShadeModel::Phong ? "phong" : "smooth");
                if (ccw) {
                    EXPECT_EQ(got, (Rgba8{229, 26, 26, 255})); // 0.9f * 255 = 229.49999: 229
                } else if (two) {
                    EXPECT_EQ(got, (Rgba8{26, 26, 229, 255})); // back material with -n
                } else {
                    EXPECT_EQ(got, (Rgba8{0, 0, 0, 255})); // front material, n . L = -1 -> 0
                }
            }
}

TEST(PipelineLighting, FlatShadingUsesTheLitProvokingVertex) {
    LightingParams p;
    p.lights[0].enabled = true;
    p.lights[0].position = {0, 0, 1, 0};
    p.model.ambient = {0, 0, 0, 1};
    p.front.ambient = {0, 0, 0, 1};
    RenderState s = window_state(16, 16);
    s.raster.shade_model = ShadeModel::Flat;
    s.lighting.enabled = true;
    s.lighting.prepared = prepare_lighting(p);
    Mesh m;
    const float nz[3] = {1, 0.5f, 0.25f}; // last vertex provokes: diffuse 0.8 * 0.25
    const Vec2 pts[3] = {{1, 1}, {15, 1}, {1, 15}};
    for (int i = 0; i < 3; ++i) {
        m.vertex(pts[i].x, pts[i].y, 0);
        m.normal.insert(m.normal.end(), {0, 0, nz[i]});
    }
    Renderer r(RendererOptions{1});
    Framebuffer fb(16, 16);
    r.draw(s, PrimitiveType::Triangles, m.stream(), fb);
    EXPECT_EQ(fb.pixel(5, 3), (Rgba8{51, 51, 51, 255})); // 0.8 * 0.25 = 0.2 -> 51
}

TEST(PipelineLighting, SingleColourLightingDrawsTheSameWithoutTheZeroSecondaryColour) {
    // Lighting turns the colour sum on; in SINGLE_COLOR mode the secondary colour is zero and
    // the renderer drops it from draws whose fragment chain only stores (Renderer::draw,
    // sum_only_clamps). Enabling the colour sum explicitly keeps it: the images must be equal.
    std::mt19937 rng(23);
    std::uniform_real_distribution<float> d(-1.6f, 1.6f), c(0, 1);
    for (int round = 0; round < 6; ++round) {
        LightingParams p = random_params(rng);
        p.model.color_control = ColorControl::SingleColor;
        p.model.two_sided = round % 2 == 0;
        RenderState s = window_state(96, 80);
        s.transform.projection = perspective(50.0f, 96.0f / 80.0f, 0.5f, 20.0f);
        s.transform.modelview = translate(0, 0, -3.5f);
        s.viewport.rect = ViewportRect{0, 0, 96, 80};
        s.lighting.enabled = true;
        s.lighting.prepared = prepare_lighting(p);
        s.depth.test_enabled = true;
        s.raster.shade_model = round % 3 == 2 ? ShadeModel::Flat : ShadeModel::Smooth;
        std::vector<float> pos, nrm, col;
        for (int i = 0; i < 900; ++i) {
            pos.insert(pos.end(), {d(rng), d(rng), d(rng), 1});
            nrm.insert(nrm.end(), {d(rng), d(rng), d(rng)});
            col.insert(col.end(), {c(rng), c(rng), c(rng), c(rng)});
        }
        VertexStream v;
        v.vertex_count = 900;
        v.position = AttributeArray::array(pos.data(), 4);
        v.normal = AttributeArray::array(nrm.data(), 3);
        v.color = AttributeArray::array(col.data(), 4);
        RenderState summed = s;
        summed.color_sum.enabled = true;
        Framebuffer a(96, 80), b(96, 80);
        for (Framebuffer* fb : {&a, &b}) {
            fb->clear_color({0.1f, 0.2f, 0.3f, 1});
            fb->clear_depth(1.0);
        }
        Renderer r(RendererOptions{1});
        r.draw(s, PrimitiveType::Triangles, v, a);
        r.draw(summed, PrimitiveType::Triangles, v, b);
        int drawn = 0;
        for (int y = 0; y < 80; ++y)
            for (int x = 0; x < 96; ++x) {
                ASSERT_EQ(a.pixel(x, y), b.pixel(x, y))
                    << "round " << round << " at " << x << "," << y;
                drawn += a.pixel(x, y) != Rgba8{26, 51, 77, 255};
            }
        EXPECT_GT(drawn, 2000);
    }
}

} // namespace
} // namespace candela
