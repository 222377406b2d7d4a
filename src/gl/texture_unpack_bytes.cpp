// The UNSIGNED_BYTE upload fast path (texture_unpack_bytes.hpp).
#include "gl/texture_unpack_bytes.hpp"

#include "candela/fixed/unorm_runtime.hpp"
#include "gl/pixel_transfer.hpp"
#include "gl/pixel_types.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace candela::gl {

namespace {

/// Where RGBA channel c of an unpacked group comes from (spec 3.6.4's conversion to RGBA):
/// component k of the group (k >= 0), or the constant 0 (-1) or 1 (-2).
std::array<int, 4> rgba_sources(GLenum format) {
    switch (format) {
    case GL_RED:
        return {0, -1, -1, -2};
    case GL_GREEN:
        return {-1, 0, -1, -2};
    case GL_BLUE:
        return {-1, -1, 0, -2};
    case GL_ALPHA:
        return {-1, -1, -1, 0};
    case GL_LUMINANCE:
        return {0, 0, 0, -2};
    case GL_LUMINANCE_ALPHA:
        return {0, 0, 0, 1};
    case GL_RGB:
        return {0, 1, 2, -2};
    case GL_BGR:
        return {2, 1, 0, -2};
    case GL_BGRA:
        return {2, 1, 0, 3};
    default: // GL_RGBA
        return {0, 1, 2, 3};
    }
}

// Images of at least this many stored bytes are written with streaming stores.
constexpr std::size_t kStreamingBytes = std::size_t{4} << 20;
// Images of at least this many texels are converted by bands on several threads.
constexpr std::size_t kParallelTexels = std::size_t{1} << 18;

// One stored texel, with a non-temporal store where SSE has one (texels are 16-byte aligned).
inline void store_texel(Rgba* dst, float r, float g, float b, float a) {
#if defined(__SSE2__)
    _mm_stream_ps(reinterpret_cast<float*>(dst), _mm_setr_ps(r, g, b, a));
#else
    *dst = Rgba{r, g, b, a};
#endif
}
inline void finish_streaming() {
#if defined(__SSE2__)
    _mm_sfence(); // the streamed texels are ordered before what the caller writes next
#endif
}

// rows(j0, j1) for every row of the image: large images by bands of rows on `parallel`'s
// threads (every row is its own), others in one call.
void by_bands(const ParallelFor& parallel, int width, int height,
              const std::function<void(int, int)>& rows) {
    const std::size_t texels = static_cast<std::size_t>(std::max(width, 0)) *
                               static_cast<std::size_t>(std::max(height, 0));
    if (!parallel || texels < kParallelTexels) return rows(0, height);
    const int band_rows = std::max(1, static_cast<int>(kParallelTexels) / std::max(width, 1));
    parallel(static_cast<std::size_t>((height + band_rows - 1) / band_rows), [&](std::size_t b) {
        const int j0 = static_cast<int>(b) * band_rows;
        rows(j0, std::min(height, j0 + band_rows));
    });
}

} // namespace

bool takes_bytes_path(GLenum format, GLenum type, const void* pixels,
                      const PixelTransfer& transfer) {
    if (!pixels) return format != GL_DEPTH_COMPONENT; // black, before any transfer
    return type == GL_UNSIGNED_BYTE && color_format_components(format) > 0 &&
           color_transfer_is_identity(transfer);
}

void stored_texels_from_bytes(const PixelStoreModes& modes, int width, int height, GLenum format,
                              const void* pixels, const TexelConverter& convert,
                              std::span<Rgba> out, const ParallelFor& parallel) {
    if (!pixels) { // the reference unpacks transparent black
        std::fill(out.begin(), out.end(), convert(Rgba{0, 0, 0, 0}));
        return;
    }
    // Per stored channel: the byte of the group it is read from, or its constant value.
    const std::array<int, 4> rgba = rgba_sources(format);
    std::array<int, 4> byte{};
    std::array<float, 4> constant{};
    for (int t = 0; t < 4; ++t) {
        const int c = convert.source_channel(t);
        const int k = c < 0 ? -1 : rgba[static_cast<std::size_t>(c)];
        byte[static_cast<std::size_t>(t)] = k;
        // A constant channel reads any code; a constant source channel is code 0 or 255.
        constant[static_cast<std::size_t>(t)] = convert.from_unorm8(t, k == -2 ? 255 : 0);
    }
    const auto group = static_cast<std::size_t>(color_format_components(format));
    const std::size_t stride = modes.row_stride(width, group, 1);
    const auto* base =
        static_cast<const std::uint8_t*>(pixels) + modes.start_offset(width, group, 1);
    const bool every_byte = std::all_of(byte.begin(), byte.end(), [](int k) { return k >= 0; });
    const bool aligned = reinterpret_cast<std::uintptr_t>(out.data()) % 16 == 0;
    // A large image every channel of which comes from a byte: no branch a channel, and the
    // texels streamed to memory (they could not stay in the caches anyway, and a streaming
    // store does not read the line it writes first).
    const bool stream = every_byte && aligned && out.size() * sizeof(Rgba) >= kStreamingBytes;
    const auto b0 = static_cast<std::size_t>(std::max(byte[0], 0));
    const auto b1 = static_cast<std::size_t>(std::max(byte[1], 0));
    const auto b2 = static_cast<std::size_t>(std::max(byte[2], 0));
    const auto b3 = static_cast<std::size_t>(std::max(byte[3], 0));
    // The rows' loops take everything they read as values: stores through `dst` could alias
    // anything reached through a capture by reference, which would be reloaded every texel.
    const auto streamed_rows = [out, base, stride, group, width, b0, b1, b2, b3, &convert](int j0,
                                                                                           int j1) {
        const TexelConverter& c = convert;
        Rgba* dst = out.data() + static_cast<std::size_t>(j0) * static_cast<std::size_t>(width);
        for (int j = j0; j < j1; ++j) {
            const std::uint8_t* p = base + static_cast<std::size_t>(j) * stride;
            for (int i = 0; i < width; ++i, p += group, ++dst)
                store_texel(dst, c.from_unorm8(0, p[b0]), c.from_unorm8(1, p[b1]),
                            c.from_unorm8(2, p[b2]), c.from_unorm8(3, p[b3]));
        }
        finish_streaming();
    };
    const auto plain_rows = [out, base, stride, group, width, byte, constant, &convert](int j0,
                                                                                        int j1) {
        Rgba* dst = out.data() + static_cast<std::size_t>(j0) * static_cast<std::size_t>(width);
        for (int j = j0; j < j1; ++j) {
            const std::uint8_t* p = base + static_cast<std::size_t>(j) * stride;
            for (int i = 0; i < width; ++i, p += group, ++dst) {
                float v[4];
                for (int t = 0; t < 4; ++t) {
                    const int k = byte[static_cast<std::size_t>(t)];
                    v[t] = k >= 0 ? convert.from_unorm8(t, p[k])
                                  : constant[static_cast<std::size_t>(t)];
                }
                *dst = Rgba{v[0], v[1], v[2], v[3]};
            }
        }
    };
    const auto rows = [&](int j0, int j1) { stream ? streamed_rows(j0, j1) : plain_rows(j0, j1); };
    by_bands(parallel, width, height, rows);
}

void stored_codes_from_bytes(const PixelStoreModes& modes, int width, int height, GLenum format,
                             const void* pixels, const TexelConverter& convert,
                             std::span<std::uint32_t> out, const ParallelFor& parallel) {
    if (!pixels) { // the reference unpacks transparent black
        std::fill(out.begin(), out.end(), encode_unorm8_texel(convert(Rgba{0, 0, 0, 0})));
        return;
    }
    // Per stored channel t, the byte of the group it is read from (any, for a constant) and the
    // code word bits each byte value gives it: the converter's value, encoded.
    const std::array<int, 4> rgba = rgba_sources(format);
    std::array<std::size_t, 4> byte{};
    std::array<std::array<std::uint32_t, 256>, 4> bits{};
    bool identity = true;
    for (int t = 0; t < 4; ++t) {
        const int c = convert.source_channel(t);
        const int k = c < 0 ? -1 : rgba[static_cast<std::size_t>(c)];
        byte[static_cast<std::size_t>(t)] = static_cast<std::size_t>(std::max(k, 0));
        identity = identity && k == t;
        for (int v = 0; v < 256; ++v) {
            // A constant channel reads any code; a constant source channel is code 0 or 255.
            const int code = k >= 0 ? v : (k == -2 ? 255 : 0);
            const std::uint32_t mine = unorm_from_float(convert.from_unorm8(t, code), 8);
            bits[static_cast<std::size_t>(t)][static_cast<std::size_t>(v)] = mine << (8 * t);
            identity = identity && mine == static_cast<std::uint32_t>(v);
        }
    }
    const auto group = static_cast<std::size_t>(color_format_components(format));
    const std::size_t stride = modes.row_stride(width, group, 1);
    const auto* base =
        static_cast<const std::uint8_t*>(pixels) + modes.start_offset(width, group, 1);
    const auto w = static_cast<std::size_t>(width);
    // RGBA bytes into a format that keeps all four as they come: the rows are the code words.
    if (identity && group == 4 && std::endian::native == std::endian::little) {
        by_bands(parallel, width, height, [out, base, stride, w](int j0, int j1) {
            for (int j = j0; j < j1; ++j)
                std::memcpy(out.data() + static_cast<std::size_t>(j) * w,
                            base + static_cast<std::size_t>(j) * stride, w * 4);
        });
        return;
    }
    // The loop takes what it reads by value: stores through `dst` could alias any capture.
    const auto* table = &bits;
    by_bands(parallel, width, height, [out, base, stride, group, w, byte, table](int j0, int j1) {
        const auto& [t0, t1, t2, t3] = *table;
        std::uint32_t* dst = out.data() + static_cast<std::size_t>(j0) * w;
        for (int j = j0; j < j1; ++j) {
            const std::uint8_t* p = base + static_cast<std::size_t>(j) * stride;
            for (std::size_t i = 0; i < w; ++i, p += group, ++dst)
                *dst = t0[p[byte[0]]] | t1[p[byte[1]]] | t2[p[byte[2]]] | t3[p[byte[3]]];
        }
    });
}

void unpacked_colors_from_bytes(const PixelStoreModes& modes, int width, int height, GLenum format,
                                const void* pixels, std::span<Rgba> out) {
    // RGBA32F stores every component as it comes (convert_to_texel is the identity there).
    static const TexelConverter keep({BaseFormat::Rgba, TexelPrecision::Float32});
    stored_texels_from_bytes(modes, width, height, format, pixels, keep, out);
}

} // namespace candela::gl
