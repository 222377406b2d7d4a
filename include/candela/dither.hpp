#pragma once
// Dithering (spec 4.1.9) and the final quantisation of a colour component to n bits (2.14.9).
// DITHER is enabled in GL's initial state. Off: round to nearest of clamp(v)*(2^n-1), exactly.
// On: ordered dither with the 4x4 Bayer matrix: floor(v*(2^n-1) + t(x,y)) with threshold
// t = (bayer[y mod 4][x mod 4] + 0.5) / 16 in (0,1), so the result is one of the two representable
// values nearest v (at most 1 LSB from the undithered result) and a 4x4 block averages to v.

#include "candela/color.hpp"
#include "candela/fragment_error.hpp"
#include "candela/logic_op.hpp"
#include "candela/saturate.hpp"

#include <cstdint>

namespace candela {

/// The classic 4x4 Bayer index matrix (row = y mod 4, column = x mod 4).
inline constexpr int kBayer4[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

/// Candela's dithering is ordered and applies to channels narrower than this many bits. Spec
/// 4.1.9 leaves the algorithm to the implementation; at 8 bits and more a 1-LSB dither is
/// invisible, so those channels round to nearest as if DITHER were off (as Mesa's llvmpipe does),
/// while few-bit buffers (5-6-5, 4-4-4-4, 5-5-5-1, the 2-bit alpha of RGB10_A2) get the dither
/// that keeps their gradients from banding.
inline constexpr int kDitherBelowBits = 8;

/// Whether a unorm channel of `bits` bits is dithered while DITHER is enabled.
constexpr bool dithers_channel(int bits) {
    return bits > 0 && bits < kDitherBelowBits;
}

/// The dither threshold at window pixel (x, y): (bayer + 0.5) / 16; 0.5 when dithering is off.
constexpr float dither_threshold(bool dither, int x, int y) {
    return dither ? (static_cast<float>(kBayer4[y & 3][x & 3]) + 0.5f) / 16.0f : 0.5f;
}

/// One component in [0,1] (clamped here; NaN -> 0) to an n-bit unorm value, 1 <= bits <= 16.
/// Throws FragmentStateError for bits outside [1, 16].
constexpr std::uint32_t quantize_unorm(float v, int bits, float threshold) {
    if (bits < 1 || bits > 16) throw FragmentStateError("quantize_unorm: bits must be in [1, 16]");
    const std::uint32_t max = (1u << bits) - 1u;
    // In double the product of a float and a 16-bit integer and the sum with the threshold (a
    // multiple of 1/32) are exact, so the floor is the exact rounding of the float value.
    const double scaled = static_cast<double>(saturate(v)) * max + threshold;
    const auto k = static_cast<std::uint32_t>(scaled); // floor: scaled >= 0
    return k > max ? max : k;
}

/// A colour to integer components for a buffer with the given channel bits (0 = absent -> 0);
/// with `dither`, the channels dithers_channel() selects are dithered.
constexpr UColor quantize_rgba(Rgba c, ChannelBits bits, bool dither, int x, int y) {
    const float t = dither_threshold(dither, x, y);
    auto q = [t](float v, int n) {
        return n <= 0 ? 0u : quantize_unorm(v, n, dithers_channel(n) ? t : 0.5f);
    };
    return {q(c.r, bits.r), q(c.g, bits.g), q(c.b, bits.b), q(c.a, bits.a)};
}

/// A colour index with fraction to an integer index: floor(index + threshold), then masked to the
/// buffer's index bits (1..32; others throw FragmentStateError). Negative or NaN indices become 0.
constexpr std::uint32_t quantize_index(float index, int bits, bool dither, int x, int y) {
    if (bits < 1 || bits > 32) throw FragmentStateError("quantize_index: bits must be in [1, 32]");
    const float v = index + dither_threshold(dither, x, y);
    const std::uint32_t mask = bits >= 32 ? ~0u : (1u << bits) - 1u;
    if (!(v >= 0)) return 0;
    if (v >= 4294967296.0f) return mask; // beyond 32 bits: saturate rather than overflow
    return static_cast<std::uint32_t>(v) & mask;
}

} // namespace candela
