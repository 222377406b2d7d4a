// The glReadPixels byte fast path (read_pixels_bytes.hpp).
#include "gl/read_pixels_bytes.hpp"

#include "gl/pixel_transfer.hpp"

#include <algorithm>
#include <cstring>

namespace candela::gl {

bool takes_rgba8_bytes_path(const Framebuffer& fb, const PackLayout& layout, GLenum type,
                            const PixelTransfer& transfer) {
    if (type != GL_UNSIGNED_BYTE || fb.index_mode() || fb.config().color != PixelFormat::Rgba8)
        return false;
    if (layout.depth || layout.index || layout.stencil) return false;
    for (int k = 0; k < layout.components; ++k)
        if (layout.order[k] == 4) return false; // luminance sums and clamps
    return color_transfer_is_identity(transfer);
}

void read_rgba8_bytes(const Framebuffer& fb, int x, int y, int w, int h, const PackLayout& layout,
                      const PackDestination& dst) {
    const long long x0 = std::max<long long>(x, 0);
    const long long x1 = std::min<long long>(static_cast<long long>(x) + w, fb.width());
    if (x1 <= x0) return;
    const int n = layout.components;
    const auto count = static_cast<std::size_t>(x1 - x0);
    for (int j = 0; j < h; ++j) {
        const long long wy = static_cast<long long>(y) + j;
        if (wy < 0 || wy >= fb.height()) continue;
        const Rgba8* src = fb.color_row(static_cast<int>(wy)) + x0;
        unsigned char* out = dst.group(static_cast<int>(x0 - x), j);
        if (n == 4 && layout.order[0] == 0 && layout.order[1] == 1 && layout.order[2] == 2 &&
            layout.order[3] == 3) {
            std::memcpy(out, src, count * 4);
            continue;
        }
        for (std::size_t i = 0; i < count; ++i, out += n) {
            const std::uint8_t v[4] = {src[i].r, src[i].g, src[i].b, src[i].a};
            for (int k = 0; k < n; ++k) out[k] = v[layout.order[k]];
        }
    }
}

} // namespace candela::gl
