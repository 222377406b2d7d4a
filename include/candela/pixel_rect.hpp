#pragma once
// The raster position (spec 2.13) and pixel rectangles: the window-space fragments of glBitmap,
// glDrawPixels and glCopyPixels (spec 3.6.4 - 3.7, 4.3.3), which then go through the whole
// fragment pipeline (texturing, colour sum, fog, alpha, stencil, depth, blending, logic op,
// masks, dither, scissor) like the fragments of a primitive. Renderer::draw_pixels and
// Renderer::draw_stencil_pixels (pipeline.hpp) draw them.

#include "candela/color.hpp"
#include "candela/limits.hpp"
#include "candela/math.hpp"
#include "candela/render_state.hpp"

#include <array>
#include <cstddef>
#include <cstdint>

namespace candela {

/// The current vertex values glRasterPos transforms like a vertex.
struct RasterPosInput {
    Vec4 position{0, 0, 0, 1};
    Vec4 color{1, 1, 1, 1};
    Vec4 secondary_color{0, 0, 0, 1};
    Vec3 normal{0, 0, 1};
    float index = 1;
    float fog_coord = 0;
    std::array<Vec4, kMaxTextureUnits> tex_coord = [] {
        std::array<Vec4, kMaxTextureUnits> t;
        t.fill(Vec4{0, 0, 0, 1});
        return t;
    }();
};

/// The current raster position state (Table 6.6 CURRENT_RASTER_*), with its initial values.
struct RasterPosition {
    bool valid = true;
    Vec4 window{0, 0, 0, 1}; // window x, y, z (in the depth range) and clip w
    float distance = 0;      // eye distance, or the fog coordinate with FOG_COORD source
    Rgba color{1, 1, 1, 1};  // lit (front face) when lighting is on, clamped
    Rgba secondary{0, 0, 0, 1};
    float index = 1;
    std::array<Vec4, kMaxTextureUnits> tex_coord = RasterPosInput{}.tex_coord;
};

/// glRasterPos (spec 2.13): `in` through the vertex stage of `state` (modelview, projection,
/// lighting with the front colours, colour material as the state has it, texgen and the texture
/// matrix of every unit, fog distance), clipped against the view volume and the enabled user
/// clip planes (outside: invalid, the rest unchanged from `previous`), then to window
/// coordinates with the state's viewport (the whole `width` x `height` drawable without one).
/// The state's lighting must be prepared when lighting is on.
RasterPosition transform_raster_position(const RenderState& state, const RasterPosInput& in,
                                         const RasterPosition& previous, int width, int height);

/// glWindowPos (GL 1.4, spec 2.13): the position given directly in window coordinates (z
/// clamped to [0,1] and mapped to the depth range), always valid; colour, index, texture
/// coordinates and fog distance come from the current values unlit and untransformed.
RasterPosition window_raster_position(const RenderState& state, const RasterPosInput& in, float x,
                                      float y, float z);

/// A rectangle of source groups drawn at a window position with a zoom. Group (i, j) (row j
/// from the bottom) produces the fragments of the window pixels whose centres lie in
/// [x + zoom_x*i, x + zoom_x*(i+1)) x [y + zoom_y*j, y + zoom_y*(j+1)) (with negative zooms
/// the interval runs the other way), spec 3.6.5.
struct PixelRectangle {
    int width = 0, height = 0;
    double x = 0, y = 0;
    float zoom_x = 1, zoom_y = 1;
    /// Per group, width*height rows bottom-up; null: every fragment takes `color`.
    const Rgba* colors = nullptr;
    /// Instead of `colors`: RGBA8 codes, group (i, j) at rgba8 + j * rgba8_row_bytes + 4 i (rows
    /// bottom-up), code k standing for the float nearest k / 255 (what unpacking an UNSIGNED_BYTE
    /// image gives). A rectangle whose fragment chain only stores into RGBA8 is then copied byte
    /// for byte (the round trip k -> k / 255 -> k is exact); any other chain reads the floats.
    const std::uint8_t* rgba8 = nullptr;
    std::ptrdiff_t rgba8_row_bytes = 0;
    /// Per group window depth in [0,1]; null: every fragment takes `z`.
    const float* depths = nullptr;
    /// Per group, 0: no fragment (the zeros of a bitmap); null: every group makes fragments.
    const std::uint8_t* coverage = nullptr;
    double z = 0;
    Rgba color{1, 1, 1, 1}, secondary{0, 0, 0, 1};
    float fog_coord = 0; // the raster distance: the fog coordinate c of every fragment
    std::array<Vec4, kMaxTextureUnits> tex_coord = RasterPosInput{}.tex_coord;
    // Colour-index mode (a target in index mode): the fragments carry indices, already masked to
    // the buffer's bits (with their fraction), instead of colours.
    /// Per group, width*height rows bottom-up; null: every fragment takes `index`.
    const float* indices = nullptr;
    float index = 0; // the raster index
};

/// Stencil indices written by glDrawPixels / glCopyPixels(STENCIL): only the pixel ownership
/// test, the scissor test and the front stencil write mask apply (spec 4.3.1).
struct StencilRectangle {
    int width = 0, height = 0;
    double x = 0, y = 0;
    float zoom_x = 1, zoom_y = 1;
    const std::uint32_t* values = nullptr; // width*height rows bottom-up (already transferred)
};

} // namespace candela
