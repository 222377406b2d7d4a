// glRasterPos and glWindowPos (spec 2.13): one vertex through the pipeline's own vertex stage,
// so the raster position is lit, fogged and texture-transformed exactly like a vertex.
#include "candela/pixel_rect.hpp"

#include "layout.hpp"
#include "vertex_buffer.hpp"
#include "vertex_stage.hpp"

#include <algorithm>
#include <cmath>

namespace candela {

using namespace pipeline;

namespace {

bool inside_view_volume(float x, float y, float z, float w) {
    return -w <= x && x <= w && -w <= y && y <= w && -w <= z && z <= w;
}

} // namespace

RasterPosition transform_raster_position(const RenderState& state_in, const RasterPosInput& in,
                                         const RasterPosition& previous, int width, int height) {
    // Every unit's coordinates are carried (texgen and the texture matrix apply to all of them,
    // as in Mesa), the front colours only, and the fog distance is the eye distance (2.13).
    RenderState state = state_in;
    for (auto& unit : state.texture_units) unit.enabled = true;
    StateKey key = state.key();
    if (static_cast<ShadeModel>(key.shade) == ShadeModel::Phong)
        key.shade = static_cast<std::uint64_t>(ShadeModel::Smooth);
    key.two_sided = 0;
    key.fog_per_vertex = 0;
    // Only the vertex layout is used; without the colour sum the raster layout of eight units
    // stays within kMaxRasterAttrs (the vertex stage writes the secondary colour regardless).
    key.color_sum = 0;
    if (state.fog_coord.source != FogCoordSource::FogCoordinate)
        key.fog_source = static_cast<std::uint64_t>(FogCoordSource::EyeRadial);
    const Layouts layouts = make_layouts(state, key);
    const VertexLayout& L = layouts.vertex;

    VertexStream s;
    s.vertex_count = 1;
    s.position = AttributeArray::value(in.position);
    s.normal = AttributeArray::value(Vec4{in.normal.x, in.normal.y, in.normal.z, 0});
    s.color = AttributeArray::value(in.color);
    s.secondary_color = AttributeArray::value(in.secondary_color);
    s.fog_coord = AttributeArray::value(Vec4{in.fog_coord, 0, 0, 1});
    s.color_index = AttributeArray::value(Vec4{in.index, 0, 0, 1});
    for (std::size_t u = 0; u < kMaxTextureUnits; ++u)
        s.tex_coord[u] = AttributeArray::value(in.tex_coord[u]);

    VertexBuffer vb;
    vb.reset(1, L.count);
    const VertexTransforms transforms = make_vertex_transforms(state);
    run_vertex_stage(VertexStageInput{state, key, L, transforms, s}, vb, 0, 1);

    const float cx = vb.get(0, 0), cy = vb.get(1, 0), cz = vb.get(2, 0), cw = vb.get(3, 0);
    bool valid = inside_view_volume(cx, cy, cz, cw);
    for (int k = 0; valid && k < L.user_planes; ++k) valid = vb.get(L.clip_dist + k, 0) >= 0.0f;
    if (!valid) {
        RasterPosition out = previous;
        out.valid = false;
        return out;
    }

    RasterPosition out;
    const ViewportRect r = state.viewport.rect.value_or(ViewportRect{0, 0, width, height});
    const double n = std::clamp(state.viewport.depth_near, 0.0, 1.0);
    const double f = std::clamp(state.viewport.depth_far, 0.0, 1.0);
    const double xd = double(cx) / cw, yd = double(cy) / cw, zd = double(cz) / cw;
    out.window = Vec4{static_cast<float>(r.x + (xd + 1.0) * 0.5 * r.width),
                      static_cast<float>(r.y + (yd + 1.0) * 0.5 * r.height),
                      static_cast<float>(zd * (f - n) * 0.5 + (f + n) * 0.5), cw};
    out.distance = vb.get(L.fog, 0);
    out.color = {vb.get(L.primary[0], 0), vb.get(L.primary[0] + 1, 0), vb.get(L.primary[0] + 2, 0),
                 vb.get(L.primary[0] + 3, 0)};
    out.secondary = {vb.get(L.secondary[0], 0), vb.get(L.secondary[0] + 1, 0),
                     vb.get(L.secondary[0] + 2, 0), vb.get(L.secondary[0] + 3, 0)};
    out.index = vb.get(L.index[0], 0);
    for (std::size_t u = 0; u < kMaxTextureUnits; ++u) {
        const int t = L.tex[u];
        out.tex_coord[u] =
            t < 0 ? in.tex_coord[u]
                  : Vec4{vb.get(t, 0), vb.get(t + 1, 0), vb.get(t + 2, 0), vb.get(t + 3, 0)};
    }
    return out;
}

RasterPosition window_raster_position(const RenderState& state, const RasterPosInput& in, float x,
                                      float y, float z) {
    RasterPosition out;
    const double n = std::clamp(state.viewport.depth_near, 0.0, 1.0);
    const double f = std::clamp(state.viewport.depth_far, 0.0, 1.0);
    const double zc = std::clamp(static_cast<double>(z), 0.0, 1.0);
    out.window = Vec4{x, y, static_cast<float>(n + zc * (f - n)), 1.0f};
    out.distance = state.fog_coord.source == FogCoordSource::FogCoordinate ? in.fog_coord : 0.0f;
    out.color = clamp01(Rgba{in.color.x, in.color.y, in.color.z, in.color.w});
    out.secondary = clamp01(Rgba{in.secondary_color.x, in.secondary_color.y, in.secondary_color.z,
                                 in.secondary_color.w});
    out.index = in.index;
    out.tex_coord = in.tex_coord;
    return out;
}

} // namespace candela
