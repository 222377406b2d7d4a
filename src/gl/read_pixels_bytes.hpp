#pragma once
// The readback fast path of glReadPixels: an RGBA8 colour buffer read as UNSIGNED_BYTE in a
// format without luminance (RGBA, BGRA, RGB, BGR, RED, GREEN, BLUE, ALPHA), with no colour
// transfer, copies bytes row by row (a memcpy for RGBA): the values the reference path (the
// stored colour to float, then Table 4.7's conversion back to bytes) gives, since k / 255
// converts back to k. tests/gl/read_pixels_bytes_test.cpp compares the two.

#include "candela/framebuffer.hpp"
#include "gl/pixel_pack.hpp"
#include "gl/pixel_state.hpp"

namespace candela::gl {

/// Whether read_rgba8_bytes takes this read.
bool takes_rgba8_bytes_path(const Framebuffer& fb, const PackLayout& layout, GLenum type,
                            const PixelTransfer& transfer);

/// The w x h rectangle at window (x, y) into `dst`; pixels outside the framebuffer are left
/// as they are (their values are undefined, spec 4.3.2). Only for what the check above takes.
void read_rgba8_bytes(const Framebuffer& fb, int x, int y, int w, int h, const PackLayout& layout,
                      const PackDestination& dst);

} // namespace candela::gl
