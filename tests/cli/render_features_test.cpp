// render_scene with each fragment feature of the scene format: fog at known depths, a textured
// quad's texels (rows flipped: the PNG's top row is t = 1), a blend result, RGB565 quantization,
// accumulation antialiasing across an edge, HDR values in a float framebuffer, and the output
// encodings (sRGB, linear, gamma, ICC through lcms2) decoded back to the framebuffer's values.

#include "candela/output_encoding.hpp"
#include "candela/scene_render.hpp"

#include "../scene/temp_dir.hpp"

#include <gtest/gtest.h>
#include <lcms2.h>

#include <cmath>

namespace candela::test {
namespace {

/// An orthographic camera on +z looking at the origin: x, y in [-1, 1] fill the image and the
/// eye distance of a point at z is 5 - z.
SceneDescription flat_scene(int w, int h) {
    SceneDescription s;
    s.camera.projection = Projection::Ortho;
    s.camera.bounds = {-1, 1, -1, 1};
    s.camera.position = {0, 0, 5};
    s.camera.z_near = 0.5f;
    s.camera.z_far = 20;
    s.background = {0, 0, 0, 1};
    s.output.width = w;
    s.output.height = h;
    return s;
}

/// An unlit rectangle facing the camera: x in [x0, x1], y in [y0, y1], at depth z.
ObjectDesc quad(float x0, float x1, float y0, float y1, float z, Rgba color) {
    ObjectDesc o;
    o.shape = PlaneParams{x1 - x0, y1 - y0, 1};
    TransformOp t;
    t.kind = TransformOp::Kind::Translate;
    t.vector = {(x0 + x1) / 2, (y0 + y1) / 2, z};
    o.transform = {t};
    o.lighting = false;
    o.color = color;
    return o;
}

RenderOptions no_dither() {
    RenderOptions o;
    o.dither = false;
    return o;
}

/// The framebuffer colour at (x, y), y from the top.
Rgba at(const RenderResult& r, int x, int y) {
    return r.linear[static_cast<std::size_t>(y) * static_cast<std::size_t>(r.image.width) +
                    static_cast<std::size_t>(x)];
}

int code8(float v) {
    return static_cast<int>(std::floor(v * 255 + 0.5f));
}

using Codes = std::array<int, 3>;
Codes codes(Rgba c) {
    return {code8(c.r), code8(c.g), code8(c.b)};
}

TEST(RenderFeatures, LinearFogAtTwoKnownDepths) {
    SceneDescription s = flat_scene(32, 16);
    s.fog.enabled = true;
    s.fog.mode = FogMode::Linear;
    s.fog.start = 2;
    s.fog.end = 10;
    s.fog.set_color({0, 0.2f, 1, 1});
    const Rgba c{1, 0.5f, 0.25f, 1};
    s.objects = {quad(-1, 0, -1, 1, 0, c), quad(0, 1, -1, 1, -3, c)};
    const RenderResult r = render_scene(s, no_dither());
    // Left: eye distance 5, f = (10 - 5) / 8 = 0.625: C = f c + (1 - f) fog.
    // (159.375, 98.81, 135.47) -> 159, 99, 135.
    EXPECT_EQ(codes(at(r, 8, 8)), (Codes{159, 99, 135}));
    // Right: distance 8, f = 0.25: (63.75, 70.13, 207.2) -> 64, 70, 207.
    EXPECT_EQ(codes(at(r, 24, 8)), (Codes{64, 70, 207}));
}

TEST(RenderFeatures, TexturedQuadShowsThePngTopRowAtTheTop) {
    testing::TempDir dir("render-texture");
    Image png(2, 2, 3);
    const std::uint16_t texels[2][2][3] = {{{200, 30, 40}, {20, 210, 60}},   // top row
                                           {{70, 80, 220}, {240, 230, 10}}}; // bottom row
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x)
            for (int c = 0; c < 3; ++c) png.at(x, y, c) = texels[y][x][c];
    TextureDesc t;
    t.file = "checker.png";
    t.path = dir.path / t.file;
    write_png(t.path, png);
    t.image = std::make_shared<Image>(read_png(t.path));
    t.env_mode = TexEnvMode::Replace;
    t.sampler.min_filter = MinFilter::Nearest;
    t.sampler.mag_filter = MagFilter::Nearest;

    SceneDescription s = flat_scene(16, 16);
    ObjectDesc o = quad(-1, 1, -1, 1, 0, {1, 1, 1, 1});
    o.texture = t;
    s.objects = {o};
    // display (the default): the PNG's codes go in and come out unchanged, as in a GL program.
    for (OutputEncoding e : {OutputEncoding::Display, OutputEncoding::Srgb}) {
        s.output.encoding = e;
        // srgb: the texture is decoded from sRGB and the output re-encoded; sRGB storage keeps
        // the 8-bit codes exact through the framebuffer.
        s.output.format.pixel_format =
            e == OutputEncoding::Srgb ? PixelFormat::Srgb8Alpha8 : PixelFormat::Rgba8;
        const RenderResult r = render_scene(s, no_dither());
        const auto px = [&](int x, int y, int c) { return int(r.image.at(x, y, c)); };
        for (auto [x, y, tx, ty] :
             {std::array{3, 3, 0, 0}, {12, 3, 1, 0}, {3, 12, 0, 1}, {12, 12, 1, 1}})
            for (int c = 0; c < 3; ++c)
                EXPECT_EQ(px(x, y, c), texels[ty][tx][c]) << x << "," << y << " " << int(e);
    }
}

TEST(RenderFeatures, AlphaBlendOverAnOpaqueQuad) {
    SceneDescription s = flat_scene(16, 16);
    ObjectDesc back = quad(-1, 1, -1, 1, -1, {1, 0.5f, 0, 1});
    ObjectDesc front = quad(-1, 0, -1, 1, 0, {0, 0, 1, 0.25f});
    front.blend = BlendState{};
    front.blend->enabled = true;
    front.blend->set_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha, BlendFactor::One,
                          BlendFactor::Zero);
    s.objects = {back, front};
    const RenderResult r = render_scene(s, no_dither());
    // 0.25 (0, 0, 1) + 0.75 (1, 0.5, 0) = (0.75, 0.375, 0.25) -> 191, 96, 64 (the destination
    // was stored at 8 bits first: 0.5 -> 128/255; 0.75 * 128 = 96).
    EXPECT_EQ(codes(at(r, 4, 8)), (Codes{191, 96, 64}));
    EXPECT_EQ(codes(at(r, 12, 8)), (Codes{255, 128, 0})); // no blend on the right half
}

TEST(RenderFeatures, Rgb565QuantizesEachChannelToItsBits) {
    SceneDescription s = flat_scene(8, 8);
    s.output.format.pixel_format = PixelFormat::Rgb565;
    s.output.encoding = OutputEncoding::Linear;
    s.objects = {quad(-1, 1, -1, 1, 0, {0.5f, 0.5f, 0.3f, 1})};
    const RenderResult r = render_scene(s, no_dither());
    const Rgba c = at(r, 4, 4);
    // round(0.5 * 31) = 16 (a tie, up), round(0.5 * 63) = 32, round(0.3 * 31) = 9.
    EXPECT_FLOAT_EQ(c.r, 16.0f / 31);
    EXPECT_FLOAT_EQ(c.g, 32.0f / 63);
    EXPECT_FLOAT_EQ(c.b, 9.0f / 31);
    // Linear encoding writes those values as 8-bit codes: 131.6, 129.5, 74.03.
    EXPECT_EQ(r.image.at(4, 4, 0), 132);
    EXPECT_EQ(r.image.at(4, 4, 1), 130);
    EXPECT_EQ(r.image.at(4, 4, 2), 74);
    EXPECT_FALSE(r.png.srgb);
    EXPECT_DOUBLE_EQ(r.png.gamma, 1.0);
}

TEST(RenderFeatures, AccumulationSamplesCoverAnEdgeFractionally) {
    // A white quad whose right edge is at pixel x = 8.25 of 16. Each pass moves the image by its
    // offset dx, so pixel 8 (centre 8.5) is covered when 8.25 + dx > 8.5: the offsets above
    // 0.25 are 3 of the first 16 Halton base-2 points (0.875, 0.8125 and 0.9375, minus 0.5).
    SceneDescription s = flat_scene(16, 4);
    s.objects = {quad(-1, 8.25f / 8 - 1, -1, 1, 0, {1, 1, 1, 1})};
    const RenderResult one = render_scene(s, no_dither());
    EXPECT_EQ(code8(at(one, 7, 2).r), 255);
    EXPECT_EQ(code8(at(one, 8, 2).r), 0); // one sample at the centre: uncovered
    s.output.samples = 16;
    const RenderResult many = render_scene(s, no_dither());
    EXPECT_EQ(many.passes, 16);
    EXPECT_EQ(code8(at(many, 7, 2).r), 255);
    EXPECT_NEAR(at(many, 8, 2).r, 3.0f / 16, 1.5f / 255);
    EXPECT_EQ(code8(at(many, 9, 2).r), 0);
    // Columns 0..7 of 4 rows in every pass, column 8 in 3 of the 16.
    EXPECT_EQ(one.fragments, 32u);
    EXPECT_EQ(many.fragments, 16u * 32u + 3u * 4u);
}

TEST(RenderFeatures, FloatFramebufferKeepsAdditiveBlendsAboveOne) {
    SceneDescription s = flat_scene(8, 8);
    s.output.format.pixel_format = PixelFormat::Rgba32F;
    ObjectDesc a = quad(-1, 1, -1, 1, -1, {0.75f, 0.5f, 0.25f, 1});
    ObjectDesc b = quad(-1, 1, -1, 1, 0, {0.75f, 0.25f, 0.5f, 1});
    b.blend = BlendState{};
    b.blend->enabled = true;
    b.blend->set_func(BlendFactor::One, BlendFactor::One, BlendFactor::One, BlendFactor::One);
    s.objects = {a, b};
    const RenderResult r = render_scene(s, no_dither());
    const Rgba c = at(r, 4, 4);
    EXPECT_FLOAT_EQ(c.r, 1.5f);
    EXPECT_FLOAT_EQ(c.g, 0.75f);
    EXPECT_FLOAT_EQ(c.b, 0.75f);
    EXPECT_EQ(r.image.bit_depth, 16);
    EXPECT_EQ(r.image.at(4, 4, 0), 65535); // the PNG clamps; the PFM keeps 1.5
}

/// lcms2's view of a PNG sample: decode `code` (8-bit) from `profile` to linear sRGB.
std::array<double, 3> decode_with(cmsHPROFILE profile, std::array<std::uint8_t, 3> code) {
    cmsCIExyY d65;
    cmsWhitePointFromTemp(&d65, 6504);
    const cmsCIExyYTRIPLE srgb = {{0.64, 0.33, 1}, {0.30, 0.60, 1}, {0.15, 0.06, 1}};
    cmsToneCurve* lin = cmsBuildGamma(nullptr, 1.0);
    cmsToneCurve* curves[3] = {lin, lin, lin};
    cmsHPROFILE linear = cmsCreateRGBProfile(&d65, &srgb, curves);
    cmsHTRANSFORM t = cmsCreateTransform(profile, TYPE_RGB_8, linear, TYPE_RGB_DBL,
                                         INTENT_RELATIVE_COLORIMETRIC, cmsFLAGS_NOCACHE);
    std::array<double, 3> out{};
    cmsDoTransform(t, code.data(), out.data(), 1);
    cmsDeleteTransform(t);
    cmsCloseProfile(linear);
    cmsFreeToneCurve(lin);
    return out;
}

cmsHPROFILE gamma_profile(double gamma, const cmsCIExyYTRIPLE& primaries) {
    cmsCIExyY d65;
    cmsWhitePointFromTemp(&d65, 6504);
    cmsToneCurve* g = cmsBuildGamma(nullptr, gamma);
    cmsToneCurve* curves[3] = {g, g, g};
    cmsHPROFILE p = cmsCreateRGBProfile(&d65, &primaries, curves);
    cmsFreeToneCurve(g);
    return p;
}

const cmsCIExyYTRIPLE kSrgbPrimaries = {{0.64, 0.33, 1}, {0.30, 0.60, 1}, {0.15, 0.06, 1}};
const cmsCIExyYTRIPLE kAdobePrimaries = {{0.64, 0.33, 1}, {0.21, 0.71, 1}, {0.15, 0.06, 1}};

SceneDescription colour_patch(Rgba c) {
    SceneDescription s = flat_scene(4, 4);
    s.output.format.pixel_format = PixelFormat::Rgba16; // 16-bit linear: no 8-bit banding
    s.objects = {quad(-1, 1, -1, 1, 0, c)};
    return s;
}

TEST(RenderFeatures, GammaEncodingRoundTripsThroughLcms) {
    SceneDescription s = colour_patch({0.2f, 0.5f, 0.05f, 1});
    s.output.encoding = OutputEncoding::Gamma;
    s.output.gamma = 2.2;
    const RenderResult r = render_scene(s, no_dither());
    EXPECT_DOUBLE_EQ(r.png.gamma, 2.2);
    EXPECT_FALSE(r.png.srgb);
    // 16-bit PNG (the framebuffer has 16 bits): compare v^(1/2.2) exactly, then decode.
    EXPECT_EQ(r.image.at(1, 1, 0), std::lround(std::pow(0.2, 1 / 2.2) * 65535));
    cmsHPROFILE p = gamma_profile(2.2, kSrgbPrimaries);
    const auto back = decode_with(p, {static_cast<std::uint8_t>(r.image.at(1, 1, 0) / 257),
                                      static_cast<std::uint8_t>(r.image.at(1, 1, 1) / 257),
                                      static_cast<std::uint8_t>(r.image.at(1, 1, 2) / 257)});
    cmsCloseProfile(p);
    EXPECT_NEAR(back[0], 0.2, 0.003);
    EXPECT_NEAR(back[1], 0.5, 0.003);
    EXPECT_NEAR(back[2], 0.05, 0.003);
}

TEST(RenderFeatures, IccEncodingIntoAWiderGamutRoundTripsThroughLcms) {
    cmsHPROFILE adobe = gamma_profile(2.2, kAdobePrimaries);
    cmsUInt32Number size = 0;
    cmsSaveProfileToMem(adobe, nullptr, &size);
    std::vector<std::uint8_t> bytes(size);
    cmsSaveProfileToMem(adobe, bytes.data(), &size);

    const Rgba c{0.1f, 0.6f, 0.3f, 1};
    SceneDescription s = colour_patch(c);
    s.output.encoding = OutputEncoding::Icc;
    s.output.icc_profile = "adobe.icc";
    s.output.icc_data = bytes;
    RenderResult r = render_scene(s, no_dither());
    EXPECT_EQ(r.png.icc_profile, bytes);
    // Wider gamut: the same green needs a smaller green code than in sRGB.
    SceneDescription plain = colour_patch(c);
    plain.output.encoding = OutputEncoding::Srgb;
    EXPECT_LT(r.image.at(1, 1, 1), render_scene(plain, no_dither()).image.at(1, 1, 1));
    const auto to8 = [&](int ch) { return static_cast<std::uint8_t>(r.image.at(1, 1, ch) / 257); };
    const auto back = decode_with(adobe, {to8(0), to8(1), to8(2)});
    cmsCloseProfile(adobe);
    EXPECT_NEAR(back[0], c.r, 0.006);
    EXPECT_NEAR(back[1], c.g, 0.006);
    EXPECT_NEAR(back[2], c.b, 0.006);
}

TEST(RenderFeatures, DisplayEncodingIsTheDefaultAndWritesTheValues) {
    SceneDescription s = colour_patch({0.2f, 0.002f, 1, 1});
    EXPECT_EQ(s.output.encoding, OutputEncoding::Display);
    const RenderResult r = render_scene(s, no_dither());
    EXPECT_TRUE(r.png.srgb); // shown as an sRGB monitor shows a GL window's values
    EXPECT_EQ(r.image.at(1, 1, 0), std::lround(0.2 * 65535));
    EXPECT_EQ(r.image.at(1, 1, 1), std::lround(0.002 * 65535));
    EXPECT_EQ(r.image.at(1, 1, 2), 65535);
}

TEST(RenderFeatures, SrgbEncodingMatchesTheFormula) {
    SceneDescription s = colour_patch({0.2f, 0.002f, 1, 1});
    s.output.encoding = OutputEncoding::Srgb;
    const RenderResult r = render_scene(s, no_dither());
    EXPECT_TRUE(r.png.srgb);
    const double v = 1.055 * std::pow(double(std::lround(0.2 * 65535)) / 65535, 1 / 2.4) - 0.055;
    EXPECT_EQ(r.image.at(1, 1, 0), std::lround(v * 65535));
    EXPECT_EQ(r.image.at(1, 1, 1), std::lround(12.92 * std::lround(0.002 * 65535) / 65535 * 65535));
    EXPECT_EQ(r.image.at(1, 1, 2), 65535);
}

TEST(RenderFeatures, BadIccProfileIsAnError) {
    SceneDescription s = colour_patch({0.5f, 0.5f, 0.5f, 1});
    s.output.encoding = OutputEncoding::Icc;
    s.output.icc_profile = "junk.icc";
    s.output.icc_path = "junk.icc";
    s.output.icc_data = {1, 2, 3, 4, 5};
    try {
        render_scene(s);
        ADD_FAILURE() << "no error";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("output.icc_profile"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("junk.icc"), std::string::npos) << e.what();
    }
}

TEST(RenderFeatures, FourSamplesHalveThePixelAnEdgeCrosses) {
    // Edge at x = 7.7; the offsets of 4 passes are 0, -0.25, 0.25, -0.375 (Halton base 2 minus
    // 0.5): pixel 7 (centre 7.5) is covered when 7.7 + dx > 7.5, in 2 passes of 4.
    SceneDescription s = flat_scene(16, 4);
    s.objects = {quad(-1, 7.7f / 8 - 1, -1, 1, 0, {1, 1, 1, 1})};
    s.output.samples = 4;
    const RenderResult r = render_scene(s, no_dither());
    EXPECT_NEAR(at(r, 7, 2).r, 0.5f, 1.5f / 255);
    EXPECT_EQ(code8(at(r, 6, 2).r), 255);
}

} // namespace
} // namespace candela::test
