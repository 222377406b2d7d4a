// A colour plane in memory the caller owns (ExternalColor): rows placed by the pitch either way
// up, clears and stores landing there, copies owning their pixels, detaching keeping the image.
#include "candela/framebuffer.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace candela {
namespace {

FramebufferConfig rgba8(int w, int h) {
    FramebufferConfig c;
    c.width = w, c.height = h, c.depth_bits = 0;
    return c;
}

TEST(ExternalColor, RowsFollowThePitchBothWaysUp) {
    std::vector<std::byte> up(3 * 2 * 4), down(3 * 2 * 4);
    Framebuffer a(rgba8(3, 2), ExternalColor{up.data(), 12});
    Framebuffer b(rgba8(3, 2), ExternalColor{down.data() + 12, -12});
    a.set_pixel(2, 1, {1, 2, 3, 4});
    b.set_pixel(2, 1, {1, 2, 3, 4});
    EXPECT_EQ(static_cast<int>(up[12 + 8]), 1);  // row 1 is the second row in memory
    EXPECT_EQ(static_cast<int>(down[0 + 8]), 1); // ... or the first, top-down
    EXPECT_TRUE(a.color_attached());
    EXPECT_EQ(a.pixel(2, 1), (Rgba8{1, 2, 3, 4}));
}

TEST(ExternalColor, ClearsAndStoresWriteTheCallersMemoryOnly) {
    std::vector<std::byte> mem(2 * 6 * 4, std::byte{7}); // rows of 6 pixels, 4 used
    Framebuffer fb(rgba8(4, 2), ExternalColor{mem.data(), 24});
    fb.clear_color({1, 0, 0, 1});
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 4; ++x) EXPECT_EQ(static_cast<int>(mem[y * 24 + x * 4]), 255);
        for (int x = 4; x < 6; ++x) EXPECT_EQ(static_cast<int>(mem[y * 24 + x * 4]), 7);
    }
    ClearRequest dithered;
    dithered.color = true, dithered.dither = true, dithered.color_value = {0.5f, 0.5f, 0.5f, 1};
    dithered.scissor = ViewportRect{1, 0, 2, 1};
    fb.clear(dithered);
    EXPECT_EQ(static_cast<int>(mem[0]), 255); // outside the scissor box
    EXPECT_EQ(static_cast<int>(mem[4]), 128); // 8-bit channels round, they do not dither
    EXPECT_EQ(static_cast<int>(mem[24 + 4]), 255);
}

TEST(ExternalColor, EveryFormatStoresInItsPackedLayout) {
    FramebufferConfig c = rgba8(1, 1);
    c.color = PixelFormat::Rgba16;
    std::vector<std::uint16_t> mem(4, 0);
    Framebuffer fb(c, ExternalColor{reinterpret_cast<std::byte*>(mem.data()), 8});
    fb.store_color(0, 0, {1.0f, 0.5f, 0.0f, 0.25f});
    EXPECT_EQ(mem[0], 65535);
    EXPECT_EQ(mem[1], 32768);
    EXPECT_EQ(mem[3], 16384);
    EXPECT_FLOAT_EQ(fb.read_color(0, 0).g, 32768.0f / 65535.0f);
}

TEST(ExternalColor, ACopyOwnsItsPixelsAndDetachKeepsTheImage) {
    std::vector<std::byte> mem(2 * 2 * 4, std::byte{0});
    Framebuffer fb(rgba8(2, 2), ExternalColor{mem.data(), 8});
    fb.set_pixel(1, 1, {9, 9, 9, 9});
    Framebuffer copy = fb;
    EXPECT_FALSE(copy.color_attached());
    copy.set_pixel(1, 1, {5, 5, 5, 5});
    EXPECT_EQ(static_cast<int>(mem[12]), 9); // the original's memory is not the copy's
    fb.detach_color();
    EXPECT_FALSE(fb.color_attached());
    EXPECT_EQ(fb.pixel(1, 1), (Rgba8{9, 9, 9, 9}));
    fb.set_pixel(1, 1, {1, 1, 1, 1});
    EXPECT_EQ(static_cast<int>(mem[12]), 9); // detached: the caller's memory is left alone
}

TEST(ExternalColor, BadMemoryIsRefusedWithAMessage) {
    std::vector<std::byte> mem(64);
    Framebuffer fb(rgba8(4, 2));
    EXPECT_THROW(fb.attach_color(ExternalColor{nullptr, 16}), FramebufferError);
    EXPECT_THROW(fb.attach_color(ExternalColor{mem.data(), 15}), FramebufferError);
    EXPECT_THROW(fb.attach_color(ExternalColor{mem.data(), -15}), FramebufferError);
    EXPECT_FALSE(fb.color_attached()); // refused: nothing changed
    FramebufferConfig index = rgba8(4, 2);
    index.index_bits = 8;
    EXPECT_THROW(Framebuffer(index, ExternalColor{mem.data(), 16}), FramebufferError);
}

} // namespace
} // namespace candela
