#pragma once
// The accumulation buffer's operations on runs of channels in SIMD (Highway, run-time dispatch):
// the fast form of AccumBuffer's per-pixel float arithmetic for 8-bit colour buffers, bit for bit
// the same (decode c / 32767, the op in float, encode round(clamp(v, -1, 1) * 32767) ties up,
// NaN -> 0). A channel is a channel: RGBA order does not matter, so runs are flat arrays.

#include <cstddef>
#include <cstdint>

namespace candela::accum_kernel {

/// ACCUM (load false): cells[i] = encode(decode(cells[i]) + value * (colors[i] / 255));
/// LOAD (load true): cells[i] = encode(value * (colors[i] / 255)); i < count.
void accumulate_unorm8(std::int16_t* cells, const std::uint8_t* colors, std::size_t count,
                       float value, bool load);
/// ADD (mult false): encode(decode(c) + value); MULT (mult true): encode(decode(c) * value).
void add_or_mult(std::int16_t* cells, std::size_t count, float value, bool mult);
/// RETURN into 8-bit channels: out[i] = unorm8(clamp(value * decode(cells[i]), 0, 1)).
void return_unorm8(const std::int16_t* cells, std::uint8_t* out, std::size_t count, float value);

} // namespace candela::accum_kernel
