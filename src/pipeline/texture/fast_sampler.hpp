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
#include <cstdint>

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
    /// Whether prepared_state() is valid: the prepared cases and GL_CLAMP, which only the span
    /// chain kernel implements (its LINEAR filter reads the border colour).
    bool state_ready() const { return state_ready_; }

    using Lanes = float __attribute__((vector_size(16))); // an Rgba in one vector (GCC, Clang)

    struct Level {
        const Rgba* texels = nullptr;         // the level's floats, or
        const std::uint32_t* codes = nullptr; // its RGBA8 code words (stores_unorm8)
        int width = 0, height = 0;
        int mask_w = -1, mask_h = -1; // size - 1 for a power-of-two size, else -1
    };

    /// What the prepared path decided for the draw, for samplers that repeat its arithmetic
    /// lane by lane (chain_span_kernel.cpp). Valid when state_ready().
    struct Prepared {
        const std::array<Level, Texture::kMaxLevels>* levels = nullptr;
        double base_w = 0, base_h = 0;
        float bias = 0, min_lod = 0, max_lod = 0, switch_over = 0;
        int base = 0, q = 0;
        MinFilter min_filter = MinFilter::Nearest;
        bool mag_linear = false, mag_is_min = false;
        bool repeat_s = false, repeat_t = false; // else CLAMP_TO_EDGE or CLAMP
        bool clamp_s = false, clamp_t = false;   // GL_CLAMP: s in [0, 1], LINEAR reaches the border
        Rgba border{};                           // the texture's border texel
    };
    Prepared prepared_state() const {
        Prepared p;
        p.levels = &levels_;
        p.base_w = base_w_;
        p.base_h = base_h_;
        p.bias = bias_;
        p.min_lod = min_lod_;
        p.max_lod = max_lod_;
        p.switch_over = switch_over_;
        p.base = base_;
        p.q = q_;
        p.min_filter = min_filter_;
        p.mag_linear = mag_linear_;
        p.mag_is_min = mag_is_min_;
        p.repeat_s = repeat_s_;
        p.repeat_t = repeat_t_;
        p.clamp_s = clamp_s_;
        p.clamp_t = clamp_t_;
        p.border = border_;
        return p;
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
    bool clamp_s_ = false, clamp_t_ = false;
    Rgba border_{};
    bool state_ready_ = false;
};

} // namespace candela
