#pragma once
// Colour index: a colour map of 2^n RGBA entries, n = index bits of the colour buffer (1..16).
//
// The masking rule (spec 2.14.6): a colour index is converted to fixed point, its fraction bits are
// kept, and its integer part is ANDed with 2^n - 1. Negative indices mask as two's complement
// (-1 -> 2^n - 1, -1.25 -> 2^n - 2 + 0.75). The fraction survives masking (so it can still be
// interpolated or offset) and is resolved only at lookup, by rounding to nearest (halves up,
// 2.5 -> 3) and masking again (so 2^n - 0.5 wraps to entry 0). A non-finite index has no fixed
// point value; it is taken as 0.

#include "candela/color.hpp"

#include <cstdint>
#include <vector>

namespace candela {

/// The fraction_bits argument of mask_color_index that keeps the fraction exactly (as double).
inline constexpr int kExactIndexFraction = -1;

/// The masked index (spec 2.14.6): the index converted to fixed point with `fraction_bits` bits
/// of fraction (round to nearest, halves away from zero; kExactIndexFraction keeps the double's
/// fraction), then (integer part AND 2^n - 1) + fraction, in [0, 2^n). The one masking rule of
/// the library: the lighting stage, fog and the palette all use it. Throws
/// std::invalid_argument for n outside 1..30 or fraction_bits outside -1..16.
double mask_color_index(double index, int bits, int fraction_bits = kExactIndexFraction);

/// The entry an index selects: round to nearest, then AND 2^n - 1.
std::uint32_t color_index_entry(double index, int bits);

class Palette {
  public:
    /// 2^n entries, all opaque black. Throws std::invalid_argument for n outside 1..16.
    explicit Palette(int bits);
    /// 2^n entries ramping from black to white (entry k = k / (2^n - 1)), alpha 1.
    static Palette grayscale(int bits);

    int bits() const { return bits_; }
    std::uint32_t size() const { return static_cast<std::uint32_t>(entries_.size()); }

    /// Checked access by entry number: throws std::out_of_range for entry >= size().
    const Rgba& at(std::uint32_t entry) const;
    void set(std::uint32_t entry, Rgba color);

    /// The colour an index (as the pipeline computes it) shows: entries_[color_index_entry()].
    const Rgba& lookup(double index) const;

  private:
    int bits_;
    std::vector<Rgba> entries_;
};

} // namespace candela
