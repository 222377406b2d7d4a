// The UNSIGNED_BYTE upload fast path (gl/texture_unpack_bytes.hpp) against the reference
// (unpack_texture_image, then convert_to_texel), bit for bit, on random images, client formats,
// internal formats and unpack modes; and glTexSubImage with GENERATE_MIPMAP and a re-specified
// image of the same shape against building the texture from scratch.
#include "colour_texture_formats.hpp"
#include "gl/pixel_unpack.hpp"
#include "gl/texture_unpack.hpp"
#include "gl/texture_unpack_bytes.hpp"
#include "gl_fixture.hpp"

#include <array>
#include <cstring>
#include <functional>
#include <random>
#include <thread>
#include <vector>

namespace candela::test {
namespace {

const GLenum kByteFormats[] = {
    GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
    GL_RGB, GL_BGR,   GL_RGBA, GL_BGRA};

TEST(TextureUploadBytes, MatchesTheReferenceOnRandomImages) {
    std::mt19937 rng(3);
    const std::vector<TextureFormat> formats = colour_texture_formats();
    const gl::PixelTransfer identity;
    const gl::PixelMaps maps;
    int taken = 0;
    for (int trial = 0; trial < 600; ++trial) {
        const GLenum format = kByteFormats[rng() % std::size(kByteFormats)];
        const TextureFormat tf = formats[rng() % formats.size()];
        const int w = std::uniform_int_distribution<int>(1, 23)(rng);
        const int h = std::uniform_int_distribution<int>(1, 9)(rng);
        gl::PixelStoreModes modes;
        modes.alignment = 1 << std::uniform_int_distribution<int>(0, 3)(rng);
        if (rng() % 2) modes.row_length = w + static_cast<int>(rng() % 5);
        modes.skip_pixels = static_cast<int>(rng() % 3);
        modes.skip_rows = static_cast<int>(rng() % 3);
        std::vector<std::uint8_t> bytes(4096);
        for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
        const bool null_image = trial % 40 == 0;
        const void* pixels = null_image ? nullptr : bytes.data();
        ASSERT_TRUE(gl::takes_bytes_path(format, GL_UNSIGNED_BYTE, pixels, identity));
        std::vector<Rgba> reference;
        gl::unpack_texture_image(modes, identity, maps, w, h, format, GL_UNSIGNED_BYTE, pixels,
                                 reference);
        for (Rgba& c : reference) c = convert_to_texel(tf, c);
        std::vector<Rgba> fast(reference.size(), Rgba{-7, -7, -7, -7});
        gl::stored_texels_from_bytes(modes, w, h, format, pixels, TexelConverter(tf), fast);
        ASSERT_EQ(std::memcmp(fast.data(), reference.data(), fast.size() * sizeof(Rgba)), 0)
            << "trial " << trial << " format 0x" << std::hex << format << " into "
            << texture_format_name(tf);
        ++taken;
    }
    EXPECT_EQ(taken, 600);
}

TEST(TextureUploadBytes, CodeWordsAreTheReferenceTexelsEncoded) {
    // The 8-bit formats keep RGBA8 code words: stored_codes_from_bytes must give the reference's
    // texels, encoded, for every client format into every 8-bit base format (RGBA into RGBA8
    // copies rows), with random unpack modes, whole and by bands of rows on several threads.
    std::mt19937 rng(31);
    const gl::PixelTransfer identity;
    const gl::PixelMaps maps;
    const ParallelFor threads = [](std::size_t n, const std::function<void(std::size_t)>& job) {
        std::vector<std::thread> pool;
        for (std::size_t i = n; i-- > 0;) pool.emplace_back([&job, i] { job(i); });
        for (std::thread& t : pool) t.join();
    };
    for (int trial = 0; trial < 400; ++trial) {
        const GLenum format =
            trial % 4 == 0 ? GLenum{GL_RGBA} : kByteFormats[rng() % std::size(kByteFormats)];
        const TextureFormat tf{static_cast<BaseFormat>(trial % 8 < 2 ? 5 : rng() % 6),
                               TexelPrecision::Bits8};
        const bool large = trial % 50 == 0; // over the banding threshold
        const int w = large ? 600 : std::uniform_int_distribution<int>(1, 23)(rng);
        const int h = large ? 450 : std::uniform_int_distribution<int>(1, 9)(rng);
        gl::PixelStoreModes modes;
        modes.alignment = 1 << std::uniform_int_distribution<int>(0, 3)(rng);
        if (rng() % 2) modes.row_length = w + static_cast<int>(rng() % 5);
        modes.skip_pixels = static_cast<int>(rng() % 3);
        modes.skip_rows = static_cast<int>(rng() % 3);
        std::vector<std::uint8_t> bytes(static_cast<std::size_t>((w + 8) * (h + 3) * 4 + 64));
        for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
        const void* pixels = trial % 40 == 1 ? nullptr : bytes.data();
        std::vector<Rgba> reference;
        gl::unpack_texture_image(modes, identity, maps, w, h, format, GL_UNSIGNED_BYTE, pixels,
                                 reference);
        std::vector<std::uint32_t> want(reference.size());
        for (std::size_t i = 0; i < reference.size(); ++i) {
            want[i] = encode_unorm8_texel(convert_to_texel(tf, reference[i]));
            ASSERT_EQ(std::memcmp(std::array{decode_unorm8_texel(want[i])}.data(),
                                  std::array{convert_to_texel(tf, reference[i])}.data(),
                                  sizeof(Rgba)),
                      0); // the code word stands for the reference's value exactly
        }
        std::vector<std::uint32_t> fast(reference.size(), 0xDEADBEEFu);
        gl::stored_codes_from_bytes(modes, w, h, format, pixels, TexelConverter(tf), fast,
                                    large ? threads : ParallelFor{});
        ASSERT_EQ(fast, want) << "trial " << trial << " format 0x" << std::hex << format << " into "
                              << texture_format_name(tf);
    }
}

TEST(TextureUploadBytes, LargeImagesTakeTheStreamingPathWithTheSameTexels) {
    // Images of 4 MiB of texels and more, every channel from a byte (RGBA, BGRA into 8- and
    // 4-bit RGBA), are written with streaming stores; the texels are the reference's, into an
    // aligned buffer and into one that is not (which takes the plain stores), whole and by
    // bands of rows on several threads.
    std::mt19937 rng(17);
    const gl::PixelTransfer identity;
    const gl::PixelMaps maps;
    const int w = 700, h = 400; // 280000 texels, 4.5 MB stored
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>((w + 3) * (h + 2) * 4));
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    for (const GLenum format : {GLenum{GL_RGBA}, GLenum{GL_BGRA}})
        for (const TexelPrecision p : {TexelPrecision::Bits8, TexelPrecision::Bits4}) {
            const TextureFormat tf{BaseFormat::Rgba, p};
            gl::PixelStoreModes modes;
            modes.row_length = w + 3;
            modes.skip_rows = 2;
            modes.skip_pixels = 1;
            std::vector<Rgba> reference;
            gl::unpack_texture_image(modes, identity, maps, w, h, format, GL_UNSIGNED_BYTE,
                                     bytes.data(), reference);
            for (Rgba& c : reference) c = convert_to_texel(tf, c);
            // Also converted by bands of rows, every band on a thread of its own, last first.
            const ParallelFor threads = [](std::size_t n,
                                           const std::function<void(std::size_t)>& job) {
                std::vector<std::thread> pool;
                for (std::size_t i = n; i-- > 0;) pool.emplace_back([&job, i] { job(i); });
                for (std::thread& t : pool) t.join();
            };
            for (int run = 0; run < 4; ++run) {
                const std::size_t offset = run % 2 == 0 ? 0 : 1;
                const bool banded = run >= 2;
                std::vector<float> storage(4 * (reference.size() + 2), -7.0f);
                // Rgba is four floats: a span starting one float in is not 16-byte aligned.
                auto* first = reinterpret_cast<Rgba*>(storage.data() + offset);
                const std::span<Rgba> fast(first, reference.size());
                gl::stored_texels_from_bytes(modes, w, h, format, bytes.data(), TexelConverter(tf),
                                             fast, banded ? threads : ParallelFor{});
                ASSERT_EQ(
                    std::memcmp(fast.data(), reference.data(), reference.size() * sizeof(Rgba)), 0)
                    << "format 0x" << std::hex << format << " into " << texture_format_name(tf)
                    << " offset " << offset << (banded ? " in bands" : "");
            }
        }
}

TEST(TextureUploadBytes, DrawPixelsColoursAreUnpackImagesColours) {
    std::mt19937 rng(6);
    for (int trial = 0; trial < 300; ++trial) {
        const GLenum format = kByteFormats[rng() % std::size(kByteFormats)];
        const int w = std::uniform_int_distribution<int>(1, 19)(rng);
        const int h = std::uniform_int_distribution<int>(1, 7)(rng);
        gl::PixelStoreModes modes;
        modes.alignment = 1 << std::uniform_int_distribution<int>(0, 3)(rng);
        modes.skip_pixels = static_cast<int>(rng() % 3);
        std::vector<std::uint8_t> bytes(2048);
        for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
        std::vector<Rgba> reference;
        gl::unpack_image(modes, w, h, format, GL_UNSIGNED_BYTE, bytes.data(), reference);
        std::vector<Rgba> fast(reference.size());
        gl::unpacked_colors_from_bytes(modes, w, h, format, bytes.data(), fast);
        ASSERT_EQ(std::memcmp(fast.data(), reference.data(), fast.size() * sizeof(Rgba)), 0)
            << "trial " << trial;
    }
}

TEST(TextureUploadBytes, TransferTypesAndDepthTakeTheReferencePath) {
    gl::PixelTransfer scaled;
    scaled.scale[1] = 0.5f;
    const std::uint8_t byte = 0;
    EXPECT_FALSE(gl::takes_bytes_path(GL_RGBA, GL_UNSIGNED_BYTE, &byte, scaled));
    EXPECT_TRUE(gl::takes_bytes_path(GL_RGBA, GL_UNSIGNED_BYTE, nullptr, scaled)); // black
    EXPECT_FALSE(gl::takes_bytes_path(GL_RGBA, GL_FLOAT, &byte, gl::PixelTransfer{}));
    EXPECT_FALSE(gl::takes_bytes_path(GL_COLOR_INDEX, GL_UNSIGNED_BYTE, &byte, {}));
    EXPECT_FALSE(gl::takes_bytes_path(GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, nullptr, {}));
}

/// Level `level` of the bound 2D texture as RGBA bytes.
std::vector<std::uint8_t> level_bytes(int level, int w, int h) {
    std::vector<std::uint8_t> out(static_cast<std::size_t>(w * h * 4));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
    return out;
}

class TextureUpload : public GlTest {};

TEST_F(TextureUpload, SubImageWithGenerateMipmapMatchesAFreshTexture) {
    const int w = 37, h = 20; // odd sizes: the boxes drop a row and a column
    std::mt19937 rng(8);
    std::vector<std::uint8_t> image(static_cast<std::size_t>(w * h * 4)), patch(9 * 5 * 3);
    for (auto& b : image) b = static_cast<std::uint8_t>(rng());
    for (auto& b : patch) b = static_cast<std::uint8_t>(rng());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    GLuint names[2];
    glGenTextures(2, names);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
    glTexSubImage2D(GL_TEXTURE_2D, 0, 21, 13, 9, 5, GL_RGB, GL_UNSIGNED_BYTE, patch.data());
    // The same image assembled on the client, uploaded whole.
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 9; ++i) {
            for (int c = 0; c < 3; ++c)
                image[static_cast<std::size_t>(((13 + j) * w + 21 + i) * 4 + c)] =
                    patch[static_cast<std::size_t>((j * 9 + i) * 3 + c)];
            image[static_cast<std::size_t>(((13 + j) * w + 21 + i) * 4 + 3)] = 255;
        }
    glBindTexture(GL_TEXTURE_2D, names[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    for (int level = 0, lw = w, lh = h; level < 6;
         ++level, lw = std::max(1, lw / 2), lh = std::max(1, lh / 2)) {
        glBindTexture(GL_TEXTURE_2D, names[1]);
        const auto want = level_bytes(level, lw, lh);
        glBindTexture(GL_TEXTURE_2D, names[0]);
        EXPECT_EQ(level_bytes(level, lw, lh), want) << "level " << level;
    }
}

TEST_F(TextureUpload, TheSameShapeAgainReplacesTheTexelsAndTheInternalFormat) {
    std::vector<std::uint8_t> first(4 * 4 * 4, 10), second(4 * 4 * 4, 200);
    glBindTexture(GL_TEXTURE_2D, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, first.data());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, second.data());
    EXPECT_EQ(level_bytes(0, 4, 4), second);
    GLint ifmt = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &ifmt);
    EXPECT_EQ(ifmt, GL_RGBA8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(level_bytes(0, 4, 4), std::vector<std::uint8_t>(4 * 4 * 4, 0)); // black again
}

} // namespace
} // namespace candela::test
