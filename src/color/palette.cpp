#include "candela/palette.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace candela {
namespace {

void check_bits(int bits) {
    if (bits < 1 || bits > 16)
        throw std::invalid_argument("colour index bits must be 1..16, got " + std::to_string(bits));
}

} // namespace

double mask_color_index(double index, int bits, int fraction_bits) {
    if (bits < 1 || bits > 30 || fraction_bits < kExactIndexFraction || fraction_bits > 16)
        throw std::invalid_argument("mask_color_index: index bits must be 1..30 (got " +
                                    std::to_string(bits) + ") and fraction bits -1..16 (got " +
                                    std::to_string(fraction_bits) + ")");
    if (!std::isfinite(index)) return 0;
    // index mod 2^n with a floor quotient is the two's-complement AND of the integer part with
    // the fraction left alone; both steps are exact in double (power-of-two divisor).
    const double size = std::ldexp(1.0, bits);
    if (fraction_bits >= 0) { // fixed point first: reduce (exact), then round the fraction
        const double scale = std::ldexp(1.0, fraction_bits);
        index = std::round(std::fmod(index, size) * scale) / scale;
    }
    const double masked = index - size * std::floor(index / size);
    return masked < size ? masked : 0; // a tiny negative index can round up to a full size
}

std::uint32_t color_index_entry(double index, int bits) {
    check_bits(bits);
    const double masked = mask_color_index(index, bits);
    const auto entry = static_cast<std::uint32_t>(std::floor(masked + 0.5));
    return entry & ((std::uint32_t{1} << bits) - 1);
}

Palette::Palette(int bits) : bits_(bits) {
    check_bits(bits);
    entries_.assign(std::size_t{1} << bits, Rgba{0, 0, 0, 1});
}

Palette Palette::grayscale(int bits) {
    Palette p(bits);
    const double max = static_cast<double>(p.size() - 1);
    for (std::uint32_t k = 0; k < p.size(); ++k) {
        const auto v = static_cast<float>(k / max);
        p.entries_[k] = {v, v, v, 1.0f};
    }
    return p;
}

const Rgba& Palette::at(std::uint32_t entry) const {
    if (entry >= size())
        throw std::out_of_range("palette entry " + std::to_string(entry) + " is outside 0.." +
                                std::to_string(size() - 1));
    return entries_[entry];
}

void Palette::set(std::uint32_t entry, Rgba color) {
    if (entry >= size())
        throw std::out_of_range("palette entry " + std::to_string(entry) + " is outside 0.." +
                                std::to_string(size() - 1));
    entries_[entry] = color;
}

const Rgba& Palette::lookup(double index) const {
    return entries_[color_index_entry(index, bits_)];
}

} // namespace candela
