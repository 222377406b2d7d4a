// The accumulation buffer's SIMD runs (framebuffer/accum_kernel) against the scalar reference:
// AccumBuffer's float operations (accum / load from k / 255 colours, return_colors then
// to_rgba8) and the encode / decode rule, on random cells, colours and values, including
// values that saturate, NaN and infinities, on every compiled Highway target, over runs whose
// lengths are not multiples of any vector width.

#include "candela/accum_buffer.hpp"
#include "candela/framebuffer.hpp"
#include "framebuffer/accum_kernel.hpp"

#include "every_simd_target.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace candela {
namespace {

float random_value(std::mt19937& rng) {
    switch (rng() % 8) {
    case 0:
        return std::numeric_limits<float>::quiet_NaN();
    case 1:
        return (rng() & 1) ? INFINITY : -INFINITY;
    case 2:
        return std::uniform_real_distribution<float>(-40.0f, 40.0f)(rng);
    case 3:
        return 1.0f / static_cast<float>(1 + rng() % 16);
    default:
        return std::uniform_real_distribution<float>(-1.5f, 1.5f)(rng);
    }
}

// A buffer of random cells (any code in [-32767, 32767]) and an RGBA8 image of the same size.
struct Case {
    int width, height;
    AccumBuffer accum;
    std::vector<std::uint8_t> colors;
    Case(std::mt19937& rng, int w, int h) : width(w), height(h), accum(w, h) {
        std::uniform_int_distribution<int> code(-AccumBuffer::kOne, AccumBuffer::kOne);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                // Random cells through LOAD of a random colour, then a random MULT of its own.
                const Rgba c{AccumBuffer::decode(static_cast<std::int16_t>(code(rng))),
                             AccumBuffer::decode(static_cast<std::int16_t>(code(rng))),
                             AccumBuffer::decode(static_cast<std::int16_t>(code(rng))),
                             AccumBuffer::decode(static_cast<std::int16_t>(code(rng)))};
                const Rgba one[1] = {c};
                accum.load(1.0f, one, PixelRect{x, y, 1, 1});
            }
        colors.resize(static_cast<std::size_t>(w * h * 4));
        for (auto& b : colors) b = static_cast<std::uint8_t>(rng());
    }
    std::vector<Rgba> float_colors(PixelRect r) const {
        std::vector<Rgba> out;
        for (int y = r.y; y < r.y + r.height; ++y)
            for (int x = r.x; x < r.x + r.width; ++x) {
                const std::uint8_t* p = &colors[static_cast<std::size_t>((y * width + x) * 4)];
                out.push_back({p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f});
            }
        return out;
    }
    const std::uint8_t* color_at(PixelRect r) const {
        return &colors[static_cast<std::size_t>((r.y * width + r.x) * 4)];
    }
};

void expect_same_cells(const AccumBuffer& got, const AccumBuffer& want, const char* what) {
    for (int y = 0; y < got.height(); ++y)
        for (int x = 0; x < got.width(); ++x)
            ASSERT_EQ(got.raw_at(x, y), want.raw_at(x, y))
                << what << " at (" << x << ", " << y << ")";
}

PixelRect random_rect(std::mt19937& rng, int w, int h) {
    const int x = static_cast<int>(rng() % static_cast<unsigned>(w));
    const int y = static_cast<int>(rng() % static_cast<unsigned>(h));
    return {x, y, 1 + static_cast<int>(rng() % static_cast<unsigned>(w - x)),
            1 + static_cast<int>(rng() % static_cast<unsigned>(h - y))};
}

TEST(AccumKernel, EveryOpMatchesTheFloatReferenceOnEveryTarget) {
    const auto tried = test::on_every_simd_target([] {
        std::mt19937 rng(20261221);
        for (int round = 0; round < 120; ++round) {
            const int w = 1 + static_cast<int>(rng() % 37), h = 1 + static_cast<int>(rng() % 5);
            Case fast(rng, w, h);
            AccumBuffer reference = fast.accum;
            const PixelRect r = random_rect(rng, w, h);
            const float value = random_value(rng);
            SCOPED_TRACE(::testing::Message() << "seed round " << round << " value " << value);
            switch (round % 5) {
            case 0:
                fast.accum.accum_unorm8(AccumOp::Accum, value, r, fast.color_at(r), w * 4);
                reference.accum(value, fast.float_colors(r), r);
                break;
            case 1:
                fast.accum.accum_unorm8(AccumOp::Load, value, r, fast.color_at(r), w * 4);
                reference.load(value, fast.float_colors(r), r);
                break;
            case 2:
            case 3: { // ADD and MULT, against encode(decode(c) op value) channel by channel
                const bool mult = round % 5 == 3;
                if (mult)
                    fast.accum.mult(value, r);
                else
                    fast.accum.add(value, r);
                for (int y = r.y; y < r.y + r.height; ++y)
                    for (int x = r.x; x < r.x + r.width; ++x) {
                        const auto got = fast.accum.raw_at(x, y), was = reference.raw_at(x, y);
                        for (int c = 0; c < 4; ++c) {
                            const float a = AccumBuffer::decode(was[c]);
                            ASSERT_EQ(got[c], AccumBuffer::encode(mult ? a * value : a + value));
                        }
                    }
                continue;
            }
            case 4: { // RETURN into RGBA8 rows
                std::vector<std::uint8_t> out(static_cast<std::size_t>(w * h * 4), 7);
                fast.accum.return_unorm8(
                    value, r, &out[static_cast<std::size_t>((r.y * w + r.x) * 4)], w * 4);
                const std::vector<Rgba> want = reference.return_colors(value, r);
                std::size_t k = 0;
                for (int y = 0; y < h; ++y)
                    for (int x = 0; x < w; ++x) {
                        const std::uint8_t* p = &out[static_cast<std::size_t>((y * w + x) * 4)];
                        const bool inside =
                            x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height;
                        if (!inside) {
                            for (int c = 0; c < 4; ++c) ASSERT_EQ(p[c], 7) << "outside written";
                            continue;
                        }
                        const Rgba8 e = to_rgba8(want[k++]);
                        ASSERT_EQ(p[0], e.r);
                        ASSERT_EQ(p[1], e.g);
                        ASSERT_EQ(p[2], e.b);
                        ASSERT_EQ(p[3], e.a);
                    }
                continue;
            }
            }
            expect_same_cells(fast.accum, reference, round % 5 == 0 ? "ACCUM" : "LOAD");
        }
    });
    RecordProperty("targets", test::target_names(tried));
}

TEST(AccumKernel, RowPitchMayBeNegative) {
    // A top-down client buffer: row y + 1 is before row y in memory.
    AccumBuffer a(3, 2), b(3, 2);
    const std::uint8_t rows[2][12] = {{10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120},
                                      {255, 0, 128, 1, 2, 3, 4, 5, 6, 7, 8, 9}};
    // rows[1] holds y = 0, rows[0] y = 1.
    a.accum_unorm8(AccumOp::Load, 0.5f, a.full(), rows[1], -12);
    std::vector<Rgba> colors;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) {
            const std::uint8_t* p = &rows[1 - y][x * 4];
            colors.push_back({p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f});
        }
    b.load(0.5f, colors, b.full());
    expect_same_cells(a, b, "LOAD");
    EXPECT_THROW(a.accum_unorm8(AccumOp::Mult, 1.0f, a.full(), rows[1], 12), std::invalid_argument);
    EXPECT_THROW(a.accum_unorm8(AccumOp::Load, 1.0f, PixelRect{1, 0, 3, 1}, rows[1], 12),
                 std::out_of_range);
}

} // namespace
} // namespace candela
