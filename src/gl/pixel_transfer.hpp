#pragma once
// The pixel transfer operations (spec 3.6.4 "Pixel Transfer Operations" and 4.3.2), one pure
// function per kind of pixel group, shared by glDrawPixels, glCopyPixels, glReadPixels and
// glCopyTexImage.

#include "candela/color.hpp"
#include "gl/pixel_state.hpp"

#include <cstdint>

namespace candela::gl {

/// RGBA components: c*scale + bias per component, then with MAP_COLOR the R_TO_R .. A_TO_A
/// lookup (clamp to [0,1], index round(c * (size-1))). Not clamped afterwards: the caller's
/// final conversion clamps where the spec says so.
Rgba transfer_color(const PixelTransfer& t, const PixelMaps& maps, Rgba c);

/// Index arithmetic: shifted left by INDEX_SHIFT (right when negative), plus INDEX_OFFSET.
std::int64_t shift_index(const PixelTransfer& t, std::int64_t index);

/// A colour index in RGBA mode: shifted and offset, then the I_TO_R .. I_TO_A maps, each
/// indexed by the index AND (size - 1) (their sizes are powers of two).
Rgba index_to_rgba(const PixelTransfer& t, const PixelMaps& maps, std::int64_t index);

/// A stencil index: shifted and offset, then with MAP_STENCIL the S_TO_S map (index AND
/// (size - 1)); the caller masks to the buffer's bits.
std::uint32_t transfer_stencil(const PixelTransfer& t, const PixelMaps& maps, std::int64_t index);

/// A depth value: d*DEPTH_SCALE + DEPTH_BIAS, clamped to [0, 1].
float transfer_depth(const PixelTransfer& t, float d);

/// Whether transfer_color is the identity (no scale, no bias, no map): the fast path.
bool color_transfer_is_identity(const PixelTransfer& t);

} // namespace candela::gl
