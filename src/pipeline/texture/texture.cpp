// Texture images and texture objects: storage, parameters, completeness (spec 3.8.10) and mipmap
// generation (include/candela/texture.hpp).

#include "candela/texture.hpp"

#include "candela/fixed/unorm_runtime.hpp"
#include "pipeline/texture/mipmap_kernel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace candela {

namespace {

std::string size_text(int w, int h) {
    return std::to_string(w) + "x" + std::to_string(h);
}
std::string size_text(int w, int h, int d) {
    return d == 1 ? size_text(w, h) : size_text(w, h) + "x" + std::to_string(d);
}

int floor_log2(int v) {
    int n = 0;
    while (v > 1) {
        v >>= 1;
        ++n;
    }
    return n;
}

} // namespace

std::uint32_t encode_unorm8_texel(const Rgba& texel) {
    // The fixed module's rule (clamped, NaN to 0, exact rounding): k for each stored k / 255.
    const auto code = [](float v) { return unorm_from_float(v, 8); };
    return code(texel.r) | code(texel.g) << 8 | code(texel.b) << 16 | code(texel.a) << 24;
}

void TextureImage::store(std::span<const Rgba> texels) {
    if (!unorm8_) {
        texels_.assign(texels.begin(), texels.end());
        return;
    }
    codes_.resize(texels.size());
    std::transform(texels.begin(), texels.end(), codes_.begin(), encode_unorm8_texel);
}

TextureImage::TextureImage(int width, int height, TextureFormat format,
                           std::span<const Rgba> texels)
    : TextureImage(width, height, 1, format, texels) {}

TextureImage::TextureImage(int width, int height, int depth, TextureFormat format,
                           std::span<const Rgba> texels) {
    *this = shaped(0, width, height, depth, format, texels.size());
    std::vector<Rgba> converted(texels.size());
    std::transform(texels.begin(), texels.end(), converted.begin(),
                   texel_convert_function(format)); // validated above
    store(converted);
}

TextureImage TextureImage::shaped(int border_dims, int width, int height, int depth,
                                  TextureFormat format, std::size_t count) {
    const char* who = border_dims == 0 ? "TextureImage" : "TextureImage::with_border";
    TextureImage img;
    if (border_dims == 0) {
        if (width < 0 || height < 0 || depth < 0 || width > kMaxSize || height > kMaxSize ||
            depth > kMaxSize)
            throw std::invalid_argument("TextureImage: size " + size_text(width, height, depth) +
                                        " outside [0, " + std::to_string(kMaxSize) + "]");
        img.width_ = width, img.height_ = height, img.depth_ = depth;
    } else {
        if (border_dims < 1 || border_dims > 3)
            throw std::invalid_argument("TextureImage::with_border: dims " +
                                        std::to_string(border_dims) + " outside [1, 3]");
        const int bx = 1, by = border_dims >= 2 ? 1 : 0, bz = border_dims >= 3 ? 1 : 0;
        if (width < 2 * bx || height < 2 * by || depth < 2 * bz)
            throw std::invalid_argument("TextureImage::with_border: size " +
                                        size_text(width, height, depth) +
                                        " has no room for a border of width 1");
        if (width - 2 * bx > kMaxSize || height - 2 * by > kMaxSize || depth - 2 * bz > kMaxSize)
            throw std::invalid_argument("TextureImage::with_border: size " +
                                        size_text(width, height, depth) + " above " +
                                        std::to_string(kMaxSize) + " plus the border");
        img.border_ = 1, img.bx_ = bx, img.by_ = by, img.bz_ = bz;
        img.width_ = width - 2 * bx, img.height_ = height - 2 * by, img.depth_ = depth - 2 * bz;
    }
    if (!is_valid(format))
        throw std::invalid_argument(std::string(who) + ": invalid internal format (base " +
                                    std::to_string(static_cast<int>(format.base)) + ", precision " +
                                    std::to_string(static_cast<int>(format.precision)) + ")");
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                          static_cast<std::size_t>(depth);
    if (count != n)
        throw std::invalid_argument(std::string(who) + ": " + std::to_string(count) +
                                    " texels for a " + size_text(width, height, depth) + " image");
    img.format_ = format;
    img.unorm8_ = stores_unorm8(format);
    return img;
}

TextureImage TextureImage::filled(int width, int height, TextureFormat format, Rgba color) {
    return filled(width, height, 1, format, color);
}

TextureImage TextureImage::filled(int width, int height, int depth, TextureFormat format,
                                  Rgba color) {
    if (width < 0 || height < 0 || depth < 0 || width > kMaxSize || height > kMaxSize ||
        depth > kMaxSize)
        throw std::invalid_argument("TextureImage::filled: size " +
                                    size_text(width, height, depth) + " outside [0, " +
                                    std::to_string(kMaxSize) + "]");
    const std::vector<Rgba> texels(static_cast<std::size_t>(width) *
                                       static_cast<std::size_t>(height) *
                                       static_cast<std::size_t>(depth),
                                   color);
    return TextureImage(width, height, depth, format, texels);
}

TextureImage TextureImage::with_border(int dims, int width, int height, int depth,
                                       TextureFormat format, std::span<const Rgba> texels) {
    TextureImage img = shaped(dims, width, height, depth, format, texels.size());
    std::vector<Rgba> converted(texels.size());
    std::transform(texels.begin(), texels.end(), converted.begin(),
                   texel_convert_function(format)); // validated above
    img.store(converted);
    return img;
}

TextureImage TextureImage::from_stored(int border_dims, int width, int height, int depth,
                                       TextureFormat format, std::vector<Rgba> texels) {
    TextureImage img = shaped(border_dims, width, height, depth, format, texels.size());
    if (img.unorm8_)
        img.store(texels);
    else
        img.texels_ = std::move(texels);
    return img;
}

TextureImage TextureImage::from_codes(int border_dims, int width, int height, int depth,
                                      TextureFormat format, std::vector<std::uint32_t> codes) {
    TextureImage img = shaped(border_dims, width, height, depth, format, codes.size());
    if (!img.unorm8_)
        throw std::invalid_argument("TextureImage::from_codes: " + texture_format_name(format) +
                                    " does not store RGBA8 codes");
    img.codes_ = std::move(codes);
    return img;
}

template <class Stored, class Given, class Put>
void TextureImage::replace_box(std::vector<Stored>& storage, int x, int y, int z, int w, int h,
                               int d, std::span<const Given> texels, Put put) {
    const int sw = stored_width(), sh = stored_height(), sd = stored_depth();
    if (x < 0 || y < 0 || z < 0 || w < 0 || h < 0 || d < 0 || x + w > sw || y + h > sh ||
        z + d > sd)
        throw std::out_of_range("TextureImage::replace_stored: box at (" + std::to_string(x) +
                                ", " + std::to_string(y) + ", " + std::to_string(z) + ") of " +
                                size_text(w, h, d) + " outside " + size_text(sw, sh, sd));
    const auto row = static_cast<std::size_t>(w);
    if (texels.size() != row * static_cast<std::size_t>(h) * static_cast<std::size_t>(d))
        throw std::invalid_argument(
            "TextureImage::replace_stored: " + std::to_string(texels.size()) + " texels for a " +
            size_text(w, h, d) + " box");
    const Given* src = texels.data();
    for (int k = 0; k < d; ++k)
        for (int j = 0; j < h; ++j, src += row) {
            const std::size_t at = (static_cast<std::size_t>(z + k) * static_cast<std::size_t>(sh) +
                                    static_cast<std::size_t>(y + j)) *
                                       static_cast<std::size_t>(sw) +
                                   static_cast<std::size_t>(x);
            put(src, src + row, storage.begin() + static_cast<std::ptrdiff_t>(at));
        }
}

void TextureImage::replace_stored(int x, int y, int z, int w, int h, int d,
                                  std::span<const Rgba> texels) {
    if (unorm8_)
        return replace_box(codes_, x, y, z, w, h, d, texels, [](auto from, auto to, auto at) {
            std::transform(from, to, at, encode_unorm8_texel);
        });
    replace_box(texels_, x, y, z, w, h, d, texels,
                [](auto from, auto to, auto at) { std::copy(from, to, at); });
}

void TextureImage::replace_codes(int x, int y, int z, int w, int h, int d,
                                 std::span<const std::uint32_t> codes) {
    if (!unorm8_)
        throw std::invalid_argument("TextureImage::replace_codes: " + texture_format_name(format_) +
                                    " does not store RGBA8 codes");
    replace_box(codes_, x, y, z, w, h, d, codes,
                [](auto from, auto to, auto at) { std::copy(from, to, at); });
}

Rgba TextureImage::texel(int i, int j, int k) const {
    if (i < 0 || j < 0 || k < 0 || i >= width_ || j >= height_ || k >= depth_)
        throw std::out_of_range("TextureImage::texel: (" + std::to_string(i) + ", " +
                                std::to_string(j) + ", " + std::to_string(k) + ") outside " +
                                size_text(width_, height_, depth_));
    return texel_unchecked(i, j, k);
}

Texture::Texture(TextureTarget target) : target_(target) {
    if (static_cast<int>(target) < 0 || static_cast<int>(target) >= kTextureTargetCount)
        throw std::invalid_argument("Texture: unknown TextureTarget");
    for (auto& f : faces_) f.resize(kMaxLevels);
    update();
}

std::vector<TextureImage>& Texture::levels(CubeFace face) {
    return faces_[static_cast<std::size_t>(face)];
}

void Texture::set_image(int level, TextureImage image) {
    if (target_ == TextureTarget::CubeMap)
        throw std::invalid_argument("Texture::set_image: a cube map takes set_face_image");
    if (level < 0 || level >= kMaxLevels)
        throw std::invalid_argument("Texture::set_image: level " + std::to_string(level) +
                                    " outside [0, " + std::to_string(kMaxLevels) + ")");
    if (target_ == TextureTarget::Texture1D && !image.empty() && image.height() != 1)
        throw std::invalid_argument("Texture::set_image: a 1D image has height 1, got " +
                                    std::to_string(image.height()));
    if (target_ != TextureTarget::Texture3D && !image.empty() && image.depth() != 1)
        throw std::invalid_argument("Texture::set_image: a 1D or 2D image has depth 1, got " +
                                    std::to_string(image.depth()));
    levels(CubeFace::PositiveX)[static_cast<std::size_t>(level)] = std::move(image);
    generated_[0][static_cast<std::size_t>(level)] = false;
    update();
}

void Texture::set_face_image(CubeFace face, int level, TextureImage image) {
    if (target_ != TextureTarget::CubeMap)
        throw std::invalid_argument("Texture::set_face_image: not a cube map");
    if (static_cast<int>(face) < 0 || static_cast<int>(face) > 5)
        throw std::invalid_argument("Texture::set_face_image: unknown CubeFace");
    if (level < 0 || level >= kMaxLevels)
        throw std::invalid_argument("Texture::set_face_image: level " + std::to_string(level) +
                                    " outside [0, " + std::to_string(kMaxLevels) + ")");
    if (image.width() != image.height() || image.depth() > 1)
        throw std::invalid_argument("Texture::set_face_image: cube faces are square, got " +
                                    size_text(image.width(), image.height()));
    levels(face)[static_cast<std::size_t>(level)] = std::move(image);
    generated_[static_cast<std::size_t>(face)][static_cast<std::size_t>(level)] = false;
    update();
}

TextureImage& Texture::image_to_replace(int level, CubeFace face) {
    if (level < 0 || level >= kMaxLevels || static_cast<int>(face) >= face_count() ||
        image(level, face).empty())
        throw std::invalid_argument("Texture::replace_stored: level " + std::to_string(level) +
                                    " of face " + std::to_string(static_cast<int>(face)) +
                                    " is not specified");
    generated_[static_cast<std::size_t>(face)][static_cast<std::size_t>(level)] = false;
    return levels(face)[static_cast<std::size_t>(level)];
}

void Texture::replace_stored(int level, CubeFace face, int x, int y, int z, int w, int h, int d,
                             std::span<const Rgba> texels) {
    image_to_replace(level, face).replace_stored(x, y, z, w, h, d, texels);
}

void Texture::replace_codes(int level, CubeFace face, int x, int y, int z, int w, int h, int d,
                            std::span<const std::uint32_t> codes) {
    image_to_replace(level, face).replace_codes(x, y, z, w, h, d, codes);
}

TextureImage& Texture::image_to_overwrite(int level, CubeFace face, bool codes) {
    const char* who = codes ? "Texture::overwrite_codes" : "Texture::overwrite_stored";
    if (level < 0 || level >= kMaxLevels || static_cast<int>(face) >= face_count() ||
        image(level, face).empty())
        throw std::invalid_argument(std::string(who) + ": level " + std::to_string(level) +
                                    " of face " + std::to_string(static_cast<int>(face)) +
                                    " is not specified");
    TextureImage& img = levels(face)[static_cast<std::size_t>(level)];
    if (stores_unorm8(img.format()) != codes)
        throw std::invalid_argument(std::string(who) + ": level " + std::to_string(level) +
                                    (codes ? " does not store codes" : " stores codes"));
    generated_[static_cast<std::size_t>(face)][static_cast<std::size_t>(level)] = false;
    return img;
}

std::span<Rgba> Texture::overwrite_stored(int level, CubeFace face) {
    return image_to_overwrite(level, face, false).stored_floats();
}

std::span<std::uint32_t> Texture::overwrite_codes(int level, CubeFace face) {
    return image_to_overwrite(level, face, true).stored_codes();
}

const TextureImage& Texture::image(int level, CubeFace face) const {
    static const TextureImage none;
    const auto f = static_cast<std::size_t>(face);
    if (level < 0 || level >= kMaxLevels || f >= faces_.size()) return none;
    return faces_[f][static_cast<std::size_t>(level)];
}

void Texture::set_params(const SamplerParams& p) {
    if (p.base_level < 0 || p.max_level < 0)
        throw std::invalid_argument("Texture::set_params: negative base or max level");
    if (std::isnan(p.min_lod) || std::isnan(p.max_lod) || std::isnan(p.lod_bias))
        throw std::invalid_argument("Texture::set_params: NaN level-of-detail parameter");
    params_ = p;
    params_.border_color = clamp01(p.border_color);
    update();
}

BaseFormat Texture::base_format() const {
    return image(params_.base_level).format().base;
}

int Texture::max_level_used() const {
    const TextureImage& base = image(params_.base_level);
    if (base.empty()) return params_.base_level;
    const int p =
        floor_log2(std::max({base.width(), base.height(), base.depth()})) + params_.base_level;
    return std::min(p, params_.max_level);
}

void Texture::update() {
    complete_ = false;
    const int b = params_.base_level;
    const TextureImage& base = image(b);
    border_texel_ = expand_base_format(base.format().base, params_.border_color);
    auto fail = [&](std::string why) { incomplete_reason_ = std::move(why); };

    if (b >= kMaxLevels) return fail("level_base " + std::to_string(b) + " has no image");
    for (int f = 0; f < face_count(); ++f) {
        const TextureImage& img = image(b, static_cast<CubeFace>(f));
        if (img.empty())
            return fail("level_base " + std::to_string(b) + " of face " + std::to_string(f) +
                        " is empty");
        // Cube completeness: six square faces of one size and one internal format.
        if (img.width() != base.width() || img.height() != base.height() ||
            !(img.format() == base.format()) || img.border() != base.border())
            return fail("cube face " + std::to_string(f) +
                        " differs from face 0 in size, format or border");
    }
    if (uses_mipmaps(params_.min_filter)) {
        if (b > params_.max_level) return fail("level_base > level_max");
        const int q = max_level_used();
        for (int f = 0; f < face_count(); ++f)
            for (int k = b + 1; k <= q; ++k) {
                const TextureImage& img = image(k, static_cast<CubeFace>(f));
                const int w = std::max(1, base.width() >> (k - b));
                const int h = std::max(1, base.height() >> (k - b));
                const int d = std::max(1, base.depth() >> (k - b));
                if (k >= kMaxLevels || img.width() != w || img.height() != h || img.depth() != d)
                    return fail("level " + std::to_string(k) + " of face " + std::to_string(f) +
                                " should be " + size_text(w, h, d) + ", is " +
                                size_text(img.width(), img.height(), img.depth()));
                if (!(img.format() == base.format()))
                    return fail("level " + std::to_string(k) + " has another internal format");
                if (img.border() != base.border())
                    return fail("level " + std::to_string(k) + " has another border width");
            }
    }
    incomplete_reason_.clear();
    complete_ = true;
}

namespace {

/// Texel (i, j) of the level below a 2D (or 1D) image: the mean of its 2x2 box (odd sizes drop
/// the last row / column), not yet converted.
Rgba box_2x2(const TextureImage& src, int i, int j) {
    const int i0 = std::min(2 * i, src.width() - 1), i1 = std::min(2 * i + 1, src.width() - 1);
    const int j0 = std::min(2 * j, src.height() - 1);
    const int j1 = std::min(2 * j + 1, src.height() - 1);
    const Rgba a = src.texel_unchecked(i0, j0), b = src.texel_unchecked(i1, j0);
    const Rgba c = src.texel_unchecked(i0, j1), d = src.texel_unchecked(i1, j1);
    return {(a.r + b.r + c.r + d.r) * 0.25f, (a.g + b.g + c.g + d.g) * 0.25f,
            (a.b + b.b + c.b + d.b) * 0.25f, (a.a + b.a + c.a + d.a) * 0.25f};
}

// Whether the 8-bit SIMD box (mipmap_kernel.hpp) computes row j's texels [x0, x1) of the level
// below src: code words, no border, every box two texels wide.
bool boxes_in_simd(const TextureImage& src) {
    return stores_unorm8(src.format()) && src.border() == 0 && src.depth() == 1 && src.width() >= 2;
}

// The storage of a level below a 2D (or 1D) image (no border, depth 1, the source's format):
// its floats or its codes, the other empty; `width` texels a row.
struct LevelOut {
    std::span<Rgba> floats;
    std::span<std::uint32_t> codes;
    int width = 0;
};

// Texels [x0, x1) of row j of the level below a 2D (or 1D) image, into row j of `out`.
void box_row(const TextureImage& src, int j, int x0, int x1, const LevelOut& out) {
    const std::size_t at = static_cast<std::size_t>(j) * static_cast<std::size_t>(out.width) +
                           static_cast<std::size_t>(x0);
    if (boxes_in_simd(src)) {
        const auto row = [&src](int jj) {
            return src.codes().data() + static_cast<std::size_t>(std::min(jj, src.height() - 1)) *
                                            static_cast<std::size_t>(src.width());
        };
        mipmap_kernel::box_row_codes(row(2 * j) + 2 * x0, row(2 * j + 1) + 2 * x0,
                                     out.codes.data() + at, static_cast<std::size_t>(x1 - x0));
        return;
    }
    // The expanded texels re-enter the conversion: Table 3.15 picks L = R, I = R, A = A again.
    const TexelConvertFn convert = texel_convert_function(src.format());
    for (int i = x0; i < x1; ++i) {
        const Rgba t = convert(box_2x2(src, i, j));
        const std::size_t k = at + static_cast<std::size_t>(i - x0);
        if (out.codes.empty())
            out.floats[k] = t;
        else
            out.codes[k] = encode_unorm8_texel(t);
    }
}

constexpr std::size_t kParallelLevelTexels = 1 << 16; // smaller levels: one thread
constexpr int kBandRows = 16;

// The whole level below a 2D (or 1D) image into `out`; bands of rows on `parallel`'s threads
// for large levels (every row is computed on its own).
void box_level_2d(const TextureImage& src, const LevelOut& out, const ParallelFor& parallel = {}) {
    const int w = std::max(1, src.width() / 2), h = std::max(1, src.height() / 2);
    const auto rows = [&](int j0, int j1) {
        for (int j = j0; j < j1; ++j) box_row(src, j, 0, w, out);
    };
    if (!parallel ||
        static_cast<std::size_t>(w) * static_cast<std::size_t>(h) < kParallelLevelTexels)
        return rows(0, h);
    parallel(static_cast<std::size_t>((h + kBandRows - 1) / kBandRows), [&](std::size_t band) {
        const int j0 = static_cast<int>(band) * kBandRows;
        rows(j0, std::min(h, j0 + kBandRows));
    });
}

TextureImage half_size_2d(const TextureImage& src) {
    const int w = std::max(1, src.width() / 2), h = std::max(1, src.height() / 2);
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    if (stores_unorm8(src.format())) {
        std::vector<std::uint32_t> codes(n);
        box_level_2d(src, {{}, codes, w});
        return TextureImage::from_codes(0, w, h, 1, src.format(), std::move(codes));
    }
    std::vector<Rgba> out(n);
    box_level_2d(src, {out, {}, w});
    return TextureImage::from_stored(0, w, h, 1, src.format(), std::move(out));
}

// A 3D level of depth > 1: the 2x2x2 box of spec 3.8.8's 3D reduction (images 2k and 2k + 1).
TextureImage half_size_3d(const TextureImage& src) {
    const int w = std::max(1, src.width() / 2), h = std::max(1, src.height() / 2);
    const int d = std::max(1, src.depth() / 2);
    std::vector<Rgba> out;
    out.reserve(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) *
                static_cast<std::size_t>(d));
    const auto pair = [](int i, int n) {
        return std::array<int, 2>{std::min(2 * i, n - 1), std::min(2 * i + 1, n - 1)};
    };
    for (int k = 0; k < d; ++k)
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                Rgba sum{0, 0, 0, 0};
                for (int kk : pair(k, src.depth()))
                    for (int jj : pair(j, src.height()))
                        for (int ii : pair(i, src.width())) {
                            const Rgba t = src.texel_unchecked(ii, jj, kk);
                            sum = {sum.r + t.r, sum.g + t.g, sum.b + t.b, sum.a + t.a};
                        }
                out.push_back({sum.r * 0.125f, sum.g * 0.125f, sum.b * 0.125f, sum.a * 0.125f});
            }
    return TextureImage(w, h, d, src.format(), out);
}

// A bordered level (spec 3.8.8 leaves the filter open): inner texel i averages source texels 2i
// and 2i + 1 on each axis (2i alone when the source is 1 wide); a border texel (-1 or the new
// size) takes the source's border texel on that axis, so border rows are reduced along the
// border and corners are copied (as Mesa's software mipmap generator does).
TextureImage half_size_bordered(const TextureImage& src, int dims) {
    const int w = std::max(1, src.width() / 2);
    const int h = dims >= 2 ? std::max(1, src.height() / 2) : src.height();
    const int d = dims >= 3 ? std::max(1, src.depth() / 2) : src.depth();
    const auto sources = [](int i, int n_dst, int n_src, bool bordered) -> std::array<int, 2> {
        if (!bordered) return {i, i};
        if (i < 0) return {-1, -1};
        if (i >= n_dst) return {n_src, n_src};
        return {std::min(2 * i, n_src - 1), std::min(2 * i + 1, n_src - 1)};
    };
    const int bx = 1, by = dims >= 2 ? 1 : 0, bz = dims >= 3 ? 1 : 0;
    std::vector<Rgba> out;
    out.reserve(static_cast<std::size_t>(w + 2 * bx) * static_cast<std::size_t>(h + 2 * by) *
                static_cast<std::size_t>(d + 2 * bz));
    for (int k = -bz; k < d + bz; ++k)
        for (int j = -by; j < h + by; ++j)
            for (int i = -bx; i < w + bx; ++i) {
                Rgba sum{0, 0, 0, 0};
                for (int kk : sources(k, d, src.depth(), bz != 0))
                    for (int jj : sources(j, h, src.height(), by != 0))
                        for (int ii : sources(i, w, src.width(), true)) {
                            const Rgba t = src.texel_unchecked(ii, jj, kk);
                            sum = {sum.r + t.r, sum.g + t.g, sum.b + t.b, sum.a + t.a};
                        }
                out.push_back({sum.r * 0.125f, sum.g * 0.125f, sum.b * 0.125f, sum.a * 0.125f});
            }
    return TextureImage::with_border(dims, w + 2 * bx, h + 2 * by, d + 2 * bz, src.format(), out);
}

TextureImage half_size(const TextureImage& src, int dims) {
    if (src.border() != 0) return half_size_bordered(src, dims);
    return src.depth() > 1 ? half_size_3d(src) : half_size_2d(src);
}

} // namespace

void Texture::generate_mipmaps() {
    if (image(params_.base_level).empty())
        throw std::logic_error("Texture::generate_mipmaps: level_base " +
                               std::to_string(params_.base_level) + " is empty");
    for (int f = 0; f < face_count(); ++f) {
        if (image(params_.base_level, static_cast<CubeFace>(f)).empty())
            throw std::logic_error("Texture::generate_mipmaps: face " + std::to_string(f) +
                                   " has no level_base image");
        derive_levels(static_cast<CubeFace>(f));
    }
    update();
}

void Texture::generate_mipmaps(CubeFace face, const ParallelFor& parallel) {
    if (image(params_.base_level, face).empty())
        throw std::logic_error("Texture::generate_mipmaps: face " +
                               std::to_string(static_cast<int>(face)) + " has no level_base image");
    derive_levels(face, parallel);
    update();
}

void Texture::derive_levels(CubeFace face, const ParallelFor& parallel) {
    const int b = params_.base_level;
    auto& lv = levels(face);
    const TextureImage& base = lv[static_cast<std::size_t>(b)];
    const int p = std::min(floor_log2(std::max({base.width(), base.height(), base.depth()})) + b,
                           kMaxLevels - 1);
    const int dims = target_ == TextureTarget::Texture1D   ? 1
                     : target_ == TextureTarget::Texture3D ? 3
                                                           : 2;
    for (int k = b + 1; k <= p; ++k) {
        const TextureImage& src = lv[static_cast<std::size_t>(k - 1)];
        TextureImage& dst = lv[static_cast<std::size_t>(k)];
        const int w = std::max(1, src.width() / 2), h = std::max(1, src.height() / 2);
        // A level of the same shape again (the same image loaded each frame) is written where it
        // lies: no allocation, no fresh pages to fault in.
        if (src.border() == 0 && src.depth() == 1 && dst.width() == w && dst.height() == h &&
            dst.depth() == 1 && dst.border() == 0 && dst.format() == src.format())
            box_level_2d(src, {dst.stored_floats(), dst.stored_codes(), w}, parallel);
        else
            dst = half_size(src, dims);
        generated_[static_cast<std::size_t>(face)][static_cast<std::size_t>(k)] = true;
    }
}

void Texture::generate_mipmaps(CubeFace face, int x0, int y0, int x1, int y1) {
    const int b = params_.base_level;
    const TextureImage& base = image(b, face);
    if (base.empty() || base.border() != 0 || target_ == TextureTarget::Texture3D)
        return generate_mipmaps(face);
    const int p = std::min(floor_log2(std::max(base.width(), base.height())) + b, kMaxLevels - 1);
    auto& lv = levels(face);
    auto& generated = generated_[static_cast<std::size_t>(face)];
    x0 = std::clamp(x0, 0, base.width()), x1 = std::clamp(x1, x0, base.width());
    y0 = std::clamp(y0, 0, base.height()), y1 = std::clamp(y1, y0, base.height());
    for (int k = b + 1; k <= p && x1 > x0 && y1 > y0; ++k) {
        const TextureImage& src = lv[static_cast<std::size_t>(k - 1)];
        TextureImage& dst = lv[static_cast<std::size_t>(k)];
        const int w = std::max(1, src.width() / 2), h = std::max(1, src.height() / 2);
        if (!generated[static_cast<std::size_t>(k)] || dst.width() != w || dst.height() != h ||
            dst.depth() != 1 || !(dst.format() == src.format()) || dst.border() != 0) {
            dst = half_size_2d(src); // not ours to patch: the whole level, then all below it
            generated[static_cast<std::size_t>(k)] = true;
            x0 = 0, y0 = 0, x1 = w, y1 = h;
            continue;
        }
        // Texel i of this level reads texels 2i and 2i + 1 of the one above (clamped).
        x0 = std::min(x0 / 2, w - 1), x1 = std::min((x1 - 1) / 2, w - 1) + 1;
        y0 = std::min(y0 / 2, h - 1), y1 = std::min((y1 - 1) / 2, h - 1) + 1;
        const LevelOut out{dst.stored_floats(), dst.stored_codes(), w};
        for (int j = y0; j < y1; ++j) box_row(src, j, x0, x1, out);
    }
    update();
}

} // namespace candela
