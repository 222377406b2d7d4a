#include "gl/evaluators.hpp"

#include "gl/context.hpp"

#include <cmath>

namespace candela::gl {

int eval_target_slot(GLenum target, GLenum base) {
    const long s = static_cast<long>(target) - static_cast<long>(base);
    return s >= 0 && s < kEvalTargets ? static_cast<int>(s) : -1;
}

Evaluators::Evaluators() {
    // Table 6.38: order 1, domain [0, 1], the one control point the attribute's initial value.
    static const std::array<std::array<double, 4>, kEvalTargets> initial = {{{1, 1, 1, 1},
                                                                             {1, 0, 0, 0},
                                                                             {0, 0, 1, 0},
                                                                             {0, 0, 0, 0},
                                                                             {0, 0, 0, 0},
                                                                             {0, 0, 0, 0},
                                                                             {0, 0, 0, 1},
                                                                             {0, 0, 0, 0},
                                                                             {0, 0, 0, 1}}};
    for (int s = 0; s < kEvalTargets; ++s) {
        const auto i = static_cast<std::size_t>(s);
        const auto k = static_cast<std::size_t>(kEvalComponents[i]);
        map1[i].points.assign(initial[i].begin(), initial[i].begin() + static_cast<long>(k));
        map2[i].points = map1[i].points;
    }
}

double bernstein(int n, int i, double t) {
    if (i < 0 || i > n) return 0;
    double c = 1;
    for (int j = 1; j <= i; ++j) c = c * (n - i + j) / j;
    return c * std::pow(t, i) * std::pow(1 - t, n - i);
}

void eval_curve(const double* points, int order, int k, double t, double* out, double* dt) {
    // de Casteljau on a copy; the derivative is (order - 1) times the difference of the two
    // points of the next-to-last level.
    std::array<double, kMaxEvalOrder * 4> b{};
    for (int i = 0; i < order * k; ++i) b[static_cast<std::size_t>(i)] = points[i];
    auto at = [&](int i, int c) -> double& { return b[static_cast<std::size_t>(i * k + c)]; };
    for (int level = order - 1; level >= 1; --level) {
        if (level == 1 && dt)
            for (int c = 0; c < k; ++c) dt[c] = (order - 1) * (at(1, c) - at(0, c));
        for (int i = 0; i < level; ++i)
            for (int c = 0; c < k; ++c) at(i, c) = (1 - t) * at(i, c) + t * at(i + 1, c);
    }
    if (order == 1 && dt)
        for (int c = 0; c < k; ++c) dt[c] = 0;
    for (int c = 0; c < k; ++c) out[c] = at(0, c);
}

void eval_surface(const double* points, int uorder, int vorder, int k, double s, double t,
                  double* out, double* ds, double* dt) {
    // Each row i (fixed u index) is a curve in v: evaluate it at t, then the resulting column of
    // uorder points (and their v derivatives) as curves in u at s.
    std::array<double, kMaxEvalOrder * 4> col{}, dcol{};
    for (int i = 0; i < uorder; ++i)
        eval_curve(points + static_cast<std::ptrdiff_t>(i) * vorder * k, vorder, k, t,
                   col.data() + i * k, dt ? dcol.data() + i * k : nullptr);
    eval_curve(col.data(), uorder, k, s, out, ds);
    if (dt) eval_curve(dcol.data(), uorder, k, s, dt);
}

namespace {

/// The enabled map of the highest dimension among slots [first, last], or -1.
int highest_enabled(const std::array<bool, kEvalTargets>& enabled, int first, int last) {
    for (int s = last; s >= first; --s)
        if (enabled[static_cast<std::size_t>(s)]) return s;
    return -1;
}

Vec4 to_vec4(const double* v, int k, Vec4 defaults) {
    float c[4] = {defaults.x, defaults.y, defaults.z, defaults.w};
    for (int i = 0; i < k; ++i) c[i] = static_cast<float>(v[i]);
    return {c[0], c[1], c[2], c[3]};
}

/// Writes the evaluated value of slot `s` into the attribute it stands for.
void store(int s, const double* v, CurrentAttributes& a) {
    switch (s) {
    case kEvalColor:
        a.color = to_vec4(v, 4, {0, 0, 0, 1});
        break;
    case kEvalIndex:
        a.index = static_cast<float>(v[0]);
        break;
    case kEvalNormal:
        a.normal = {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
        break;
    default: // texture coordinates, as TexCoord1..4 would set them
        a.tex_coord[0] = to_vec4(v, kEvalComponents[static_cast<std::size_t>(s)], {0, 0, 0, 1});
        break;
    }
}

/// Slots evaluated besides the vertex: colour, index, normal, the texture map of highest dimension.
template <class F>
void for_each_attribute_map(const std::array<bool, kEvalTargets>& enabled, bool skip_normal,
                            F&& f) {
    for (const int s : {static_cast<int>(kEvalColor), static_cast<int>(kEvalIndex)})
        if (enabled[static_cast<std::size_t>(s)]) f(s);
    if (!skip_normal && enabled[kEvalNormal]) f(kEvalNormal);
    if (const int t = highest_enabled(enabled, kEvalTex1, kEvalTex4); t >= 0) f(t);
}

} // namespace

std::optional<Vec4> evaluate1(const Evaluators& e, double u, CurrentAttributes& attrs) {
    const EvalAttrib& a = e.attrib;
    auto eval = [&](int s, double* out) {
        const Map1& m = e.map1[static_cast<std::size_t>(s)];
        const double t = (u - m.u1) / (m.u2 - m.u1);
        eval_curve(m.points.data(), m.order, kEvalComponents[static_cast<std::size_t>(s)], t, out);
    };
    for_each_attribute_map(a.map1_enabled, false, [&](int s) {
        double v[4];
        eval(s, v);
        store(s, v, attrs);
    });
    const int vs = highest_enabled(a.map1_enabled, kEvalVertex3, kEvalVertex4);
    if (vs < 0) return std::nullopt;
    double p[4];
    eval(vs, p);
    return to_vec4(p, kEvalComponents[static_cast<std::size_t>(vs)], {0, 0, 0, 1});
}

std::optional<Vec4> evaluate2(const Evaluators& e, double u, double v, CurrentAttributes& attrs) {
    const EvalAttrib& a = e.attrib;
    auto param = [&](const Map2& m) {
        return std::array<double, 2>{(u - m.u1) / (m.u2 - m.u1), (v - m.v1) / (m.v2 - m.v1)};
    };
    const int vs = highest_enabled(a.map2_enabled, kEvalVertex3, kEvalVertex4);
    const bool auto_normal = a.auto_normal && vs >= 0;
    for_each_attribute_map(a.map2_enabled, auto_normal, [&](int s) {
        const Map2& m = e.map2[static_cast<std::size_t>(s)];
        const auto st = param(m);
        double out[4];
        eval_surface(m.points.data(), m.uorder, m.vorder,
                     kEvalComponents[static_cast<std::size_t>(s)], st[0], st[1], out);
        store(s, out, attrs);
    });
    if (vs < 0) return std::nullopt;
    const Map2& m = e.map2[static_cast<std::size_t>(vs)];
    const int k = kEvalComponents[static_cast<std::size_t>(vs)];
    const auto st = param(m);
    double p[4] = {0, 0, 0, 1}, ds[4] = {0, 0, 0, 0}, dt[4] = {0, 0, 0, 0};
    eval_surface(m.points.data(), m.uorder, m.vorder, k, st[0], st[1], p, ds, dt);
    if (auto_normal) {
        // m = dp/du x dp/dv (chain rule over the domain mapping), with p = (x, y, z) / w for
        // VERTEX_4: d(x/w) = (x' w - w' x) / w^2 (the positive 1/w^2 drops out in normalizing).
        const double su = 1.0 / (m.u2 - m.u1), sv = 1.0 / (m.v2 - m.v1);
        double du[3], dv[3];
        for (int c = 0; c < 3; ++c) {
            du[c] = (k == 4 ? ds[c] * p[3] - ds[3] * p[c] : ds[c]) * su;
            dv[c] = (k == 4 ? dt[c] * p[3] - dt[3] * p[c] : dt[c]) * sv;
        }
        const double n[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2],
                             du[0] * dv[1] - du[1] * dv[0]};
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        const double inv = len > 0 ? 1.0 / len : 0.0; // a degenerate patch point: zero normal
        attrs.normal = {static_cast<float>(n[0] * inv), static_cast<float>(n[1] * inv),
                        static_cast<float>(n[2] * inv)};
    }
    return to_vec4(p, k, {0, 0, 0, 1});
}

} // namespace candela::gl
