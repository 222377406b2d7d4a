// The glReadPixels byte fast path (gl/read_pixels_bytes.hpp) against the reference conversion
// (the stored colour as float, then PackDestination::put_color), byte for byte, on random
// framebuffers, formats, pack modes and rectangles reaching outside the window.
#include "gl/read_pixels_bytes.hpp"
#include "gl_fixture.hpp"

#include <random>
#include <vector>

namespace candela::test {
namespace {

TEST(ReadPixelsBytes, MatchesTheReferenceConversion) {
    std::mt19937 rng(4);
    const GLenum formats[] = {GL_RGBA, GL_BGRA,  GL_RGB,  GL_BGR,
                              GL_RED,  GL_GREEN, GL_BLUE, GL_ALPHA};
    for (int trial = 0; trial < 300; ++trial) {
        const int fw = std::uniform_int_distribution<int>(1, 30)(rng);
        const int fh = std::uniform_int_distribution<int>(1, 12)(rng);
        Framebuffer fb(fw, fh);
        for (int y = 0; y < fh; ++y)
            for (int x = 0; x < fw; ++x)
                fb.set_pixel(x, y,
                             {static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()),
                              static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng())});
        const GLenum format = formats[rng() % std::size(formats)];
        const gl::PackLayout layout = *gl::pack_layout(format);
        ASSERT_TRUE(gl::takes_rgba8_bytes_path(fb, layout, GL_UNSIGNED_BYTE, {}));
        gl::PixelStoreModes modes;
        modes.alignment = 1 << std::uniform_int_distribution<int>(0, 3)(rng);
        const int x = std::uniform_int_distribution<int>(-4, fw)(rng);
        const int y = std::uniform_int_distribution<int>(-4, fh)(rng);
        const int w = std::uniform_int_distribution<int>(1, fw + 4)(rng);
        const int h = std::uniform_int_distribution<int>(1, fh + 4)(rng);
        if (rng() % 2) modes.row_length = w + static_cast<int>(rng() % 4);
        modes.skip_pixels = static_cast<int>(rng() % 3);
        modes.skip_rows = static_cast<int>(rng() % 3);
        std::vector<unsigned char> fast(8192, 0x5A), reference(8192, 0x5A);
        gl::read_rgba8_bytes(fb, x, y, w, h, layout,
                             gl::PackDestination(modes, w, layout, GL_UNSIGNED_BYTE, fast.data()));
        const gl::PackDestination ref(modes, w, layout, GL_UNSIGNED_BYTE, reference.data());
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                if (x + i < 0 || x + i >= fw || y + j < 0 || y + j >= fh) continue;
                const Rgba c = fb.read_color(x + i, y + j);
                const float rgba[4] = {c.r, c.g, c.b, c.a};
                float comps[4];
                for (int k = 0; k < layout.components; ++k) comps[k] = rgba[layout.order[k]];
                ref.put_color(i, j, comps);
            }
        ASSERT_EQ(fast, reference) << "trial " << trial << " format 0x" << std::hex << format;
    }
}

TEST(ReadPixelsBytes, OtherReadsTakeTheReferencePath) {
    Framebuffer rgba8(2, 2);
    const gl::PackLayout rgba = *gl::pack_layout(GL_RGBA);
    EXPECT_FALSE(gl::takes_rgba8_bytes_path(rgba8, rgba, GL_FLOAT, {}));
    EXPECT_FALSE(
        gl::takes_rgba8_bytes_path(rgba8, *gl::pack_layout(GL_LUMINANCE), GL_UNSIGNED_BYTE, {}));
    gl::PixelTransfer biased;
    biased.bias[0] = 0.25f;
    EXPECT_FALSE(gl::takes_rgba8_bytes_path(rgba8, rgba, GL_UNSIGNED_BYTE, biased));
    FramebufferConfig c;
    c.width = 2, c.height = 2, c.color = PixelFormat::Rgba16;
    EXPECT_FALSE(gl::takes_rgba8_bytes_path(Framebuffer(c), rgba, GL_UNSIGNED_BYTE, {}));
}

} // namespace
} // namespace candela::test
