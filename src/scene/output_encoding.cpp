// Output encodings of the renderer's linear colours (output_encoding.hpp); ICC through lcms2.
#include "candela/output_encoding.hpp"

#include <lcms2.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace candela {
namespace {

double clamp_unit(double v) {
    return v > 0 ? (v < 1 ? v : 1) : 0; // NaN -> 0
}

std::uint16_t to_code(double v, int bit_depth) {
    const double max = bit_depth == 16 ? 65535.0 : 255.0;
    return static_cast<std::uint16_t>(std::floor(clamp_unit(v) * max + 0.5));
}

struct ProfileCloser {
    void operator()(void* p) const {
        if (p) cmsCloseProfile(p);
    }
};
struct TransformCloser {
    void operator()(void* t) const {
        if (t) cmsDeleteTransform(t);
    }
};
using Profile = std::unique_ptr<void, ProfileCloser>;
using Transform = std::unique_ptr<void, TransformCloser>;

/// Linear light with the sRGB primaries and the D65 white point: what the framebuffer holds.
Profile linear_srgb_profile() {
    cmsCIExyY d65;
    cmsWhitePointFromTemp(&d65, 6504);
    const cmsCIExyYTRIPLE primaries = {
        {0.6400, 0.3300, 1.0}, {0.3000, 0.6000, 1.0}, {0.1500, 0.0600, 1.0}};
    cmsToneCurve* linear = cmsBuildGamma(nullptr, 1.0);
    cmsToneCurve* curves[3] = {linear, linear, linear};
    Profile p(cmsCreateRGBProfile(&d65, &primaries, curves));
    cmsFreeToneCurve(linear);
    return p;
}

void encode_icc(Image& image, std::span<const Rgba> linear, const OutputDesc& out) {
    const std::string name = out.icc_profile.empty() ? std::string("the ICC profile")
                                                     : "ICC profile " + out.icc_path.string();
    if (out.icc_data.empty())
        throw std::invalid_argument("output.icc_profile: " + name + " was not loaded");
    Profile source = linear_srgb_profile();
    Profile target(cmsOpenProfileFromMem(out.icc_data.data(),
                                         static_cast<cmsUInt32Number>(out.icc_data.size())));
    if (!target) throw std::invalid_argument("output.icc_profile: lcms2 cannot read " + name);
    if (cmsGetColorSpace(target.get()) != cmsSigRgbData)
        throw std::invalid_argument("output.icc_profile: " + name +
                                    " is not an RGB profile (the PNG stores RGB)");
    const cmsUInt32Number format = image.bit_depth == 16 ? TYPE_RGB_16 : TYPE_RGB_8;
    Transform transform(cmsCreateTransform(source.get(), TYPE_RGB_DBL, target.get(), format,
                                           INTENT_RELATIVE_COLORIMETRIC, cmsFLAGS_NOCACHE));
    if (!transform)
        throw std::invalid_argument("output.icc_profile: lcms2 cannot transform into " + name +
                                    " (it must be an RGB display or output profile)");
    const std::size_t n = linear.size();
    std::vector<double> in(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        in[3 * i] = clamp_unit(linear[i].r);
        in[3 * i + 1] = clamp_unit(linear[i].g);
        in[3 * i + 2] = clamp_unit(linear[i].b);
    }
    if (image.bit_depth == 16) {
        std::vector<std::uint16_t> rgb(3 * n);
        cmsDoTransform(transform.get(), in.data(), rgb.data(), static_cast<cmsUInt32Number>(n));
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) image.samples[4 * i + c] = rgb[3 * i + c];
    } else {
        std::vector<std::uint8_t> rgb(3 * n);
        cmsDoTransform(transform.get(), in.data(), rgb.data(), static_cast<cmsUInt32Number>(n));
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) image.samples[4 * i + c] = rgb[3 * i + c];
    }
}

} // namespace

double encode_channel(OutputEncoding encoding, double gamma, double linear) {
    const double v = clamp_unit(linear);
    switch (encoding) {
    case OutputEncoding::Srgb:
        return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
    case OutputEncoding::Gamma:
        return std::pow(v, 1 / gamma);
    case OutputEncoding::Display:
    case OutputEncoding::Linear:
    case OutputEncoding::Icc:
        break;
    }
    return v;
}

EncodedOutput encode_output(int width, int height, std::span<const Rgba> linear,
                            const OutputDesc& output, int bit_depth) {
    if (width < 1 || height < 1 ||
        linear.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
        throw std::invalid_argument("encode_output: " + std::to_string(linear.size()) +
                                    " colours for a " + std::to_string(width) + "x" +
                                    std::to_string(height) + " image");
    if (bit_depth != 8 && bit_depth != 16)
        throw std::invalid_argument("encode_output: bit depth " + std::to_string(bit_depth) +
                                    " is not 8 or 16");
    if (output.encoding == OutputEncoding::Gamma && !(output.gamma > 0))
        throw std::invalid_argument("output.gamma: " + std::to_string(output.gamma) +
                                    " is not > 0");
    EncodedOutput out;
    out.image = Image(width, height, 4, bit_depth);
    for (std::size_t i = 0; i < linear.size(); ++i) {
        const Rgba c = linear[i];
        for (int k = 0; k < 3; ++k) {
            const float v = k == 0 ? c.r : (k == 1 ? c.g : c.b);
            out.image.samples[4 * i + k] =
                to_code(encode_channel(output.encoding, output.gamma, v), bit_depth);
        }
        out.image.samples[4 * i + 3] = to_code(c.a, bit_depth);
    }
    switch (output.encoding) {
    case OutputEncoding::Display: // the values as shown on an sRGB monitor
    case OutputEncoding::Srgb:
        out.png.srgb = true;
        break;
    case OutputEncoding::Linear:
        out.png.srgb = false;
        out.png.gamma = 1.0;
        break;
    case OutputEncoding::Gamma:
        out.png.srgb = false;
        out.png.gamma = output.gamma;
        break;
    case OutputEncoding::Icc:
        encode_icc(out.image, linear, output);
        out.png.srgb = false;
        out.png.icc_profile = output.icc_data;
        break;
    }
    return out;
}

} // namespace candela
