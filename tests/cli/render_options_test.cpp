// `candela render` options and their errors: framebuffer format, encodings, PFM output, samples,
// the summary line, every example scene, and bad input (exit 2, file:line:column: field, nothing
// written, an existing output left untouched).

#include "run_candela.hpp"

#include "../scene/exr_reader.hpp"
#include "candela/half.hpp"
#include "candela/hdr_io.hpp"
#include "candela/image_io.hpp"
#include "candela/scene_render.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <unistd.h>

namespace candela::test {
namespace {

namespace fs = std::filesystem;

// One folder per test process: ctest runs the tests of this file in parallel processes, and
// patch_scene rewrites its file, which another process could read half written.
fs::path out_dir() {
    auto d = fs::temp_directory_path() / ("candela-cli-options-test-" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
}

fs::path fresh(const std::string& name) {
    const auto p = out_dir() / name;
    fs::remove(p);
    return p;
}

/// A scene file with one unlit quad filling an orthographic view, colour (0.5, 0.5, 0.3).
fs::path patch_scene() {
    const auto p = out_dir() / "patch.json";
    std::ofstream(p) << R"({
  "camera": {"projection": "ortho", "bounds": [-1, 1, -1, 1], "position": [0, 0, 5]},
  "output": {"width": 8, "height": 8},
  "objects": [{"shape": "plane", "lighting": false, "color": [0.5, 0.5, 0.3, 1]}]
})";
    return p;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void expect_bad_input(const RunResult& r, const std::string& needle) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST(CliRenderOptions, FormatAndLinearEncodingGiveTheQuantizedCodes) {
    const auto path = fresh("565.png");
    const RunResult r = run_candela({"render", patch_scene().string(), "-o", path.string(),
                                     "--format", "rgb565", "--linear", "--no-dither"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("8x8 rgb565 linear, 1 pass, 2 triangles, 64 fragments"), std::string::npos)
        << r.out;
    const Image png = read_png(path);
    // 16/31, 32/63, 9/31 as 8-bit codes.
    EXPECT_EQ(png.at(4, 4, 0), 132);
    EXPECT_EQ(png.at(4, 4, 1), 130);
    EXPECT_EQ(png.at(4, 4, 2), 74);
    EXPECT_NE(slurp(path).find("gAMA"), std::string::npos);
}

TEST(CliRenderOptions, GammaAndIccChunksAreWritten) {
    const auto gamma = fresh("gamma.png");
    ASSERT_EQ(run_candela(
                  {"render", patch_scene().string(), "-o", gamma.string(), "--gamma", "2.2", "-q"})
                  .exit_code,
              0);
    EXPECT_NE(slurp(gamma).find("gAMA"), std::string::npos);
    EXPECT_EQ(slurp(gamma).find("sRGB"), std::string::npos);
    // 0.5^(1/2.2) = 0.7297 -> 186.
    EXPECT_EQ(read_png(gamma).at(4, 4, 0), 186);
}

TEST(CliRenderOptions, PfmHoldsTheFloatFramebuffer) {
    const auto path = fresh("hdr.pfm");
    const RunResult r =
        run_candela({"render", patch_scene().string(), "-o", path.string(), "--format", "rgba32f"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("rgba32f linear float"), std::string::npos) << r.out;
    const FloatImage pfm = read_pfm(path);
    ASSERT_EQ(pfm.width, 8);
    EXPECT_FLOAT_EQ(pfm.rgb[3 * (4 * 8 + 4)], 0.5f);
    EXPECT_FLOAT_EQ(pfm.rgb[3 * (4 * 8 + 4) + 2], 0.3f);
}

TEST(CliRenderOptions, ExrHoldsTheFloatFramebuffer) {
    // rgba16f: HALF channels by default (exact for that buffer); rgba32f: FLOAT.
    for (const char* format : {"rgba16f", "rgba32f"}) {
        SCOPED_TRACE(format);
        const auto path = fresh(std::string("hdr-") + format + ".exr");
        const RunResult r = run_candela(
            {"render", patch_scene().string(), "-o", path.string(), "--format", format});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const bool half = std::string(format) == "rgba16f";
        EXPECT_NE(r.out.find(std::string(format) +
                             (half ? " linear half OpenEXR" : " linear float OpenEXR")),
                  std::string::npos)
            << r.out;
        std::ifstream in(path, std::ios::binary);
        const testing::ExrFile f = testing::parse_exr(
            {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()});
        ASSERT_EQ(f.width(), 8);
        ASSERT_EQ(f.height(), 8);
        EXPECT_EQ(f.channels.at(0).pixel_type, half ? 1 : 2);
        // Channels A, B, G, R: the patch is (0.5, 0.5, 0.3, 1) everywhere.
        const auto value = [&](std::size_t c) {
            const std::uint32_t bits = f.raw(4, 4, c);
            if (half) return half_to_float(static_cast<std::uint16_t>(bits));
            float v;
            std::memcpy(&v, &bits, 4);
            return v;
        };
        EXPECT_EQ(value(0), 1.0f);
        EXPECT_EQ(value(1), half ? round_to_half(0.3f) : 0.3f);
        EXPECT_EQ(value(2), 0.5f);
        EXPECT_EQ(value(3), 0.5f);
    }
    // --exr-pixel chooses: an rgba32f buffer written as HALF.
    const auto path = fresh("hdr-choice.exr");
    ASSERT_EQ(run_candela({"render", patch_scene().string(), "-o", path.string(), "--format",
                           "rgba32f", "--exr-pixel", "half", "-q"})
                  .exit_code,
              0);
    std::ifstream in(path, std::ios::binary);
    const testing::ExrFile f =
        testing::parse_exr({std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()});
    EXPECT_EQ(f.channels.at(0).pixel_type, 1);
}

TEST(CliRenderOptions, SamplesAreCountedInTheSummary) {
    const auto path = fresh("aa.png");
    const RunResult r =
        run_candela({"render", "-o", path.string(), "--size", "64x48", "--samples", "4"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("4 passes"), std::string::npos) << r.out;
}

TEST(CliRenderOptions, EveryExampleSceneRenders) {
    for (const auto& entry :
         fs::directory_iterator(std::string(CANDELA_SOURCE_DIR) + "/examples/scenes")) {
        if (entry.path().extension() != ".json") continue;
        const auto path = fresh(entry.path().stem().string() + ".png");
        const RunResult r = run_candela(
            {"render", entry.path().string(), "-o", path.string(), "--size", "80x60", "-q"});
        EXPECT_EQ(r.exit_code, 0) << entry.path() << ": " << r.err;
        EXPECT_TRUE(fs::exists(path)) << entry.path();
    }
}

TEST(CliRenderOptions, BadOptionsNameTheProblem) {
    const auto path = fresh("bad.png");
    const std::string scene = patch_scene().string();
    expect_bad_input(run_candela({"render", scene, "-o", path.string(), "--format", "rgb999"}),
                     "--format: \"rgb999\" is not one of rgba8");
    expect_bad_input(run_candela({"render", scene, "-o", (out_dir() / "x.jpg").string()}),
                     "must end in .png (an image), .pfm or .exr");
    expect_bad_input(run_candela({"render", scene, "-o", (out_dir() / "x.exr").string(), "--srgb"}),
                     "an OpenEXR file holds linear values");
    expect_bad_input(
        run_candela({"render", scene, "-o", (out_dir() / "x.exr").string(), "--exr-pixel", "int"}),
        "--exr-pixel: \"int\" is not one of half, float");
    expect_bad_input(run_candela({"render", scene, "-o", path.string(), "--exr-pixel", "half"}),
                     "--exr-pixel applies to .exr output only");
    expect_bad_input(
        run_candela({"render", scene, "-o", (out_dir() / "x.pfm").string(), "--gamma", "2"}),
        "a PFM holds linear values");
    expect_bad_input(run_candela({"render", scene, "-o", path.string(), "--icc", "/nonexistent"}),
                     "/nonexistent");
    expect_bad_input(
        run_candela({"render", scene, "-o", path.string(), "--gamma", "2", "--linear"}),
        "excludes");
    expect_bad_input(run_candela({"render", scene, "-o", path.string(), "--samples", "0"}),
                     "--samples");
    const auto junk = out_dir() / "junk.icc";
    std::ofstream(junk) << "not a profile";
    expect_bad_input(run_candela({"render", scene, "-o", path.string(), "--icc", junk.string()}),
                     "output.icc_profile: lcms2 cannot read ICC profile " + junk.string());
    EXPECT_FALSE(fs::exists(path));
    EXPECT_FALSE(fs::exists(out_dir() / "x.exr"));
    EXPECT_FALSE(fs::exists(out_dir() / "x.pfm"));
}

TEST(CliRenderOptions, SceneErrorsGiveFileLineColumnAndField) {
    const auto scene = out_dir() / "cutoff.json";
    std::ofstream(scene) << "{\n  \"lights\": [\n    {\"spot_cutoff\": 120}\n  ]\n}\n";
    const auto path = fresh("cutoff.png");
    expect_bad_input(run_candela({"render", scene.string(), "-o", path.string()}),
                     scene.string() + ":3:21: lights[0].spot_cutoff: 120 is outside [0, 90]");
    EXPECT_FALSE(fs::exists(path));

    const auto tex = out_dir() / "tex.json";
    std::ofstream(tex) << "{\"objects\": [{\"texture\": {\"file\": \"missing.png\"}}]}";
    expect_bad_input(run_candela({"render", tex.string(), "-o", path.string()}),
                     tex.string() + ":1:35: objects[0].texture.file");
    EXPECT_FALSE(fs::exists(path));
}

TEST(CliRenderOptions, AFailedRenderLeavesAnExistingOutputAlone) {
    const auto path = fresh("keep.png");
    ASSERT_EQ(run_candela({"render", patch_scene().string(), "-o", path.string(), "-q"}).exit_code,
              0);
    const std::string before = slurp(path);
    const auto index4 = out_dir() / "keep-index4.json";
    std::ofstream(index4) << "{\"output\": {\"format\": \"index4\"}}\n";
    expect_bad_input(run_candela({"render", index4.string(), "-o", path.string()}),
                     "colour-index buffers of 4 bits");
    EXPECT_EQ(slurp(path), before);
    // An unwritable target: the error names it and no temporary file is left.
    const auto nowhere = out_dir() / "no-such-dir" / "out.png";
    expect_bad_input(run_candela({"render", patch_scene().string(), "-o", nowhere.string()}),
                     nowhere.string());
    EXPECT_FALSE(fs::exists(nowhere.parent_path()));
}

TEST(CliRenderOptions, HelpListsTheOptions) {
    const RunResult r = run_candela({"render", "--help"});
    EXPECT_EQ(r.exit_code, 0);
    for (const char* option :
         {"--size", "--shade", "--format", "--samples", "--srgb", "--linear", "--gamma", "--icc",
          "--no-dither", "--threads", "--quiet", ".pfm", ".exr", "--exr-pixel"})
        EXPECT_NE(r.out.find(option), std::string::npos) << option;
}

} // namespace
} // namespace candela::test
