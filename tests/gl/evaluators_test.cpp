// Evaluators (spec 5.1): values against the Bernstein formulas in double precision, with
// asymmetric control points; errors, queries, display lists and the attribute stack.
#include "gl/context.hpp"
#include "gl/evaluators.hpp"
#include "gl_fixture.hpp"

#include <cmath>

namespace candela::test {
namespace {

using gl::bernstein;

TEST(Bernstein, MatchesTheClosedForm) {
    // B_1^3(t) = 3 t (1-t)^2; B_2^4(t) = 6 t^2 (1-t)^2
    EXPECT_NEAR(bernstein(3, 1, 0.3), 3 * 0.3 * 0.7 * 0.7, 1e-15);
    EXPECT_NEAR(bernstein(4, 2, 0.8), 6 * 0.64 * 0.04, 1e-15);
    EXPECT_EQ(bernstein(3, 4, 0.5), 0.0);
}

TEST(EvalCurve, DeCasteljauEqualsBernsteinSumAndDerivative) {
    const double pts[4 * 2] = {1, -2, 3.5, 0.25, -1, 4, 2, 7}; // 4 points of 2 components
    for (const double t : {0.0, 0.15, 0.5, 0.9, 1.0}) {
        double out[2], d[2];
        gl::eval_curve(pts, 4, 2, t, out, d);
        for (int c = 0; c < 2; ++c) {
            double want = 0, dwant = 0;
            for (int i = 0; i < 4; ++i) {
                want += bernstein(3, i, t) * pts[i * 2 + c];
                // d/dt B_i^3 = 3 (B_{i-1}^2 - B_i^2)
                dwant += 3 * (bernstein(2, i - 1, t) - bernstein(2, i, t)) * pts[i * 2 + c];
            }
            EXPECT_NEAR(out[c], want, 1e-12) << t;
            EXPECT_NEAR(d[c], dwant, 1e-12) << t;
        }
    }
}

TEST(EvalSurface, TensorProductOfBernsteinPolynomials) {
    // 3 x 2 points of 3 components, all distinct.
    double pts[3 * 2 * 3];
    for (int i = 0; i < 18; ++i) pts[i] = std::sin(1.7 * i + 0.3) * (i + 1);
    const double s = 0.3, t = 0.8;
    double out[3], ds[3], dt[3];
    gl::eval_surface(pts, 3, 2, 3, s, t, out, ds, dt);
    for (int c = 0; c < 3; ++c) {
        double want = 0, dswant = 0, dtwant = 0;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 2; ++j) {
                const double r = pts[(i * 2 + j) * 3 + c];
                want += bernstein(2, i, s) * bernstein(1, j, t) * r;
                dswant +=
                    2 * (bernstein(1, i - 1, s) - bernstein(1, i, s)) * bernstein(1, j, t) * r;
                dtwant += bernstein(2, i, s) * (bernstein(0, j - 1, t) - bernstein(0, j, t)) * r;
            }
        EXPECT_NEAR(out[c], want, 1e-12);
        EXPECT_NEAR(ds[c], dswant, 1e-12);
        EXPECT_NEAR(dt[c], dtwant, 1e-12);
    }
}

using GlEval = GlTest;

gl::Context& ctx() {
    return *gl::current_context();
}

/// The vertices the last glEnd drew, read back from the feedback of the pipeline is tested in
/// feedback_test.cpp; here the evaluation is observed through evaluate1/evaluate2 on the context.
TEST_F(GlEval, Map1CubicOverADomainWithStride) {
    // Order 4 curve, VERTEX_3 with stride 5 (two padding values per point), domain [2, 6].
    const GLfloat pts[4 * 5] = {1,  -2, 3, 99, 99, 4, 0.5, -1, 99, 99,
                                -3, 6,  2, 99, 99, 5, 5,   -4, 99, 99};
    glMap1f(GL_MAP1_VERTEX_3, 2.0f, 6.0f, 5, 4, pts);
    glEnable(GL_MAP1_VERTEX_3);
    ASSERT_EQ(glGetError(), GL_NO_ERROR);
    gl::CurrentAttributes a = ctx().current;
    const auto p = gl::evaluate1(ctx().eval, 3.0, a); // t = 0.25
    ASSERT_TRUE(p.has_value());
    const double t = 0.25;
    double want[3] = {0, 0, 0};
    for (int i = 0; i < 4; ++i)
        for (int c = 0; c < 3; ++c) want[c] += bernstein(3, i, t) * pts[i * 5 + c];
    EXPECT_NEAR(p->x, want[0], 1e-6);
    EXPECT_NEAR(p->y, want[1], 1e-6);
    EXPECT_NEAR(p->z, want[2], 1e-6);
    EXPECT_EQ(p->w, 1.0f);
}

TEST_F(GlEval, HighestDimensionMapsWinAndCurrentValuesStay) {
    const GLfloat v3[2 * 3] = {0, 0, 0, 1, 1, 1};
    const GLfloat v4[2 * 4] = {1, 2, 3, 2, 5, 6, 7, 4};
    const GLfloat c4[2 * 4] = {0.1f, 0.2f, 0.3f, 0.4f, 0.9f, 0.7f, 0.5f, 0.3f};
    const GLfloat t2[2 * 2] = {0.0f, 1.0f, 1.0f, 0.5f};
    const GLfloat t1[2] = {7, 8};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, v3);
    glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 2, v4);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, c4);
    glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 1, 2, 2, t2);
    glMap1f(GL_MAP1_TEXTURE_COORD_1, 0, 1, 1, 2, t1);
    for (GLenum e : {GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP1_COLOR_4, GL_MAP1_TEXTURE_COORD_1,
                     GL_MAP1_TEXTURE_COORD_2})
        glEnable(e);
    ASSERT_EQ(glGetError(), GL_NO_ERROR);
    gl::CurrentAttributes a = ctx().current;
    const auto p = gl::evaluate1(ctx().eval, 0.25, a);
    ASSERT_TRUE(p.has_value());
    EXPECT_FLOAT_EQ(p->x, 0.75f * 1 + 0.25f * 5); // VERTEX_4 wins
    EXPECT_FLOAT_EQ(p->w, 0.75f * 2 + 0.25f * 4);
    EXPECT_FLOAT_EQ(a.color.y, 0.75f * 0.2f + 0.25f * 0.7f);
    EXPECT_FLOAT_EQ(a.tex_coord[0].y, 0.75f * 1.0f + 0.25f * 0.5f); // TEXTURE_COORD_2 wins
    EXPECT_EQ(a.tex_coord[0].z, 0.0f);
    EXPECT_EQ(a.tex_coord[0].w, 1.0f);
    // glEvalCoord inside Begin/End changes no current value (spec 5.1).
    glBegin(GL_POINTS);
    glEvalCoord1f(0.25f);
    glEnd();
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    EXPECT_EQ(c[0], 1.0f);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, c);
    EXPECT_EQ(c[1], 0.0f);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlEval, AVertexAfterAnEvaluatedOneTakesTheCurrentAttributes) {
    // Immediate mode looks only at the attributes a call touched since the previous vertex;
    // an evaluated vertex brings attributes of its own, so the glVertex after it must get the
    // current colour again (red), not the evaluated one (green). 8x6 buffer, identity
    // matrices: NDC (x, y) is pixel (4 + 4x, 3 + 3y).
    const GLfloat v3[2 * 3] = {-0.6f, -0.5f, 0, -0.6f, -0.5f, 0};
    const GLfloat c4[2 * 4] = {0, 1, 0, 1, 0, 1, 0, 1};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, v3);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, c4);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glDisable(GL_DITHER);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 0, 0);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);     // pixel (1, 1), green: the first vertex, so far a constant
    glVertex2f(0.4f, 0.5f);  // pixel (5, 4), red: no call touched the colour since
    glVertex2f(0.4f, -0.5f); // pixel (5, 1), red
    glEnd();
    glFinish();
    const auto rgb = [&](int x, int y) {
        const unsigned char* p = pixel(x, y);
        return std::array<int, 3>{p[0], p[1], p[2]};
    };
    EXPECT_EQ(rgb(5, 4), (std::array<int, 3>{255, 0, 0}));
    EXPECT_EQ(rgb(1, 1), (std::array<int, 3>{0, 255, 0}));
    EXPECT_EQ(rgb(5, 1), (std::array<int, 3>{255, 0, 0}));
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlEval, AutoNormalIsTheNormalizedCrossProductOfThePartials) {
    // A bilinear patch over the domain [0,2] x [1,3] (not the unit square: the chain rule's
    // factors are equal here, but the orientation depends on both partials).
    const GLfloat pts[2 * 2 * 3] = {0, 0, 0, 0, 1, 0.5f, 1, 0, 0.25f, 1, 1, 2};
    glMap2f(GL_MAP2_VERTEX_3, 0, 2, 6, 2, 1, 3, 3, 2, pts);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    ASSERT_EQ(glGetError(), GL_NO_ERROR);
    gl::CurrentAttributes a = ctx().current;
    const double s = 0.3, t = 0.6; // u = 0.6, v = 2.2
    const auto p = gl::evaluate2(ctx().eval, 2 * s, 1 + 2 * t, a);
    ASSERT_TRUE(p.has_value());
    // p(s,t) = (1-s)(1-t) P00 + (1-s) t P01 + s (1-t) P10 + s t P11, point (i,j) = pts[(2i+j)*3]
    auto P = [&](int i, int j, int c) { return static_cast<double>(pts[(2 * i + j) * 3 + c]); };
    double ps[3], pt[3];
    for (int c = 0; c < 3; ++c) {
        ps[c] = (1 - t) * (P(1, 0, c) - P(0, 0, c)) + t * (P(1, 1, c) - P(0, 1, c));
        pt[c] = (1 - s) * (P(0, 1, c) - P(0, 0, c)) + s * (P(1, 1, c) - P(1, 0, c));
    }
    double n[3] = {ps[1] * pt[2] - ps[2] * pt[1], ps[2] * pt[0] - ps[0] * pt[2],
                   ps[0] * pt[1] - ps[1] * pt[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    EXPECT_NEAR(a.normal.x, n[0] / len, 1e-6);
    EXPECT_NEAR(a.normal.y, n[1] / len, 1e-6);
    EXPECT_NEAR(a.normal.z, n[2] / len, 1e-6);
    // A reversed u domain flips dp/du and so the normal (spec: derivatives in u, v).
    glMap2f(GL_MAP2_VERTEX_3, 2, 0, 6, 2, 1, 3, 3, 2, pts);
    gl::CurrentAttributes b = ctx().current;
    (void)gl::evaluate2(ctx().eval, 2 - 2 * s, 1 + 2 * t, b);
    EXPECT_NEAR(b.normal.x, -n[0] / len, 1e-6);
    EXPECT_NEAR(b.normal.z, -n[2] / len, 1e-6);
}

TEST_F(GlEval, AutoNormalOfARationalPatchUsesTheProjectedPoint) {
    // VERTEX_4 with w varying: the normal of p/w, compared with finite differences of p/w.
    const GLfloat pts[2 * 2 * 4] = {0, 0, 0, 1, 0, 2, 1, 2, 3, 0, 0, 3, 1, 1, 2, 1};
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 8, 2, 0, 1, 4, 2, pts);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_AUTO_NORMAL);
    auto proj = [&](double s, double t, int c) {
        double v[4];
        gl::eval_surface(ctx().eval.map2[gl::kEvalVertex4].points.data(), 2, 2, 4, s, t, v);
        return v[c] / v[3];
    };
    const double s = 0.4, t = 0.7, h = 1e-6;
    double du[3], dv[3];
    for (int c = 0; c < 3; ++c) {
        du[c] = (proj(s + h, t, c) - proj(s - h, t, c)) / (2 * h);
        dv[c] = (proj(s, t + h, c) - proj(s, t - h, c)) / (2 * h);
    }
    double n[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2],
                   du[0] * dv[1] - du[1] * dv[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    gl::CurrentAttributes a = ctx().current;
    ASSERT_TRUE(gl::evaluate2(ctx().eval, s, t, a).has_value());
    EXPECT_NEAR(a.normal.x, n[0] / len, 1e-5);
    EXPECT_NEAR(a.normal.y, n[1] / len, 1e-5);
    EXPECT_NEAR(a.normal.z, n[2] / len, 1e-5);
}

TEST_F(GlEval, GetMapRoundTripsInEveryForm) {
    const GLdouble pts[3 * 2 * 2] = {0.5, -1.25, 2, 3, 4.75, 5, 6, 7, 8, 9, 10, 11};
    glMap2d(GL_MAP2_TEXTURE_COORD_2, -1, 2, 4, 3, 0.5, 4, 2, 2, pts);
    ASSERT_EQ(glGetError(), GL_NO_ERROR);
    GLint order[2];
    glGetMapiv(GL_MAP2_TEXTURE_COORD_2, GL_ORDER, order);
    EXPECT_EQ(order[0], 3);
    EXPECT_EQ(order[1], 2);
    GLdouble dom[4];
    glGetMapdv(GL_MAP2_TEXTURE_COORD_2, GL_DOMAIN, dom);
    EXPECT_EQ(dom[0], -1.0);
    EXPECT_EQ(dom[1], 2.0);
    EXPECT_EQ(dom[2], 0.5);
    EXPECT_EQ(dom[3], 4.0);
    GLfloat coeff[12];
    glGetMapfv(GL_MAP2_TEXTURE_COORD_2, GL_COEFF, coeff);
    for (int i = 0; i < 12; ++i) EXPECT_EQ(coeff[i], static_cast<float>(pts[i])) << i;
    GLint icoeff[12];
    glGetMapiv(GL_MAP2_TEXTURE_COORD_2, GL_COEFF, icoeff);
    EXPECT_EQ(icoeff[1], -1); // -1.25 rounds to -1
    EXPECT_EQ(icoeff[4], 5);  // 4.75 rounds to 5
    // Initial state of an untouched map: order 1, domain [0,1], the initial normal.
    GLfloat n[3];
    glGetMapfv(GL_MAP1_NORMAL, GL_COEFF, n);
    EXPECT_EQ(n[2], 1.0f);
    GLint o1 = 0;
    glGetMapiv(GL_MAP1_NORMAL, GL_ORDER, &o1);
    EXPECT_EQ(o1, 1);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlEval, ErroneousMapCommandsChangeNothing) {
    const GLfloat pts[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, pts);
    ASSERT_EQ(glGetError(), GL_NO_ERROR);
    auto order = [] {
        GLint o = 0;
        glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &o);
        return o;
    };
    glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 1, pts); // u1 == u2
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 1, pts); // stride < k
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, pts); // order < 1
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    GLint max_order = 0;
    glGetIntegerv(GL_MAX_EVAL_ORDER, &max_order);
    EXPECT_EQ(max_order, 30);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, max_order + 1, pts);
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 1, pts); // a MAP2 target for Map1
    EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 1, 0, 0, 3, 1, pts); // v1 == v2
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 1, 0, 1, 2, 1, pts); // vstride < k
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    glActiveTexture(GL_TEXTURE1);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 1, pts);
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    glActiveTexture(GL_TEXTURE0);
    glBegin(GL_POINTS);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 1, pts);
    glEnd();
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    EXPECT_EQ(order(), 2);
    glGetMapiv(GL_MAP1_VERTEX_3, GL_COLOR, &max_order);
    EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
    glGetMapiv(GL_TEXTURE_2D, GL_ORDER, &max_order);
    EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
    glMapGrid1f(0, 0, 1);
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    glMapGrid2f(3, 0, 1, -1, 0, 1);
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    glEvalMesh1(GL_FILL, 0, 1);
    EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
    glEvalMesh2(GL_POLYGON, 0, 1, 0, 1);
    EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
    GLint seg = 0;
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &seg);
    EXPECT_EQ(seg, 1);
}

TEST_F(GlEval, GridStateQueriesAndEvalBit) {
    glMapGrid1d(7, -0.5, 2.5);
    glMapGrid2f(3, 0.25f, 0.75f, 5, -1, 1);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_AUTO_NORMAL);
    GLdouble d[4];
    glGetDoublev(GL_MAP1_GRID_DOMAIN, d);
    EXPECT_EQ(d[0], -0.5);
    EXPECT_EQ(d[1], 2.5);
    glGetDoublev(GL_MAP2_GRID_DOMAIN, d);
    EXPECT_EQ(d[1], 0.75);
    EXPECT_EQ(d[2], -1.0);
    GLint seg[2];
    glGetIntegerv(GL_MAP2_GRID_SEGMENTS, seg);
    EXPECT_EQ(seg[0], 3);
    EXPECT_EQ(seg[1], 5);
    GLboolean b = GL_FALSE;
    glGetBooleanv(GL_MAP2_COLOR_4, &b);
    EXPECT_EQ(b, GL_TRUE);
    glPushAttrib(GL_EVAL_BIT);
    glMapGrid1f(2, 0, 1);
    glDisable(GL_MAP2_COLOR_4);
    glDisable(GL_AUTO_NORMAL);
    glPopAttrib();
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, seg);
    EXPECT_EQ(seg[0], 7);
    EXPECT_TRUE(glIsEnabled(GL_MAP2_COLOR_4));
    EXPECT_TRUE(glIsEnabled(GL_AUTO_NORMAL));
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_MAP2_COLOR_4);
    glMapGrid1f(2, 0, 1);
    glPopAttrib();
    EXPECT_TRUE(glIsEnabled(GL_MAP2_COLOR_4));
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, seg);
    EXPECT_EQ(seg[0], 2); // ENABLE_BIT does not restore the grid
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlEval, DisplayListsCopyControlPointsAtCompileTime) {
    GLfloat pts[2 * 3] = {1, 2, 3, 4, 5, 6};
    glNewList(1, GL_COMPILE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, pts);
    glMapGrid1f(4, 0, 1);
    glEndList();
    pts[0] = 100; // the list keeps the old value
    GLint order = 0;
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
    EXPECT_EQ(order, 1); // not executed at compile time
    glCallList(1);
    GLfloat c[6];
    glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, c);
    EXPECT_EQ(c[0], 1.0f);
    EXPECT_EQ(c[5], 6.0f);
    GLint seg = 0;
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &seg);
    EXPECT_EQ(seg, 4);
    // An invalid Map in a list raises its error when the list runs, not when it is compiled.
    glNewList(2, GL_COMPILE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, pts);
    glEndList();
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
    glCallList(2);
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
    EXPECT_EQ(order, 2);
}

} // namespace
} // namespace candela::test
