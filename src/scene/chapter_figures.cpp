// The chapter's figures (chapter_figures.hpp): each one a few scenes in code, rendered through
// render_scene and composed into one page. Lit panels sit on a near-black background, plots on
// white; every render uses 4 accumulation passes so edges read cleanly at figure size.
#include "candela/chapter_figures.hpp"

#include "candela/figures.hpp"
#include "candela/fixed/biased.hpp"
#include "candela/output_encoding.hpp"
#include "candela/scene_draw.hpp"
#include "candela/scene_render.hpp"

#include <algorithm>
#include <cmath>

namespace candela {
namespace {

constexpr int kPanel = 240;
constexpr Rgba kDark{0.02f, 0.02f, 0.025f, 1};

TransformOp translate(float x, float y, float z) {
    TransformOp t;
    t.kind = TransformOp::Kind::Translate;
    t.vector = {x, y, z};
    return t;
}
TransformOp rotate(float degrees, float x, float y, float z) {
    TransformOp t;
    t.kind = TransformOp::Kind::Rotate;
    t.angle = degrees;
    t.vector = {x, y, z};
    return t;
}
TransformOp scale(float x, float y, float z) {
    TransformOp t;
    t.kind = TransformOp::Kind::Scale;
    t.vector = {x, y, z};
    return t;
}

Light light(Vec4 position, float diffuse = 1, float specular = 1, float ambient = 0) {
    Light l;
    l.enabled = true;
    l.position = position;
    l.ambient = {ambient, ambient, ambient, 1};
    l.diffuse = {diffuse, diffuse, diffuse, 1};
    l.specular = {specular, specular, specular, 1};
    return l;
}

/// A perspective view of the origin from +z, one key light from the upper left.
SceneDescription lit_panel(int width = kPanel, int height = kPanel) {
    SceneDescription s;
    s.camera.position = {0, 0, 4.2f};
    s.camera.fov = 33;
    s.background = kDark;
    s.lights = {light({-1, 1, 1.2f, 0}, 1, 1, 0.3f)};
    s.output.width = width;
    s.output.height = height;
    s.output.samples = 4;
    return s;
}

ObjectDesc sphere(const Material& m, SceneShadeModel shade = SceneShadeModel::Phong) {
    ObjectDesc o;
    o.shape = SphereParams{1, 48, 24};
    o.material = m;
    o.shade_model = shade;
    return o;
}

Image render(const SceneDescription& s) {
    return render_scene(s).image;
}

constexpr Rgba kBlack{0, 0, 0, 1};

// Figure 3.4: ambient, diffuse, specular and emissive reflection apart, then summed.
Image figure_components() {
    Material full;
    full.ambient = {0.35f, 0.12f, 0.08f, 1};
    full.diffuse = {0.75f, 0.28f, 0.18f, 1};
    full.specular = {0.8f, 0.8f, 0.8f, 1};
    full.shininess = 40;
    full.emission = {0.06f, 0.04f, 0.16f, 1};
    std::vector<Material> parts(5, full);
    parts[0].diffuse = parts[0].specular = parts[0].emission = kBlack;
    parts[1].ambient = parts[1].specular = parts[1].emission = kBlack;
    parts[2].ambient = parts[2].diffuse = parts[2].emission = kBlack;
    parts[3].ambient = parts[3].diffuse = parts[3].specular = kBlack;
    std::vector<Image> panels;
    for (const Material& m : parts) {
        SceneDescription s = lit_panel(200, 200);
        s.objects = {sphere(m)};
        panels.push_back(render(s));
    }
    return compose_panels(panels, 5);
}

// Figure 3.5: a closed sphere and an open cylinder (its inside visible) under one-sided and
// two-sided lighting; the back material is blue. Closed: both the same. Open: one-sided lights the
// inside with the front material and the outward normal (dark, wrong); two-sided with the back.
Image figure_sidedness() {
    Material front, back;
    front.ambient = {0.25f, 0.2f, 0.07f, 1};
    front.diffuse = {0.78f, 0.6f, 0.2f, 1};
    front.specular = {0.6f, 0.55f, 0.4f, 1};
    front.shininess = 30;
    back.ambient = {0.05f, 0.1f, 0.25f, 1};
    back.diffuse = {0.2f, 0.4f, 0.9f, 1};
    back.specular = {0.3f, 0.3f, 0.3f, 1};
    back.shininess = 20;
    std::vector<Image> panels;
    for (bool two_sided : {false, true}) {
        SceneDescription closed = lit_panel();
        closed.light_model.two_sided = two_sided;
        ObjectDesc ball = sphere(front);
        ball.back_material = back;
        closed.objects = {ball};
        panels.push_back(render(closed));

        SceneDescription open = lit_panel();
        open.light_model.two_sided = two_sided;
        open.lights = {light({-0.6f, 1, 1.5f, 0}, 1, 1, 0.4f)};
        ObjectDesc tube;
        tube.shape = CylinderParams{0.7f, 0.7f, 1.5f, 48, 1, false};
        tube.transform = {rotate(-62, 1, 0, 0), rotate(20, 0, 0, 1), translate(0, 0, -0.75f)};
        tube.material = front;
        tube.back_material = back;
        tube.shade_model = SceneShadeModel::Phong;
        open.objects = {tube};
        panels.push_back(render(open));
    }
    return compose_panels(panels, 2);
}

// Figure 3.6: diffuse (matte, no specular) against specular (a dark glossy surface) reflection.
Image figure_diffuse_specular() {
    Material matte, glossy;
    matte.ambient = {0.1f, 0.14f, 0.1f, 1};
    matte.diffuse = {0.35f, 0.7f, 0.35f, 1};
    glossy.ambient = {0.02f, 0.04f, 0.02f, 1};
    glossy.diffuse = {0.06f, 0.12f, 0.06f, 1};
    glossy.specular = {0.9f, 0.9f, 0.9f, 1};
    glossy.shininess = 60;
    std::vector<Image> panels;
    for (const Material& m : {matte, glossy}) {
        SceneDescription s = lit_panel();
        s.objects = {sphere(m)};
        panels.push_back(render(s));
    }
    return compose_panels(panels, 2);
}

/// A floor (a finely divided plane) with three spheres, seen from above and in front.
SceneDescription floor_scene() {
    SceneDescription s = lit_panel(320, 240);
    s.camera.position = {0, 3.2f, 5.5f};
    s.camera.target = {0, 0, 0};
    s.camera.fov = 40;
    Material floor_material;
    floor_material.ambient = {0.08f, 0.08f, 0.08f, 1};
    floor_material.diffuse = {0.8f, 0.8f, 0.75f, 1};
    floor_material.specular = {0.2f, 0.2f, 0.2f, 1};
    floor_material.shininess = 10;
    ObjectDesc floor;
    floor.shape = PlaneParams{7, 7, 32};
    floor.transform = {rotate(-90, 1, 0, 0)};
    floor.material = floor_material;
    floor.shade_model = SceneShadeModel::Phong;
    s.objects = {floor};
    Material ball;
    ball.diffuse = {0.7f, 0.25f, 0.2f, 1};
    ball.specular = {0.6f, 0.6f, 0.6f, 1};
    ball.shininess = 40;
    for (float x : {-2.0f, 0.0f, 2.0f}) {
        ObjectDesc o = sphere(ball);
        o.shape = SphereParams{0.6f, 40, 20};
        o.transform = {translate(x, 0.6f, 0)};
        s.objects.push_back(o);
    }
    return s;
}

// Figure 3.7: a directional light (parallel rays, w = 0: every sphere lit alike, the floor
// evenly) against a positional light just above the middle sphere (w = 1, attenuated: a pool of
// light, each sphere lit from its own direction).
Image figure_light_position() {
    SceneDescription directional = floor_scene();
    directional.lights = {light({-0.4f, 1, 0.5f, 0}, 0.9f, 0.8f, 0.1f)};
    SceneDescription positional = floor_scene();
    Light bulb = light({0, 1.9f, 0.6f, 1}, 1.6f, 1.0f, 0.1f);
    bulb.linear_attenuation = 0.25f;
    bulb.quadratic_attenuation = 0.15f;
    positional.lights = {bulb};
    return compose_panels({render(directional), render(positional)}, 2);
}

// Figure 3.8: a spotlight straight down onto a floor. Top row: cutoff 15, 30 and 45 degrees
// (exponent 0: a hard edge). Bottom row: cutoff 45 with exponents 0, 8 and 64 (the light
// concentrates towards the axis).
Image figure_spotlight() {
    std::vector<Image> panels;
    const auto panel = [](float cutoff, float exponent) {
        SceneDescription s = lit_panel(220, 220);
        // Straight down onto the floor, so the cones' footprints are circles.
        s.camera.position = {0, 7.5f, 0};
        s.camera.up = {0, 0, -1};
        s.camera.fov = 45;
        Material m;
        m.ambient = {0.05f, 0.05f, 0.05f, 1};
        m.diffuse = {0.9f, 0.85f, 0.6f, 1};
        ObjectDesc floor;
        floor.shape = PlaneParams{8, 8, 24};
        floor.transform = {rotate(-90, 1, 0, 0)};
        floor.material = m;
        floor.shade_model = SceneShadeModel::Phong;
        s.objects = {floor};
        Light spot = light({0, 2.5f, 0, 1}, 1, 0, 0);
        spot.spot_direction = {0, -1, 0};
        spot.spot_cutoff = cutoff;
        spot.spot_exponent = exponent;
        s.lights = {spot};
        s.light_model.ambient = {0.05f, 0.05f, 0.05f, 1};
        return render(s);
    };
    for (float cutoff : {15.0f, 30.0f, 45.0f}) panels.push_back(panel(cutoff, 0));
    for (float exponent : {0.0f, 8.0f, 64.0f}) panels.push_back(panel(45, exponent));
    return compose_panels(panels, 3);
}

/// An unlit axis-aligned box (a plot mark) at z = 0 of an orthographic view.
ObjectDesc mark(float x0, float x1, float y0, float y1, Rgba color) {
    ObjectDesc o;
    o.shape = PlaneParams{std::max(x1 - x0, 1e-4f), std::max(y1 - y0, 1e-4f), 1};
    o.transform = {translate((x0 + x1) / 2, (y0 + y1) / 2, 0)};
    o.lighting = false;
    o.color = color;
    return o;
}

// Figure 3.9: the biased representation as a plot. The 16 codes k of a 4-bit Biased<4, 1, 1>
// (u = v / 2 + 1/2) along x, the value each represents, (2k - 15) / 15, as a bar: the values
// are symmetric, and 0 falls between codes 7 and 8 (not representable). A thin grey line is the
// continuous map u -> 2u - 1.
Image figure_biased() {
    SceneDescription s;
    s.camera.projection = Projection::Ortho;
    s.camera.bounds = {-1.5f, 17.5f, -1.25f, 1.25f};
    s.camera.position = {0, 0, 5};
    s.background = {1, 1, 1, 1};
    s.output.width = 760;
    s.output.height = 200;
    s.output.samples = 4;
    const Rgba negative{0.75f, 0.15f, 0.1f, 1}, positive{0.1f, 0.3f, 0.75f, 1}, axis{0, 0, 0, 1},
        grid{0.7f, 0.7f, 0.7f, 1};
    for (float y : {-1.0f, 1.0f})
        s.objects.push_back(mark(-0.5f, 16.5f, y - 0.004f, y + 0.004f, grid));
    using B = Biased<4, 1, 1>;
    for (int k = 0; k < 16; ++k) {
        const float v = static_cast<float>(B::from_bits(static_cast<std::uint32_t>(k)).value());
        const float x = static_cast<float>(k) + 0.5f;
        s.objects.push_back(mark(x - 0.32f, x + 0.32f, std::min(v, 0.0f), std::max(v, 0.0f),
                                 v < 0 ? negative : positive));
    }
    // The continuous map as a staircase of thin segments (u = x / 16 over the plot).
    for (int i = 0; i < 160; ++i) {
        const float x = 16.0f * (static_cast<float>(i) + 0.5f) / 160;
        const float v = 2 * x / 16 - 1;
        s.objects.push_back(mark(x - 0.06f, x + 0.06f, v - 0.012f, v + 0.012f, grid));
    }
    s.objects.push_back(mark(-0.5f, 16.5f, -0.006f, 0.006f, axis)); // v = 0
    s.objects.push_back(mark(-0.02f, 0.02f, -1.1f, 1.1f, axis));    // the value axis
    // Depth: later marks are drawn over earlier ones at the same depth only with LEQUAL; keep
    // them apart in z instead, the axes in front.
    for (std::size_t i = 0; i < s.objects.size(); ++i)
        s.objects[i].transform.push_back(translate(0, 0, 0.001f * static_cast<float>(i)));
    return compose_panels({render(s)}, 1);
}

// Table 3.1: the common materials as a chart of spheres (the built-in gallery).
Image figure_materials() {
    SceneDescription s = default_scene();
    s.output.width = 800;
    s.output.height = 600;
    s.output.samples = 4;
    return compose_panels({render(s)}, 1);
}

// Flat, Gouraud and Phong shading of one coarse sphere (12 x 8 facets): facets, smooth colours
// with a broken highlight, and the highlight computed per fragment.
Image figure_shading() {
    Material m;
    m.ambient = {0.1f, 0.1f, 0.25f, 1};
    m.diffuse = {0.3f, 0.4f, 0.85f, 1};
    m.specular = {0.9f, 0.9f, 0.9f, 1};
    m.shininess = 50;
    std::vector<Image> panels;
    for (SceneShadeModel shade :
         {SceneShadeModel::Flat, SceneShadeModel::Smooth, SceneShadeModel::Phong}) {
        SceneDescription s = lit_panel();
        ObjectDesc o = sphere(m, shade);
        o.shape = SphereParams{1, 12, 8};
        o.transform = {rotate(-70, 1, 0, 0), rotate(15, 0, 0, 1)}; // the poles up and back
        s.objects = {o};
        panels.push_back(render(s));
    }
    return compose_panels(panels, 3);
}

// A ramp at 4, 5, 6 and 8 bits per component, top to bottom: the same linear ramp rendered
// (dither off) into RGBA4444, RGB5_A1, RGB565 (its 6-bit green shown as grey) and RGBA8. The ramp
// is a white quad under linear fog to black (the fog factor falls linearly across it, tilted away
// from an orthographic camera). The stored codes are shown directly, as on a display without
// gamma correction, so every band has the same width.
Image figure_bit_depth() {
    struct Row {
        PixelFormat format;
        int channel; // shown as grey
    };
    const Row rows[] = {{PixelFormat::Rgba4444, 0},
                        {PixelFormat::Rgb5A1, 0},
                        {PixelFormat::Rgb565, 1},
                        {PixelFormat::Rgba8, 0}};
    std::vector<Image> panels;
    for (const Row& row : rows) {
        SceneDescription s;
        s.camera.projection = Projection::Ortho;
        s.camera.bounds = {-1, 1, -0.1f, 0.1f};
        s.camera.position = {0, 0, 5};
        s.output.width = 640;
        s.output.height = 64;
        s.output.format.pixel_format = row.format;
        s.fog.enabled = true;
        s.fog.mode = FogMode::Linear;
        // The quad is rotated about y so that x = -1 is at eye distance 4 and x = 1 at 6; with
        // start 6 and end 4, f runs from 0 (black) to 1 (white) left to right.
        s.fog.start = 6;
        s.fog.end = 4;
        ObjectDesc quad;
        quad.shape = PlaneParams{2, 0.2f, 1};
        quad.transform = {rotate(45, 0, 1, 0), scale(std::sqrt(2.0f), 1, 1)};
        quad.lighting = false;
        s.objects = {quad};
        RenderOptions options;
        options.dither = false;
        const RenderResult r = render_scene(s, options);
        Image grey(r.image.width, r.image.height, 3);
        for (int y = 0; y < grey.height; ++y)
            for (int x = 0; x < grey.width; ++x) {
                const Rgba c = r.linear[static_cast<std::size_t>(y * grey.width + x)];
                const float v = row.channel == 0 ? c.r : c.g;
                const auto code =
                    static_cast<std::uint16_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
                // A mid-grey frame keeps the white end apart from the page.
                const bool frame = x == 0 || y == 0 || x == grey.width - 1 || y == grey.height - 1;
                for (int k = 0; k < 3; ++k) grey.at(x, y, k) = frame ? 128 : code;
            }
        panels.push_back(grey);
    }
    return compose_panels(panels, 1, 12);
}

// Colour-index mode with fog: five spheres receding into haze in an 8-bit index buffer, and the
// palette below them (entries 16 .. 95). Each sphere is lit through the ramp 16 .. 47 (ambient,
// diffuse and specular colour indexes 16, 38, 47; 2.14.5); fog adds (1 - f) * FOG_INDEX to the
// lit index (3.10, FOG_INDEX 48), so a lit index walks on through the ramp 48 .. 63 toward the
// haze colour and, fully fogged, lands in 64 .. 95, all haze (also the clear index).
Image figure_color_index_fog() {
    constexpr Rgba kHaze{0.6f, 0.62f, 0.68f, 1};
    constexpr Rgba kLitDark{0.03f, 0.008f, 0.004f, 1}, kLitBright{1, 0.6f, 0.42f, 1};
    SceneDescription s;
    s.camera.position = {0, 1, 4.5f};
    s.camera.target = {-1.2f, 0, -8};
    s.camera.fov = 42;
    s.camera.z_near = 0.5f;
    s.camera.z_far = 40;
    s.lights = {light({-0.2f, 1, 0.9f, 0})};
    s.output.width = 480;
    s.output.height = 240;
    s.output.format.index_bits = 8;
    s.output.encoding = OutputEncoding::Srgb; // the palette's ramps are linear light
    ColorIndexDesc palette;
    palette.entries = {kBlack};
    palette.ramps = {
        {16, 32, kLitDark, kLitBright}, {48, 16, kLitBright, kHaze}, {64, 32, kHaze, kHaze}};
    palette.clear_index = 64;
    s.color_index = palette;
    s.fog.enabled = true;
    s.fog.mode = FogMode::Linear;
    s.fog.start = 4;
    s.fog.end = 28;
    s.fog.index = 48;
    Material m;
    m.ambient_index = 16;
    m.diffuse_index = 36;
    m.specular_index = 47;
    m.shininess = 40;
    for (int i = 0; i < 5; ++i) {
        ObjectDesc o = sphere(m);
        o.shape = SphereParams{0.8f, 48, 24};
        o.transform = {translate(1.6f - 2.3f * float(i), 0, -1 - 3.4f * float(i))};
        s.objects.push_back(o);
    }
    const RenderResult r = render_scene(s);
    // The palette strip: entries 16 .. 95, 6 pixels each, encoded as the render is (sRGB).
    const Palette p = make_palette(s);
    constexpr int kFirst = 16, kCount = 80, kCell = 6, kStrip = 24;
    Image strip(kCount * kCell, kStrip, 3);
    for (int x = 0; x < strip.width; ++x) {
        const Rgba e = p.at(static_cast<std::uint32_t>(kFirst + x / kCell));
        const float rgb[3] = {e.r, e.g, e.b};
        for (int y = 0; y < strip.height; ++y)
            for (int c = 0; c < 3; ++c)
                strip.at(x, y, c) = static_cast<std::uint16_t>(
                    std::lround(encode_channel(OutputEncoding::Srgb, 2.2, rgb[c]) * 255));
    }
    // The render above the strip, on white with a 12-pixel margin.
    constexpr int kGap = 12;
    Image page(r.image.width + 2 * kGap, r.image.height + kStrip + 3 * kGap, 3);
    std::fill(page.samples.begin(), page.samples.end(), std::uint16_t{255});
    for (int y = 0; y < r.image.height; ++y)
        for (int x = 0; x < r.image.width; ++x)
            for (int c = 0; c < 3; ++c) page.at(kGap + x, kGap + y, c) = r.image.at(x, y, c);
    const int strip_x = kGap + (r.image.width - strip.width) / 2;
    for (int y = 0; y < strip.height; ++y)
        for (int x = 0; x < strip.width; ++x)
            for (int c = 0; c < 3; ++c)
                page.at(strip_x + x, 2 * kGap + r.image.height + y, c) = strip.at(x, y, c);
    return page;
}

} // namespace

Image compose_panels(const std::vector<Image>& panels, int columns, int gap) {
    if (panels.empty() || columns < 1 || gap < 0)
        throw std::invalid_argument("compose_panels: no panels, or columns < 1, or gap < 0");
    int cell_w = 0, cell_h = 0;
    for (const Image& p : panels) {
        if (p.channels < 3 || p.bit_depth != 8)
            throw std::invalid_argument("compose_panels: panels must be 8-bit RGB or RGBA");
        cell_w = std::max(cell_w, p.width);
        cell_h = std::max(cell_h, p.height);
    }
    const int n = static_cast<int>(panels.size());
    const int cols = std::min(columns, n), rows = (n + cols - 1) / cols;
    Image page(gap + cols * (cell_w + gap), gap + rows * (cell_h + gap), 3);
    std::fill(page.samples.begin(), page.samples.end(), std::uint16_t{255});
    for (int i = 0; i < n; ++i) {
        const Image& p = panels[static_cast<std::size_t>(i)];
        const int x0 = gap + (i % cols) * (cell_w + gap) + (cell_w - p.width) / 2;
        const int y0 = gap + (i / cols) * (cell_h + gap) + (cell_h - p.height) / 2;
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x)
                for (int c = 0; c < 3; ++c) page.at(x0 + x, y0 + y, c) = p.at(x, y, c);
    }
    return page;
}

const std::vector<ChapterFigure>& chapter_figures() {
    static const std::vector<ChapterFigure> figures = {
        {"gamma", "figure-3.1-3.2-gamma.png",
         "an intensity ramp on a gamma-2.5 display, uncorrected (top) and corrected through a "
         "lookup table (bottom)",
         "", [] { return figure_gamma(); }},
        {"components", "figure-3.4-lighting-components.png",
         "ambient, diffuse, specular and emissive reflection apart, then their sum", "",
         figure_components},
        {"sidedness", "figure-3.5-one-two-sided.png",
         "a closed sphere and an open cylinder (back material blue) under one-sided (top) and "
         "two-sided (bottom) lighting",
         "", figure_sidedness},
        {"diffuse-specular", "figure-3.6-diffuse-specular.png",
         "diffuse (matte) against specular (glossy) reflection", "", figure_diffuse_specular},
        {"light-position", "figure-3.7-directional-positional.png",
         "a directional light (left) against a positional, attenuated light (right)", "",
         figure_light_position},
        {"spotlight", "figure-3.8-spotlight.png",
         "a spotlight: cutoff 15, 30, 45 degrees (top), exponent 0, 8, 64 at cutoff 45 (bottom)",
         "", figure_spotlight},
        {"biased", "figure-3.9-biased.png",
         "the biased representation: the value (2k - 15) / 15 of each 4-bit code k; zero falls "
         "between two codes",
         "", figure_biased},
        {"materials", "table-3.1-materials.png", "the common materials of table 3.1 as spheres", "",
         figure_materials},
        {"shading", "shading-flat-gouraud-phong.png",
         "flat, Gouraud and Phong shading of one coarse sphere", "", figure_shading},
        {"bit-depth", "ramp-4-5-6-8-bits.png",
         "one ramp stored at 4, 5, 6 and 8 bits per component (top to bottom)", "",
         figure_bit_depth},
        {"color-index-fog", "color-index-fog.png",
         "colour-index mode with fog: lit spheres (index ramp 16..47) receding into haze as fog "
         "adds up to FOG_INDEX 48 to the index; the palette 16..95 below",
         "", figure_color_index_fog},
    };
    return figures;
}

} // namespace candela
