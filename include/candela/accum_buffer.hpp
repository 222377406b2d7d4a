#pragma once
// The accumulation buffer (GL 2.1 section 4.2.4): the one buffer that holds negative colours.
//
// Representation: each channel is a signed 16-bit integer c in [-32767, 32767] standing for
// c / 32767, so -1, 0 and +1 are exact and the scale is symmetric (-32768 is never stored).
// Every operation computes in float from the decoded values and stores round-to-nearest of
// clamp(v, -1, 1) * 32767: results outside [-1, 1] (undefined in the spec) saturate.

#include "candela/color.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace candela {

enum class AccumOp { Accum, Load, Add, Mult, Return };

/// A window-coordinate rectangle (the scissor box restricts accumulation operations).
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
};

class AccumBuffer {
  public:
    static constexpr int kBits = 16;
    static constexpr std::int16_t kOne = 32767;

    /// width, height >= 0 (else std::invalid_argument); cleared to (0, 0, 0, 0).
    AccumBuffer(int width, int height);

    int width() const { return width_; }
    int height() const { return height_; }
    PixelRect full() const { return {0, 0, width_, height_}; }

    static std::int16_t encode(float v); ///< round(clamp(v, -1, 1) * 32767); NaN -> 0
    static float decode(std::int16_t c) { return static_cast<float>(c) / 32767.0f; }

    /// Clear to ClearAccum's colour (clamped to [-1, 1]) inside `rect`.
    void clear(Rgba color, PixelRect rect);
    void clear(Rgba color) { clear(color, full()); }

    /// `rect` must lie inside the buffer (callers intersect the scissor box first), else
    /// std::out_of_range.
    /// ACCUM: acc += value * colour; LOAD: acc = value * colour. `colors` are the read buffer's
    /// colours (already converted to float, in [0, 1]) for `rect`, row-major from its lower left.
    void accum(float value, std::span<const Rgba> colors, PixelRect rect);
    void load(float value, std::span<const Rgba> colors, PixelRect rect);
    /// ADD: acc += value; MULT: acc *= value.
    void add(float value, PixelRect rect);
    void mult(float value, PixelRect rect);
    /// RETURN: clamp(value * acc, 0, 1) for `rect`, row-major; the caller writes them through the
    /// colour path (pixel ownership, scissor, dither and colour mask only, spec 4.2.4).
    std::vector<Rgba> return_colors(float value, PixelRect rect) const;

    /// ACCUM (op Accum) or LOAD (op Load) from 8-bit RGBA colours, the same values as accum /
    /// load with colours k / 255: `colors` points at the read buffer's pixel (rect.x, rect.y),
    /// 4 bytes a pixel, and row y + 1 is `row_pitch` bytes after row y (negative for top-down
    /// buffers). SIMD (framebuffer/accum_kernel). std::out_of_range as accum, and
    /// std::invalid_argument for another op.
    void accum_unorm8(AccumOp op, float value, PixelRect rect, const std::uint8_t* colors,
                      std::ptrdiff_t row_pitch);
    /// RETURN into an RGBA8 buffer, every channel written: to_rgba8(return_colors(...)) per
    /// pixel, stored at `out` (pixel (rect.x, rect.y)) with rows `row_pitch` bytes apart.
    void return_unorm8(float value, PixelRect rect, std::uint8_t* out,
                       std::ptrdiff_t row_pitch) const;

    /// One entry point by op; Return is not an in-place op (use return_colors), so it throws.
    void apply(AccumOp op, float value, std::span<const Rgba> colors, PixelRect rect);

    Rgba value_at(int x, int y) const; ///< decoded, throws std::out_of_range outside
    std::array<std::int16_t, 4> raw_at(int x, int y) const;

  private:
    std::size_t index(int x, int y) const;
    void check_rect(PixelRect rect, const char* what) const;
    std::int16_t* row_cells(int x, int y) { return values_[index(x, y)].data(); }
    const std::int16_t* row_cells(int x, int y) const { return values_[index(x, y)].data(); }

    int width_, height_;
    std::vector<std::array<std::int16_t, 4>> values_;
};

} // namespace candela
