// `candela render --frames N [--orbit DEGREES] -o PATTERN`: the files and their names, frame 0
// against the single-image render in every output format, the camera of frame k seen through
// marker cubes, the summary line, --quiet, and the errors (exit 2, nothing written).

#include "run_candela.hpp"

#include "candela/image_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h> // getpid: a folder per test process (ctest -j runs them at once)

namespace candela::test {
namespace {

namespace fs = std::filesystem;

/// An empty folder of its own for each test.
fs::path fresh_dir(const std::string& name) {
    const auto d = fs::temp_directory_path() /
                   ("candela-cli-frames-test-" + std::to_string(::getpid())) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::vector<std::string> files_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Orthographic camera at (0, 0, 5) looking at the origin, up y, 4 pixels per unit on 16 x 16:
/// an unlit red cube at x = +1.5 and a green one at z = +1.5 show where the eye is.
fs::path marker_scene(const fs::path& dir) {
    const auto p = dir / "markers.json";
    std::ofstream(p) << R"({
  "camera": {"projection": "ortho", "bounds": [-2, 2, -2, 2], "position": [0, 0, 5]},
  "output": {"width": 16, "height": 16},
  "objects": [
    {"shape": "cube", "lighting": false, "color": [1, 0, 0, 1],
     "transform": [{"translate": [1.5, 0, 0]}]},
    {"shape": "cube", "lighting": false, "color": [0, 1, 0, 1],
     "transform": [{"translate": [0, 0, 1.5]}]}
  ]
})";
    return p;
}

enum Marker { None, Red, Green };

Marker marker_at(const Image& png, int x, int y) {
    const int r = png.at(x, y, 0), g = png.at(x, y, 1), b = png.at(x, y, 2);
    if (r == 255 && g == 0 && b == 0) return Red;
    if (r == 0 && g == 255 && b == 0) return Green;
    EXPECT_EQ(r + g + b, 0) << "pixel " << x << "," << y << " is neither marker nor background";
    return None;
}

/// What the frame shows on the left (pixels 0-3), centre (6-9) and right (12-15) of row 8.
std::array<Marker, 3> markers(const fs::path& png_path) {
    const Image png = read_png(png_path);
    return {marker_at(png, 2, 8), marker_at(png, 8, 8), marker_at(png, 13, 8)};
}

void expect_bad_input(const RunResult& r, const std::string& needle) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST(CliRenderFrames, WritesOneFilePerFrameNamedByThePattern) {
    const auto dir = fresh_dir("names");
    const auto scene = marker_scene(dir);
    const auto out = dir / "out";
    fs::create_directories(out);
    const RunResult r = run_candela(
        {"render", scene.string(), "--frames", "3", "-o", (out / "f%%_%03d.png").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // No temporary file is left beside them.
    EXPECT_EQ(files_in(out), (std::vector<std::string>{"f%_000.png", "f%_001.png", "f%_002.png"}));
    EXPECT_NE(r.out.find("wrote 3 frames " + (out / "f%_000.png").string() + " .. " +
                         (out / "f%_002.png").string() +
                         ": 16x16 rgba8 display, 1 pass, orbit 360 degrees, 24 triangles per "
                         "frame, "),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find(" fragments in all, "), std::string::npos) << r.out;

    // %d has no padding; past the width a number takes the digits it needs, as printf.
    ASSERT_EQ(run_candela({"render", scene.string(), "--frames", "11", "-q", "-o",
                           (dir / "g%d.png").string()})
                  .exit_code,
              0);
    EXPECT_TRUE(fs::exists(dir / "g0.png"));
    EXPECT_TRUE(fs::exists(dir / "g10.png"));
    EXPECT_FALSE(fs::exists(dir / "g11.png"));
    ASSERT_EQ(run_candela({"render", scene.string(), "--frames", "11", "-q", "-o",
                           (dir / "h%01d.png").string()})
                  .exit_code,
              0);
    EXPECT_TRUE(fs::exists(dir / "h9.png"));
    EXPECT_TRUE(fs::exists(dir / "h10.png"));
}

TEST(CliRenderFrames, FrameZeroIsTheSingleImageInEveryFormat) {
    const auto dir = fresh_dir("frame0");
    const auto scene = marker_scene(dir);
    const std::vector<std::vector<std::string>> variants = {
        {".png"},
        {".png", "--samples", "4", "--gamma", "2.2"},
        {".pfm", "--format", "rgba32f", "--samples", "3"},
        {".exr", "--format", "rgba16f", "--samples", "2"},
    };
    int i = 0;
    for (const auto& v : variants) {
        const std::string single = (dir / ("single" + std::to_string(i) + v[0])).string();
        const std::string pattern = (dir / ("seq" + std::to_string(i) + "_%02d" + v[0])).string();
        std::vector<std::string> a = {"render", scene.string(), "-q", "-o", single};
        a.insert(a.end(), v.begin() + 1, v.end());
        ASSERT_EQ(run_candela(a).exit_code, 0) << v[0];
        a[4] = pattern;
        a.insert(a.end(), {"--frames", "2"});
        ASSERT_EQ(run_candela(a).exit_code, 0) << v[0];
        const auto first = dir / ("seq" + std::to_string(i) + "_00" + v[0]);
        const auto second = dir / ("seq" + std::to_string(i) + "_01" + v[0]);
        EXPECT_EQ(slurp(first), slurp(single)) << v[0] << " " << i;
        EXPECT_FALSE(slurp(first).empty());
        EXPECT_NE(slurp(second), slurp(single)) << v[0] << " " << i; // the camera moved
        ++i;
    }
}

TEST(CliRenderFrames, FrameKOrbitsTheTargetCounterClockwiseAboutUp) {
    const auto dir = fresh_dir("orbit");
    const auto scene = marker_scene(dir);
    ASSERT_EQ(run_candela({"render", scene.string(), "--frames", "4", "-q", "-o",
                           (dir / "f%d.png").string()})
                  .exit_code,
              0);
    // Frame k's eye is at k * 90 degrees: (0,0,5), (5,0,0), (0,0,-5), (-5,0,0).
    using M = std::array<Marker, 3>;
    EXPECT_EQ(markers(dir / "f0.png"), (M{None, Green, Red})); // looking down -z
    EXPECT_EQ(markers(dir / "f1.png"), (M{Green, Red, None})); // from +x: screen right is -z
    EXPECT_EQ(markers(dir / "f2.png"), (M{Red, Green, None})); // from -z: screen right is -x
    EXPECT_EQ(markers(dir / "f3.png"), (M{None, Red, Green})); // from -x: screen right is +z

    // --orbit: frame k at k * DEGREES / N, so 2 frames over -180 end at -90 = frame 3 above.
    ASSERT_EQ(run_candela({"render", scene.string(), "--frames", "2", "--orbit", "-180", "-q", "-o",
                           (dir / "n%d.png").string()})
                  .exit_code,
              0);
    EXPECT_EQ(markers(dir / "n1.png"), (M{None, Red, Green}));
    // 2 frames over 180 degrees: frame 1 at 90, the same camera as frame 1 of the full turn.
    ASSERT_EQ(run_candela({"render", scene.string(), "--frames", "2", "--orbit", "180", "-q", "-o",
                           (dir / "h%d.png").string()})
                  .exit_code,
              0);
    EXPECT_EQ(slurp(dir / "h1.png"), slurp(dir / "f1.png"));
}

TEST(CliRenderFrames, QuietWritesTheFramesAndPrintsNothing) {
    const auto dir = fresh_dir("quiet");
    const RunResult r = run_candela({"render", marker_scene(dir).string(), "--frames", "2", "-q",
                                     "-o", (dir / "q_%04d.png").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(fs::exists(dir / "q_0000.png"));
    EXPECT_TRUE(fs::exists(dir / "q_0001.png"));
}

TEST(CliRenderFrames, BadCountsPatternsAndCombinationsExitWithStatus2AndWriteNothing) {
    const auto dir = fresh_dir("errors");
    const std::string scene = marker_scene(dir).string();
    const auto run = [&](std::vector<std::string> extra) {
        std::vector<std::string> a = {"render", scene};
        a.insert(a.end(), extra.begin(), extra.end());
        return run_candela(a);
    };
    const std::string p = (dir / "f_%03d.png").string();
    expect_bad_input(run({"--frames", "0", "-o", p}), "--frames");
    expect_bad_input(run({"--frames", "-3", "-o", p}), "--frames");
    expect_bad_input(run({"--frames", "100001", "-o", p}), "--frames");
    expect_bad_input(run({"--frames", "many", "-o", p}), "--frames");
    expect_bad_input(run({"--frames", "2", "--orbit", "nan", "-o", p}), "--orbit");
    expect_bad_input(run({"--frames", "2", "--orbit", "1e9", "-o", p}), "--orbit");
    expect_bad_input(run({"--orbit", "90", "-o", (dir / "one.png").string()}),
                     "--orbit requires --frames");
    // A sequence needs a pattern: not a plain name, not the default candela.png.
    expect_bad_input(run({"--frames", "2", "-o", (dir / "one.png").string()}),
                     "has no frame number");
    expect_bad_input(run({"--frames", "2"}), "-o candela.png has no frame number");
    expect_bad_input(run({"--frames", "2", "-o", (dir / "f_%d_%d.png").string()}),
                     "more than one frame number");
    expect_bad_input(run({"--frames", "2", "-o", (dir / "f_%s.png").string()}),
                     "\"%s\" is not a frame number");
    expect_bad_input(run({"--frames", "2", "-o", (dir / "f_%4d.png").string()}),
                     "\"%4\" is not a frame number");
    expect_bad_input(run({"--frames", "2", "-o", (dir / "f_%010d.png").string()}),
                     "is not %0Nd with one digit N of 1..9");
    expect_bad_input(run({"--frames", "2", "-o", (dir / "f_%02d.jpg").string()}),
                     "must end in .png");
    // A single image named like a sequence is a forgotten --frames.
    expect_bad_input(run({"-o", p}), "needs --frames N");
    // A folder that does not exist: the first frame fails, nothing is left behind.
    expect_bad_input(run({"--frames", "2", "-o", (dir / "missing" / "f%d.png").string()}),
                     "missing");
    EXPECT_EQ(files_in(dir), (std::vector<std::string>{"markers.json"}));
}

} // namespace
} // namespace candela::test
