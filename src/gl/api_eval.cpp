// Evaluators (spec 5.1): glMap1/glMap2, glGetMap, glEvalCoord, glMapGrid, glEvalMesh and
// glEvalPoint. Evaluated vertices go into the Begin/End accumulator exactly as glVertex would
// put them, with the evaluated attributes on a copy of the current ones.
#include "gl/api_eval.hpp"
#include "gl/context.hpp"

#include <vector>

using namespace candela;
using namespace candela::gl;

namespace {

int components(int slot) {
    return kEvalComponents[static_cast<std::size_t>(slot)];
}

/// The control points of a map packed tightly (point stride k), for display lists: empty when
/// the arguments are invalid (the recorded command then raises the error when it runs).
template <class T>
std::vector<double> copy_points(int k, GLint ustride, GLint uorder, GLint vstride, GLint vorder,
                                const T* points) {
    std::vector<double> out;
    if (!points || k == 0 || uorder < 1 || uorder > kMaxEvalOrder || vorder < 1 ||
        vorder > kMaxEvalOrder || ustride < k || vstride < k)
        return out;
    out.reserve(static_cast<std::size_t>(uorder * vorder * k));
    for (GLint i = 0; i < uorder; ++i)
        for (GLint j = 0; j < vorder; ++j)
            for (int c = 0; c < k; ++c)
                out.push_back(
                    static_cast<double>(points[static_cast<std::ptrdiff_t>(i) * ustride +
                                               static_cast<std::ptrdiff_t>(j) * vstride + c]));
    return out;
}

/// glMap2 (and glMap1 as vorder 1) after the display-list step: errors in Mesa's order, then the
/// map replaced. `points` are read with the strides given.
template <class T>
void set_map(Context& ctx, GLenum target, bool two_d, double u1, double u2, GLint ustride,
             GLint uorder, double v1, double v2, GLint vstride, GLint vorder, const T* points) {
    if (u1 == u2 || (two_d && v1 == v2)) return ctx.record_error(GL_INVALID_VALUE);
    if (uorder < 1 || uorder > kMaxEvalOrder || vorder < 1 || vorder > kMaxEvalOrder)
        return ctx.record_error(GL_INVALID_VALUE);
    if (!points) return ctx.record_error(GL_INVALID_VALUE);
    const int slot = eval_target_slot(target, two_d ? GL_MAP2_COLOR_4 : GL_MAP1_COLOR_4);
    if (slot < 0) return ctx.record_error(GL_INVALID_ENUM);
    const int k = components(slot);
    if (ustride < k || (two_d && vstride < k)) return ctx.record_error(GL_INVALID_VALUE);
    // Spec 2.1 (F.2.13): maps are per context, not per texture unit; Map with another active
    // unit is INVALID_OPERATION.
    if (ctx.active_texture != 0) return ctx.record_error(GL_INVALID_OPERATION);
    std::vector<double> packed;
    packed.reserve(static_cast<std::size_t>(uorder * vorder * k));
    for (GLint i = 0; i < uorder; ++i)
        for (GLint j = 0; j < vorder; ++j)
            for (int c = 0; c < k; ++c)
                packed.push_back(
                    static_cast<double>(points[static_cast<std::ptrdiff_t>(i) * ustride +
                                               static_cast<std::ptrdiff_t>(j) * vstride + c]));
    const auto s = static_cast<std::size_t>(slot);
    if (two_d) {
        Map2& m = ctx.eval.map2[s];
        m = Map2{uorder, vorder, u1, u2, v1, v2, std::move(packed)};
    } else {
        Map1& m = ctx.eval.map1[s];
        m = Map1{uorder, u1, u2, std::move(packed)};
    }
}

template <class T>
void map_command(GLenum target, bool two_d, double u1, double u2, GLint ustride, GLint uorder,
                 double v1, double v2, GLint vstride, GLint vorder, const T* points) {
    Context* ctx = current_context();
    if (!ctx) return;
    if (ctx->lists.recording()) {
        // The list keeps a copy of the points (spec 5.4); strides as given so that invalid ones
        // still raise their error when the list runs.
        const int slot = eval_target_slot(target, two_d ? GL_MAP2_COLOR_4 : GL_MAP1_COLOR_4);
        const int k = slot < 0 ? 0 : components(slot);
        std::vector<double> copy =
            copy_points(k, ustride, uorder, two_d ? vstride : k, vorder, points);
        // With an empty copy some check fails before the points are read; a non-null dummy
        // keeps the error the original arguments raise.
        static const double dummy = 0;
        const bool packed = !copy.empty();
        const GLint us = packed ? vorder * k : ustride, vs = packed ? k : vstride;
        const double* none = points ? &dummy : nullptr;
        auto replay = [=, copy = std::move(copy)] {
            Context* c = current_context();
            if (!c || c->reject_inside_begin_end()) return;
            set_map(*c, target, two_d, u1, u2, us, uorder, v1, v2, vs, vorder,
                    packed ? copy.data() : none);
        };
        if (ctx->compiled(std::move(replay))) return;
    }
    if (ctx->reject_inside_begin_end()) return;
    set_map(*ctx, target, two_d, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}

/// u_i = u1 + i (u2 - u1) / n, exactly u2 at i = n (spec 5.1).
double grid_value(int i, int n, double a, double b) {
    return i == n ? b : a + i * (b - a) / n;
}

// EvalCoord, EvalPoint and the Begin/End of EvalMesh after the display-list step.
void emit_coord1(Context& ctx, double u) {
    CurrentAttributes a = ctx.current;
    const std::optional<Vec4> p = evaluate1(ctx.eval, u, a);
    // Without a vertex map nothing is generated; outside Begin/End a vertex has no effect.
    if (p && ctx.immediate.active()) {
        // Attributes of its own, not the current ones (which evaluation leaves alone): every
        // one is compared for this vertex and again for the next.
        ctx.immediate.touch(Immediate::kAllAttributes);
        ctx.immediate.add_vertex(*p, a);
        ctx.immediate.touch(Immediate::kAllAttributes);
    }
}
void emit_coord2(Context& ctx, double u, double v) {
    CurrentAttributes a = ctx.current;
    const std::optional<Vec4> p = evaluate2(ctx.eval, u, v, a);
    if (p && ctx.immediate.active()) {
        // Attributes of its own, not the current ones (which evaluation leaves alone): every
        // one is compared for this vertex and again for the next.
        ctx.immediate.touch(Immediate::kAllAttributes);
        ctx.immediate.add_vertex(*p, a);
        ctx.immediate.touch(Immediate::kAllAttributes);
    }
}
void eval_point1(Context& ctx, GLint i) {
    const EvalAttrib& g = ctx.eval.attrib;
    emit_coord1(ctx, grid_value(i, g.grid1_n, g.grid1_u1, g.grid1_u2));
}
void eval_point2(Context& ctx, GLint i, GLint j) {
    const EvalAttrib& g = ctx.eval.attrib;
    emit_coord2(ctx, grid_value(i, g.grid2_un, g.grid2_u1, g.grid2_u2),
                grid_value(j, g.grid2_vn, g.grid2_v1, g.grid2_v2));
}
void begin(Context& ctx, PrimitiveType type) {
    ctx.immediate.begin(type);
}
void end(Context& ctx) {
    const PrimitiveType type = ctx.immediate.mode();
    ctx.draw(type, ctx.immediate.end());
}

void put_map_query(Context& ctx, int slot, bool two_d, GLenum query, const Out& out) {
    const auto s = static_cast<std::size_t>(slot);
    switch (query) {
    case GL_COEFF: {
        const std::vector<double>& p = two_d ? ctx.eval.map2[s].points : ctx.eval.map1[s].points;
        for (std::size_t i = 0; i < p.size(); ++i) out.value(static_cast<int>(i), p[i]);
        return;
    }
    case GL_ORDER:
        if (two_d) {
            out.integer(0, ctx.eval.map2[s].uorder);
            out.integer(1, ctx.eval.map2[s].vorder);
        } else {
            out.integer(0, ctx.eval.map1[s].order);
        }
        return;
    case GL_DOMAIN:
        if (two_d) {
            const Map2& m = ctx.eval.map2[s];
            out.value(0, m.u1), out.value(1, m.u2), out.value(2, m.v1), out.value(3, m.v2);
        } else {
            out.value(0, ctx.eval.map1[s].u1), out.value(1, ctx.eval.map1[s].u2);
        }
        return;
    default:
        ctx.record_error(GL_INVALID_ENUM);
    }
}

} // namespace

namespace candela::gl {

bool* eval_enable_flag(Context& ctx, GLenum cap) {
    EvalAttrib& a = ctx.eval.attrib;
    if (cap == GL_AUTO_NORMAL) return &a.auto_normal;
    if (const int s = eval_target_slot(cap, GL_MAP1_COLOR_4); s >= 0)
        return &a.map1_enabled[static_cast<std::size_t>(s)];
    if (const int s = eval_target_slot(cap, GL_MAP2_COLOR_4); s >= 0)
        return &a.map2_enabled[static_cast<std::size_t>(s)];
    return nullptr;
}

namespace api {

void map1(GLenum target, double u1, double u2, GLint stride, GLint order, const GLfloat* points) {
    map_command(target, false, u1, u2, stride, order, 0.0, 1.0, 0, 1, points);
}
void map1(GLenum target, double u1, double u2, GLint stride, GLint order, const GLdouble* points) {
    map_command(target, false, u1, u2, stride, order, 0.0, 1.0, 0, 1, points);
}
void map2(GLenum target, double u1, double u2, GLint ustride, GLint uorder, double v1, double v2,
          GLint vstride, GLint vorder, const GLfloat* points) {
    map_command(target, true, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}
void map2(GLenum target, double u1, double u2, GLint ustride, GLint uorder, double v1, double v2,
          GLint vstride, GLint vorder, const GLdouble* points) {
    map_command(target, true, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}

void get_map(GLenum target, GLenum query, const Out& out) {
    Context* ctx = current_context();
    if (!ctx || ctx->reject_inside_begin_end()) return;
    const int s1 = eval_target_slot(target, GL_MAP1_COLOR_4);
    const int s2 = eval_target_slot(target, GL_MAP2_COLOR_4);
    if (s1 < 0 && s2 < 0) return ctx->record_error(GL_INVALID_ENUM);
    if (out.is_null()) return;
    put_map_query(*ctx, s1 >= 0 ? s1 : s2, s1 < 0, query, out);
}

void eval_coord1(double u) {
    Context* ctx = current_context();
    if (!ctx || ctx->compiled([=] { eval_coord1(u); })) return;
    emit_coord1(*ctx, u);
}

void eval_coord2(double u, double v) {
    Context* ctx = current_context();
    if (!ctx || ctx->compiled([=] { eval_coord2(u, v); })) return;
    emit_coord2(*ctx, u, v);
}

void map_grid1(GLint un, double u1, double u2) {
    Context* ctx = recorded_context([=] { map_grid1(un, u1, u2); });
    if (!ctx) return;
    if (un < 1) return ctx->record_error(GL_INVALID_VALUE);
    EvalAttrib& g = ctx->eval.attrib;
    g.grid1_n = un, g.grid1_u1 = u1, g.grid1_u2 = u2;
}

void map_grid2(GLint un, double u1, double u2, GLint vn, double v1, double v2) {
    Context* ctx = recorded_context([=] { map_grid2(un, u1, u2, vn, v1, v2); });
    if (!ctx) return;
    if (un < 1 || vn < 1) return ctx->record_error(GL_INVALID_VALUE);
    EvalAttrib& g = ctx->eval.attrib;
    g.grid2_un = un, g.grid2_u1 = u1, g.grid2_u2 = u2;
    g.grid2_vn = vn, g.grid2_v1 = v1, g.grid2_v2 = v2;
}

} // namespace api

bool query_evaluators(Context& ctx, GLenum pname, const Out& out) {
    const EvalAttrib& g = ctx.eval.attrib;
    switch (pname) {
    case GL_MAX_EVAL_ORDER:
        return out.integer(0, kMaxEvalOrder), true;
    case GL_MAP1_GRID_DOMAIN:
        return out.value(0, g.grid1_u1), out.value(1, g.grid1_u2), true;
    case GL_MAP1_GRID_SEGMENTS:
        return out.integer(0, g.grid1_n), true;
    case GL_MAP2_GRID_DOMAIN:
        out.value(0, g.grid2_u1), out.value(1, g.grid2_u2);
        return out.value(2, g.grid2_v1), out.value(3, g.grid2_v2), true;
    case GL_MAP2_GRID_SEGMENTS:
        return out.integer(0, g.grid2_un), out.integer(1, g.grid2_vn), true;
    default:
        return false;
    }
}

} // namespace candela::gl

extern "C" {

void GLAPIENTRY glEvalPoint1(GLint i) {
    Context* ctx = current_context();
    if (!ctx || ctx->compiled([=] { glEvalPoint1(i); })) return;
    eval_point1(*ctx, i);
}

void GLAPIENTRY glEvalPoint2(GLint i, GLint j) {
    Context* ctx = current_context();
    if (!ctx || ctx->compiled([=] { glEvalPoint2(i, j); })) return;
    eval_point2(*ctx, i, j);
}

void GLAPIENTRY glEvalMesh1(GLenum mode, GLint i1, GLint i2) {
    Context* ctx = recorded_context([=] { glEvalMesh1(mode, i1, i2); });
    if (!ctx) return;
    if (mode != GL_POINT && mode != GL_LINE) return ctx->record_error(GL_INVALID_ENUM);
    // Spec 5.1: Begin(POINTS or LINE_STRIP); EvalPoint1(i) for i1..i2; End.
    begin(*ctx, mode == GL_POINT ? PrimitiveType::Points : PrimitiveType::LineStrip);
    for (GLint i = i1; i <= i2; ++i) eval_point1(*ctx, i);
    end(*ctx);
}

void GLAPIENTRY glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
    Context* ctx = recorded_context([=] { glEvalMesh2(mode, i1, i2, j1, j2); });
    if (!ctx) return;
    switch (mode) {
    case GL_FILL: {
        // Spec 5.1: a QUAD_STRIP per row. How a quad splits into triangles is the
        // implementation's; Mesa draws a TRIANGLE_STRIP of the same vertices in every shade and
        // polygon mode (measured: flat rows take two colours a quad, LINE mode shows the
        // diagonals), and so does Candela, so the images match Mesa's.
        for (GLint j = j1; j < j2; ++j) {
            begin(*ctx, PrimitiveType::TriangleStrip);
            for (GLint i = i1; i <= i2; ++i) {
                eval_point2(*ctx, i, j);
                eval_point2(*ctx, i, j + 1);
            }
            end(*ctx);
        }
        break;
    }
    case GL_LINE:
        for (GLint j = j1; j <= j2; ++j) {
            begin(*ctx, PrimitiveType::LineStrip);
            for (GLint i = i1; i <= i2; ++i) eval_point2(*ctx, i, j);
            end(*ctx);
        }
        for (GLint i = i1; i <= i2; ++i) {
            begin(*ctx, PrimitiveType::LineStrip);
            for (GLint j = j1; j <= j2; ++j) eval_point2(*ctx, i, j);
            end(*ctx);
        }
        break;
    case GL_POINT:
        begin(*ctx, PrimitiveType::Points);
        for (GLint j = j1; j <= j2; ++j)
            for (GLint i = i1; i <= i2; ++i) eval_point2(*ctx, i, j);
        end(*ctx);
        break;
    default:
        ctx->record_error(GL_INVALID_ENUM);
    }
}

} // extern "C"
