// The vertex stage on its own: clip positions, the fog coordinate sources, texture coordinates
// through texgen and the texture matrix, normals with rescale and normalize (seen through
// sphere-map texgen, which uses the eye normal), all against scalar formulas.
#include "candela/pipeline_lighting.hpp"
#include "pipeline/texgen.hpp"
#include "pipeline/vertex_stage.hpp"
#include "pipeline_test_util.hpp"

#include <gtest/gtest.h>

#include <random>

namespace candela::pipeline {
namespace {

using test::frustum;
using test::translate;

Mat4 asymmetric_modelview() {
    // Rotation about an oblique axis, non-uniform scale (2, 3, 0.5 mixed in), translation.
    const float p[16] = {0.8f, 0.6f,  0.0f, 0, -1.2f, 1.6f,  0.3f,  0,
                         0.1f, -0.2f, 0.5f, 0, 1.5f,  -2.0f, -6.0f, 1};
    return Mat4::from_column_major(p);
}

struct StageRun {
    RenderState state;
    VertexStream stream;
    std::vector<float> pos, nrm, tex, fog;
    Layouts layouts;
    VertexBuffer out;
    void go() {
        const StateKey key = state.key();
        layouts = make_layouts(state, key);
        const VertexTransforms t = make_vertex_transforms(state);
        out.reset(stream.vertex_count, layouts.vertex.count);
        run_vertex_stage({state, key, layouts.vertex, t, stream}, out, 0, stream.vertex_count);
    }
};

StageRun random_run(std::size_t n) {
    StageRun r;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> d(-3, 3);
    for (std::size_t i = 0; i < n; ++i) {
        r.pos.insert(r.pos.end(), {d(rng), d(rng), d(rng), 1});
        r.nrm.insert(r.nrm.end(), {d(rng), d(rng), d(rng)});
        r.tex.insert(r.tex.end(), {d(rng), d(rng), d(rng), 1 + 0.1f * d(rng)});
        r.fog.push_back(d(rng));
    }
    r.stream.vertex_count = n;
    r.stream.position = AttributeArray::array(r.pos.data(), 4);
    r.stream.normal = AttributeArray::array(r.nrm.data(), 3);
    r.stream.tex_coord[1] = AttributeArray::array(r.tex.data(), 4);
    r.stream.fog_coord = AttributeArray::array(r.fog.data(), 1);
    r.state.transform.modelview = asymmetric_modelview();
    r.state.transform.projection = frustum(-1, 1.5f, -0.8f, 1, 1, 20);
    return r;
}

Vec4 obj(const StageRun& r, std::size_t i) {
    return {r.pos[4 * i], r.pos[4 * i + 1], r.pos[4 * i + 2], r.pos[4 * i + 3]};
}

TEST(VertexStage, ClipPositionIsProjectionTimesModelview) {
    StageRun r = random_run(150); // more than two batches
    r.go();
    for (std::size_t i = 0; i < 150; ++i) {
        const Vec4 c = r.state.transform.projection * (r.state.transform.modelview * obj(r, i));
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(r.out.get(k, i), c[static_cast<std::size_t>(k)], 1e-4f);
    }
}

TEST(VertexStage, FogCoordinateSources) {
    for (FogCoordSource src : {FogCoordSource::EyePlaneAbsolute, FogCoordSource::EyeRadial,
                               FogCoordSource::FogCoordinate}) {
        StageRun r = random_run(70);
        r.state.fog_coord.source = src;
        r.go();
        for (std::size_t i = 0; i < 70; ++i) {
            const Vec4 e = r.state.transform.modelview * obj(r, i);
            const float want = src == FogCoordSource::EyePlaneAbsolute ? std::fabs(e.z)
                               : src == FogCoordSource::EyeRadial      ? length(e.xyz())
                                                                       : r.fog[i];
            EXPECT_NEAR(r.out.get(r.layouts.vertex.fog, i), want, 1e-5f) << static_cast<int>(src);
        }
    }
}

TEST(VertexStage, TextureMatrixAppliesToTheCoordinates) {
    StageRun r = random_run(40);
    r.state.texture_units[1].enabled = true;
    Mat4 tm = translate(0.25f, -0.5f, 2);
    tm(0, 1) = 0.3f; // shear s by t
    r.state.transform.texture[1] = tm;
    r.go();
    const int slot = r.layouts.vertex.tex[1];
    ASSERT_GE(slot, 0);
    for (std::size_t i = 0; i < 40; ++i) {
        const Vec4 t{r.tex[4 * i], r.tex[4 * i + 1], r.tex[4 * i + 2], r.tex[4 * i + 3]};
        const Vec4 want = tm * t;
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(r.out.get(slot + k, i), want[static_cast<std::size_t>(k)], 1e-5f);
    }
}

TEST(VertexStage, TexGenObjectEyeAndSphereMap) {
    StageRun r = random_run(90);
    auto& u = r.state.texture_units[1];
    u.enabled = true;
    u.gen[0] = {true, TexGenMode::ObjectLinear, {0.5f, -1, 2, 0.25f}, {}};
    u.gen[1] = {true, TexGenMode::EyeLinear, {}, {-0.3f, 0.7f, 0.1f, 1.5f}};
    u.gen[2] = {true, TexGenMode::ReflectionMap, {}, {}};
    u.gen[3] = {false, TexGenMode::EyeLinear, {}, {}};
    r.state.transform.normalize = true;
    r.go();
    const int slot = r.layouts.vertex.tex[1];
    const Mat4 nm = normal_matrix(r.state.transform.modelview);
    for (std::size_t i = 0; i < 90; ++i) {
        const Vec4 o = obj(r, i), e = r.state.transform.modelview * o;
        const Vec3 n =
            normalize(transform_direction(nm, {r.nrm[3 * i], r.nrm[3 * i + 1], r.nrm[3 * i + 2]}));
        EXPECT_NEAR(r.out.get(slot, i), dot(u.gen[0].object_plane, o), 1e-4f);
        EXPECT_NEAR(r.out.get(slot + 1, i), dot(u.gen[1].eye_plane, e), 1e-4f);
        const Vec3 uu = normalize(e.xyz());
        const Vec3 refl = uu - (2 * dot(n, uu)) * n;
        EXPECT_NEAR(r.out.get(slot + 2, i), refl.z, 1e-4f);
        EXPECT_NEAR(r.out.get(slot + 3, i), r.tex[4 * i + 3], 1e-6f); // q not generated
    }
}

TEST(VertexStage, SphereMapIsTheChaptersFormula) {
    // Hand case: eye position straight ahead, normal tilted in x: u = (0,0,-1), n = (s,0,c),
    // r = u - 2(n.u)n = (2cs, 0, -1 + 2c^2), m = 2 sqrt(rx^2 + ry^2 + (rz+1)^2) = 4c; s = rx/m +
    // 1/2.
    const float a = 0.3f, s = std::sin(a), c = std::cos(a);
    TexGen g{true, TexGenMode::SphereMap, {}, {}};
    const float got = texgen_reference(g, 0, {}, {0, 0, -5, 1}, {s, 0, c});
    EXPECT_NEAR(got, (2 * c * s) / (4 * c) + 0.5f, 1e-6f);
    EXPECT_NEAR(texgen_reference(g, 1, {}, {0, 0, -5, 1}, {s, 0, c}), 0.5f, 1e-6f);
}

TEST(VertexStage, RescaleNormalUndoesAUniformScale) {
    // Uniform scale 4: rescaled normals come out unit length (seen through normal-map texgen).
    StageRun r = random_run(20);
    Mat4 mv;
    mv(0, 0) = mv(1, 1) = mv(2, 2) = 4;
    r.state.transform.modelview = mv;
    r.state.transform.rescale_normal = true;
    auto& u = r.state.texture_units[1];
    u.enabled = true;
    for (int k = 0; k < 3; ++k)
        u.gen[static_cast<std::size_t>(k)] = {true, TexGenMode::NormalMap, {}, {}};
    for (std::size_t i = 0; i < 20; ++i) { // unit object normals
        const Vec3 n = normalize(Vec3{r.nrm[3 * i], r.nrm[3 * i + 1], r.nrm[3 * i + 2]});
        r.nrm[3 * i] = n.x, r.nrm[3 * i + 1] = n.y, r.nrm[3 * i + 2] = n.z;
    }
    r.go();
    const int slot = r.layouts.vertex.tex[1];
    for (std::size_t i = 0; i < 20; ++i) {
        EXPECT_NEAR(r.out.get(slot, i), r.nrm[3 * i], 1e-5f);
        EXPECT_NEAR(r.out.get(slot + 2, i), r.nrm[3 * i + 2], 1e-5f);
    }
    r.state.transform.rescale_normal = false; // without it the normals are 1/4 long
    r.go();
    EXPECT_NEAR(r.out.get(slot, 3), r.nrm[9] / 4, 1e-5f);
}

// Per-vertex material (LightingSegment): one light along the normal, no ambient, so the lit
// colour is the diffuse material of the segment the vertex falls in. The segments start inside
// and at the edges of the 64-vertex batches.
TEST(VertexStage, LightingSegmentsLightEachVertexWithItsMaterial) {
    StageRun r = random_run(150);
    r.state.transform.modelview = Mat4{};
    r.stream.normal = AttributeArray::value({0, 0, 1, 0});
    r.state.lighting.enabled = true;
    auto params_with = [](float red) {
        LightingParams p;
        p.model.ambient = {0, 0, 0, 1};
        p.lights[0].enabled = true;
        p.lights[0].position = {0, 0, 1, 0};
        p.lights[0].specular = {0, 0, 0, 1};
        p.front.ambient = {0, 0, 0, 1};
        p.front.diffuse = {red, 0.5f, 0.25f, 1};
        return p;
    };
    r.state.lighting.prepared = prepare_lighting(params_with(0.125f));
    const auto a = prepare_lighting(params_with(0.375f)), b = prepare_lighting(params_with(0.75f));
    const LightingSegment segments[] = {{10, a.get()}, {64, b.get()}, {65, a.get()}};
    r.stream.lighting_segments = segments;
    r.go();
    const int red = r.layouts.vertex.primary[0];
    for (std::size_t i = 0; i < 150; ++i) {
        const float want = i < 10 ? 0.125f : i == 64 ? 0.75f : 0.375f;
        EXPECT_FLOAT_EQ(r.out.get(red, i), want) << i;
        EXPECT_FLOAT_EQ(r.out.get(red + 1, i), 0.5f) << i;
    }
}

TEST(VertexStage, UnsortedOrEmptyLightingSegmentsAreDrawErrors) {
    StageRun r = random_run(8);
    const auto lit = prepare_lighting(LightingParams{});
    Framebuffer fb(4, 4);
    const LightingSegment unsorted[] = {{5, lit.get()}, {5, lit.get()}};
    r.stream.lighting_segments = unsorted;
    EXPECT_THROW(Renderer(RendererOptions{1}).draw(r.state, PrimitiveType::Points, r.stream, fb),
                 DrawError);
    const LightingSegment empty[] = {{2, nullptr}};
    r.stream.lighting_segments = empty;
    EXPECT_THROW(Renderer(RendererOptions{1}).draw(r.state, PrimitiveType::Points, r.stream, fb),
                 DrawError);
}

TEST(VertexStage, MalformedDrawRunsAreDrawErrors) {
    // Runs (merged draws of quads) start at 0, ascend, hold whole quads, lie in the stream and
    // come without indices.
    StageRun r = random_run(16);
    Framebuffer fb(4, 4);
    const auto draws = [&](std::span<const DrawRun> runs) {
        r.stream.draw_runs = runs;
        try {
            Renderer(RendererOptions{1}).draw(r.state, PrimitiveType::Quads, r.stream, fb);
            return true;
        } catch (const DrawError&) {
            return false;
        }
    };
    const DrawRun good[] = {{0}, {4, true}, {12}};
    EXPECT_TRUE(draws(good));
    const DrawRun late[] = {{4}}, unsorted[] = {{0}, {8}, {8}}, partial[] = {{0}, {6}},
                  beyond[] = {{0}, {16}};
    EXPECT_FALSE(draws(late));
    EXPECT_FALSE(draws(unsorted));
    EXPECT_FALSE(draws(partial));
    EXPECT_FALSE(draws(beyond));
}

} // namespace
} // namespace candela::pipeline
