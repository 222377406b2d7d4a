#pragma once
// Every valid colour internal format (each base format at each precision up to Float32), for
// tests that go through all of them.
#include "candela/texture.hpp"

#include <vector>

namespace candela::test {

inline std::vector<TextureFormat> colour_texture_formats() {
    std::vector<TextureFormat> out;
    for (int b = 0; b < 6; ++b)
        for (int p = 0; p <= static_cast<int>(TexelPrecision::Float32); ++p) {
            const TextureFormat f{static_cast<BaseFormat>(b), static_cast<TexelPrecision>(p)};
            if (is_valid(f)) out.push_back(f);
        }
    return out;
}

} // namespace candela::test
