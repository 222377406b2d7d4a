// The SIMD batch against the scalar reference on random inputs: relative error <= 1e-5 per
// component, never NaN; and the pow edge cases (0^0 = 1, exponents up to 1024) in the batch path.
#include "random_scene.hpp"
#include "test_util.hpp"

#include "every_simd_target.hpp"

#include <cmath>
#include <sstream>

namespace candela {
namespace {

using test::RandomOptions;
using test::RandomScene;
using test::SoaBatch;

struct Mismatch {
    int count = 0;
    std::string first;
};

void compare_component(float got, float want, const char* what, std::size_t i, Mismatch& m) {
    const bool ok = !std::isnan(got) &&
                    (got == want || std::fabs(got - want) <= 1e-5f * std::fabs(want) + 1e-30f);
    if (ok) return;
    if (m.count++ == 0) {
        std::ostringstream s;
        s.precision(9);
        s << "vertex " << i << " " << what << ": batch " << got << ", reference " << want;
        m.first = s.str();
    }
}

// Runs one random state over `count` random vertices, both faces.
void run(unsigned seed, const RandomOptions& o, std::size_t count) {
    RandomScene rs(seed);
    const LightingParams p = rs.params(o);
    const LightingSetup setup(p);
    SoaBatch batch;
    for (std::size_t i = 0; i < count; ++i) batch.add(rs.vertex(o));
    for (Face face : {Face::Front, Face::Back}) {
        light_batch(setup, face, batch.in(), batch.out());
        Mismatch m;
        for (std::size_t i = 0; i < count; ++i) {
            const LitColor want =
                light_vertex(setup, face, batch.position(i), batch.normal(i), batch.color(i));
            const LitColor got = batch.lit(i);
            const float* g = &got.primary.r;
            const float* w = &want.primary.r;
            const char* names[8] = {"r", "g", "b", "a", "sr", "sg", "sb", "sa"};
            for (int k = 0; k < 4; ++k) compare_component(g[k], w[k], names[k], i, m);
            const float* gs = &got.secondary.r;
            const float* ws = &want.secondary.r;
            for (int k = 0; k < 4; ++k) compare_component(gs[k], ws[k], names[4 + k], i, m);
        }
        EXPECT_EQ(m.count, 0) << "seed " << seed << (face == Face::Front ? " front: " : " back: ")
                              << m.first;
    }
}

TEST(LightBatch, MatchesReferenceOnRandomStates) {
    for (unsigned seed = 1; seed <= 60; ++seed) run(seed, {}, 257);
}

TEST(LightBatch, MatchesReferenceOnEveryCompiledTarget) {
    const auto tried = test::on_every_simd_target([] {
        RandomOptions o;
        o.max_exponent = 1024;
        o.allow_w_zero = true;
        for (unsigned seed = 500; seed < 510; ++seed) run(seed, o, 37);
    });
    EXPECT_GE(tried.size(), 2u); // at least one SIMD target and the fallback
    RecordProperty("targets", test::target_names(tried));
}

TEST(LightBatch, MatchesReferenceWithExponentsUpTo1024) {
    RandomOptions o;
    o.max_exponent = 1024;
    for (unsigned seed = 100; seed < 140; ++seed) run(seed, o, 129);
}

TEST(LightBatch, MatchesReferenceWithNonUnitNormals) {
    RandomOptions o;
    o.unit_normals = false;
    for (unsigned seed = 200; seed < 220; ++seed) run(seed, o, 100);
}

TEST(LightBatch, MatchesReferenceWithVerticesAtInfinity) {
    RandomOptions o;
    o.allow_w_zero = true;
    for (unsigned seed = 300; seed < 320; ++seed) run(seed, o, 100);
}

TEST(LightBatch, EveryTailLength) {
    for (std::size_t n = 1; n <= 33; ++n) run(400 + static_cast<unsigned>(n), {}, n);
}

// A single light along +z with an infinite viewer: h = +z exactly, so the specular factor is
// n.z^shininess and can be computed in double from the same float n.z.
LightingParams pow_scene(float shininess, float max_exp) {
    LightingParams p = test::dark_params();
    p.max_exponent = max_exp;
    p.model.color_control = ColorControl::SeparateSpecular;
    p.front.specular = {1, 0.5f, 0.25f, 1};
    p.front.shininess = shininess;
    p.lights[0].enabled = true;
    p.lights[0].specular = {1, 1, 1, 1};
    return p;
}

float batch_secondary_red(const LightingSetup& s, Vec4 v, Vec3 n) {
    SoaBatch b;
    RandomScene::Vertex vx{v, n, {0, 0, 0, 1}};
    for (int i = 0; i < 5; ++i) b.add(vx); // more than one vector on narrow targets
    light_batch(s, Face::Front, b.in(), b.out());
    for (std::size_t i = 1; i < b.size(); ++i) EXPECT_EQ(b.sr[i], b.sr[0]);
    return b.sr[0];
}

TEST(LightBatch, PowLargeExponents) {
    const Vec3 n = normalize(Vec3{0.03f, 0, 1});
    for (float e : {1.0f, 7.5f, 128.0f, 500.0f, 1000.0f, 1024.0f}) {
        SCOPED_TRACE(e);
        const LightingSetup s(pow_scene(e, 1024));
        const double want = std::pow(static_cast<double>(n.z), static_cast<double>(e));
        const float got = batch_secondary_red(s, {0, 0, -3, 1}, n);
        EXPECT_NEAR(got, want, 1e-6 * want);
        EXPECT_NEAR(light_vertex(s, Face::Front, {0, 0, -3, 1}, n, {}).secondary.r, want,
                    1e-6 * want);
    }
}

TEST(LightBatch, PowZeroToTheZeroIsOne) {
    // The geometry of LightVertex.ShininessZeroGivesFullSpecular: n.h = 0 with the gate open.
    LightingParams p = pow_scene(0, 128);
    p.lights[0].position = {1, 0, 0, 0};
    const float s = normalize(Vec3{1, 0, 1}).x;
    EXPECT_EQ(batch_secondary_red(LightingSetup(p), {0, 0, -5, 1}, {s, 0, -s}), 1.0f);
    p.front.shininess = 3; // 0^3 = 0
    EXPECT_EQ(batch_secondary_red(LightingSetup(p), {0, 0, -5, 1}, {s, 0, -s}), 0.0f);
}

TEST(LightBatch, SpotExponentZeroAtTheCutoffInBatch) {
    // Cutoff 90 with the perpendicular vertex: cos = 0 >= cos(90) = 0; 0^0 = 1 keeps it lit.
    LightingParams p = test::dark_params();
    p.front.ambient = {1, 1, 1, 1};
    p.lights[1].enabled = true;
    p.lights[1].position = {0, 0, 0, 1};
    p.lights[1].spot_cutoff = 90;
    p.lights[1].ambient = {0.5f, 0.5f, 0.5f, 1};
    SoaBatch b;
    b.add({{0, 5, 0, 1}, {0, 0, 1}, {}});
    light_batch(LightingSetup(p), Face::Front, b.in(), b.out());
    EXPECT_EQ(b.r[0], 0.5f);
    p.lights[1].spot_exponent = 2;
    light_batch(LightingSetup(p), Face::Front, b.in(), b.out());
    EXPECT_EQ(b.r[0], 0.0f);
}

TEST(LightBatch, NullArraysAreAClearError) {
    LightingParams p;
    p.color_material.enabled = true;
    const LightingSetup s(p);
    SoaBatch b;
    b.add({{0, 0, -1, 1}, {0, 0, 1}, {}});
    LightingBatchIn in = b.in();
    in.cr = nullptr;
    EXPECT_THROW(light_batch(s, Face::Front, in, b.out()), std::invalid_argument);
    in = b.in();
    in.nx = nullptr;
    EXPECT_THROW(light_batch(s, Face::Front, in, b.out()), std::invalid_argument);
    // Without colour material the colours may be null.
    LightingParams lit;
    lit.lights[0].enabled = true;
    const LightingSetup plain(lit);
    in = b.in();
    in.cr = in.cg = in.cb = in.ca = nullptr;
    EXPECT_NO_THROW(light_batch(plain, Face::Front, in, b.out()));
    EXPECT_NEAR(b.r[0], 0.2f * 0.2f + 0.8f, 1e-6f);
}

TEST(LightBatch, NanInputDoesNotCrash) {
    LightingParams p;
    p.lights[0].enabled = true;
    const LightingSetup s(p);
    SoaBatch b;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    b.add({{nan, 0, -1, 1}, {0, nan, 1}, {}});
    b.add({{0, 0, -1, 1}, {0, 0, 1}, {}});
    light_batch(s, Face::Front, b.in(), b.out());
    EXPECT_NEAR(b.r[1], 0.2f * 0.2f + 0.8f, 1e-6f); // the NaN lane does not leak into others
}

} // namespace
} // namespace candela
