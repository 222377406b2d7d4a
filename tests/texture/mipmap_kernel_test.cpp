// GENERATE_MIPMAP's 8-bit SIMD box (pipeline/texture/mipmap_kernel) against the scalar
// reference, the 2x2 mean of the codes' values then the format's own conversion
// (texel_convert_function), for every
// base format of 8-bit precision, rows of every length up to a few vectors and sums that land
// on the halfway codes, on every compiled Highway target; and whole chains generated in place
// (the same image loaded again) against chains generated afresh.

#include "candela/texture.hpp"
#include "pipeline/texture/mipmap_kernel.hpp"

#include "every_simd_target.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstring>
#include <functional>
#include <random>
#include <thread>
#include <vector>

namespace candela {
namespace {

constexpr BaseFormat kBases[] = {
    BaseFormat::Alpha,     BaseFormat::Luminance, BaseFormat::LuminanceAlpha,
    BaseFormat::Intensity, BaseFormat::Rgb,       BaseFormat::Rgba};

// Stored texels of the format: random colours through its conversion, some channels at the
// codes whose means are halfway between two codes.
std::vector<Rgba> random_texels(std::mt19937& rng, TextureFormat f, std::size_t n) {
    std::vector<Rgba> out(n);
    std::uniform_int_distribution<int> code(0, 255);
    for (Rgba& t : out) {
        auto c = [&] {
            return static_cast<float>(rng() % 4 == 0 ? 127 + rng() % 2 : code(rng)) / 255.0f;
        };
        t = convert_to_texel(f, Rgba{c(), c(), c(), c()});
    }
    return out;
}

std::vector<std::uint32_t> codes_of(const std::vector<Rgba>& texels) {
    std::vector<std::uint32_t> out(texels.size());
    std::transform(texels.begin(), texels.end(), out.begin(), encode_unorm8_texel);
    return out;
}

TEST(MipmapKernel, BoxRowsMatchTheScalarMeanAndConversionOnEveryTarget) {
    const auto tried = test::on_every_simd_target([] {
        std::mt19937 rng(808);
        for (const BaseFormat base : kBases) {
            const TextureFormat f{base, TexelPrecision::Bits8};
            const TexelConvertFn convert = texel_convert_function(f);
            for (std::size_t count = 1; count <= 70; ++count) {
                const auto row0 = codes_of(random_texels(rng, f, 2 * count));
                const auto row1 = codes_of(random_texels(rng, f, 2 * count));
                std::vector<std::uint32_t> got(count);
                mipmap_kernel::box_row_codes(row0.data(), row1.data(), got.data(), count);
                for (std::size_t i = 0; i < count; ++i) {
                    const Rgba a = decode_unorm8_texel(row0[2 * i]),
                               b = decode_unorm8_texel(row0[2 * i + 1]),
                               c = decode_unorm8_texel(row1[2 * i]),
                               d = decode_unorm8_texel(row1[2 * i + 1]);
                    const Rgba want =
                        convert({(a.r + b.r + c.r + d.r) * 0.25f, (a.g + b.g + c.g + d.g) * 0.25f,
                                 (a.b + b.b + c.b + d.b) * 0.25f, (a.a + b.a + c.a + d.a) * 0.25f});
                    ASSERT_EQ(got[i], encode_unorm8_texel(want))
                        << "seed base " << static_cast<int>(base) << " count " << count << " texel "
                        << i;
                }
            }
        }
    });
    RecordProperty("targets", test::target_names(tried));
}

TEST(MipmapKernel, AChainGeneratedInPlaceEqualsOneGeneratedAfresh) {
    std::mt19937 rng(99);
    for (const BaseFormat base : kBases) {
        const TextureFormat f{base, TexelPrecision::Bits8};
        for (const auto& [w, h] :
             {std::pair{37, 21}, std::pair{64, 1}, std::pair{1, 16}, std::pair{32, 32}}) {
            Texture again(TextureTarget::Texture2D), fresh(TextureTarget::Texture2D);
            // `again` first holds a chain of another image, then this one loaded over it.
            again.set_image(
                0, TextureImage(w, h, f, random_texels(rng, f, static_cast<std::size_t>(w * h))));
            again.generate_mipmaps();
            const auto texels = random_texels(rng, f, static_cast<std::size_t>(w * h));
            again.set_image(0, TextureImage(w, h, f, texels));
            again.generate_mipmaps();
            fresh.set_image(0, TextureImage(w, h, f, texels));
            fresh.generate_mipmaps();
            for (int level = 1; level <= fresh.max_level_used(); ++level) {
                const TextureImage& x = again.image(level);
                const TextureImage& y = fresh.image(level);
                ASSERT_EQ(x.width(), y.width());
                ASSERT_EQ(x.height(), y.height());
                for (int j = 0; j < y.height(); ++j)
                    for (int i = 0; i < y.width(); ++i)
                        ASSERT_EQ(std::memcmp(std::array{x.texel_unchecked(i, j)}.data(),
                                              std::array{y.texel_unchecked(i, j)}.data(),
                                              sizeof(Rgba)),
                                  0)
                            << "level " << level << " at " << i << "," << j;
            }
        }
    }
}

TEST(MipmapKernel, AChainBoxedInParallelBandsEqualsTheSerialOne) {
    // Large levels are boxed by bands of rows on the ParallelFor the GL layer passes (the
    // renderer's threads): every job on a thread of its own, the last band first, must give the
    // serial chain's texels.
    std::mt19937 rng(4242);
    const TextureFormat f{BaseFormat::Rgba, TexelPrecision::Bits8};
    const int w = 700, h = 520; // level 1 is 350 x 260, over the parallel threshold
    const auto texels = random_texels(rng, f, static_cast<std::size_t>(w * h));
    std::atomic<int> jobs{0};
    const ParallelFor threads = [&](std::size_t n, const std::function<void(std::size_t)>& job) {
        std::vector<std::thread> pool;
        for (std::size_t i = n; i-- > 0;) pool.emplace_back([&job, i] { job(i); });
        for (std::thread& t : pool) t.join();
        jobs += static_cast<int>(n);
    };
    Texture serial(TextureTarget::Texture2D), parallel(TextureTarget::Texture2D);
    const auto before = random_texels(rng, f, static_cast<std::size_t>(w * h));
    for (Texture* t : {&serial, &parallel}) {
        t->set_image(0, TextureImage(w, h, f, before));
        t->generate_mipmaps(); // levels of this shape exist: the next chain is boxed in place
        t->set_image(0, TextureImage(w, h, f, texels));
    }
    serial.generate_mipmaps(CubeFace::PositiveX);
    parallel.generate_mipmaps(CubeFace::PositiveX, threads);
    EXPECT_GT(jobs.load(), 0);
    for (int level = 1; level <= serial.max_level_used(); ++level) {
        const TextureImage& x = parallel.image(level);
        const TextureImage& y = serial.image(level);
        for (int j = 0; j < y.height(); ++j)
            for (int i = 0; i < y.width(); ++i)
                ASSERT_EQ(std::memcmp(std::array{x.texel_unchecked(i, j)}.data(),
                                      std::array{y.texel_unchecked(i, j)}.data(), sizeof(Rgba)),
                          0)
                    << "level " << level << " at " << i << "," << j;
    }
}

} // namespace
} // namespace candela
