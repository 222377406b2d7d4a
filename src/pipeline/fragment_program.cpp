// The general fragment path (fragment_program.hpp): the stage routines and their selection.
#include "fragment_program.hpp"

#include "candela/depth_texture.hpp"
#include "candela/dither.hpp"
#include "candela/pipeline.hpp"
#include "candela/texture_sampling.hpp"
#include "fragment_pipeline.hpp"

#include <algorithm>
#include <span>
#include <string>

namespace candela::pipeline {

namespace {

Rgba lane_color(const FragmentQuad& q, int l) {
    return {q.color[0][l], q.color[1][l], q.color[2][l], q.color[3][l]};
}
void set_lane_color(FragmentQuad& q, int l, Rgba c) {
    q.color[0][l] = c.r;
    q.color[1][l] = c.g;
    q.color[2][l] = c.b;
    q.color[3][l] = c.a;
}
bool alive(const FragmentQuad& q, int l) {
    return (q.mask >> l) & 1u;
}
void kill(FragmentQuad& q, int l) {
    q.mask &= ~(1u << l);
}

// ---- depth ---------------------------------------------------------------------------------

template <CompareFunc F, bool Write>
void depth_stage(FragmentQuad& q, const DrawContext& ctx) {
    const std::uint32_t max = ctx.program->depth_max;
    for (int l = 0; l < 4; ++l) {
        if (!alive(q, l)) continue;
        std::uint32_t* d = ctx.target->depth_row(q.y + (l >> 1)) + q.x + (l & 1);
        const std::uint32_t z = depth_to_fixed(q.z[l], max);
        if (compare(F, z, *d)) {
            if constexpr (Write) *d = z;
        } else {
            kill(q, l);
        }
    }
}

template <bool Write>
QuadFn depth_fn(CompareFunc f) {
    switch (f) {
    case CompareFunc::Never:
        return &depth_stage<CompareFunc::Never, Write>;
    case CompareFunc::Less:
        return &depth_stage<CompareFunc::Less, Write>;
    case CompareFunc::Equal:
        return &depth_stage<CompareFunc::Equal, Write>;
    case CompareFunc::LessEqual:
        return &depth_stage<CompareFunc::LessEqual, Write>;
    case CompareFunc::Greater:
        return &depth_stage<CompareFunc::Greater, Write>;
    case CompareFunc::NotEqual:
        return &depth_stage<CompareFunc::NotEqual, Write>;
    case CompareFunc::GreaterEqual:
        return &depth_stage<CompareFunc::GreaterEqual, Write>;
    case CompareFunc::Always:
        return &depth_stage<CompareFunc::Always, Write>;
    }
    return &depth_stage<CompareFunc::Always, Write>;
}

// ---- shading, colour sum ---------------------------------------------------------------------

template <ShadeModel S, bool Secondary>
void shade_stage(FragmentQuad& q, const DrawContext& ctx) {
    if constexpr (S == ShadeModel::Phong)
        shade_per_fragment(q, ctx);
    else
        shade_from_attributes<Secondary>(q, ctx);
}

void color_sum_stage(FragmentQuad& q, const DrawContext& ctx) {
    color_sum(q, ctx);
}

// ---- texturing -------------------------------------------------------------------------------

// (s/q, t/q, r/q) of every lane, then per lane the derivatives from its row and column partner
// in the quad (every lane holds its own pixel's coordinates, covered or not), the texture
// module's sample (LOD, level selection, filters, cube faces) and the environment chain.
void texture_stage(FragmentQuad& q, const DrawContext& ctx) {
    const FragmentProgram& p = *ctx.program;
    Rgba texels[4][kMaxTextureUnits];
    for (auto& lane : texels) // a disabled unit reads (0,0,0,0) (crossbar); only units
        for (int u = 0; u < p.unit_count; ++u) lane[u] = {0, 0, 0, 0}; // < unit_count are read
    for (int i = 0; i < p.active_count; ++i) {
        const ActiveTexture& at = *p.active[static_cast<std::size_t>(i)];
        Vec3 str[4];
        for (int l = 0; l < 4; ++l) {
            const float inv = 1.0f / q.attr[at.attr + 3][l];
            str[l] = {q.attr[at.attr][l] * inv, q.attr[at.attr + 1][l] * inv,
                      q.attr[at.attr + 2][l] * inv};
        }
        Rgba lane_texels[4];
        at.sampler.sample_quad(str, q.mask, lane_texels); // texture/fast_sampler.hpp
        for (int l = 0; l < 4; ++l)
            if (alive(q, l)) texels[l][at.unit] = lane_texels[l];
    }
    const std::span<const ResolvedTexUnit> units(p.units.data(),
                                                 static_cast<std::size_t>(p.unit_count));
    for (int l = 0; l < 4; ++l) {
        if (!alive(q, l)) continue;
        if (p.fast_env.prepared()) {
            set_lane_color(q, l, p.fast_env.apply(texels[l], lane_color(q, l)));
            continue;
        }
        const Rgba c = apply_texture_env(
            units, std::span<const Rgba>(texels[l], static_cast<std::size_t>(p.unit_count)),
            lane_color(q, l));
        set_lane_color(q, l, c);
    }
}

// ---- fog, alpha test ---------------------------------------------------------------------------

template <bool PerVertex>
void fog_stage(FragmentQuad& q, const DrawContext& ctx) {
    const FogState& fog = ctx.program->fog;
    const int a = ctx.raster.fog;
    for (int l = 0; l < 4; ++l) {
        if (!alive(q, l)) continue;
        const float f = PerVertex ? saturate(q.attr[a][l]) : fog_factor(fog, q.attr[a][l]);
        set_lane_color(q, l, apply_fog(fog.color, f, lane_color(q, l)));
    }
}

// Antialiasing application (spec 3.12): alpha times the fragment's coverage, after fog.
void coverage_stage(FragmentQuad& q, const DrawContext&) {
    if (!q.has_coverage) return;
    for (int l = 0; l < 4; ++l)
        if (alive(q, l)) q.color[3][l] *= q.coverage[l];
}

template <bool Fixed>
void alpha_stage(FragmentQuad& q, const DrawContext& ctx) {
    const FragmentProgram& p = *ctx.program;
    for (int l = 0; l < 4; ++l) {
        if (!alive(q, l)) continue;
        const bool pass = Fixed ? alpha_test_fixed(p.alpha, q.color[3][l], p.alpha_bits)
                                : alpha_test(p.alpha, q.color[3][l]);
        if (!pass) kill(q, l);
    }
}

// ---- stencil and depth (late) -------------------------------------------------------------------

template <bool Depth>
void stencil_depth_stage(FragmentQuad& q, const DrawContext& ctx) {
    const FragmentProgram& p = *ctx.program;
    const StencilFace& face = p.stencil.face(q.front_facing);
    constexpr int kBits = 8;
    for (int l = 0; l < 4; ++l) {
        if (!alive(q, l)) continue;
        const int x = q.x + (l & 1), y = q.y + (l >> 1);
        std::uint8_t& s = ctx.target->stencil_row(y)[x];
        const std::uint32_t stored = s;
        if (!stencil_test(face, stored, kBits)) {
            s = static_cast<std::uint8_t>(stencil_update(face, stored, kBits, false, false));
            kill(q, l);
            continue;
        }
        bool depth_pass = true;
        if constexpr (Depth) {
            std::uint32_t& d = ctx.target->depth_row(y)[x];
            const std::uint32_t z = depth_to_fixed(q.z[l], p.depth_max);
            depth_pass = compare(p.depth_func, z, d);
            if (depth_pass && p.depth_write) d = z;
        }
        s = static_cast<std::uint8_t>(stencil_update(face, stored, kBits, true, depth_pass));
        if (!depth_pass) kill(q, l);
    }
}

// ---- occlusion queries
// ---------------------------------------------------------------------------

// ARB_occlusion_query: the last stage, so the lanes still alive passed every test (no later
// stage discards).
void count_samples_stage(FragmentQuad& q, const DrawContext&) {
    q.samples_passed += static_cast<std::uint64_t>(__builtin_popcount(q.mask));
}

// ---- blend / logic op / dither / mask / store ---------------------------------------------------

enum class StoreMode { Replace, BlendFloat, BlendFixed, Logic };

std::uint8_t keep(bool write, std::uint32_t incoming, std::uint8_t stored) {
    return write ? static_cast<std::uint8_t>(incoming) : stored;
}

// RGBA8 directly on the bytes.
template <StoreMode M>
void store_rgba8(FragmentQuad& q, const DrawContext& ctx) {
    const FragmentProgram& p = *ctx.program;
    for (int l = 0; l < 4; ++l) {
        if (!alive(q, l)) continue;
        const int x = q.x + (l & 1), y = q.y + (l >> 1);
        Rgba8& px = ctx.target->color_row(y)[x];
        Rgba c = clamp01(lane_color(q, l));
        std::uint32_t r, g, b, a;
        if constexpr (M == StoreMode::BlendFixed) {
            const CodeRgba o = blend_fixed<8>(p.blend, p.blend_constant8, to_codes<8>(c),
                                              CodeRgba{px.r, px.g, px.b, px.a});
            r = o.r, g = o.g, b = o.b, a = o.a;
        } else if constexpr (M == StoreMode::Logic) {
            const UColor o =
                logic_op_rgba(p.logic_op, quantize_rgba(c, p.channel_bits, p.dither, x, y),
                              UColor{px.r, px.g, px.b, px.a}, p.channel_bits);
            r = o.r, g = o.g, b = o.b, a = o.a;
        } else {
            if constexpr (M == StoreMode::BlendFloat)
                c = blend(p.blend, c,
                          Rgba{px.r / 255.0f, px.g / 255.0f, px.b / 255.0f, px.a / 255.0f});
            const float t = dither_threshold(p.dither, x, y);
            r = quantize_unorm(c.r, 8, t), g = quantize_unorm(c.g, 8, t);
            b = quantize_unorm(c.b, 8, t), a = quantize_unorm(c.a, 8, t);
        }
        px = {keep(p.mask.r, r, px.r), keep(p.mask.g, g, px.g), keep(p.mask.b, b, px.b),
              keep(p.mask.a, a, px.a)};
    }
}

// A channel's integer code for the logic op: the stored code of an exactly representable value
// (threshold 0.5) or the dithered quantization of a fragment's; sRGB channels use the encoding.
std::uint32_t logic_code(const PixelFormatInfo& info, int i, float v, float threshold) {
    const int bits = info.channels[static_cast<std::size_t>(i)].bits;
    if (info.srgb && i < 3) return srgb8_encode(v);
    return quantize_unorm(v, bits, threshold);
}
float from_logic_code(const PixelFormatInfo& info, int i, std::uint32_t code) {
    const int bits = info.channels[static_cast<std::size_t>(i)].bits;
    if (info.srgb && i < 3) return srgb8_decode(static_cast<std::uint8_t>(code));
    return static_cast<float>(code) / static_cast<float>((1u << bits) - 1u);
}

// Any format, through pack / unpack (sRGB: blending sees linear values, the store encodes).
template <StoreMode M>
void store_generic(FragmentQuad& q, const DrawContext& ctx) {
    const FragmentProgram& p = *ctx.program;
    const PixelFormatInfo& info = *p.format;
    const auto bpp = static_cast<std::size_t>(info.bytes_per_pixel);
    const bool need_dst = M != StoreMode::Replace || !p.mask.all();
    for (int l = 0; l < 4; ++l) {
        if (!alive(q, l)) continue;
        const int x = q.x + (l & 1), y = q.y + (l >> 1);
        const std::span<std::byte> bytes(ctx.target->color_bytes(x, y), bpp);
        Rgba c = lane_color(q, l);
        if (p.clamp) c = clamp01(c);
        const Rgba dst = need_dst ? unpack(info.format, bytes) : Rgba{};
        if constexpr (M == StoreMode::BlendFloat) c = blend(p.blend, c, dst, p.blend_clamp);
        if constexpr (M == StoreMode::Logic) {
            const float dithered = dither_threshold(p.dither, x, y);
            float v[4] = {c.r, c.g, c.b, c.a};
            const float d[4] = {dst.r, dst.g, dst.b, dst.a};
            for (int i = 0; i < 4; ++i) {
                const int bits = info.channels[static_cast<std::size_t>(i)].bits;
                if (bits <= 0) continue;
                const float t = dithers_channel(bits) ? dithered : 0.5f;
                const std::uint32_t code = logic_op_bits(p.logic_op, logic_code(info, i, v[i], t),
                                                         logic_code(info, i, d[i], 0.5f), bits);
                v[i] = from_logic_code(info, i, code);
            }
            c = {v[0], v[1], v[2], v[3]};
        } else if (p.dither) {
            c = dither_for_format(info, c, x, y);
        }
        if (!p.mask.all()) c = apply_color_mask(p.mask, c, dst);
        pack(info.format, c, bytes, PackOptions{p.clamp});
    }
}

QuadFn shade_fn(ShadeModel s, bool secondary) {
    switch (s) {
    case ShadeModel::Flat:
        return secondary ? &shade_stage<ShadeModel::Flat, true>
                         : &shade_stage<ShadeModel::Flat, false>;
    case ShadeModel::Smooth:
        return secondary ? &shade_stage<ShadeModel::Smooth, true>
                         : &shade_stage<ShadeModel::Smooth, false>;
    case ShadeModel::Phong:
        return &shade_stage<ShadeModel::Phong, true>;
    }
    return &shade_stage<ShadeModel::Smooth, false>;
}

void push(FragmentProgram& p, QuadFn f) {
    p.stages[static_cast<std::size_t>(p.stage_count++)] = f;
}

// The span chain kernel's reading of the program (FragmentProgram::span_chain): `on` when the
// stages are, in order, ones it implements.
SpanChain span_chain_of(const FragmentProgram& p, const StateKey& key, const RenderState& state) {
    SpanChain c;
    const FragmentState& f = state.fragment;
    const auto shade = static_cast<ShadeModel>(key.shade);
    if (shade == ShadeModel::Phong || p.format == nullptr ||
        (p.format->format != PixelFormat::Rgba8 && p.format->format != PixelFormat::Rgb565 &&
         p.format->format != PixelFormat::Rgba32F) ||
        (p.depth_on && p.depth_max == kDepth32FMax))
        return c;
    // A partial colour mask: RGBA8 keeps the masked bytes; the other formats take the quad chain.
    if (!(p.mask.all() || p.mask.none()) && p.format->format != PixelFormat::Rgba8) return c;
    c.write_mask = (p.mask.r ? 0xFFu : 0u) | (p.mask.g ? 0xFF00u : 0u) |
                   (p.mask.b ? 0xFF0000u : 0u) | (p.mask.a ? 0xFF000000u : 0u);
    c.rgb565 = p.format->format == PixelFormat::Rgb565;
    c.rgba32f = p.format->format == PixelFormat::Rgba32F;
    c.dither = p.dither;
    c.thresholds = &dither_thresholds(p.dither);
    c.clamp = p.clamp;
    if (p.dither && !c.rgb565) return c; // (RGBA8 is never dithered: dither.hpp)
    // Textures: every sampling unit prepared, and the environment chain FastTexEnv's, unit for
    // unit.
    if (p.active_count > 0 && (!p.fast_env.prepared() || p.fast_env.count() != p.active_count))
        return c;
    for (int u = 0; u < p.active_count; ++u) {
        const ActiveTexture& at = *p.active[static_cast<std::size_t>(u)];
        if (!at.sampler.state_ready() || p.fast_env.unit(u).index != at.unit) return c;
        c.env[static_cast<std::size_t>(u)] = p.fast_env.unit(u);
        const FastSampler::Prepared sp = at.sampler.prepared_state();
        const int last = uses_mipmaps(sp.min_filter) ? sp.q : sp.base;
        for (int k = sp.base; k <= last; ++k) { // repeat wraps by masks: power-of-two sizes
            const FastSampler::Level& l = (*sp.levels)[static_cast<std::size_t>(k)];
            if ((sp.repeat_s && l.mask_w < 0) || (sp.repeat_t && l.mask_h < 0)) return c;
        }
    }
    c.units = p.active_count;
    int i = 0;
    const auto next = [&p, &i](QuadFn fn) {
        if (i < p.stage_count && p.stages[static_cast<std::size_t>(i)] == fn) return ++i, true;
        return false;
    };
    const QuadFn depth = p.depth_on ? depth_stage_fn(p.depth_func, p.depth_write) : nullptr;
    c.early_depth = p.depth_on && next(depth);
    if (!next(shade_fn(shade, key.color_sum))) return c;
    if (c.units > 0 && !next(&texture_stage)) return c;
    c.color_sum = next(&color_sum_stage);
    if (f.fog.enabled) {
        if (!next(key.fog_per_vertex ? &fog_stage<true> : &fog_stage<false>)) return c;
        c.fog = key.fog_per_vertex              ? SpanChain::Fog::PerVertex
                : f.fog.mode == FogMode::Linear ? SpanChain::Fog::Linear
                : f.fog.mode == FogMode::Exp    ? SpanChain::Fog::Exp
                                                : SpanChain::Fog::Exp2;
    }
    c.alpha_test = p.alpha_bits == 8 && next(&alpha_stage<true>);
    c.stencil = p.stencil_on && next(stencil_depth_stage_fn(p.depth_on));
    if (p.stencil_on && !c.stencil) return c;
    c.late_depth = !c.stencil && p.depth_on && !c.early_depth && next(depth);
    if (p.depth_on && !c.early_depth && !c.late_depth && !c.stencil) return c;
    c.store = !p.mask.none();
    if (c.rgb565 || c.rgba32f) { // the replacing store (their blending is in float: the quad chain)
        if (c.store && !next(&store_generic<StoreMode::Replace>)) return c;
    } else {
        c.blend = c.store && next(&store_rgba8<StoreMode::BlendFixed>);
        if (c.store && !c.blend && !next(&store_rgba8<StoreMode::Replace>)) return c;
    }
    c.count = next(&count_samples_stage);
    c.on = i == p.stage_count;
    return c;
}
} // namespace

void push_stage(FragmentProgram& p, QuadFn f) {
    push(p, f);
}
QuadFn depth_stage_fn(CompareFunc f, bool write) {
    return write ? depth_fn<true>(f) : depth_fn<false>(f);
}
QuadFn stencil_depth_stage_fn(bool depth) {
    return depth ? &stencil_depth_stage<true> : &stencil_depth_stage<false>;
}

const DitherThresholds& dither_thresholds(bool dither) {
    static constexpr auto make = [](bool d) {
        DitherThresholds t{};
        for (int y = 0; y < 4; ++y)
            for (std::size_t x = 0; x < t[0].size(); ++x)
                t[static_cast<std::size_t>(y)][x] = dither_threshold(d, static_cast<int>(x), y);
        return t;
    };
    static constexpr DitherThresholds kOn = make(true), kOff = make(false);
    return dither ? kOn : kOff;
}

void process_chain(FragmentQuad& q, const DrawContext& ctx) {
    const FragmentProgram& p = *ctx.program;
    for (int i = 0; i < p.stage_count; ++i) {
        p.stages[static_cast<std::size_t>(i)](q, ctx);
        if (!q.mask) return;
    }
}

FragmentProgram make_fragment_program(const RenderState& state, const StateKey& key,
                                      const RasterLayout& raster, const Framebuffer& target,
                                      FragmentOptions options) {
    const FragmentState& f = state.fragment;
    FragmentProgram p;

    // Texturing: the units that sample, and every unit's combiner up to the last of them,
    // resolved now (legacy modes reduced for the bound base format).
    for (std::size_t u = 0; u < kMaxTextureUnits; ++u) {
        if (!state.samples_texture(u) || raster.tex[u] < 0) continue;
        const Texture* t = f.textures[u].texture.get();
        p.active[static_cast<std::size_t>(p.active_count++)].emplace(
            ActiveTexture{t, static_cast<int>(u), raster.tex[u], f.textures[u].lod_bias,
                          FastSampler(*t, f.textures[u].lod_bias)});
        p.unit_count = static_cast<int>(u) + 1;
    }
    try {
        for (std::size_t u = 0; u < static_cast<std::size_t>(p.unit_count); ++u) {
            const bool on = state.samples_texture(u);
            const TexUnitEnv& env = f.tex_env[u];
            if (on && env.mode == TexEnvMode::Combine)
                validate_combiner(env.combiner, kMaxTextureUnits);
            p.units[u] = resolve_tex_unit( // depth textures: their DEPTH_TEXTURE_MODE's base
                env, on, on ? environment_base_format(*f.textures[u].texture) : BaseFormat::Rgba);
        }
    } catch (const FragmentStateError& e) {
        throw DrawError(std::string("draw: texture environment: ") + e.what());
    }
    p.fast_env = FastTexEnv(std::span<const ResolvedTexUnit>(
        p.units.data(), static_cast<std::size_t>(p.unit_count))); // texturing fast path

    // Fog: FogState::source mirrors fog_coord.source (the vertex stage computes the coordinate).
    p.fog = f.fog;
    if (f.fog.enabled) {
        const FogSource want = state.fog_coord.source == FogCoordSource::FogCoordinate
                                   ? FogSource::FogCoord
                                   : FogSource::FragmentDepth;
        if (f.fog.source != want)
            throw DrawError("draw: fragment.fog.source does not match fog_coord.source");
    }

    const PixelFormatInfo& info = target.format_info();
    const bool unorm = info.type == ChannelType::Unorm;
    p.format = &info;
    p.alpha = f.alpha_test;
    p.alpha_bits = unorm ? info.channels[3].bits : 0;

    p.stencil = f.stencil;
    p.stencil_on = f.stencil.enabled && target.has_stencil(); // no buffer: the test passes
    p.depth_on = key.depth_test;
    p.depth_func = static_cast<CompareFunc>(key.depth_func);
    p.depth_write = key.depth_write;
    p.depth_max = target.depth_max();

    p.clamp = unorm || f.clamp_fragment_color;
    p.blend = f.blend;
    p.blend_clamp = p.clamp ? BlendClamp::Clamp : BlendClamp::None;
    p.blend_constant8 = to_codes<8>(f.blend.color);
    p.logic_op = f.logic_op;
    p.channel_bits = {info.channels[0].bits, info.channels[1].bits, info.channels[2].bits,
                      info.channels[3].bits};
    p.mask = f.color_mask;
    // Dithering only matters for the few-bit channels (dither.hpp); an RGBA8 target then keeps
    // the exact fixed-point blend.
    p.dither = f.dither && info.type == ChannelType::Unorm && !info.srgb &&
               std::any_of(info.channels.begin(), info.channels.end(),
                           [](const ChannelLayout& c) { return dithers_channel(c.bits); });
    if (key.index_mode) {    // colour-index mode: its own chain (fragment_index.cpp)
        p.dither = f.dither; // index fractions are always dithered (quantize_index)
        make_index_stages(p, state, key, target);
        if (state.count_samples) push(p, &count_samples_stage); // ARB_occlusion_query
        return p;
    }

    // The chain.
    const bool can_discard = f.alpha_test.enabled || p.stencil_on;
    if (p.depth_on && !can_discard)
        push(p, p.depth_write ? depth_fn<true>(p.depth_func) : depth_fn<false>(p.depth_func));
    const auto shade = static_cast<ShadeModel>(key.shade);
    push(p, shade_fn(shade, key.color_sum));
    if (p.active_count > 0) push(p, &texture_stage);
    if (key.color_sum || shade == ShadeModel::Phong) push(p, &color_sum_stage);
    if (f.fog.enabled) push(p, key.fog_per_vertex ? &fog_stage<true> : &fog_stage<false>);
    if (state.needs_coverage()) push(p, &coverage_stage);
    if (f.alpha_test.enabled) push(p, p.alpha_bits > 0 ? &alpha_stage<true> : &alpha_stage<false>);
    if (p.stencil_on)
        push(p, p.depth_on ? &stencil_depth_stage<true> : &stencil_depth_stage<false>);
    else if (p.depth_on && can_discard)
        push(p, p.depth_write ? depth_fn<true>(p.depth_func) : depth_fn<false>(p.depth_func));
    if (!p.mask.none()) {
        const bool logic = f.logic_op_enabled && unorm; // no logic op on float buffers (GL 3.0)
        if (info.format == PixelFormat::Rgba8) {
            if (logic)
                push(p, &store_rgba8<StoreMode::Logic>);
            else if (!f.blend.enabled)
                push(p, &store_rgba8<StoreMode::Replace>);
            else if (options.fixed_point_blend && !p.dither)
                push(p, &store_rgba8<StoreMode::BlendFixed>);
            else
                push(p, &store_rgba8<StoreMode::BlendFloat>);
        } else {
            if (logic)
                push(p, &store_generic<StoreMode::Logic>);
            else if (f.blend.enabled && !(f.logic_op_enabled && !unorm))
                push(p, &store_generic<StoreMode::BlendFloat>);
            else
                push(p, &store_generic<StoreMode::Replace>);
        }
    }
    if (state.count_samples) push(p, &count_samples_stage); // ARB_occlusion_query
    p.span_chain = span_chain_of(p, key, state);
    return p;
}

bool stores_rgba8_unchanged(const FragmentProgram& p) {
    return p.stage_count == 2 && p.stages[0] == shade_fn(ShadeModel::Smooth, false) &&
           p.stages[1] == &store_rgba8<StoreMode::Replace> && p.mask.all() && !p.dither;
}

} // namespace candela::pipeline
