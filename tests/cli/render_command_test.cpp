// `candela render`: the built-in scene, an example file, overrides, and bad input (exit 2, a
// message naming the problem, no output file).

#include "run_candela.hpp"

#include "candela/image_io.hpp"
#include "candela/scene_render.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h> // getpid: a folder per test process (ctest -j runs them at once)

namespace candela::test {
namespace {

std::filesystem::path out_dir() {
    auto d = std::filesystem::temp_directory_path() /
             ("candela-cli-render-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
}

std::filesystem::path fresh(const std::string& name) {
    const auto p = out_dir() / name;
    std::filesystem::remove(p);
    return p;
}

std::string example(const std::string& name) {
    return std::string(CANDELA_SOURCE_DIR) + "/examples/scenes/" + name;
}

/// The RGB samples whatever the PNG's channel count.
std::vector<std::uint16_t> rgb(const Image& im) {
    std::vector<std::uint16_t> out;
    for (std::size_t i = 0; i < im.samples.size(); i += im.channels)
        out.insert(out.end(), im.samples.begin() + i, im.samples.begin() + i + 3);
    return out;
}

RenderOptions small() {
    RenderOptions o;
    o.width = 96;
    o.height = 72;
    return o;
}

TEST(CliRender, DefaultSceneMatchesTheLibraryAndSummarizes) {
    const auto path = fresh("default.png");
    const RunResult r = run_candela({"render", "-o", path.string(), "--size", "96x72"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("96x72"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("triangles"), std::string::npos) << r.out;
    const Image png = read_png(path);
    ASSERT_EQ(png.width, 96);
    ASSERT_EQ(png.height, 72);
    EXPECT_EQ(rgb(png), rgb(render_scene(default_scene(), small()).image));
}

TEST(CliRender, ExampleSceneRendersAsTheLibraryDoes) {
    const auto path = fresh("shade-models.png");
    const RunResult r = run_candela(
        {"render", example("shade-models.json"), "-o", path.string(), "--size", "96x72", "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(rgb(read_png(path)),
              rgb(render_scene(read_scene(example("shade-models.json")), small()).image));
}

TEST(CliRender, ShadeFlatDiffersFromSmooth) {
    const auto flat = fresh("flat.png"), smooth = fresh("smooth.png");
    ASSERT_EQ(run_candela({"render", "-o", flat.string(), "--size", "96x72", "--shade", "flat"})
                  .exit_code,
              0);
    ASSERT_EQ(run_candela({"render", "-o", smooth.string(), "--size", "96x72", "--shade", "smooth"})
                  .exit_code,
              0);
    EXPECT_NE(rgb(read_png(flat)), rgb(read_png(smooth)));
}

TEST(CliRender, UnsupportedFeatureIsBadInputAndWritesNothing) {
    const auto scene = out_dir() / "index4.json";
    std::ofstream(scene) << "{\"output\": {\"format\": \"index4\"}}\n";
    const auto path = fresh("index4.png");
    const RunResult r =
        run_candela({"render", scene.string(), "-o", path.string(), "--size", "96x72"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("index4.json: colour-index buffers of 4 bits (the framebuffer has 8 or "
                         "12) (output.format): not supported by the renderer yet (docs/status.md)"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(CliRender, ColourIndexExampleShowsItsPaletteAndFog) {
    const auto path = fresh("index.png");
    const RunResult r = run_candela(
        {"render", example("color-index-fog.json"), "-o", path.string(), "--size", "160x120"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("index8"), std::string::npos) << r.out;
    const Image im = read_png(path);
    // The corner is the clear index 64: the haze (0.62, 0.64, 0.7) sRGB-encoded.
    EXPECT_EQ(im.at(0, 0, 0), 206);
    EXPECT_EQ(im.at(0, 0, 1), 209);
    EXPECT_EQ(im.at(0, 0, 2), 218);
    // The near torus (left) is red-dominant from its ramp, the far sphere (right) blue-dominant.
    const int ty = 120 / 2, tx = 160 / 4 - 16; // on the torus's outer ring
    EXPECT_GT(im.at(tx, ty, 0), im.at(tx, ty, 2)) << tx << "," << ty;
    int sx = 0;
    for (int x = 80; x < 160 && sx == 0; ++x)
        if (im.at(x, 120 / 2 - 6, 2) > im.at(x, 120 / 2 - 6, 0) + 20) sx = x;
    EXPECT_GT(sx, 0) << "no blue-ramp pixel right of centre";
}

TEST(CliRender, MalformedSceneNamesFileAndLine) {
    const auto scene = out_dir() / "bad.json";
    std::ofstream(scene) << "{\n  \"camera\": {\"fov\": \"wide\"}\n}\n";
    const auto path = fresh("bad.png");
    const RunResult r = run_candela({"render", scene.string(), "-o", path.string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(scene.string() + ":2:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("camera.fov"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(CliRender, BadOptionsAreBadInput) {
    const auto path = fresh("opts.png");
    const RunResult size = run_candela({"render", "-o", path.string(), "--size", "96by72"});
    EXPECT_EQ(size.exit_code, 2);
    EXPECT_NE(size.err.find("--size"), std::string::npos) << size.err;
    const RunResult shade = run_candela({"render", "-o", path.string(), "--shade", "gouraud"});
    EXPECT_EQ(shade.exit_code, 2);
    EXPECT_NE(shade.err.find("gouraud"), std::string::npos) << shade.err;
    const RunResult missing =
        run_candela({"render", "/nonexistent/scene.json", "-o", path.string()});
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.err.find("/nonexistent/scene.json"), std::string::npos) << missing.err;
    EXPECT_FALSE(std::filesystem::exists(path));
}

} // namespace
} // namespace candela::test
