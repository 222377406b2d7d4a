#pragma once
// The upload fast path of glTexImage / glTexSubImage: client images of UNSIGNED_BYTE components
// in the plain colour formats, with no colour transfer active, become stored texels by table
// lookup (TexelConverter), in one pass, with exactly the values of the reference path
// (unpack_texture_image, then convert_to_texel). glDrawPixels unpacks such images the same way.
// tests/gl/texture_upload_test.cpp compares them.

#include "candela/texel_converter.hpp"
#include "candela/texture.hpp"
#include "gl/pixel_state.hpp"
#include "gl/pixel_store.hpp"

#include <GL/gl.h>

#include <cstdint>
#include <span>

namespace candela::gl {

/// Whether stored_texels_from_bytes takes this image: a null image (transparent black, no
/// transfer applies) of any colour format, or UNSIGNED_BYTE components of RED, GREEN, BLUE,
/// ALPHA, LUMINANCE, LUMINANCE_ALPHA, RGB, BGR, RGBA or BGRA with an identity colour transfer.
bool takes_bytes_path(GLenum format, GLenum type, const void* pixels,
                      const PixelTransfer& transfer);

/// The width x height image (rows bottom-up) as stored texels of the converter's format, into
/// `out` (width * height of them). Only for what takes_bytes_path accepts. Large images are
/// converted by bands of rows on `parallel` (the renderer's threads) when one is given.
void stored_texels_from_bytes(const PixelStoreModes& modes, int width, int height, GLenum format,
                              const void* pixels, const TexelConverter& convert,
                              std::span<Rgba> out, const ParallelFor& parallel = {});

/// The same for a converter whose format stores_unorm8: the image as RGBA8 code words
/// (TextureImage::codes), the values stored_texels_from_bytes gives, encoded; RGBA rows into
/// RGBA8 are copied as they are.
void stored_codes_from_bytes(const PixelStoreModes& modes, int width, int height, GLenum format,
                             const void* pixels, const TexelConverter& convert,
                             std::span<std::uint32_t> out, const ParallelFor& parallel = {});

/// The same image unpacked only (spec 3.6.4's colours before any conversion: what unpack_image
/// gives), for glDrawPixels: the byte path with a converter that keeps every value (RGBA32F).
void unpacked_colors_from_bytes(const PixelStoreModes& modes, int width, int height, GLenum format,
                                const void* pixels, std::span<Rgba> out);

} // namespace candela::gl
