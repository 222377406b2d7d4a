#pragma once
// Pixel-rectangle state of a context (spec 2.13, 3.6.3 - 3.6.5, 4.2.1, 4.3.2): the current raster
// position, glPixelTransfer, glPixelZoom, glPixelMap and the draw / read buffers. The pixel maps
// are in no attribute group (as in Mesa); the rest is saved by glPushAttrib (CURRENT_BIT: the
// raster position; PIXEL_MODE_BIT: transfer, zoom, read buffer; COLOR_BUFFER_BIT: draw buffer).

#include "candela/pixel_rect.hpp"

#include <GL/gl.h>

#include <array>
#include <vector>

namespace candela::gl {

inline constexpr int kMaxPixelMapTable = 256; // GL_MAX_PIXEL_MAP_TABLE (Mesa's value)

/// glPixelTransfer values (Table 6.17 initial values).
struct PixelTransfer {
    std::array<float, 4> scale{1, 1, 1, 1}; // RED_SCALE .. ALPHA_SCALE
    std::array<float, 4> bias{0, 0, 0, 0};  // RED_BIAS .. ALPHA_BIAS
    float depth_scale = 1, depth_bias = 0;
    int index_shift = 0, index_offset = 0;
    bool map_color = false, map_stencil = false;
};

/// The ten maps, in GL enum order (PIXEL_MAP_I_TO_I = 0x0C70 ... PIXEL_MAP_A_TO_A = 0x0C79).
enum class PixelMapId { IToI, SToS, IToR, IToG, IToB, IToA, RToR, GToG, BToB, AToA };
inline constexpr int kPixelMapCount = 10;

/// Each map has at least one entry (initially one 0). Index maps (I_TO_I, S_TO_S) hold index
/// values (S_TO_S rounded to integers), the others colours clamped to [0, 1].
struct PixelMaps {
    std::array<std::vector<float>, kPixelMapCount> maps = [] {
        std::array<std::vector<float>, kPixelMapCount> m;
        for (auto& v : m) v.assign(1, 0.0f);
        return m;
    }();
    const std::vector<float>& operator[](PixelMapId id) const {
        return maps[static_cast<std::size_t>(id)];
    }
};

struct PixelState {
    RasterPosition raster;
    PixelTransfer transfer;
    float zoom_x = 1, zoom_y = 1;
    GLenum draw_buffer = GL_FRONT; // a single-buffered OSMesa drawable
    GLenum read_buffer = GL_FRONT;
};

} // namespace candela::gl
