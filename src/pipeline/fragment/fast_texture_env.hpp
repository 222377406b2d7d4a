#pragma once
// The texture environment chain specialized per draw for the common legacy setups (the fast
// path of apply_texture_env, bit-identical to it).
//
// A unit qualifies when its resolved combiner is REPLACE, MODULATE or ADD for both RGB and alpha
// (RGB also INTERPOLATE, with a colour or an alpha as its third argument), reads only TEXTURE and
// PREVIOUS with the plain operands (SRC_COLOR / SRC_ALPHA), at scale 1: that is every legacy
// REPLACE, MODULATE, ADD and DECAL reduction, for every base format. combine() then computes
// saturate(1 * a0), saturate(1 * (a0 * a1)), saturate(1 * (a0 + a1)) or
// saturate(1 * (a0 * a2 + a1 * (1 - a2))) per channel, which is what this evaluates (1 * x is x
// exactly). A chain with any other enabled unit is not
// prepared and the caller runs apply_texture_env.

#include "candela/saturate.hpp"
#include "candela/texture_env.hpp"

#include <array>
#include <span>

namespace candela {

class FastTexEnv {
  public:
    FastTexEnv() = default;
    explicit FastTexEnv(std::span<const ResolvedTexUnit> units);

    bool prepared() const { return prepared_; }
    /// One unit, RGB and alpha TEXTURE * PREVIOUS (saturated): apply() is that product.
    bool modulates_one() const { return prepared_ && modulate_one_; }

    /// The chain's result for unit texels `texels` (indexed by unit) and the primary colour.
    /// Only valid when prepared().
    Rgba apply(const Rgba* texels, Rgba primary) const {
        if (modulate_one_) { // the commonest: one unit, MODULATE of an RGBA-like texture
            const Rgba& t = texels[units_[0].index];
            return {saturate(t.r * primary.r), saturate(t.g * primary.g), saturate(t.b * primary.b),
                    saturate(t.a * primary.a)};
        }
        return apply_chain(texels, primary);
    }

    struct Unit {
        int index = 0;                              // the texture unit
        bool rgb_modulate = false, rgb_add = false; // none of the three: REPLACE
        bool rgb_interpolate = false; // a0 a2 + a1 (1 - a2), a2 a colour or (arg2_alpha) an alpha
        bool rgb_arg2_alpha = false;
        bool alpha_modulate = false, alpha_add = false;
        // Source of argument 0 / 1 / 2: TEXTURE, else PREVIOUS.
        bool rgb_src_texture[3] = {true, true, true};
        bool alpha_src_texture[2] = {true, true};
    };

    /// The enabled units in order (count() of them), when prepared().
    int count() const { return count_; }
    const Unit& unit(int k) const { return units_[static_cast<std::size_t>(k)]; }

  private:
    Rgba apply_chain(const Rgba* texels, Rgba primary) const;

    bool prepared_ = false;
    bool modulate_one_ = false; // one unit, RGB and alpha = TEXTURE * PREVIOUS
    int count_ = 0;             // enabled units, in order
    std::array<Unit, kMaxTextureUnits> units_{};
};

} // namespace candela
