#pragma once
// convert_to_texel (texture.hpp) prepared once for an internal format, for the upload paths:
// the per-texel conversion without the per-call format check, and a table of what every 8-bit
// client code becomes in each channel, so UNSIGNED_BYTE images convert by lookup. Both give
// exactly convert_to_texel's values (tests/texture/texel_converter_test.cpp).

#include "candela/texture.hpp"

#include <array>

namespace candela {

class TexelConverter {
  public:
    /// Throws std::invalid_argument for an invalid format (as convert_to_texel does).
    explicit TexelConverter(TextureFormat format);

    TextureFormat format() const { return format_; }
    /// convert_to_texel(format(), c).
    Rgba operator()(Rgba c) const { return convert_(c); }

    /// Table 3.15 then 3.20: the channel (0..3 = R, G, B, A) of the incoming RGBA colour that
    /// channel t of the stored texel is made from, or -1 when that channel is a constant.
    int source_channel(int t) const { return source_[static_cast<std::size_t>(t)]; }
    /// Channel t of the stored texel when its source channel (any channel, for a constant) is
    /// k / 255: the value UNSIGNED_BYTE code k becomes.
    float from_unorm8(int t, int k) const {
        return unorm8_[static_cast<std::size_t>(k)][static_cast<std::size_t>(t)];
    }

  private:
    TextureFormat format_;
    TexelConvertFn convert_;
    std::array<int, 4> source_{};
    std::array<std::array<float, 4>, 256> unorm8_{};
};

} // namespace candela
