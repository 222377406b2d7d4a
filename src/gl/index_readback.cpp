// glReadPixels of colour indices (index_readback.hpp).
#include "gl/index_readback.hpp"

#include <cmath>
#include <cstring>

namespace candela::gl {

double transfer_index(std::uint32_t index, const IndexTransfer& t) {
    return std::ldexp(static_cast<double>(index), t.shift) + t.offset;
}

void store_index_component(unsigned char* dst, GLenum type, std::uint32_t index,
                           const IndexTransfer& t, bool swap) {
    const double v = transfer_index(index, t);
    auto put = [&](const void* src, std::size_t n) {
        if (!swap) return void(std::memcpy(dst, src, n));
        const auto* s = static_cast<const unsigned char*>(src);
        for (std::size_t i = 0; i < n; ++i) dst[i] = s[n - 1 - i];
    };
    if (type == GL_FLOAT) {
        const auto f = static_cast<float>(v);
        return put(&f, 4);
    }
    // The integer part in two's complement (a negative offset wraps like GL's masking), then
    // the type's mask. fmod keeps the value inside int64 whatever the shift.
    const double whole = std::fmod(std::floor(v), 4294967296.0);
    const auto bits = static_cast<std::uint32_t>(static_cast<std::int64_t>(whole));
    switch (type) {
    case GL_UNSIGNED_BYTE:
        *dst = static_cast<GLubyte>(bits & 0xFFu);
        return;
    case GL_BYTE:
        *dst = static_cast<GLubyte>(bits & 0x7Fu);
        return;
    case GL_UNSIGNED_SHORT: {
        const auto s = static_cast<GLushort>(bits & 0xFFFFu);
        return put(&s, 2);
    }
    case GL_SHORT: {
        const auto s = static_cast<GLshort>(bits & 0x7FFFu);
        return put(&s, 2);
    }
    case GL_UNSIGNED_INT: {
        const GLuint u = bits;
        return put(&u, 4);
    }
    case GL_INT: {
        const auto i = static_cast<GLint>(bits & 0x7FFFFFFFu);
        return put(&i, 4);
    }
    default:
        return;
    }
}

} // namespace candela::gl
