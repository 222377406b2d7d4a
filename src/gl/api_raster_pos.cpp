// glRasterPos / glWindowPos (spec 2.13) and the CURRENT_RASTER_* queries; the suffix variants
// are generated (scripts/gen-gl-entrypoints.py) and forward to api::raster_pos / window_pos.
#include "gl/api.hpp"
#include "gl/api_pixels.hpp"
#include "gl/context.hpp"
#include "gl/feedback_select.hpp"

using namespace candela;
using namespace candela::gl;

namespace {

RasterPosInput current_input(const Context& ctx, Vec4 position) {
    RasterPosInput in;
    in.position = position;
    in.color = ctx.current.color;
    in.secondary_color = ctx.current.secondary_color;
    in.normal = ctx.current.normal;
    in.index = ctx.current.index;
    in.fog_coord = ctx.current.fog_coord;
    in.tex_coord = ctx.current.tex_coord;
    return in;
}

} // namespace

namespace candela::gl::api {

void raster_pos(float x, float y, float z, float w) {
    Context* ctx = recorded_context([=] { raster_pos(x, y, z, w); });
    if (!ctx) return;
    const Framebuffer* fb = ctx->framebuffer();
    try {
        ctx->pixels.raster = transform_raster_position(
            ctx->render_state(), current_input(*ctx, {x, y, z, w}), ctx->pixels.raster,
            fb ? fb->width() : 0, fb ? fb->height() : 0);
    } catch (const std::exception&) {
        ctx->record_error(GL_INVALID_OPERATION);
        return;
    }
    // Spec 5.2: in SELECT mode a valid raster position inside the view volume is a hit.
    if (ctx->pixels.raster.valid) select_raster_hit(*ctx, ctx->pixels.raster.window.z);
}

void window_pos(float x, float y, float z) {
    Context* ctx = recorded_context([=] { window_pos(x, y, z); });
    if (!ctx) return;
    ctx->pixels.raster =
        window_raster_position(ctx->state, current_input(*ctx, {x, y, z, 1}), x, y, z);
    select_raster_hit(*ctx, ctx->pixels.raster.window.z); // always valid (spec 5.2, as RasterPos)
}

} // namespace candela::gl::api
