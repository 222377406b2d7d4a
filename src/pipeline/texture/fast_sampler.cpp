// The per-draw prepared sampler (fast_sampler.hpp). Every expression mirrors the reference in
// texture_sampling.cpp / texture_lod.cpp (same operations, same order, same types), so results
// are bit-identical; tests/texture/fast_sampler_test.cpp checks that on random inputs.

#include "pipeline/texture/fast_sampler.hpp"

#include "candela/depth_texture.hpp"
#include "candela/lod_math.hpp"
#include "candela/texture_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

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

[[gnu::always_inline]] inline int repeat_index(long long k, int size, int mask) {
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

// The reference's per-channel lerp a + t * (b - a) on four lanes at once: the same IEEE
// operations per channel, so the same bits (GCC / Clang vector extension).
using Lanes = FastSampler::Lanes;
static_assert(sizeof(Rgba) == sizeof(Lanes));

Lanes load(const Rgba& c) {
    Lanes v;
    std::memcpy(&v, &c, sizeof v);
    return v;
}
Rgba store(Lanes v) {
    return {v[0], v[1], v[2], v[3]};
}
Lanes lerp(Lanes a, Lanes b, float t) {
    const Lanes tt = {t, t, t, t};
    return a + tt * (b - a);
}

// One axis of a LINEAR lookup: the texel indices of floor(u) and floor(u) + 1 and frac(u).
// While |u| < kIntegerRange floor is taken in integers (exact: the same value as std::floor).
template <bool Repeat>
[[gnu::always_inline]] inline float linear_axis(double u, int size, int mask, int& i0, int& i1) {
    if (std::fabs(u) < kIntegerRange) {
        long long k = static_cast<long long>(u);
        if (static_cast<double>(k) > u) --k;
        const auto frac = static_cast<float>(u - static_cast<double>(k));
        if constexpr (Repeat) {
            i0 = repeat_index(k, size, mask);
            i1 = i0 + 1 == size ? 0 : i0 + 1;
        } else {
            const long long last = size - 1;
            i0 = static_cast<int>(std::clamp(k, 0LL, last));
            i1 = static_cast<int>(std::clamp(k + 1, 0LL, last));
        }
        return frac;
    }
    const double fu = std::floor(u);
    wrap_pair<Repeat>(fu, size, mask, i0, i1);
    return static_cast<float>(u - fu);
}

// One axis of a NEAREST lookup: the wrapped index of floor(u).
template <bool Repeat>
[[gnu::always_inline]] inline int nearest_axis(double u, int size, int mask) {
    if (std::fabs(u) < kIntegerRange) {
        long long k = static_cast<long long>(u);
        if (static_cast<double>(k) > u) --k;
        if constexpr (Repeat) return repeat_index(k, size, mask);
        return static_cast<int>(std::clamp(k, 0LL, static_cast<long long>(size - 1)));
    }
    return wrap_one<Repeat>(std::floor(u), size, mask);
}

bool fast_wrap(WrapMode m) {
    return m == WrapMode::Repeat || m == WrapMode::ClampToEdge;
}
bool kernel_wrap(WrapMode m) { // the span chain kernel's: also GL_CLAMP
    return fast_wrap(m) || m == WrapMode::Clamp;
}

// One level, one filter (the reference's sample_nearest / sample_linear for dims 2).
template <bool RepeatS, bool RepeatT>
[[gnu::always_inline]] inline Lanes level_lanes(const FastSampler::Level& img, bool linear, float s,
                                                float t) {
    const auto texel = [&img](int i, int j) {
        const std::size_t at = static_cast<std::size_t>(j) * static_cast<std::size_t>(img.width) +
                               static_cast<std::size_t>(i);
        return load(img.codes ? decode_unorm8_texel(img.codes[at]) : img.texels[at]);
    };
    if (!linear) {
        const double u = coordinate(s) * img.width;
        const double v = coordinate(t) * img.height;
        return texel(nearest_axis<RepeatS>(u, img.width, img.mask_w),
                     nearest_axis<RepeatT>(v, img.height, img.mask_h));
    }
    int i0, i1, j0, j1;
    const float alpha =
        linear_axis<RepeatS>(coordinate(s) * img.width - 0.5, img.width, img.mask_w, i0, i1);
    const float beta =
        linear_axis<RepeatT>(coordinate(t) * img.height - 0.5, img.height, img.mask_h, j0, j1);
    const Lanes bottom = lerp(texel(i0, j0), texel(i1, j0), alpha);
    const Lanes top = lerp(texel(i0, j1), texel(i1, j1), alpha);
    return lerp(bottom, top, beta);
}

} // namespace

FastSampler::FastSampler(const Texture& texture, float unit_bias)
    : texture_(&texture), unit_bias_(unit_bias) {
    const SamplerParams& p = texture.params();
    // Bordered images (border 1) go to the reference: it reads their border texels.
    if (!texture.complete() || texture.target() != TextureTarget::Texture2D ||
        !kernel_wrap(p.wrap_s) || !kernel_wrap(p.wrap_t) ||
        texture.image(p.base_level).border() != 0)
        return;
    if (is_depth_texture(texture)) return; // ARB_shadow: depth textures take the reference

    base_ = p.base_level;
    q_ = texture.max_level_used();
    const int last = uses_mipmaps(p.min_filter) ? q_ : base_;
    if (base_ < 0 || last >= Texture::kMaxLevels || last < base_) return;
    for (int k = base_; k <= last; ++k) {
        const TextureImage& img = texture.image(k);
        if (img.empty()) return;
        Level& l = levels_[static_cast<std::size_t>(k)];
        l.texels = img.floats().empty() ? nullptr : img.floats().data();
        l.codes = img.codes().empty() ? nullptr : img.codes().data();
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
    mag_is_min_ = (min_filter_ == MinFilter::Linear && mag_linear_) ||
                  (min_filter_ == MinFilter::Nearest && !mag_linear_);
    const bool rs = p.wrap_s == WrapMode::Repeat, rt = p.wrap_t == WrapMode::Repeat;
    repeat_s_ = rs;
    repeat_t_ = rt;
    clamp_s_ = p.wrap_s == WrapMode::Clamp;
    clamp_t_ = p.wrap_t == WrapMode::Clamp;
    border_ = texture.border_texel();
    state_ready_ = true;
    if (!fast_wrap(p.wrap_s) || !fast_wrap(p.wrap_t)) return; // GL_CLAMP: the kernel's only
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
    const Level& base = s.levels_[static_cast<std::size_t>(s.base_)];
    if (s.mag_is_min_) { // one filter at level_base whatever lambda is: skip it
        for (int l = 0; l < 4; ++l)
            if ((mask >> l) & 1u)
                out[l] =
                    store(level_lanes<RepeatS, RepeatT>(base, s.mag_linear_, str[l].x, str[l].y));
        return;
    }
    // Lane l's derivatives are its row's x difference and its column's y difference (the
    // reference's str[l | 1] - str[l & ~1] and str[l | 2] - str[l & ~2]), so the quad has only
    // four distinct |d(u,v)| lengths: each is computed once, with the reference's expression.
    const auto length = [&s](Vec3 d) { return lod_length(d.x * s.base_w_, d.y * s.base_h_); };
    double row[2] = {0, 0}, column[2] = {0, 0};
    if (mask & 0x3u) row[0] = length(str[1] - str[0]);
    if (mask & 0xCu) row[1] = length(str[3] - str[2]);
    if (mask & 0x5u) column[0] = length(str[2] - str[0]);
    if (mask & 0xAu) column[1] = length(str[3] - str[1]);
    double last_rho = std::numeric_limits<double>::quiet_NaN();
    float last_lambda = 0.0f;
    for (int l = 0; l < 4; ++l) {
        if (!((mask >> l) & 1u)) continue;
        const double rho = std::max(row[l >> 1], column[l & 1]);
        if (!(rho == last_rho)) { // equal rho, equal log2 (NaN never compares equal)
            last_rho = rho;
            last_lambda = static_cast<float>(lod_log2(rho));
        }
        out[l] = store(s.at_lambda<RepeatS, RepeatT>(last_lambda, str[l].x, str[l].y));
    }
}

template <bool RepeatS, bool RepeatT>
FastSampler::Lanes FastSampler::at_lambda(float lambda_base, float s, float t) const {
    const auto at = [&](int level, bool linear) {
        return level_lanes<RepeatS, RepeatT>(levels_[static_cast<std::size_t>(level)], linear, s,
                                             t);
    };
    // final_lod.
    if (std::isnan(lambda_base)) lambda_base = 0.0f;
    const float lambda_f = lambda_base + bias_;
    const double lambda = std::min(std::max(lambda_f, min_lod_), max_lod_);

    if (lambda <= switch_over_) return at(base_, mag_linear_);
    switch (min_filter_) {
    case MinFilter::Nearest:
        return at(base_, false);
    case MinFilter::Linear:
        return at(base_, true);
    case MinFilter::NearestMipmapNearest:
    case MinFilter::LinearMipmapNearest: {
        // eq. 3.27: the level nearest to lambda, ties toward the finer level.
        int d = q_;
        if (lambda <= 0.5)
            d = base_;
        else if (base_ + lambda <= q_ + 0.5)
            d = base_ + static_cast<int>(std::ceil(lambda + 0.5)) - 1;
        return at(d, min_filter_ == MinFilter::LinearMipmapNearest);
    }
    case MinFilter::NearestMipmapLinear:
    case MinFilter::LinearMipmapLinear: {
        // eq. 3.28 - 3.29.
        const bool linear = min_filter_ == MinFilter::LinearMipmapLinear;
        if (base_ + lambda >= q_) return at(q_, linear);
        const int d1 = base_ + static_cast<int>(std::floor(lambda));
        const auto f = static_cast<float>(lambda - std::floor(lambda));
        return lerp(at(d1, linear), at(d1 + 1, linear), f);
    }
    }
    return at(base_, false); // not reached: every MinFilter is handled above
}

} // namespace candela
