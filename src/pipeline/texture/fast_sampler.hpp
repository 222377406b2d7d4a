#pragma once
// A texture sampler prepared once per draw: the fast path of the scalar reference sample()
// (texture_sampling.hpp), giving bit-identical results.
//
// What it covers: complete 2D textures whose wrap modes are REPEAT or CLAMP_TO_EDGE, with every
// min / mag filter. Per draw it hoists what the reference recomputes per fragment (completeness,
// the level images, max_level_used, the bias sum, the switch-over c, the filter and wrap choice);
// per fragment it keeps the reference's arithmetic in the same order (lambda from lod_length and
// lod_log2 in double, level selection, wrapping, the float lerps), so every result is the
// reference's. REPEAT on a power-of-two level wraps with a mask. Anything else (1D, cube maps,
// CLAMP, CLAMP_TO_BORDER, MIRRORED_REPEAT, incomplete textures, depth textures) samples through the
// reference.

#include "candela/math.hpp"
#include "candela/texture.hpp"

#include <array>

namespace candela {

class FastSampler {
  public:
    FastSampler() = default;
    /// Prepare `texture` for one draw (it must outlive the sampler and stay unchanged).
    FastSampler(const Texture& texture, float unit_bias);

    /// The four lanes of a 2x2 quad (lane l at x + (l & 1), y + (l >> 1)); every lane holds its
    /// own pixel's (s, t, r). Lanes whose bit is set in `mask` get the texel the reference
    /// sample(texture, str[l], derivatives from the row / column partner, unit_bias) gives; the
    /// others are left unchanged.
    void sample_quad(const Vec3 (&str)[4], unsigned mask, Rgba (&out)[4]) const {
        fn_(*this, str, mask, out);
    }

    /// Whether the prepared path is used (false: every lane goes through the reference).
    bool prepared() const { return fn_ != &reference_quad; }

    using Lanes = float __attribute__((vector_size(16))); // an Rgba in one vector (GCC, Clang)

    struct Level {
        const Rgba* texels = nullptr;
        int width = 0, height = 0;
        int mask_w = -1, mask_h = -1; // size - 1 for a power-of-two size, else -1
    };

    /// What the prepared path decided for the draw, for samplers that repeat its arithmetic
    /// lane by lane (textured_span_kernel.cpp). Valid when prepared().
    struct Prepared {
        const std::array<Level, Texture::kMaxLevels>* levels = nullptr;
        double base_w = 0, base_h = 0;
        float bias = 0, min_lod = 0, max_lod = 0, switch_over = 0;
        int base = 0, q = 0;
        MinFilter min_filter = MinFilter::Nearest;
        bool mag_linear = false, mag_is_min = false;
        bool repeat_s = false, repeat_t = false; // else CLAMP_TO_EDGE
    };
    Prepared prepared_state() const {
        return {&levels_, base_w_, base_h_,     bias_,       min_lod_,    max_lod_,  switch_over_,
                base_,    q_,      min_filter_, mag_linear_, mag_is_min_, repeat_s_, repeat_t_};
    }

  private:
    using QuadFn = void (*)(const FastSampler&, const Vec3 (&)[4], unsigned, Rgba (&)[4]);
    static void reference_quad(const FastSampler& s, const Vec3 (&str)[4], unsigned mask,
                               Rgba (&out)[4]);
    template <bool RepeatS, bool RepeatT>
    static void prepared_quad(const FastSampler& s, const Vec3 (&str)[4], unsigned mask,
                              Rgba (&out)[4]);
    template <bool RepeatS, bool RepeatT>
    Lanes at_lambda(float lambda_base, float s, float t) const;

    QuadFn fn_ = &reference_quad;
    const Texture* texture_ = nullptr;
    float unit_bias_ = 0.0f;
    // Prepared state (valid when fn_ is a prepared_quad).
    std::array<Level, Texture::kMaxLevels> levels_{};
    double base_w_ = 0, base_h_ = 0;
    float bias_ = 0.0f; // final_lod's clamped, NaN-free bias sum
    float min_lod_ = 0, max_lod_ = 0;
    float switch_over_ = 0;
    int base_ = 0, q_ = 0;
    MinFilter min_filter_ = MinFilter::Nearest;
    bool mag_linear_ = false;
    bool mag_is_min_ = false; // no mipmaps and one filter for both: lambda chooses nothing
    bool repeat_s_ = false, repeat_t_ = false;
};

} // namespace candela
