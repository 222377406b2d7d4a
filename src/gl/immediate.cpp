#include "gl/immediate.hpp"

#include "gl/context.hpp"

#include <cstring>

namespace candela::gl {
void ImmediateAttribute::make_array(std::size_t vertices) {
    if (varies_) return;
    // Every vertex so far had the first value.
    values_.reserve(2 * (vertices + 1));
    values_.assign(vertices, first_);
    varies_ = true;
}

AttributeArray ImmediateAttribute::stream() const {
    if (varies_)
        return AttributeArray::array(reinterpret_cast<const float*>(values_.data()), components_,
                                     4);
    return constant(first_);
}

AttributeArray ImmediateAttribute::constant(const Vec4& first) const {
    Vec4 c{0, 0, 0, 1};
    std::memcpy(&c, &first, sizeof(float) * static_cast<std::size_t>(components_));
    return AttributeArray::value(c);
}

void Immediate::begin(PrimitiveType mode) {
    active_ = true;
    color_given_ = secondary_given_ = false;
    touched_ = kAllAttributes; // the first vertex takes every attribute
    tex_varies_ = false;
    mode_ = mode;
    // clear() keeps the capacity: steady-state immediate mode allocates nothing.
    position_.clear(), color_.clear(), secondary_.clear(), normal_.clear(), fog_.clear();
    index_.clear(), edge_flags_.clear();
    segments_.clear(), lighting_.clear();
    for (auto& t : tex_) t.clear();
}

void Immediate::add_vertex(Vec4 p, const CurrentAttributes& c) {
    const std::size_t n = size();
    position_.push_back(p);
    // Each attribute that may have changed or already varies, compared in place (add_given):
    // the normal as its three floats, the fog coordinate and the index as one. An untouched
    // constant attribute still holds this vertex's value.
    const unsigned t = touched_;
    touched_ = 0;
    color_.add_if_touched<sizeof(Vec4)>(t & kColor, n, &c.color);
    secondary_.add_if_touched<sizeof(Vec4)>(t & kSecondaryColor, n, &c.secondary_color);
    normal_.add_if_touched<sizeof(Vec3)>(t & kNormal, n, &c.normal);
    fog_.add_if_touched<sizeof(float)>(t & kFogCoord, n, &c.fog_coord);
    index_.add_if_touched<sizeof(float)>(t & kIndex, n, &c.index);
    // The texture units only when a call touched one or one varies (most vertices: neither).
    constexpr unsigned kAllTexCoords = ((1u << kMaxTextureUnits) - 1) * kTexCoord0;
    if ((t & kAllTexCoords) || tex_varies_)
        for (std::size_t u = 0; u < tex_.size(); ++u) {
            tex_[u].add_if_touched<sizeof(Vec4)>(t & (kTexCoord0 << u), n, &c.tex_coord[u]);
            tex_varies_ = tex_varies_ || tex_[u].varies();
        }
    edge_flags_.push_back(c.edge_flag ? 1 : 0);
}

void Immediate::current_constants(unsigned a, const CurrentAttributes& c, VertexStream& s) const {
    // The sizes add_vertex gives each attribute.
    if (a & kColor) s.color = color_.constant_of<sizeof(Vec4)>(&c.color);
    if (a & kSecondaryColor)
        s.secondary_color = secondary_.constant_of<sizeof(Vec4)>(&c.secondary_color);
    if (a & kNormal) s.normal = normal_.constant_of<sizeof(Vec3)>(&c.normal);
    if (a & kFogCoord) s.fog_coord = fog_.constant_of<sizeof(float)>(&c.fog_coord);
    if (a & kIndex) s.color_index = index_.constant_of<sizeof(float)>(&c.index);
    for (std::size_t u = 0; u < tex_.size(); ++u)
        if (a & (kTexCoord0 << u))
            s.tex_coord[u] = tex_[u].constant_of<sizeof(Vec4)>(&c.tex_coord[u]);
}

void Immediate::append(const Immediate& e, std::size_t vertices) {
    const std::size_t n = size();
    for (std::size_t i = 0; i < vertices; ++i) {
        position_.push_back(e.position_[i]);
        color_.add(n + i, e.color_.value(i));
        secondary_.add(n + i, e.secondary_.value(i));
        normal_.add(n + i, e.normal_.value(i));
        fog_.add(n + i, e.fog_.value(i));
        index_.add(n + i, e.index_.value(i));
        for (std::size_t u = 0; u < tex_.size(); ++u) tex_[u].add(n + i, e.tex_[u].value(i));
        edge_flags_.push_back(e.edge_flags_[i]);
    }
}

void Immediate::push_segment(std::size_t first, const LightingParams& params) {
    auto prepared = prepare_lighting(params);
    if (!segments_.empty() && segments_.back().first_vertex == first) {
        // Several changes before the next vertex: the last one counts.
        segments_.back().lighting = prepared.get();
        lighting_.back() = std::move(prepared);
        return;
    }
    segments_.push_back({first, prepared.get()});
    lighting_.push_back(std::move(prepared));
}

void Immediate::lighting_changed(const LightingParams& before, const LightingParams& after) {
    // Before the first vertex the change applies to every vertex through the draw's state.
    if (segments_.empty() && size() == 0) return;
    if (segments_.empty()) push_segment(0, before);
    push_segment(size(), after);
}

VertexStream Immediate::end() {
    active_ = false;
    VertexStream s;
    s.vertex_count = size();
    s.position = AttributeArray::array(reinterpret_cast<const float*>(position_.data()), 4);
    // A colour given with glColor inside Begin/End is per vertex even when every vertex has
    // the same one: Mesa then cuts quads differently (pipeline/quad_cut.hpp).
    if (color_given_) color_.make_array(size());
    if (secondary_given_) secondary_.make_array(size());
    s.color = color_.stream();
    s.secondary_color = secondary_.stream();
    s.normal = normal_.stream();
    s.fog_coord = fog_.stream();
    s.color_index = index_.stream();
    for (std::size_t u = 0; u < tex_.size(); ++u) s.tex_coord[u] = tex_[u].stream();
    s.edge_flags = edge_flags_.data();
    s.lighting_segments = segments_;
    return s;
}

} // namespace candela::gl
