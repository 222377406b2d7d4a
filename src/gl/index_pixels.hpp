#pragma once
// Colour indices of glDrawPixels / glCopyPixels(GL_COLOR) in colour-index mode (spec 3.6.4
// "Arithmetic on Indices" and "Color Index Lookup", 3.6.5 "Final Conversion"): the pixel
// transfer of an index that stays an index and is written through the index fragment chain.

#include "gl/pixel_state.hpp"

#include <cstdint>

namespace candela::gl {

/// The index shifted by INDEX_SHIFT as a fixed-point value (a right shift keeps the bits it
/// moves into the fraction), plus INDEX_OFFSET; then with MAP_COLOR the I_TO_I entry at the
/// integer part AND (size - 1); then masked to the buffer's `index_bits` (integer part AND
/// 2^n - 1, fraction kept; the fragment chain rounds or dithers it).
float transfer_color_index(const PixelTransfer& t, const PixelMaps& maps, std::int64_t index,
                           int index_bits);

} // namespace candela::gl
