// `candela figures`: every figure of the chapter is produced, the bit-depth ramp really holds
// 2^bits levels per row, the colour-index fog figure shows its palette, the composition.

#include "run_candela.hpp"

#include "candela/chapter_figures.hpp"
#include "candela/image_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <unistd.h> // getpid: a folder per test process (ctest -j runs them at once)

namespace candela::test {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
    const auto d = fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
    fs::remove_all(d);
    return d;
}

TEST(CliFigures, EveryFigureIsWritten) {
    const auto dir = fresh_dir("candela-cli-figures");
    const RunResult r = run_candela({"figures", "-o", dir.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    int drawn = 0;
    for (const ChapterFigure& f : chapter_figures()) {
        const auto path = dir / f.file;
        if (f.draw) {
            ++drawn;
            ASSERT_TRUE(fs::exists(path)) << f.name;
            const Image im = read_png(path);
            EXPECT_GE(im.width, 200) << f.name;
            EXPECT_GE(im.height, 100) << f.name;
            EXPECT_NE(r.out.find(path.string()), std::string::npos) << f.name;
            // Not blank: a figure has many distinct colours.
            std::set<std::array<int, 3>> colours;
            for (int y = 0; y < im.height; y += 3)
                for (int x = 0; x < im.width; x += 3)
                    colours.insert({im.at(x, y, 0), im.at(x, y, 1), im.at(x, y, 2)});
            EXPECT_GE(colours.size(), 16u) << f.name;
        } else {
            EXPECT_FALSE(fs::exists(path)) << f.name;
            EXPECT_NE(r.err.find("NOT PRODUCED: " + f.name), std::string::npos) << r.err;
        }
    }
    EXPECT_EQ(drawn, 11);
    EXPECT_NE(r.out.find("11 figures written to " + dir.string()), std::string::npos) << r.out;
    EXPECT_EQ(r.err.find("NOT PRODUCED"), std::string::npos) << r.err;
}

TEST(CliFigures, ColourIndexFogShowsTheHazeAndThePaletteStrip) {
    const auto dir = fresh_dir("candela-cli-figures-index");
    ASSERT_EQ(
        run_candela({"figures", "-o", dir.string(), "--only", "color-index-fog", "-q"}).exit_code,
        0);
    const Image im = read_png(dir / "color-index-fog.png");
    ASSERT_EQ(im.width, 480 + 24);
    ASSERT_EQ(im.height, 240 + 24 + 36);
    // The render's top-left corner: the clear index 64, the haze (0.6, 0.62, 0.68) in sRGB.
    EXPECT_EQ(im.at(12, 12, 0), 203);
    EXPECT_EQ(im.at(12, 12, 1), 206);
    EXPECT_EQ(im.at(12, 12, 2), 215);
    // The strip (y 264 .. 287, entries 16 .. 95 at 6 pixels each): entry 16 is the lit ramp's
    // dark end (0.03, 0.008, 0.004), entry 47 its bright end (1, 0.6, 0.42), entry 95 the haze.
    const int y = 12 + 240 + 12 + 12;
    const auto at = [&](int entry, int c) { return im.at(12 + (entry - 16) * 6 + 3, y, c); };
    EXPECT_EQ(at(16, 0), 48);
    EXPECT_EQ(at(16, 1), 22);
    EXPECT_EQ(at(16, 2), 13);
    EXPECT_EQ(at(47, 0), 255);
    EXPECT_EQ(at(47, 1), 203);
    EXPECT_EQ(at(47, 2), 173);
    EXPECT_EQ(at(95, 0), 203);
    EXPECT_EQ(at(95, 2), 215);
}

TEST(CliFigures, BitDepthRampRowsHoldTwoToTheBitsLevels) {
    const auto dir = fresh_dir("candela-cli-figures-ramp");
    ASSERT_EQ(run_candela({"figures", "-o", dir.string(), "--only", "bit-depth", "-q"}).exit_code,
              0);
    const Image im = read_png(dir / "ramp-4-5-6-8-bits.png");
    // Four strips of 64 rows, 12 pixels apart and 12 from the top; a 1-pixel frame each.
    const int levels[] = {16, 32, 64, 256};
    for (int row = 0; row < 4; ++row) {
        const int y = 12 + row * (64 + 12) + 32;
        std::set<int> greys;
        for (int x = 12 + 1; x < 12 + 640 - 1; ++x) greys.insert(im.at(x, y, 0));
        if (levels[row] < 256)
            EXPECT_EQ(greys.size(), static_cast<std::size_t>(levels[row])) << "row " << row;
        else
            EXPECT_GE(greys.size(), 200u);
        // Pixel centres stop half a pixel short of the ends: at 8 bits that is one code.
        EXPECT_LE(*greys.begin(), 1) << row;
        EXPECT_GE(*greys.rbegin(), 254) << row;
    }
}

TEST(CliFigures, UnknownFigureIsBadInput) {
    const auto dir = fresh_dir("candela-cli-figures-bad");
    const RunResult r = run_candela({"figures", "-o", dir.string(), "--only", "teapots"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("unknown figure \"teapots\"; figures: gamma, components"),
              std::string::npos)
        << r.err;
}

TEST(ComposePanels, GridCellsAreTheLargestPanelWithGaps) {
    Image a(10, 6, 3), b(4, 8, 4);
    std::fill(a.samples.begin(), a.samples.end(), std::uint16_t{10});
    std::fill(b.samples.begin(), b.samples.end(), std::uint16_t{20});
    const Image page = compose_panels({a, b, a}, 2, 2);
    EXPECT_EQ(page.width, 2 + 2 * (10 + 2));
    EXPECT_EQ(page.height, 2 + 2 * (8 + 2));
    EXPECT_EQ(page.at(0, 0, 0), 255);
    EXPECT_EQ(page.at(2, 3, 0), 10); // a, centred vertically: rows 3..8
    EXPECT_EQ(page.at(2, 2, 0), 255);
    EXPECT_EQ(page.at(14 + 3, 2, 1), 20); // b, centred horizontally: columns 17..20
    EXPECT_EQ(page.at(14 + 2, 2, 1), 255);
    EXPECT_EQ(page.at(2, 12 + 1, 2), 10); // the third panel starts the second row
    EXPECT_THROW(compose_panels({}, 1), std::invalid_argument);
}

} // namespace
} // namespace candela::test
