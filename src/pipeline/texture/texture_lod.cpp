// Level of detail (spec 3.8.8, eq. 3.18 - 3.21) and the mag/min switch-over (3.8.9).

#include "candela/texture_sampling.hpp"

#include "candela/lod_math.hpp"

#include "pipeline/texture/cube_map_axes.hpp"

#include <algorithm>
#include <cmath>

namespace candela {

namespace {

// d(face s, face t) from d(r): s = (sc/|ma| + 1)/2 gives ds = (dsc*|ma| - sc*d|ma|) / (2 ma^2).
Vec2 face_derivative(Vec3 r, Vec3 dr, const texture_detail::FaceAxes& a) {
    const auto at = [](Vec3 v, int i) { return v[static_cast<std::size_t>(i)]; };
    const double ma = at(r, a.major);
    const double abs_ma = std::fabs(ma);
    const double d_abs_ma = (ma >= 0 ? 1.0 : -1.0) * at(dr, a.major);
    const double sc = a.s_sign * at(r, a.s_axis), dsc = a.s_sign * at(dr, a.s_axis);
    const double tc = a.t_sign * at(r, a.t_axis), dtc = a.t_sign * at(dr, a.t_axis);
    const double den = 2.0 * ma * ma;
    return {static_cast<float>((dsc * abs_ma - sc * d_abs_ma) / den),
            static_cast<float>((dtc * abs_ma - tc * d_abs_ma) / den)};
}

} // namespace

float lod_from_derivatives(const Texture& texture, Vec3 str, const TexCoordDerivatives& d) {
    const TextureImage& base = texture.image(texture.params().base_level);
    const double w = base.width(), h = base.height(), depth = base.depth();
    double rho = 0;
    switch (texture.target()) {
    case TextureTarget::Texture1D:
        rho = std::max(std::fabs(d.d_dx.x * w), std::fabs(d.d_dy.x * w));
        break;
    case TextureTarget::Texture2D:
        rho = std::max(lod_length(d.d_dx.x * w, d.d_dx.y * h),
                       lod_length(d.d_dy.x * w, d.d_dy.y * h));
        break;
    case TextureTarget::Texture3D:
        rho = std::max(lod_length(d.d_dx.x * w, d.d_dx.y * h, d.d_dx.z * depth),
                       lod_length(d.d_dy.x * w, d.d_dy.y * h, d.d_dy.z * depth));
        break;
    case TextureTarget::CubeMap: {
        const texture_detail::FaceAxes a =
            texture_detail::face_axes(texture_detail::major_face(str));
        if (str[static_cast<std::size_t>(a.major)] == 0.0f) return 0.0f;
        const Vec2 dx = face_derivative(str, d.d_dx, a), dy = face_derivative(str, d.d_dy, a);
        rho = std::max(lod_length(dx.x * w, dx.y * h), lod_length(dy.x * w, dy.y * h));
        break;
    }
    }
    return static_cast<float>(lod_log2(rho)); // lod_math.hpp: the same bits in every path
}

float final_lod(const Texture& texture, float lambda_base, float unit_bias) {
    const SamplerParams& p = texture.params();
    if (std::isnan(lambda_base)) lambda_base = 0.0f;
    const float bias = std::clamp(p.lod_bias + unit_bias, -kMaxLodBias, kMaxLodBias);
    const float lambda = lambda_base + (std::isnan(bias) ? 0.0f : bias);
    return std::min(std::max(lambda, p.min_lod), p.max_lod);
}

float mag_min_switch_over(const SamplerParams& p) {
    const bool nearest_mip = p.min_filter == MinFilter::NearestMipmapNearest ||
                             p.min_filter == MinFilter::NearestMipmapLinear;
    return p.mag_filter == MagFilter::Linear && nearest_mip ? 0.5f : 0.0f;
}

} // namespace candela
