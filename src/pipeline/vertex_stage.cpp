#include "vertex_stage.hpp"

#include "clipper.hpp"

#include "candela/palette.hpp"
#include "texgen.hpp"
#include "vertex_lighting.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>

namespace candela::pipeline {

namespace {

constexpr std::size_t N = kVertexBatch;

struct Soa4 {
    float x[N], y[N], z[N], w[N];
    float* c(int i) { return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w)); }
};

/// Gathers array vertices [begin, begin+n) of one attribute into four component arrays.
void fetch(const AttributeArray& a, std::size_t begin, std::size_t n, Soa4& out) {
    if (a.data && a.size == 4 && (a.stride == 4 || a.stride == 0)) {
        // Four floats a vertex (immediate mode's arrays, most client arrays): one pass, each
        // vertex's components to their arrays.
        const float* __restrict src = a.data + begin * 4;
        float* __restrict x = out.x;
        float* __restrict y = out.y;
        float* __restrict z = out.z;
        float* __restrict w = out.w;
        for (std::size_t i = 0; i < n; ++i) {
            x[i] = src[4 * i];
            y[i] = src[4 * i + 1];
            z[i] = src[4 * i + 2];
            w[i] = src[4 * i + 3];
        }
        return;
    }
    for (int c = 0; c < 4; ++c) {
        float* dst = out.c(c);
        if (a.data && c < a.size) {
            const std::size_t stride = a.stride ? a.stride : static_cast<std::size_t>(a.size);
            const float* src = a.data + begin * stride + static_cast<std::size_t>(c);
            for (std::size_t i = 0; i < n; ++i) dst[i] = src[i * stride];
        } else {
            const float v =
                a.data ? (c == 3 ? 1.0f : 0.0f) : a.constant[static_cast<std::size_t>(c)];
            std::fill(dst, dst + n, v);
        }
    }
}

void transform(const Mat4& m, const Soa4& in, std::size_t n, Soa4& out) {
    // The matrix in locals and the arrays unaliased, so the loop vectorizes (the same
    // operations in the same order in every lane: no reassociation without -ffast-math).
    float a[4][4];
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) a[r][c] = m(r, c);
    const float* __restrict ix = in.x;
    const float* __restrict iy = in.y;
    const float* __restrict iz = in.z;
    const float* __restrict iw = in.w;
    float* __restrict ox = out.x;
    float* __restrict oy = out.y;
    float* __restrict oz = out.z;
    float* __restrict ow = out.w;
    for (std::size_t i = 0; i < n; ++i) {
        const float x = ix[i], y = iy[i], z = iz[i], w = iw[i];
        ox[i] = a[0][0] * x + a[0][1] * y + a[0][2] * z + a[0][3] * w;
        oy[i] = a[1][0] * x + a[1][1] * y + a[1][2] * z + a[1][3] * w;
        oz[i] = a[2][0] * x + a[2][1] * y + a[2][2] * z + a[2][3] * w;
        ow[i] = a[3][0] * x + a[3][1] * y + a[3][2] * z + a[3][3] * w;
    }
}

void store(float* dst, const float* src, std::size_t n) {
    std::copy(src, src + n, dst);
}
void store_clamped(float* dst, const float* src, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) dst[i] = clamp01(src[i]);
}
void clamp_in_place(float* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) p[i] = clamp01(p[i]);
}

/// The lighting of array vertex `v` and the first vertex after `v` where it may change.
struct LightingAt {
    const PreparedLighting* lighting;
    std::size_t until;
};
LightingAt lighting_at(const VertexStream& s, const PreparedLighting* base, std::size_t v) {
    const auto& segs = s.lighting_segments;
    const auto next = std::upper_bound(
        segs.begin(), segs.end(), v,
        [](std::size_t x, const LightingSegment& seg) { return x < seg.first_vertex; });
    const std::size_t until = next == segs.end() ? SIZE_MAX : next->first_vertex;
    return {next == segs.begin() ? base : std::prev(next)->lighting, until};
}

} // namespace

VertexTransforms make_vertex_transforms(const RenderState& state, bool normals) {
    VertexTransforms t;
    t.modelview = state.transform.modelview;
    t.projection = state.transform.projection;
    t.texture = state.transform.texture;
    if (!normals) return t; // normal = identity, rescale = 1: unread
    t.normal = normal_matrix(t.modelview);
    // Rescale factor: 1 / length of the third row of the inverse modelview's upper 3x3, which
    // is the third column of the normal matrix.
    const float l = std::sqrt(t.normal(0, 2) * t.normal(0, 2) + t.normal(1, 2) * t.normal(1, 2) +
                              t.normal(2, 2) * t.normal(2, 2));
    t.rescale = l > 0.0f ? 1.0f / l : 0.0f;
    return t;
}

void run_vertex_stage(const VertexStageInput& in, VertexBuffer& out, std::size_t begin,
                      std::size_t end) {
    const VertexLayout& L = in.layout;
    const VertexStream& s = in.stream;
    const StateKey& key = in.key;
    const PreparedLighting* base_lighting = in.state.lighting.prepared.get();
    Soa4 obj, eye, clip, nrm, col, sec, tmp;

    for (std::size_t b = begin, n = 0; b < end; b += n) {
        // A batch never straddles a material change (per-vertex material, 2.14.3).
        const LightingAt at = lighting_at(s, base_lighting, b);
        const PreparedLighting* lighting = at.lighting;
        n = std::min({N, end - b, at.until - b});
        fetch(s.position, b, n, obj);
        transform(in.transforms.modelview, obj, n, eye);
        transform(in.transforms.projection, eye, n, clip);
        store(out.slot(0) + b, clip.x, n);
        store(out.slot(1) + b, clip.y, n);
        store(out.slot(2) + b, clip.z, n);
        store(out.slot(3) + b, clip.w, n);

        if (key.normals) {
            fetch(s.normal, b, n, tmp);
            const Mat4& m = in.transforms.normal;
            const float m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2), m10 = m(1, 0), m11 = m(1, 1),
                        m12 = m(1, 2), m20 = m(2, 0), m21 = m(2, 1),
                        m22 = m(2, 2); // in locals, so the loop vectorizes
            for (std::size_t i = 0; i < n; ++i) {
                const float x = tmp.x[i], y = tmp.y[i], z = tmp.z[i];
                nrm.x[i] = m00 * x + m01 * y + m02 * z;
                nrm.y[i] = m10 * x + m11 * y + m12 * z;
                nrm.z[i] = m20 * x + m21 * y + m22 * z;
            }
            if (key.normalize == 1) {
                const float f = in.transforms.rescale;
                for (std::size_t i = 0; i < n; ++i) {
                    nrm.x[i] *= f;
                    nrm.y[i] *= f;
                    nrm.z[i] *= f;
                }
            } else if (key.normalize == 2) {
                for (std::size_t i = 0; i < n; ++i) {
                    const Vec3 u = normalize(Vec3{nrm.x[i], nrm.y[i], nrm.z[i]});
                    nrm.x[i] = u.x;
                    nrm.y[i] = u.y;
                    nrm.z[i] = u.z;
                }
            }
        }

        fetch(s.color, b, n, col);
        if (static_cast<ShadeModel>(key.shade) == ShadeModel::Phong) {
            for (int c = 0; c < 4; ++c) store(out.slot(L.eye_pos + c) + b, eye.c(c), n);
            for (int c = 0; c < 3; ++c) store(out.slot(L.eye_normal + c) + b, nrm.c(c), n);
            for (int c = 0; c < 4; ++c) store(out.slot(L.current_color + c) + b, col.c(c), n);
        } else if (key.lighting && !key.index_mode) {
            const LitBatchIn li{n,     eye.x, eye.y, eye.z, eye.w, nrm.x,
                                nrm.y, nrm.z, col.x, col.y, col.z, col.w};
            for (int face = 0; face < (key.two_sided ? 2 : 1); ++face) {
                const int p = L.primary[face], q = L.secondary[face];
                const LitBatchOut lo{out.slot(p) + b,     out.slot(p + 1) + b, out.slot(p + 2) + b,
                                     out.slot(p + 3) + b, out.slot(q) + b,     out.slot(q + 1) + b,
                                     out.slot(q + 2) + b, out.slot(q + 3) + b};
                light_rgba_batch(lighting, face == 1, li, lo);
                if (in.state.clamp_vertex_color)
                    for (int c = 0; c < 4; ++c) {
                        clamp_in_place(out.slot(p + c) + b, n);
                        clamp_in_place(out.slot(q + c) + b, n);
                    }
            }
        } else { // also colour-index mode, where the colours are carried but unused
            fetch(s.secondary_color, b, n, sec);
            const auto put = in.state.clamp_vertex_color ? &store_clamped : &store;
            for (int c = 0; c < 4; ++c) {
                put(out.slot(L.primary[0] + c) + b, col.c(c), n);
                put(out.slot(L.secondary[0] + c) + b, sec.c(c), n);
            }
        }

        // Colour index: lit with the index equation when lighting, else the vertex's index.
        if (key.lighting && in.lit_index) {
            const LitBatchIn li{n,     eye.x, eye.y,   eye.z,   eye.w,   nrm.x,
                                nrm.y, nrm.z, nullptr, nullptr, nullptr, nullptr};
            for (int face = 0; face < (key.two_sided ? 2 : 1); ++face)
                light_index_batch(lighting, face == 1, li, out.slot(L.index[face]) + b);
        } else {
            fetch(s.color_index, b, n, tmp);
            store(out.slot(L.index[0]) + b, tmp.x, n);
            if (L.index[1] != L.index[0]) store(out.slot(L.index[1]) + b, tmp.x, n);
        }
        // Colour-index mode: every index, lit or not, is masked to the buffer's bits with its
        // fraction kept (2.14.6), before flat shading, clipping and interpolation.
        if (in.index_bits > 0)
            for (int face = 0; face < (key.lighting && key.two_sided ? 2 : 1); ++face) {
                float* idx = out.slot(L.index[face]) + b;
                for (std::size_t i = 0; i < n; ++i)
                    idx[i] = static_cast<float>(mask_color_index(idx[i], in.index_bits));
            }

        // Fog coordinate.
        float* fog = out.slot(L.fog) + b;
        switch (static_cast<FogCoordSource>(key.fog_source)) {
        case FogCoordSource::EyePlaneAbsolute:
            for (std::size_t i = 0; i < n; ++i) fog[i] = std::fabs(eye.z[i]);
            break;
        case FogCoordSource::EyeRadial:
            for (std::size_t i = 0; i < n; ++i)
                fog[i] = std::sqrt(eye.x[i] * eye.x[i] + eye.y[i] * eye.y[i] + eye.z[i] * eye.z[i]);
            break;
        case FogCoordSource::FogCoordinate:
            fetch(s.fog_coord, b, n, tmp);
            store(fog, tmp.x, n);
            break;
        }
        if (key.fog_per_vertex) // hint FASTEST: the factor is what gets interpolated
            for (std::size_t i = 0; i < n; ++i) fog[i] = fog_factor(in.state.fragment.fog, fog[i]);

        // Texture coordinates.
        for (std::size_t u = 0; u < kMaxTextureUnits; ++u) {
            if (L.tex[u] < 0) continue;
            fetch(s.tex_coord[u], b, n, tmp);
            const TexGenInput g{n,     obj.x, obj.y, obj.z, obj.w, eye.x,
                                eye.y, eye.z, eye.w, nrm.x, nrm.y, nrm.z};
            if (key.texgen)
                apply_texgen(in.state.texture_units[u].gen, g, tmp.x, tmp.y, tmp.z, tmp.w);
            Soa4 t;
            transform(in.transforms.texture[u], tmp, n, t);
            for (int c = 0; c < 4; ++c) store(out.slot(L.tex[u] + c) + b, t.c(c), n);
        }

        // User clip plane distances (planes are stored in eye space).
        for (int k = 0; k < L.user_planes; ++k) {
            const Vec4 p = in.state.transform.clip_planes[static_cast<std::size_t>(
                L.user_plane_index[static_cast<std::size_t>(k)])];
            float* d = out.slot(L.clip_dist + k) + b;
            for (std::size_t i = 0; i < n; ++i)
                d[i] = p.x * eye.x[i] + p.y * eye.y[i] + p.z * eye.z[i] + p.w * eye.w[i];
        }
        store_clip_codes(out, L, b, n);
    }
}

} // namespace candela::pipeline
