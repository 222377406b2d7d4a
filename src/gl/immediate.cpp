#include "gl/immediate.hpp"

#include "gl/context.hpp"

namespace candela::gl {
namespace {

void push4(std::vector<float>& v, Vec4 a) {
    v.push_back(a.x);
    v.push_back(a.y);
    v.push_back(a.z);
    v.push_back(a.w);
}

} // namespace

void Immediate::begin(PrimitiveType mode) {
    active_ = true;
    color_given_ = secondary_given_ = false;
    mode_ = mode;
    // clear() keeps the capacity: steady-state immediate mode allocates nothing.
    position_.clear(), color_.clear(), secondary_.clear(), normal_.clear(), fog_.clear();
    index_.clear(), edge_flags_.clear();
    segments_.clear(), lighting_.clear();
    for (auto& t : tex_) t.clear();
}

void Immediate::add_vertex(Vec4 p, const CurrentAttributes& c) {
    // Colours set another way than glColor (evaluated maps) vary too once they differ.
    const auto differs = [&](const std::vector<float>& v, Vec4 a) {
        return !v.empty() && (v[0] != a.x || v[1] != a.y || v[2] != a.z || v[3] != a.w);
    };
    color_given_ = color_given_ || differs(color_, c.color);
    secondary_given_ = secondary_given_ || differs(secondary_, c.secondary_color);
    push4(position_, p);
    push4(color_, c.color);
    push4(secondary_, c.secondary_color);
    push4(normal_, Vec4{c.normal.x, c.normal.y, c.normal.z, 0});
    fog_.push_back(c.fog_coord);
    index_.push_back(c.index);
    for (std::size_t u = 0; u < tex_.size(); ++u) push4(tex_[u], c.tex_coord[u]);
    edge_flags_.push_back(c.edge_flag ? 1 : 0);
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
    s.position = AttributeArray::array(position_.data(), 4);
    const auto first = [](const std::vector<float>& v) { return Vec4{v[0], v[1], v[2], v[3]}; };
    const bool any = size() > 0;
    s.color = color_given_ || !any ? AttributeArray::array(color_.data(), 4)
                                   : AttributeArray::value(first(color_));
    s.secondary_color = secondary_given_ || !any ? AttributeArray::array(secondary_.data(), 4)
                                                 : AttributeArray::value(first(secondary_));
    s.normal = AttributeArray::array(normal_.data(), 4);
    s.fog_coord = AttributeArray::array(fog_.data(), 1);
    s.color_index = AttributeArray::array(index_.data(), 1);
    for (std::size_t u = 0; u < tex_.size(); ++u)
        s.tex_coord[u] = AttributeArray::array(tex_[u].data(), 4);
    s.edge_flags = edge_flags_.data();
    s.lighting_segments = segments_;
    return s;
}

} // namespace candela::gl
