// Display-list blocks prepared at compile time (list_block.hpp).
#include "gl/list_block.hpp"

#include "gl/context.hpp"

namespace candela::gl {

namespace {

struct PreparedBlock {
    PrimitiveType mode;
    Immediate vertices;
    VertexStream stream; // views `vertices`
    unsigned set;
    CurrentAttributes after; // the values of the attributes in `set` after the block
};

// The edge flag's bit beside Immediate's touch bits.
constexpr unsigned kEdgeFlag = 1u << 20;

void replay(const PreparedBlock& b) {
    Context* ctx = current_context();
    if (!ctx) return;
    VertexStream s = b.stream;
    CurrentAttributes& current = ctx->current;
    // Attributes the block never sets: every vertex has the value current now.
    b.vertices.current_constants(~b.set, current, s);
    if (!(b.set & kEdgeFlag)) {
        s.edge_flags = nullptr;
        s.edge_flag = current.edge_flag;
    }
    // The ones it sets are current after it, as after its calls; glColor under COLOR_MATERIAL
    // has changed the material by the draw at glEnd.
    const CurrentAttributes& a = b.after;
    if (b.set & Immediate::kColor) current.color = a.color;
    if (b.set & Immediate::kSecondaryColor) current.secondary_color = a.secondary_color;
    if (b.set & Immediate::kNormal) current.normal = a.normal;
    if (b.set & Immediate::kFogCoord) current.fog_coord = a.fog_coord;
    if (b.set & Immediate::kIndex) current.index = a.index;
    for (std::size_t u = 0; u < current.tex_coord.size(); ++u)
        if (b.set & (Immediate::kTexCoord0 << u)) current.tex_coord[u] = a.tex_coord[u];
    if (b.set & kEdgeFlag) current.edge_flag = a.edge_flag;
    if ((b.set & Immediate::kColor) && ctx->lighting.color_material.enabled)
        ctx->apply_color_material();
    ctx->draw(b.mode, s);
}

} // namespace

ListBlock::ListBlock(PrimitiveType mode) : mode_(mode) {
    vertices_.begin(mode);
}

void ListBlock::set(unsigned attributes) {
    // After the first vertex, an attribute set for the first time leaves the vertices before
    // it with the value current at replay, which the block cannot hold.
    if (has_vertex_ && (attributes & ~before_first_)) preparable_ = false;
    set_ |= attributes;
    vertices_.touch(attributes);
}

void ListBlock::vertex(Vec4 p) {
    if (!has_vertex_) before_first_ = set_;
    has_vertex_ = true;
    vertices_.add_vertex(p, current_);
}

void ListBlock::color(Vec4 c) {
    set(Immediate::kColor);
    current_.color = c;
    vertices_.color_given();
}

void ListBlock::secondary_color(Vec4 c) {
    set(Immediate::kSecondaryColor);
    current_.secondary_color = c;
    vertices_.secondary_color_given();
}

void ListBlock::normal(Vec3 n) {
    set(Immediate::kNormal);
    current_.normal = n;
}

void ListBlock::tex_coord(long unit, Vec4 t) {
    if (unit < 0 || unit >= kMaxTextureUnits) { // the call raises INVALID_ENUM at replay
        preparable_ = false;
        return;
    }
    set(Immediate::kTexCoord0 << unit);
    current_.tex_coord[static_cast<std::size_t>(unit)] = t;
}

void ListBlock::fog_coord(float f) {
    set(Immediate::kFogCoord);
    current_.fog_coord = f;
}

void ListBlock::index(float i) {
    set(Immediate::kIndex);
    current_.index = i;
}

void ListBlock::edge_flag(bool flag) {
    set(kEdgeFlag);
    current_.edge_flag = flag;
}

std::function<void()> ListBlock::finish(std::vector<std::function<void()>> commands) {
    auto run_commands = [commands = std::move(commands)] {
        for (const auto& command : commands) command();
    };
    if (!preparable_) return run_commands;
    auto b = std::make_shared<PreparedBlock>(
        PreparedBlock{mode_, std::move(vertices_), VertexStream{}, set_, current_});
    b->stream = b->vertices.end(); // views b->vertices, which stays where it is
    return [b = std::shared_ptr<const PreparedBlock>(std::move(b)),
            run_commands = std::move(run_commands)] {
        const Context* ctx = current_context();
        // Inside another Begin/End the calls add to that primitive (glBegin is an error).
        if (ctx && ctx->immediate.active()) return run_commands();
        replay(*b);
    };
}

} // namespace candela::gl
