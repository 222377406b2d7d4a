// `candela figure`: writes a readable PNG; unknown names and unwritable paths are bad input.

#include "run_candela.hpp"

#include "candela/figures.hpp"
#include "candela/image_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h> // getpid: a folder per test process (ctest -j runs them at once)

namespace candela::test {
namespace {

std::filesystem::path out_dir() {
    auto d = std::filesystem::temp_directory_path() /
             ("candela-cli-figure-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
}

TEST(CliFigure, GammaWritesTheLibraryFigureAsPng) {
    const auto path = out_dir() / "gamma.png";
    std::filesystem::remove(path);
    const RunResult r = run_candela({"figure", "gamma", "-o", path.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("wrote"), std::string::npos);
    const Image png = read_png(path);
    const Image expected = figure_gamma();
    EXPECT_EQ(png.width, expected.width);
    EXPECT_EQ(png.height, expected.height);
    EXPECT_EQ(png.channels, 3);
    EXPECT_EQ(png.samples, expected.samples);
}

TEST(CliFigure, GammaOptionsReachTheFigure) {
    const auto path = out_dir() / "gamma22.png";
    const RunResult r =
        run_candela({"figure", "gamma", "-o", path.string(), "--gamma", "2.2", "--width", "256"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(read_png(path).samples, figure_gamma({256, 2.2, 16}).samples);
}

TEST(CliFigure, UnknownFigureListsTheKnownNames) {
    const RunResult r = run_candela({"figure", "teapot", "-o", (out_dir() / "x.png").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("unknown figure \"teapot\"; known figures: gamma"), std::string::npos)
        << r.err;
}

TEST(CliFigure, BadOptionsAndUnwritablePathsAreBadInput) {
    const RunResult g =
        run_candela({"figure", "gamma", "-o", (out_dir() / "g.png").string(), "--gamma", "-1"});
    EXPECT_EQ(g.exit_code, 2);
    EXPECT_NE(g.err.find("gamma"), std::string::npos) << g.err;
    const RunResult w = run_candela({"figure", "gamma", "-o", "/nonexistent-dir/x/gamma.png"});
    EXPECT_EQ(w.exit_code, 2);
    EXPECT_NE(w.err.find("/nonexistent-dir/x/gamma.png"), std::string::npos) << w.err;
    const RunResult m = run_candela({"figure", "gamma"});
    EXPECT_EQ(m.exit_code, 2);
    EXPECT_NE(m.err.find("--output"), std::string::npos) << m.err;
}

} // namespace
} // namespace candela::test
