#pragma once
// Evaluators (GL 2.1 spec 5.1): one- and two-dimensional Bezier maps of the nine targets, the
// grids of glMapGrid, and the evaluation of a (u) or (u, v) into the vertex attributes it
// generates. Pure state and arithmetic; the GL entry points are in api_eval.cpp.

#include "candela/math.hpp"

#include <GL/gl.h>

#include <array>
#include <optional>
#include <vector>

namespace candela::gl {

struct CurrentAttributes;

inline constexpr int kMaxEvalOrder = 30; // GL_MAX_EVAL_ORDER, as in Mesa
inline constexpr int kEvalTargets = 9;   // COLOR_4, INDEX, NORMAL, TEXTURE_COORD_1..4, VERTEX_3/4

/// The slot of MAP1_x (or MAP2_x) in the tables below: x - COLOR_4, or -1.
int eval_target_slot(GLenum target, GLenum base);
/// Components per control point of each slot (k in spec Table 5.1).
inline constexpr std::array<int, kEvalTargets> kEvalComponents = {4, 1, 3, 1, 2, 3, 4, 3, 4};
enum EvalSlot : int {
    kEvalColor = 0,
    kEvalIndex = 1,
    kEvalNormal = 2,
    kEvalTex1 = 3,
    kEvalTex4 = 6,
    kEvalVertex3 = 7,
    kEvalVertex4 = 8
};

/// One curve: order control points of k components over the domain [u1, u2].
struct Map1 {
    int order = 1;
    double u1 = 0, u2 = 1;
    std::vector<double> points; // order * k, point i at [i * k]
};

/// One surface: uorder x vorder control points, point (i, j) at [(i * vorder + j) * k].
struct Map2 {
    int uorder = 1, vorder = 1;
    double u1 = 0, u2 = 1, v1 = 0, v2 = 1;
    std::vector<double> points;
};

/// What glPushAttrib(EVAL_BIT) saves (Table 6.38): the enables, AUTO_NORMAL and the grids; the
/// maps themselves are not in any attribute group.
struct EvalAttrib {
    std::array<bool, kEvalTargets> map1_enabled{}, map2_enabled{};
    bool auto_normal = false;
    int grid1_n = 1;
    double grid1_u1 = 0, grid1_u2 = 1;
    int grid2_un = 1, grid2_vn = 1;
    double grid2_u1 = 0, grid2_u2 = 1, grid2_v1 = 0, grid2_v2 = 1;
};

struct Evaluators {
    Evaluators();
    std::array<Map1, kEvalTargets> map1;
    std::array<Map2, kEvalTargets> map2;
    EvalAttrib attrib;
};

/// The Bernstein polynomial B_i^n(t) = C(n, i) t^i (1 - t)^(n - i), in double.
double bernstein(int n, int i, double t);

/// p(t) = sum_i B_i^(order-1)(t) R_i for k-component points (de Casteljau, double); optional
/// derivative dp/dt.
void eval_curve(const double* points, int order, int k, double t, double* out,
                double* dt = nullptr);
/// p(s, t) for a uorder x vorder surface; optional partial derivatives dp/ds and dp/dt.
void eval_surface(const double* points, int uorder, int vorder, int k, double s, double t,
                  double* out, double* ds = nullptr, double* dt = nullptr);

/// Evaluates the enabled MAP1 maps at u into `attrs` (a copy of the current attributes: spec
/// 5.1, the current values themselves do not change); returns the vertex when a vertex map is
/// enabled.
std::optional<Vec4> evaluate1(const Evaluators& e, double u, CurrentAttributes& attrs);
/// Evaluates the enabled MAP2 maps at (u, v), with AUTO_NORMAL, into `attrs`.
std::optional<Vec4> evaluate2(const Evaluators& e, double u, double v, CurrentAttributes& attrs);

} // namespace candela::gl
