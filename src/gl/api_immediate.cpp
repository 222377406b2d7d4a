// Immediate mode (spec 2.6, 2.7): glBegin/glEnd, the current vertex attributes, glRect.
#include "gl/api.hpp"
#include "gl/context.hpp"
#include "gl/gl_enums.hpp"

using namespace candela;
using namespace candela::gl;

namespace candela::gl::api {

void vertex(float x, float y, float z, float w) {
    Context* ctx = vertex_context();
    if (!ctx || ctx->compiled_in_block([=] { vertex(x, y, z, w); },
                                       [=](ListBlock& b) {
                                           b.vertex({x, y, z, w});
                                       }))
        return;
    // Outside Begin/End a vertex has no effect (the spec leaves it undefined; Mesa ignores it).
    if (ctx->immediate.active()) ctx->immediate.add_vertex({x, y, z, w}, ctx->current);
}

void color(float r, float g, float b, float a) {
    Context* ctx = vertex_context();
    if (!ctx || ctx->compiled_in_block([=] { color(r, g, b, a); },
                                       [=](ListBlock& l) {
                                           l.color({r, g, b, a});
                                       }))
        return;
    ctx->current.color = {r, g, b, a};
    ctx->immediate.touch(Immediate::kColor);
    if (ctx->immediate.active()) ctx->immediate.color_given();
    if (ctx->lighting.color_material.enabled) ctx->apply_color_material();
}

void secondary_color(float r, float g, float b) {
    Context* ctx = vertex_context();
    if (!ctx || ctx->compiled_in_block([=] { secondary_color(r, g, b); },
                                       [=](ListBlock& l) {
                                           l.secondary_color({r, g, b, 1});
                                       }))
        return;
    ctx->current.secondary_color = {r, g, b, 1};
    ctx->immediate.touch(Immediate::kSecondaryColor);
    if (ctx->immediate.active()) ctx->immediate.secondary_color_given();
}

void normal(float x, float y, float z) {
    Context* ctx = vertex_context();
    if (!ctx || ctx->compiled_in_block([=] { normal(x, y, z); },
                                       [=](ListBlock& l) {
                                           l.normal({x, y, z});
                                       }))
        return;
    ctx->current.normal = {x, y, z};
    ctx->immediate.touch(Immediate::kNormal);
}

void tex_coord(float s, float t, float r, float q) {
    Context* ctx = vertex_context();
    if (!ctx || ctx->compiled_in_block([=] { tex_coord(s, t, r, q); },
                                       [=](ListBlock& l) {
                                           l.tex_coord(0, {s, t, r, q});
                                       }))
        return;
    ctx->current.tex_coord[0] = {s, t, r, q};
    ctx->immediate.touch(Immediate::kTexCoord0);
}

void multi_tex_coord(GLenum unit, float s, float t, float r, float q) {
    Context* ctx = vertex_context();
    if (!ctx ||
        ctx->compiled_in_block([=] { multi_tex_coord(unit, s, t, r, q); },
                               [=](ListBlock& l) {
                                   l.tex_coord(static_cast<long>(unit) - GL_TEXTURE0, {s, t, r, q});
                               }))
        return;
    const auto u = static_cast<long>(unit) - GL_TEXTURE0;
    if (u < 0 || u >= kMaxTextureUnits) return ctx->record_error(GL_INVALID_ENUM);
    ctx->current.tex_coord[static_cast<std::size_t>(u)] = {s, t, r, q};
    ctx->immediate.touch(Immediate::kTexCoord0 << u);
}

void fog_coord(float c) {
    Context* ctx = vertex_context();
    if (!ctx ||
        ctx->compiled_in_block([=] { fog_coord(c); }, [=](ListBlock& l) { l.fog_coord(c); }))
        return;
    ctx->current.fog_coord = c;
    ctx->immediate.touch(Immediate::kFogCoord);
}

void index(float c) {
    Context* ctx = vertex_context();
    if (!ctx || ctx->compiled_in_block([=] { index(c); }, [=](ListBlock& l) { l.index(c); }))
        return;
    ctx->current.index = c;
    ctx->immediate.touch(Immediate::kIndex);
}

void edge_flag(bool flag) {
    Context* ctx = vertex_context();
    if (!ctx ||
        ctx->compiled_in_block([=] { edge_flag(flag); }, [=](ListBlock& l) { l.edge_flag(flag); }))
        return;
    ctx->current.edge_flag = flag;
}

void rect(float x1, float y1, float x2, float y2) {
    Context* ctx = current_context();
    if (!ctx || ctx->compiled([=] { rect(x1, y1, x2, y2); })) return;
    if (ctx->reject_inside_begin_end()) return;
    // Spec 2.10: exactly Begin(POLYGON) with these four vertices, in this order.
    ctx->immediate.begin(PrimitiveType::Polygon);
    ctx->immediate.add_vertex({x1, y1, 0, 1}, ctx->current);
    ctx->immediate.add_vertex({x2, y1, 0, 1}, ctx->current);
    ctx->immediate.add_vertex({x2, y2, 0, 1}, ctx->current);
    ctx->immediate.add_vertex({x1, y2, 0, 1}, ctx->current);
    ctx->draw(PrimitiveType::Polygon, ctx->immediate.end());
}

} // namespace candela::gl::api

extern "C" {

void GLAPIENTRY glBegin(GLenum mode) {
    Context* ctx = vertex_context(); // merged primitives stay kept (Context::end_primitive)
    if (!ctx) return;
    const auto type = primitive_from_gl(mode);
    if (ctx->lists.recording()) { // the block from here to glEnd may be prepared
        const bool compile_only = ctx->compiled([=] { glBegin(mode); });
        if (type) ctx->lists.open_block(*type);
        if (compile_only) return;
    }
    if (ctx->reject_inside_begin_end()) return;
    if (!type) return ctx->record_error(GL_INVALID_ENUM);
    ctx->immediate.begin(*type);
}

void GLAPIENTRY glEnd(void) {
    Context* ctx = vertex_context();
    if (!ctx) return;
    if (ctx->lists.recording()) {
        const bool compile_only = ctx->compiled_in_block([] { glEnd(); }, [](ListBlock&) {});
        ctx->lists.close_block();
        if (compile_only) return;
    }
    if (!ctx->immediate.active()) return ctx->record_error(GL_INVALID_OPERATION);
    ctx->end_primitive();
}

} // extern "C"
