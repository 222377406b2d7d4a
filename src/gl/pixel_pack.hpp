#pragma once
// Packing pixel components into client memory (spec 4.3.2 "Final Conversion" and "Placement in
// Client Memory"), shared by glReadPixels and glGetTexImage: the component layout of each
// format and the conversion of one component to the client's type.

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>
#include <optional>

namespace candela::gl {

/// The components of one client pixel group for a format.
struct PackLayout {
    int components = 0;          // per pixel
    int order[4] = {0, 1, 2, 3}; // which RGBA channel goes to component i; 4 = luminance
    bool depth = false;
    bool index = false;   // COLOR_INDEX
    bool stencil = false; // STENCIL_INDEX
};

/// The layout of a glReadPixels format (colour formats, DEPTH_COMPONENT, COLOR_INDEX,
/// STENCIL_INDEX); nullopt for anything else (INVALID_ENUM).
std::optional<PackLayout> pack_layout(GLenum format);

/// Bytes of one component of `type` (UNSIGNED_BYTE ... FLOAT); 0 for a type not supported
/// (packed types and BITMAP are not).
std::size_t pack_type_size(GLenum type);

/// Table 4.7 (GL <= 4.1): float in [0,1] (or [-1,1] for signed types) to the component type;
/// integer types clamp to [0,1] first, FLOAT stores the value as is. `swap` reverses the bytes
/// (PACK_SWAP_BYTES).
void store_component(unsigned char* dst, GLenum type, float f, bool swap);

/// A stencil index in an integer or float component (its low bits for the narrower types).
void store_index(unsigned char* dst, GLenum type, std::uint32_t v, bool swap);

} // namespace candela::gl
