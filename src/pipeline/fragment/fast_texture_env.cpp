// The specialized texture environment chain (fast_texture_env.hpp); tested against
// apply_texture_env in tests/texture/fast_sampler_test.cpp.

#include "pipeline/fragment/fast_texture_env.hpp"

#include "candela/saturate.hpp"

namespace candela {

namespace {

// Argument i of a REPLACE / MODULATE function: TEXTURE or PREVIOUS, unit 0 of the crossbar unused.
bool plain_source(const CombineArg& a, bool& is_texture) {
    is_texture = a.source == CombineSource::Texture;
    return a.source == CombineSource::Texture || a.source == CombineSource::Previous;
}

bool simple_unit(const CombinerSetup& s, FastTexEnv::Unit& u) {
    if (s.rgb_scale != CombineScale::One || s.alpha_scale != CombineScale::One) return false;
    if (s.rgb_func != CombineFunc::Replace && s.rgb_func != CombineFunc::Modulate &&
        s.rgb_func != CombineFunc::Add && s.rgb_func != CombineFunc::Interpolate)
        return false;
    if (s.alpha_func != CombineAlphaFunc::Replace && s.alpha_func != CombineAlphaFunc::Modulate &&
        s.alpha_func != CombineAlphaFunc::Add)
        return false;
    u.rgb_modulate = s.rgb_func == CombineFunc::Modulate;
    u.rgb_add = s.rgb_func == CombineFunc::Add;
    u.rgb_interpolate = s.rgb_func == CombineFunc::Interpolate;
    u.alpha_modulate = s.alpha_func == CombineAlphaFunc::Modulate;
    u.alpha_add = s.alpha_func == CombineAlphaFunc::Add;
    const int rgb_args = u.rgb_interpolate ? 3 : (u.rgb_modulate || u.rgb_add ? 2 : 1);
    const int alpha_args = u.alpha_modulate || u.alpha_add ? 2 : 1;
    for (int i = 0; i < rgb_args; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (!plain_source(s.rgb_src[k], u.rgb_src_texture[k])) return false;
        if (i == 2 && s.rgb_operand[k] == OperandRgb::SrcAlpha) { // the interpolation weight
            u.rgb_arg2_alpha = true;
            continue;
        }
        if (s.rgb_operand[k] != OperandRgb::SrcColor) return false;
    }
    for (int i = 0; i < alpha_args; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (!plain_source(s.alpha_src[k], u.alpha_src_texture[k]) ||
            s.alpha_operand[k] != OperandAlpha::SrcAlpha)
            return false;
    }
    return true;
}

} // namespace

FastTexEnv::FastTexEnv(std::span<const ResolvedTexUnit> units) {
    if (units.size() > static_cast<std::size_t>(kMaxTextureUnits)) return;
    for (std::size_t i = 0; i < units.size(); ++i) {
        if (!units[i].enabled) continue; // the reference skips it: Cv = Cp
        Unit u;
        u.index = static_cast<int>(i);
        if (!simple_unit(units[i].combiner, u)) return;
        units_[static_cast<std::size_t>(count_++)] = u;
    }
    prepared_ = true;
    const Unit& u = units_[0];
    modulate_one_ = count_ == 1 && u.rgb_modulate && u.alpha_modulate && u.rgb_src_texture[0] &&
                    !u.rgb_src_texture[1] && u.alpha_src_texture[0] && !u.alpha_src_texture[1];
}

Rgba FastTexEnv::apply_chain(const Rgba* texels, Rgba primary) const {
    Rgba color = primary;
    for (int k = 0; k < count_; ++k) {
        const Unit& u = units_[static_cast<std::size_t>(k)];
        const Rgba& t = texels[u.index];
        const Rgba prev = color;
        const Rgba& r0 = u.rgb_src_texture[0] ? t : prev;
        const Rgba& a0 = u.alpha_src_texture[0] ? t : prev;
        if (u.rgb_modulate) {
            const Rgba& r1 = u.rgb_src_texture[1] ? t : prev;
            color.r = saturate(r0.r * r1.r);
            color.g = saturate(r0.g * r1.g);
            color.b = saturate(r0.b * r1.b);
        } else if (u.rgb_add) {
            const Rgba& r1 = u.rgb_src_texture[1] ? t : prev;
            color.r = saturate(r0.r + r1.r);
            color.g = saturate(r0.g + r1.g);
            color.b = saturate(r0.b + r1.b);
        } else if (u.rgb_interpolate) {
            const Rgba& r1 = u.rgb_src_texture[1] ? t : prev;
            const Rgba& r2 = u.rgb_src_texture[2] ? t : prev;
            const auto lerp = [](float a0, float a1, float a2) {
                return saturate(a0 * a2 + a1 * (1 - a2));
            };
            color.r = lerp(r0.r, r1.r, u.rgb_arg2_alpha ? r2.a : r2.r);
            color.g = lerp(r0.g, r1.g, u.rgb_arg2_alpha ? r2.a : r2.g);
            color.b = lerp(r0.b, r1.b, u.rgb_arg2_alpha ? r2.a : r2.b);
        } else {
            color.r = saturate(r0.r);
            color.g = saturate(r0.g);
            color.b = saturate(r0.b);
        }
        if (u.alpha_modulate) {
            const Rgba& a1 = u.alpha_src_texture[1] ? t : prev;
            color.a = saturate(a0.a * a1.a);
        } else if (u.alpha_add) {
            const Rgba& a1 = u.alpha_src_texture[1] ? t : prev;
            color.a = saturate(a0.a + a1.a);
        } else {
            color.a = saturate(a0.a);
        }
    }
    return color;
}

} // namespace candela
