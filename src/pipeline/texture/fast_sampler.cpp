// The per-draw prepared sampler (fast_sampler.hpp). Every expression mirrors the reference in
// texture_sampling.cpp / texture_lod.cpp (same operations, same order, same types), so results
// are bit-identical; tests/texture/fast_sampler_test.cpp checks that on random inputs.

#include "pipeline/texture/fast_sampler.hpp"

#include "candela/texture_sampling.hpp"

#include <algorithm>
#include <cmath>

namespace candela {

namespace {

int pot_mask(int size) {
    return size > 0 && (size & (size - 1)) == 0 ? size - 1 : -1;
}

// The reference's coordinate() for REPEAT and CLAMP_TO_EDGE (no [0,1] clamp).
double coordinate(float s) {
    return std::isfinite(s) ? static_cast<double>(s) : 0.0;
}

// Below this, the reference's positive_mod takes its integer branch and fu + 1 is exact.
constexpr double kIntegerRange = 1.0e15;

int repeat_index(long long k, int size, int mask) {
    if (mask >= 0) return static_cast<int>(k & mask);
    long long m = k % size;
    if (m < 0) m += size;
    return static_cast<int>(m);
}

template <bool Repeat>
int wrap_one(double fi, int size, int mask) {
    if constexpr (Repeat) {
        if (std::fabs(fi) < kIntegerRange)
            return repeat_index(static_cast<long long>(fi), size, mask);
        return wrap_texel_index(fi, size, WrapMode::Repeat, false);
    } else {
        return static_cast<int>(std::clamp(fi, 0.0, static_cast<double>(size) - 1));
    }
}

// The texel indices of floor(u) and floor(u) + 1.
template <bool Repeat>
void wrap_pair(double fi, int size, int mask, int& i0, int& i1) {
    if constexpr (Repeat) {
        if (std::fabs(fi) < kIntegerRange) {
            i0 = repeat_index(static_cast<long long>(fi), size, mask);
            i1 = i0 + 1 == size ? 0 : i0 + 1;
            return;
        }
        i0 = wrap_texel_index(fi, size, WrapMode::Repeat, true);
        i1 = wrap_texel_index(fi + 1, size, WrapMode::Repeat, true);
    } else {
        const double n = size;
        i0 = static_cast<int>(std::clamp(fi, 0.0, n - 1));
        i1 = static_cast<int>(std::clamp(fi + 1, 0.0, n - 1));
    }
}

Rgba lerp(const Rgba& a, const Rgba& b, float t) {
    return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b),
            a.a + t * (b.a - a.a)};
}

bool fast_wrap(WrapMode m) {
    return m == WrapMode::Repeat || m == WrapMode::ClampToEdge;
}

} // namespace

FastSampler::FastSampler(const Texture& texture, float unit_bias)
    : texture_(&texture), unit_bias_(unit_bias) {
    const SamplerParams& p = texture.params();
    if (!texture.complete() || texture.target() != TextureTarget::Texture2D ||
        !fast_wrap(p.wrap_s) || !fast_wrap(p.wrap_t))
        return;
    base_ = p.base_level;
    q_ = texture.max_level_used();
    const int last = uses_mipmaps(p.min_filter) ? q_ : base_;
    if (base_ < 0 || last >= Texture::kMaxLevels || last < base_) return;
    for (int k = base_; k <= last; ++k) {
        const TextureImage& img = texture.image(k);
        if (img.empty()) return;
        Level& l = levels_[static_cast<std::size_t>(k)];
        l.texels = &img.texel_unchecked(0, 0);
        l.width = img.width();
        l.height = img.height();
        l.mask_w = pot_mask(l.width);
        l.mask_h = pot_mask(l.height);
    }
    const TextureImage& base = texture.image(base_);
    base_w_ = base.width();
    base_h_ = base.height();
    // final_lod's bias term, constant for the draw.
    const float bias = std::clamp(p.lod_bias + unit_bias, -kMaxLodBias, kMaxLodBias);
    bias_ = std::isnan(bias) ? 0.0f : bias;
    min_lod_ = p.min_lod;
    max_lod_ = p.max_lod;
    switch_over_ = mag_min_switch_over(p);
    min_filter_ = p.min_filter;
    mag_linear_ = p.mag_filter == MagFilter::Linear;
    const bool rs = p.wrap_s == WrapMode::Repeat, rt = p.wrap_t == WrapMode::Repeat;
    fn_ = rs ? (rt ? &prepared_quad<true, true> : &prepared_quad<true, false>)
             : (rt ? &prepared_quad<false, true> : &prepared_quad<false, false>);
}

void FastSampler::reference_quad(const FastSampler& s, const Vec3 (&str)[4], unsigned mask,
                                 Rgba (&out)[4]) {
    for (int l = 0; l < 4; ++l) {
        if (!((mask >> l) & 1u)) continue;
        const Vec3 dx = str[l | 1] - str[l & ~1], dy = str[l | 2] - str[l & ~2];
        out[l] = sample(*s.texture_, str[l], TexCoordDerivatives{dx, dy}, s.unit_bias_);
    }
}

template <bool RepeatS, bool RepeatT>
void FastSampler::prepared_quad(const FastSampler& s, const Vec3 (&str)[4], unsigned mask,
                                Rgba (&out)[4]) {
    for (int l = 0; l < 4; ++l) {
        if (!((mask >> l) & 1u)) continue;
        const Vec3 dx = str[l | 1] - str[l & ~1], dy = str[l | 2] - str[l & ~2];
        out[l] = s.sample_one<RepeatS, RepeatT>(str[l], dx, dy);
    }
}

template <bool RepeatS, bool RepeatT>
Rgba FastSampler::at_level(int level, bool linear, float s, float t) const {
    const Level& img = levels_[static_cast<std::size_t>(level)];
    const auto texel = [&img](int i, int j) -> const Rgba& {
        return img.texels[static_cast<std::size_t>(j) * static_cast<std::size_t>(img.width) +
                          static_cast<std::size_t>(i)];
    };
    if (!linear) {
        const double u = coordinate(s) * img.width;
        const double v = coordinate(t) * img.height;
        return texel(wrap_one<RepeatS>(std::floor(u), img.width, img.mask_w),
                     wrap_one<RepeatT>(std::floor(v), img.height, img.mask_h));
    }
    const double u = coordinate(s) * img.width - 0.5;
    const double fu = std::floor(u);
    const auto alpha = static_cast<float>(u - fu);
    int i0, i1, j0, j1;
    wrap_pair<RepeatS>(fu, img.width, img.mask_w, i0, i1);
    const double v = coordinate(t) * img.height - 0.5;
    const double fv = std::floor(v);
    const auto beta = static_cast<float>(v - fv);
    wrap_pair<RepeatT>(fv, img.height, img.mask_h, j0, j1);
    const Rgba bottom = lerp(texel(i0, j0), texel(i1, j0), alpha);
    const Rgba top = lerp(texel(i0, j1), texel(i1, j1), alpha);
    return lerp(bottom, top, beta);
}

template <bool RepeatS, bool RepeatT>
Rgba FastSampler::sample_one(Vec3 str, Vec3 dx, Vec3 dy) const {
    const float s = str.x, t = str.y;
    // Without mipmaps and with one filter for both, lambda chooses nothing: skip it.
    const bool mag_is_min = (min_filter_ == MinFilter::Linear && mag_linear_) ||
                            (min_filter_ == MinFilter::Nearest && !mag_linear_);
    if (mag_is_min) return at_level<RepeatS, RepeatT>(base_, mag_linear_, s, t);

    // lod_from_derivatives (2D) and final_lod.
    const double rho = std::max(std::hypot(dx.x * base_w_, dx.y * base_h_),
                                std::hypot(dy.x * base_w_, dy.y * base_h_));
    float lambda_base = static_cast<float>(std::log2(rho));
    if (std::isnan(lambda_base)) lambda_base = 0.0f;
    const float lambda_f = lambda_base + bias_;
    const double lambda = std::min(std::max(lambda_f, min_lod_), max_lod_);

    if (lambda <= switch_over_) return at_level<RepeatS, RepeatT>(base_, mag_linear_, s, t);
    switch (min_filter_) {
    case MinFilter::Nearest:
        return at_level<RepeatS, RepeatT>(base_, false, s, t);
    case MinFilter::Linear:
        return at_level<RepeatS, RepeatT>(base_, true, s, t);
    case MinFilter::NearestMipmapNearest:
    case MinFilter::LinearMipmapNearest: {
        int d = q_;
        if (lambda <= 0.5)
            d = base_;
        else if (base_ + lambda <= q_ + 0.5)
            d = base_ + static_cast<int>(std::ceil(lambda + 0.5)) - 1;
        return at_level<RepeatS, RepeatT>(d, min_filter_ == MinFilter::LinearMipmapNearest, s, t);
    }
    case MinFilter::NearestMipmapLinear:
    case MinFilter::LinearMipmapLinear: {
        const bool linear = min_filter_ == MinFilter::LinearMipmapLinear;
        if (base_ + lambda >= q_) return at_level<RepeatS, RepeatT>(q_, linear, s, t);
        const int d1 = base_ + static_cast<int>(std::floor(lambda));
        const auto f = static_cast<float>(lambda - std::floor(lambda));
        return lerp(at_level<RepeatS, RepeatT>(d1, linear, s, t),
                    at_level<RepeatS, RepeatT>(d1 + 1, linear, s, t), f);
    }
    }
    return sample(*texture_, str, TexCoordDerivatives{dx, dy}, unit_bias_);
}

} // namespace candela
