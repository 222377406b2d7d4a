#pragma once
// glReadPixels(GL_COLOR_INDEX) (spec 4.3.2): a stored colour index through the index arithmetic
// of pixel transfer (INDEX_SHIFT, INDEX_OFFSET) and the final conversion to the client's type.
// Kept as one small function so that glPixelTransfer / glPixelMap (MAP_COLOR, the I_TO_I map)
// can extend IndexTransfer without touching glReadPixels.

#include <GL/gl.h>

#include <cstdint>

namespace candela::gl {

/// The index part of pixel transfer. The defaults (shift 0, offset 0) leave indices unchanged;
/// GL's initial state.
struct IndexTransfer {
    int shift = 0;  ///< INDEX_SHIFT: left by shift bits when positive, right by -shift otherwise
    int offset = 0; ///< INDEX_OFFSET, added after the shift
};

/// The index after shift and offset, as a fixed-point value in double: a right shift keeps the
/// bits it moves into the fraction (spec 3.6.5: "Bits are shifted right as a fixed-point
/// value").
double transfer_index(std::uint32_t index, const IndexTransfer& t);

/// Writes one index component of `type` at dst (spec 4.3.2 final conversion): FLOAT gets the
/// value itself; an integer type gets the integer part masked with Table 4.8's mask (2^n - 1 for
/// unsigned n-bit types, 2^(n-1) - 1 for signed ones). `swap` reverses the bytes
/// (PACK_SWAP_BYTES). Unknown types write nothing.
void store_index_component(unsigned char* dst, GLenum type, std::uint32_t index,
                           const IndexTransfer& t, bool swap);

} // namespace candela::gl
