#pragma once
// Colour storage planes: an RGBA plane in any PixelFormat, and a colour-index plane of 8 or 12
// bits with its palette. Pixel (x, y) has its origin at the lower left, rows stored bottom-up,
// as GL's window coordinates.

#include "candela/color.hpp"
#include "candela/palette.hpp"
#include "candela/pixel_format.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace candela {

class ColorPlane {
  public:
    /// width, height >= 0 (else std::invalid_argument); cleared to (0, 0, 0, 0).
    ColorPlane(int width, int height, PixelFormat format);

    int width() const { return width_; }
    int height() const { return height_; }
    PixelFormat format() const { return format_; }
    const PixelFormatInfo& info() const { return *info_; }

    /// Encode through the format (pack rules, including float clamping per options).
    void store(int x, int y, Rgba color, PackOptions options = {});
    Rgba load(int x, int y) const;
    void clear(Rgba color, PackOptions options = {});

    std::span<const std::byte> bytes() const { return bytes_; }
    std::span<std::byte> bytes() { return bytes_; }
    std::span<const std::byte> pixel_bytes(int x, int y) const;

  private:
    std::size_t offset(int x, int y) const; ///< throws std::out_of_range outside the plane
    int width_, height_;
    PixelFormat format_;
    const PixelFormatInfo* info_;
    std::vector<std::byte> bytes_;
};

class IndexPlane {
  public:
    /// bits is 8 or 12 (else std::invalid_argument); cleared to index 0.
    IndexPlane(int width, int height, int bits);

    int width() const { return width_; }
    int height() const { return height_; }
    int bits() const { return bits_; }
    std::uint32_t index_mask() const { return (1u << bits_) - 1u; }

    /// Store a colour index (float, as colour-index lighting and fog produce it): rounded to the
    /// nearest integer, then only its low `bits` bits are kept (two's complement for negative
    /// values); IndexMask (write_mask) selects the bits that change. NaN stores 0.
    void store(int x, int y, float index, std::uint32_t write_mask = 0xffffffffu);
    std::uint32_t load(int x, int y) const;
    void clear(std::uint32_t index, std::uint32_t write_mask = 0xffffffffu);
    /// Stores already integer index bits (the low `bits` bits of `value`) through the write mask:
    /// for the fragment stage, which dithers and applies the logic op before the write.
    void write(int x, int y, std::uint32_t value, std::uint32_t write_mask = 0xffffffffu);

  private:
    std::size_t offset(int x, int y) const;
    int width_, height_, bits_;
    std::vector<std::uint16_t> indices_;
};

/// float index -> stored bits (round to nearest, keep the low `bits` bits).
std::uint32_t index_to_bits(float index, int bits);

} // namespace candela
