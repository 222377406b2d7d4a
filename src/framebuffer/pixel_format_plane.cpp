// ColorPlane and IndexPlane (include/candela/color_plane.hpp).

#include "candela/color_plane.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace candela {

namespace {

void check_dimensions(int width, int height, const char* what) {
    if (width < 0 || height < 0)
        throw std::invalid_argument(std::string(what) + ": negative size " + std::to_string(width) +
                                    "x" + std::to_string(height));
}

std::size_t pixel_index(int x, int y, int width, int height, const char* what) {
    if (x < 0 || y < 0 || x >= width || y >= height)
        throw std::out_of_range(std::string(what) + ": pixel (" + std::to_string(x) + ", " +
                                std::to_string(y) + ") outside " + std::to_string(width) + "x" +
                                std::to_string(height));
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
}

} // namespace

ColorPlane::ColorPlane(int width, int height, PixelFormat format)
    : width_(width), height_(height), format_(format), info_(&pixel_format_info(format)) {
    check_dimensions(width, height, "ColorPlane");
    bytes_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                  static_cast<std::size_t>(info_->bytes_per_pixel));
    clear({0, 0, 0, 0});
}

std::size_t ColorPlane::offset(int x, int y) const {
    return pixel_index(x, y, width_, height_, "ColorPlane") *
           static_cast<std::size_t>(info_->bytes_per_pixel);
}

void ColorPlane::store(int x, int y, Rgba color, PackOptions options) {
    pack(format_, color,
         std::span(bytes_).subspan(offset(x, y), static_cast<std::size_t>(info_->bytes_per_pixel)),
         options);
}

Rgba ColorPlane::load(int x, int y) const {
    return unpack(format_, pixel_bytes(x, y));
}

std::span<const std::byte> ColorPlane::pixel_bytes(int x, int y) const {
    return std::span(bytes_).subspan(offset(x, y),
                                     static_cast<std::size_t>(info_->bytes_per_pixel));
}

void ColorPlane::clear(Rgba color, PackOptions options) {
    const auto bpp = static_cast<std::size_t>(info_->bytes_per_pixel);
    if (bytes_.empty()) return;
    pack(format_, color, std::span(bytes_).first(bpp), options);
    for (std::size_t at = bpp; at < bytes_.size(); at += bpp)
        for (std::size_t k = 0; k < bpp; ++k) bytes_[at + k] = bytes_[k];
}

std::uint32_t index_to_bits(float index, int bits) {
    if (bits < 1 || bits > 16)
        throw std::invalid_argument("index_to_bits: bits must be in [1, 16], got " +
                                    std::to_string(bits));
    if (std::isnan(index)) return 0;
    // Only the low bits survive, so reduce modulo 2^bits in double before any integer cast
    // (a huge or infinite index must not overflow).
    const double modulus = static_cast<double>(1u << bits);
    double r = std::floor(static_cast<double>(index) + 0.5);
    r = std::isfinite(r) ? std::fmod(r, modulus) : 0.0;
    if (r < 0) r += modulus;
    return static_cast<std::uint32_t>(r) & ((1u << bits) - 1u);
}

IndexPlane::IndexPlane(int width, int height, int bits)
    : width_(width), height_(height), bits_(bits) {
    check_dimensions(width, height, "IndexPlane");
    if (bits != 8 && bits != 12)
        throw std::invalid_argument("IndexPlane: bits must be 8 or 12, got " +
                                    std::to_string(bits));
    indices_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
}

std::size_t IndexPlane::offset(int x, int y) const {
    return pixel_index(x, y, width_, height_, "IndexPlane");
}

void IndexPlane::store(int x, int y, float index, std::uint32_t write_mask) {
    auto& v = indices_[offset(x, y)];
    const std::uint32_t m = write_mask & index_mask();
    v = static_cast<std::uint16_t>((v & ~m) | (index_to_bits(index, bits_) & m));
}

void IndexPlane::write(int x, int y, std::uint32_t value, std::uint32_t write_mask) {
    auto& v = indices_[offset(x, y)];
    const std::uint32_t m = write_mask & index_mask();
    v = static_cast<std::uint16_t>((v & ~m) | (value & m));
}

std::uint32_t IndexPlane::load(int x, int y) const {
    return indices_[offset(x, y)];
}

void IndexPlane::clear(std::uint32_t index, std::uint32_t write_mask) {
    const std::uint32_t m = write_mask & index_mask();
    for (auto& v : indices_) v = static_cast<std::uint16_t>((v & ~m) | (index & m));
}

} // namespace candela
