#include "layout.hpp"

#include <stdexcept>
#include <string>

namespace candela::pipeline {

namespace {

struct RasterBuilder {
    RasterLayout& r;
    // Adds `n` raster attributes sourced from vertex slots front..front+n-1 / back..back+n-1.
    int add(int n, int front, int back, bool flat) {
        // Interpolated attributes are appended first; flat ones are moved behind them later.
        const int first = r.interp + r.flat;
        if (first + n > kMaxRasterAttrs)
            throw std::logic_error("make_layouts: more than " + std::to_string(kMaxRasterAttrs) +
                                   " raster attributes");
        for (int i = 0; i < n; ++i) {
            r.src[0][static_cast<std::size_t>(first + i)] = static_cast<std::uint8_t>(front + i);
            r.src[1][static_cast<std::size_t>(first + i)] = static_cast<std::uint8_t>(back + i);
        }
        (flat ? r.flat : r.interp) += n;
        return first;
    }
};

} // namespace

Layouts make_layouts(const RenderState& state, const StateKey& key) {
    Layouts out;
    VertexLayout& v = out.vertex;
    const auto shade = static_cast<ShadeModel>(key.shade);
    auto take = [&v](int n) {
        const int s = v.count;
        v.count += n;
        return s;
    };
    if (shade == ShadeModel::Phong) {
        v.eye_pos = take(4);
        v.eye_normal = take(3);
        v.current_color = take(4);
        v.primary[0] = v.primary[1] = v.current_color; // lit per fragment instead
    } else {
        v.primary[0] = take(4);
        v.primary[1] = key.two_sided ? take(4) : v.primary[0];
        v.secondary[0] = take(4);
        v.secondary[1] = key.two_sided ? take(4) : v.secondary[0];
    }
    v.index[0] = take(1);
    v.index[1] = key.two_sided ? take(1) : v.index[0];
    v.fog = take(1);
    for (int u = 0; u < kMaxTextureUnits; ++u)
        if (state.carries_tex_coords(static_cast<std::size_t>(u)))
            v.tex[static_cast<std::size_t>(u)] = take(4);
    for (int p = 0; p < kMaxClipPlanes; ++p)
        if (state.transform.clip_planes_enabled & (1u << p))
            v.user_plane_index[static_cast<std::size_t>(v.user_planes++)] = p;
    if (v.user_planes > 0) v.clip_dist = take(v.user_planes);

    // Raster layout: interpolated attributes first (the fragment's attr[0..interp)), then flat.
    RasterLayout& r = out.raster;
    RasterBuilder b{r};
    const bool flat = shade == ShadeModel::Flat;
    // Two passes so that every interpolated attribute precedes every flat one.
    for (int pass = 0; pass < 2; ++pass) {
        const bool want_flat = pass == 1;
        if (flat == want_flat) {
            if (shade == ShadeModel::Phong) {
                r.eye_pos = b.add(4, v.eye_pos, v.eye_pos, want_flat);
                r.eye_normal = b.add(3, v.eye_normal, v.eye_normal, want_flat);
                r.current_color = b.add(4, v.current_color, v.current_color, want_flat);
                // primary and secondary are computed per fragment by the lighting stage
            } else {
                r.primary = b.add(4, v.primary[0], v.primary[1], want_flat);
                // The secondary colour only matters to the colour sum.
                if (key.color_sum)
                    r.secondary = b.add(4, v.secondary[0], v.secondary[1], want_flat);
            }
            // Only what a stage reads is interpolated: the index in colour-index mode, the fog
            // coordinate with fog on (every attribute costs a plane a triangle and a step a
            // fragment).
            if (key.index_mode) r.index = b.add(1, v.index[0], v.index[1], want_flat);
        }
        if (!want_flat) {
            if (state.fragment.fog.enabled) r.fog = b.add(1, v.fog, v.fog, false);
            for (std::size_t u = 0; u < kMaxTextureUnits; ++u)
                if (v.tex[u] >= 0) r.tex[u] = b.add(4, v.tex[u], v.tex[u], false);
        }
    }
    return out;
}

} // namespace candela::pipeline
