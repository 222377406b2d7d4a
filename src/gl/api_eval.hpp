#pragma once
// Evaluators (spec 5.1) and feedback/selection (5.2, 5.3): the canonical commands the generated
// suffix variants forward to, and the hooks the enable, query and attribute code call.

#include "gl/conversions.hpp"

#include <GL/gl.h>

namespace candela::gl {

class Context;

namespace api {
void map1(GLenum target, double u1, double u2, GLint stride, GLint order, const GLfloat* points);
void map1(GLenum target, double u1, double u2, GLint stride, GLint order, const GLdouble* points);
void map2(GLenum target, double u1, double u2, GLint ustride, GLint uorder, double v1, double v2,
          GLint vstride, GLint vorder, const GLfloat* points);
void map2(GLenum target, double u1, double u2, GLint ustride, GLint uorder, double v1, double v2,
          GLint vstride, GLint vorder, const GLdouble* points);
void get_map(GLenum target, GLenum query, const Out& out);
void eval_coord1(double u);
void eval_coord2(double u, double v);
void map_grid1(GLint un, double u1, double u2);
void map_grid2(GLint un, double u1, double u2, GLint vn, double v1, double v2);
} // namespace api

/// The flag behind MAP1_x, MAP2_x or AUTO_NORMAL, or null.
bool* eval_enable_flag(Context& ctx, GLenum cap);
/// glGet of the evaluator state (grids, MAX_EVAL_ORDER); false for another pname.
bool query_evaluators(Context& ctx, GLenum pname, const Out& out);

} // namespace candela::gl
