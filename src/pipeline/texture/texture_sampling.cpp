// Filtering and mipmap level selection (spec 3.8.8 - 3.8.9): the scalar reference sampler.
//
// Wrapping is applied to integer texel coordinates, as the GL 3+ specifications write it; for
// REPEAT, CLAMP_TO_EDGE, CLAMP_TO_BORDER and MIRRORED_REPEAT this gives the same texels as GL
// 2.1's coordinate clamps, and it stays exact for huge coordinates. GL_CLAMP clamps s to [0, 1]
// first; its LINEAR filter then reaches the border (half-border blending at the edges).

#include "candela/texture_sampling.hpp"

#include "candela/depth_texture.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace candela {

namespace {

/// i mod period in [0, period) for an integer-valued i: integer arithmetic while i fits (the
/// common case, much cheaper than fmod), fmod beyond.
double positive_mod(double i, int period) {
    if (std::fabs(i) < 9.0e15) {
        const auto k = static_cast<long long>(i);
        long long m = k % period;
        if (m < 0) m += period;
        return static_cast<double>(m);
    }
    double m = std::fmod(i, period);
    if (m < 0) m += period;
    return m;
}

} // namespace

int wrap_texel_index(double i, int size, WrapMode mode, bool linear) {
    const double n = size;
    switch (mode) {
    case WrapMode::Repeat:
        return static_cast<int>(positive_mod(i, size));
    case WrapMode::MirroredRepeat: {
        const int k = static_cast<int>(positive_mod(i, 2 * size));
        return k < size ? k : 2 * size - 1 - k;
    }
    case WrapMode::ClampToEdge:
        return static_cast<int>(std::clamp(i, 0.0, n - 1));
    case WrapMode::ClampToBorder:
        return static_cast<int>(std::clamp(i, -1.0, n));
    case WrapMode::Clamp:
        return static_cast<int>(linear ? std::clamp(i, -1.0, n) : std::clamp(i, 0.0, n - 1));
    }
    throw std::invalid_argument("wrap_texel_index: unknown WrapMode");
}

namespace {

double coordinate(float s, WrapMode mode) {
    if (!std::isfinite(s)) return 0.0;
    return mode == WrapMode::Clamp ? std::clamp(static_cast<double>(s), 0.0, 1.0) : s;
}

// Indices -1 and the size are the border: the image's own border texels when it has a border
// (spec 3.8.1), the border colour otherwise.
Rgba fetch(const TextureImage& img, int i, int j, const Rgba& border) {
    if (i < 0 || j < 0 || i >= img.width() || j >= img.height())
        return img.border() != 0 && img.stores(i, j, 0) ? img.texel_unchecked(i, j) : border;
    return img.texel_unchecked(i, j);
}

Rgba fetch3(const TextureImage& img, int i, int j, int k, const Rgba& border) {
    if (i < 0 || j < 0 || k < 0 || i >= img.width() || j >= img.height() || k >= img.depth())
        return img.border() != 0 && img.stores(i, j, k) ? img.texel_unchecked(i, j, k) : border;
    return img.texel_unchecked(i, j, k);
}

Rgba lerp(const Rgba& a, const Rgba& b, float t) {
    return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b),
            a.a + t * (b.a - a.a)};
}

} // namespace

Rgba sample_nearest(const TextureImage& img, int dims, float s, float t, WrapMode wrap_s,
                    WrapMode wrap_t, const Rgba& border) {
    const double u = coordinate(s, wrap_s) * img.width();
    const int i = wrap_texel_index(std::floor(u), img.width(), wrap_s, false);
    int j = 0;
    if (dims == 2) {
        const double v = coordinate(t, wrap_t) * img.height();
        j = wrap_texel_index(std::floor(v), img.height(), wrap_t, false);
    }
    return fetch(img, i, j, border);
}

Rgba sample_linear(const TextureImage& img, int dims, float s, float t, WrapMode wrap_s,
                   WrapMode wrap_t, const Rgba& border) {
    const double u = coordinate(s, wrap_s) * img.width() - 0.5;
    const double fu = std::floor(u);
    const auto alpha = static_cast<float>(u - fu);
    const int i0 = wrap_texel_index(fu, img.width(), wrap_s, true);
    const int i1 = wrap_texel_index(fu + 1, img.width(), wrap_s, true);
    if (dims == 1) return lerp(fetch(img, i0, 0, border), fetch(img, i1, 0, border), alpha);
    const double v = coordinate(t, wrap_t) * img.height() - 0.5;
    const double fv = std::floor(v);
    const auto beta = static_cast<float>(v - fv);
    const int j0 = wrap_texel_index(fv, img.height(), wrap_t, true);
    const int j1 = wrap_texel_index(fv + 1, img.height(), wrap_t, true);
    const Rgba bottom = lerp(fetch(img, i0, j0, border), fetch(img, i1, j0, border), alpha);
    const Rgba top = lerp(fetch(img, i0, j1, border), fetch(img, i1, j1, border), alpha);
    return lerp(bottom, top, beta);
}

Rgba sample_nearest_3d(const TextureImage& img, float s, float t, float r, WrapMode wrap_s,
                       WrapMode wrap_t, WrapMode wrap_r, const Rgba& border) {
    const auto index = [](float c, WrapMode mode, int size) {
        return wrap_texel_index(std::floor(coordinate(c, mode) * size), size, mode, false);
    };
    return fetch3(img, index(s, wrap_s, img.width()), index(t, wrap_t, img.height()),
                  index(r, wrap_r, img.depth()), border);
}

Rgba sample_linear_3d(const TextureImage& img, float s, float t, float r, WrapMode wrap_s,
                      WrapMode wrap_t, WrapMode wrap_r, const Rgba& border) {
    struct Axis {
        int i0, i1;
        float weight; // of i1
    };
    const auto axis = [](float c, WrapMode mode, int size) {
        const double u = coordinate(c, mode) * size - 0.5;
        const double fu = std::floor(u);
        return Axis{wrap_texel_index(fu, size, mode, true),
                    wrap_texel_index(fu + 1, size, mode, true), static_cast<float>(u - fu)};
    };
    const Axis a = axis(s, wrap_s, img.width()), b = axis(t, wrap_t, img.height()),
               g = axis(r, wrap_r, img.depth());
    const auto slice = [&](int k) {
        const Rgba bottom =
            lerp(fetch3(img, a.i0, b.i0, k, border), fetch3(img, a.i1, b.i0, k, border), a.weight);
        const Rgba top =
            lerp(fetch3(img, a.i0, b.i1, k, border), fetch3(img, a.i1, b.i1, k, border), a.weight);
        return lerp(bottom, top, b.weight);
    };
    return lerp(slice(g.i0), slice(g.i1), g.weight);
}

Rgba sample(const Texture& tex, Vec3 str, float lambda_base, float unit_bias) {
    if (!tex.complete())
        throw std::logic_error("sample: incomplete texture (" + tex.incomplete_reason() +
                               "); its unit behaves as disabled");
    if (is_depth_texture(tex)) return sample_depth(tex, str, lambda_base, unit_bias); // ARB_shadow
    const SamplerParams& p = tex.params();
    const int dims = tex.target() == TextureTarget::Texture1D ? 1 : 2;
    CubeFace face = CubeFace::PositiveX;
    float s = str.x, t = str.y;
    if (tex.target() == TextureTarget::CubeMap) {
        const CubeCoord c = cube_face_coords(str);
        face = c.face;
        s = c.s;
        t = c.t;
    }
    const auto at_level = [&](int level, bool linear) {
        const TextureImage& img = tex.image(level, face);
        if (tex.target() == TextureTarget::Texture3D)
            return linear ? sample_linear_3d(img, s, t, str.z, p.wrap_s, p.wrap_t, p.wrap_r,
                                             tex.border_texel())
                          : sample_nearest_3d(img, s, t, str.z, p.wrap_s, p.wrap_t, p.wrap_r,
                                              tex.border_texel());
        return linear ? sample_linear(img, dims, s, t, p.wrap_s, p.wrap_t, tex.border_texel())
                      : sample_nearest(img, dims, s, t, p.wrap_s, p.wrap_t, tex.border_texel());
    };

    const double lambda = final_lod(tex, lambda_base, unit_bias);
    const int base = p.base_level;
    if (lambda <= mag_min_switch_over(p)) return at_level(base, p.mag_filter == MagFilter::Linear);

    const int q = tex.max_level_used();
    switch (p.min_filter) {
    case MinFilter::Nearest:
        return at_level(base, false);
    case MinFilter::Linear:
        return at_level(base, true);
    case MinFilter::NearestMipmapNearest:
    case MinFilter::LinearMipmapNearest: {
        // eq. 3.27 (GL 2.1): the level nearest to lambda, ties toward the finer level.
        int d = q;
        if (lambda <= 0.5)
            d = base;
        else if (base + lambda <= q + 0.5)
            d = base + static_cast<int>(std::ceil(lambda + 0.5)) - 1;
        return at_level(d, p.min_filter == MinFilter::LinearMipmapNearest);
    }
    case MinFilter::NearestMipmapLinear:
    case MinFilter::LinearMipmapLinear: {
        // eq. 3.28 - 3.29: blend the two levels around lambda by frac(lambda).
        const bool linear = p.min_filter == MinFilter::LinearMipmapLinear;
        if (base + lambda >= q) return at_level(q, linear);
        const int d1 = base + static_cast<int>(std::floor(lambda));
        const auto f = static_cast<float>(lambda - std::floor(lambda));
        return lerp(at_level(d1, linear), at_level(d1 + 1, linear), f);
    }
    }
    throw std::invalid_argument("sample: unknown MinFilter");
}

Rgba sample(const Texture& tex, Vec3 str, const TexCoordDerivatives& d, float unit_bias) {
    return sample(tex, str, lod_from_derivatives(tex, str, d), unit_bias);
}

} // namespace candela
