// The scalar reference evaluation of spec 2.14.1 (RGBA) and 2.14.5 (colour index): the truth the
// batched path is tested against. The sums run in a fixed order (docs/lighting.md): base colour,
// then each enabled light in index order, ambient and diffuse first, then specular.
#include "candela/lighting.hpp"
#include "lighting/lighting_math.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace candela {

namespace {

using namespace lighting_detail;

// What one light contributes at one vertex, before the material.
struct LightAtVertex {
    float att_spot = 0; // att_i * spot_i
    float n_dot_vp = 0; // n (.) VP
    float f_spec = 0;   // f_i * (n (.) h)^srm
};

LightAtVertex light_at_vertex(const PreparedLight& l, Vec4 v, Vec3 v_point, Vec3 eye_dir,
                              bool local_viewer, Vec3 n, float shininess) {
    Vec3 vp;
    float att_spot = 1;
    if (l.positional) {
        const Vec3 a = l.point - v_point;
        const float d_squared = dot(a, a);
        const float d = std::sqrt(d_squared);
        // unit(V -> P): normalize(P/P.w - V/V.w); when V.w = 0 the spec's rule is -V.xyz.
        vp = v.w == 0.0f ? -normalize(v.xyz()) : (d > 0.0f ? (1.0f / d) * a : Vec3{});
        att_spot = attenuation(l.k0, l.k1, l.k2, d, d_squared);
        if (l.spot) {
            const float c = clamped_dot(vp, l.neg_spot_direction);
            att_spot = att_spot * (c >= l.cos_cutoff ? spec_pow(c, l.spot_exponent) : 0.0f);
        }
    } else if (v.w == 0.0f) {
        // Both points at infinity: normalize(P.xyz - V.xyz); att = 1, spot per vertex.
        vp = normalize(l.position.xyz() - v.xyz());
        if (l.spot) {
            const float c = clamped_dot(vp, l.neg_spot_direction);
            att_spot = c >= l.cos_cutoff ? spec_pow(c, l.spot_exponent) : 0.0f;
        }
    } else {
        vp = l.vp_infinite; // directional light: VP, att = 1 and spot do not depend on V
        att_spot = l.directional_att_spot;
    }
    Vec3 h;
    if (local_viewer)
        h = normalize(vp + eye_dir);
    else if (l.positional || v.w == 0.0f)
        h = normalize(vp + Vec3{0, 0, 1});
    else
        h = l.half_infinite;

    LightAtVertex r;
    r.att_spot = att_spot;
    r.n_dot_vp = clamped_dot(n, vp);
    r.f_spec = r.n_dot_vp > 0.0f ? spec_pow(clamped_dot(n, h), shininess) : 0.0f;
    return r;
}

// The vertex quantities every light shares.
struct VertexFrame {
    Vec4 v;
    Vec3 point;   // V / V.w
    Vec3 eye_dir; // unit(V -> Pe), local viewer only
    Vec3 n;       // the face's normal
};

VertexFrame frame(const LightingSetup& setup, Face face, Vec4 v, Vec3 n) {
    VertexFrame f;
    f.v = v;
    f.point = vertex_point(v);
    if (setup.model().local_viewer) f.eye_dir = unit_to_eye(v);
    f.n = setup.uses_back_face(face) ? -n : n;
    return f;
}

} // namespace

LitColor light_vertex(const LightingSetup& setup, Face face, Vec4 eye_position, Vec3 eye_normal,
                      Rgba current_color) {
    const PreparedFace& pf = setup.face(face);
    const LightModel& model = setup.model();
    const VertexFrame vf = frame(setup, face, eye_position, eye_normal);

    // Colour material: the tracked properties take the current colour for this vertex only.
    const bool cm = pf.tracked.any();
    Material m = pf.material;
    if (pf.tracked.emission) m.emission = current_color;
    if (pf.tracked.ambient) m.ambient = current_color;
    if (pf.tracked.diffuse) m.diffuse = current_color;
    if (pf.tracked.specular) m.specular = current_color;

    Rgb pri = cm ? m.emission.rgb() + m.ambient.rgb() * model.ambient.rgb() : pf.base;
    Rgb sec{0, 0, 0};
    Rgb& spec_sum = model.color_control == ColorControl::SingleColor ? pri : sec;

    for (int i = 0; i < setup.light_count(); ++i) {
        const PreparedLight& l = setup.lights()[i];
        const auto k = static_cast<std::size_t>(i);
        const Rgb amb = cm ? m.ambient.rgb() * l.ambient.rgb() : pf.ambient_product[k];
        const Rgb dif = cm ? m.diffuse.rgb() * l.diffuse.rgb() : pf.diffuse_product[k];
        const Rgb spe = cm ? m.specular.rgb() * l.specular.rgb() : pf.specular_product[k];
        const LightAtVertex a =
            light_at_vertex(l, vf.v, vf.point, vf.eye_dir, model.local_viewer, vf.n, m.shininess);
        pri = pri + a.att_spot * (amb + a.n_dot_vp * dif);
        spec_sum = spec_sum + a.att_spot * (a.f_spec * spe);
    }
    return {Rgba::from(pri, m.diffuse.a), Rgba::from(sec, 1.0f)};
}

float light_vertex_index(const LightingSetup& setup, Face face, Vec4 eye_position,
                         Vec3 eye_normal) {
    const Material& m = setup.face(face).material; // COLOR_INDEXES never track the colour
    const LightModel& model = setup.model();
    const VertexFrame vf = frame(setup, face, eye_position, eye_normal);
    float s = 0, d = 0;
    for (int i = 0; i < setup.light_count(); ++i) {
        const PreparedLight& l = setup.lights()[i];
        const LightAtVertex a =
            light_at_vertex(l, vf.v, vf.point, vf.eye_dir, model.local_viewer, vf.n, m.shininess);
        s = s + a.att_spot * (l.specular_weight * a.f_spec);
        d = d + a.att_spot * (l.diffuse_weight * a.n_dot_vp);
    }
    const float am = m.ambient_index, dm = m.diffuse_index, sm = m.specular_index;
    const float s1 = std::min(s, 1.0f);
    const float c = am + d * (1.0f - s1) * (dm - am) + s1 * (sm - am);
    return std::min(c, sm);
}

} // namespace candela
