#pragma once
// From the framebuffer's linear colours to PNG samples: output.encoding of a scene
// (docs/scene-format.md). srgb: the IEC 61966-2-1 curve and an sRGB chunk; linear: the values as
// they are and gAMA 1.0; gamma g: v^(1/g) and gAMA 1/g; icc: lcms2 transforms linear values with
// the sRGB primaries and D65 white into the profile's space, and the profile is embedded (iCCP).
// Values are clamped to [0, 1] first; alpha is stored linear, unclamped values aside.

#include "candela/color.hpp"
#include "candela/image_io.hpp"
#include "candela/scene.hpp"

#include <span>

namespace candela {

struct EncodedOutput {
    Image image; ///< RGBA, top row first, bit_depth 8 or 16
    PngColorInfo png;
};

/// `linear` holds width * height colours, top row first. bit_depth is 8 or 16. Throws
/// std::invalid_argument for a size mismatch, a bit depth other than 8 or 16, or an ICC profile
/// lcms2 cannot open or transform into (not an RGB output profile).
EncodedOutput encode_output(int width, int height, std::span<const Rgba> linear,
                            const OutputDesc& output, int bit_depth = 8);

/// One channel of srgb, linear or gamma encoding, in [0, 1] (the value clamped first).
double encode_channel(OutputEncoding encoding, double gamma, double linear);

} // namespace candela
