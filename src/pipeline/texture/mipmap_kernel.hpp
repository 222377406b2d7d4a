#pragma once
// GENERATE_MIPMAP's 2x2 box for 8-bit texture formats in SIMD (Highway, run-time dispatch): one
// row of the level below from two rows of the level above, all as RGBA8 code words (texture.hpp),
// bit for bit what box_2x2 then the format's conversion give (texture.cpp): each code's value
// k / 255, ((a + b) + c + d) * 0.25 per channel, then the 8-bit quantization (clamp,
// floor(v * 255 + 0.5) in double). For every base format of precision Bits8 the four channels
// quantize alike (the expanded texels repeat L / I and hold alpha 1 or colour 0 exactly), so one
// routine serves them all.

#include <cstddef>
#include <cstdint>

namespace candela::mipmap_kernel {

/// out[i] for i < count from texels 2i and 2i + 1 of row0 (a, b) and of row1 (c, d): both rows
/// hold at least 2 * count texels (row1 may be row0 for a source one row high).
void box_row_codes(const std::uint32_t* row0, const std::uint32_t* row1, std::uint32_t* out,
                   std::size_t count);

} // namespace candela::mipmap_kernel
