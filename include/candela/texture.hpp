#pragma once
// Texture images and texture objects (GL 2.1 sections 3.8.1 - 3.8.10): internal formats, mipmap
// levels, 1D / 2D / 3D / cube-map targets, sampler parameters and the completeness rules. Sampling
// is in texture_sampling.hpp, texture units in texture_units.hpp; docs/textures.md has the rules.
//
// Storage: a texel is converted to its internal format when the image is specified (components
// chosen by the base format, quantized to the format's precision) and kept as the exact value
// that format holds, already expanded to RGBA by Table 3.20: the 8-bit unorm formats as RGBA8
// codes (code k is the value float(k) / 255), every other format as floats. So sampling never sees
// more precision than the format has, and filters run on linear values (sRGB decoded before
// filtering). Images have border width 0 (the border colour supplies border texels) or 1 (GL 1.0
// texture borders: the image carries its own border texels, read by CLAMP and CLAMP_TO_BORDER).

#include "candela/base_format.hpp"
#include "candela/color.hpp"
#include "candela/compare.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace candela {

/// Storage precision of a texture internal format.
enum class TexelPrecision {
    Bits4,    ///< 4 bits per component (ALPHA4, LUMINANCE4, ..., RGB4, RGBA4)
    Bits565,  ///< RGB only: R5 G6 B5
    Bits5551, ///< RGBA only: RGB5_A1
    Bits8,    ///< 8 bits per component (ALPHA8, ..., RGBA8)
    Srgb8,    ///< 8 bits, colour components sRGB-encoded (SLUMINANCE8, SLUMINANCE8_ALPHA8, SRGB8,
              ///< SRGB8_ALPHA8); alpha linear
    Half16,   ///< binary16 per component, unclamped (ARB_texture_float *16F)
    Float32,  ///< binary32 per component, unclamped (ARB_texture_float *32F)
    // ARB_depth_texture (depth_texture.hpp): base Luminance only, the depth in .r (stored as
    // (D, D, D, 1)), clamped to [0, 1]; 16 and 24 bits unorm, 32 kept as a float in [0, 1].
    Depth16,
    Depth24,
    Depth32,
};

struct TextureFormat {
    BaseFormat base = BaseFormat::Rgba;
    TexelPrecision precision = TexelPrecision::Bits8;
    friend constexpr bool operator==(TextureFormat, TextureFormat) = default;
};

/// ARB_depth_texture: whether the format holds depth components (DEPTH_COMPONENT16/24/32).
constexpr bool is_depth_format(TextureFormat f) {
    return f.precision == TexelPrecision::Depth16 || f.precision == TexelPrecision::Depth24 ||
           f.precision == TexelPrecision::Depth32;
}

/// Whether the pair names a GL internal format: Bits565 needs Rgb, Bits5551 needs Rgba, Srgb8
/// needs Luminance, LuminanceAlpha, Rgb or Rgba.
bool is_valid(TextureFormat format);
/// The GL name, e.g. "LUMINANCE4_ALPHA4", "RGB5_A1", "SRGB8_ALPHA8", "INTENSITY16F"; throws
/// std::invalid_argument for an invalid pair.
std::string texture_format_name(TextureFormat format);

/// Table 3.20: a colour holding the base format's components (L and I in .r) -> the RGBA a
/// texture of that base format returns: ALPHA (0,0,0,A), LUMINANCE (L,L,L,1), LUMINANCE_ALPHA
/// (L,L,L,A), INTENSITY (I,I,I,I), RGB (R,G,B,1), RGBA (R,G,B,A).
Rgba expand_base_format(BaseFormat base, Rgba components);

/// An RGBA colour as specified (after pixel transfer) -> the stored, expanded texel: components
/// chosen per Table 3.15 (L = R, I = R, A = A), quantized per the precision (unorm formats clamp
/// to [0,1] and round to nearest; float formats keep any value), then expanded per Table 3.20.
Rgba convert_to_texel(TextureFormat format, Rgba color);
/// convert_to_texel for a format known to be valid (is_valid), without checking it.
Rgba convert_valid_texel(TextureFormat format, Rgba color);
/// convert_valid_texel for one format as a function of the colour alone, its format switches
/// resolved at compile time (TexelConverter takes it once per image).
using TexelConvertFn = Rgba (*)(Rgba);
TexelConvertFn texel_convert_function(TextureFormat format);

/// Whether images of the format keep RGBA8 codes (TextureImage::codes) instead of floats: the
/// 8-bit unorm formats, whose every value is a code k / 255 (not sRGB, whose values are decoded).
constexpr bool stores_unorm8(TextureFormat f) {
    return f.precision == TexelPrecision::Bits8;
}

/// The four channels of an RGBA8 code word (R in the low byte) as the values they stand for:
/// float(k) / 255 each, what convert_to_texel stores for an 8-bit format (unorm_to_float(k, 8),
/// kept as a table: the samplers read it per texel).
struct Unorm8Values {
    std::array<float, 256> of{};
    constexpr Unorm8Values() {
        for (int k = 0; k < 256; ++k)
            of[static_cast<std::size_t>(k)] = static_cast<float>(k) / 255.0f;
    }
};
inline constexpr Unorm8Values kUnorm8Values{};
inline Rgba decode_unorm8_texel(std::uint32_t code) {
    const auto& v = kUnorm8Values.of;
    return {v[code & 0xFFu], v[(code >> 8) & 0xFFu], v[(code >> 16) & 0xFFu], v[code >> 24]};
}
/// The code word of a stored 8-bit texel: unorm_from_float(channel, 8) each (k for k / 255).
std::uint32_t encode_unorm8_texel(const Rgba& texel);

/// One mipmap level (or one cube face of one level). 1D and 2D images have depth 1; a 3D image
/// (EXT_texture3D, GL 1.2) is `depth` 2D images stacked along r.
class TextureImage {
  public:
    TextureImage() = default; ///< 0 x 0 x 0: not specified

    /// texels: width * height colours, row-major, row 0 at t = 0; every colour goes through
    /// convert_to_texel. Throws std::invalid_argument for negative sizes, a size mismatch, an
    /// invalid format or a dimension above kMaxSize.
    TextureImage(int width, int height, TextureFormat format, std::span<const Rgba> texels);
    /// A 3D image: width * height * depth colours, image k (r index) after image k - 1, each
    /// row-major as above. Also throws for a depth above kMaxSize.
    TextureImage(int width, int height, int depth, TextureFormat format,
                 std::span<const Rgba> texels);
    /// Every texel the same colour.
    static TextureImage filled(int width, int height, TextureFormat format, Rgba color);
    static TextureImage filled(int width, int height, int depth, TextureFormat format, Rgba color);
    /// An image with a border of width 1 (spec 3.8.1) on its first `dims` axes (1: s; 2: s, t;
    /// 3: s, t, r). The sizes are the specified ones, border included (w_s = w_t + 2); texels
    /// are all w_s * h_s * d_s of them in the order above, the border rows and columns in place.
    /// width() etc. are then the inner sizes w_t, h_t, d_t, and texel_unchecked reaches the
    /// border at index -1 and w_t. Throws std::invalid_argument for a bordered size below 2 or
    /// dims outside 1..3 (and as the constructors do).
    static TextureImage with_border(int dims, int width, int height, int depth,
                                    TextureFormat format, std::span<const Rgba> texels);

    /// An image from texels already stored (each what convert_to_texel returns for the
    /// format, as TexelConverter makes them), taken as they are: the upload paths convert
    /// once, straight from the client's bytes. border_dims 0: no border; 1 to 3: sizes and
    /// texels include a border of width 1 on that many axes, as with_border. Throws as the
    /// constructors and with_border do.
    static TextureImage from_stored(int border_dims, int width, int height, int depth,
                                    TextureFormat format, std::vector<Rgba> texels);
    /// from_stored for a format that stores_unorm8, from its code words (encode_unorm8_texel's);
    /// throws std::invalid_argument for another format, and as from_stored does.
    static TextureImage from_codes(int border_dims, int width, int height, int depth,
                                   TextureFormat format, std::vector<std::uint32_t> codes);
    /// glTexSubImage: overwrites the w x h x d box at (x, y, z) of the stored texels (border
    /// texels included: stored coordinates start at the border) with texels already stored
    /// (as from_stored), row-major, image after image. Throws std::out_of_range for a box
    /// outside the stored image and std::invalid_argument for a size mismatch.
    void replace_stored(int x, int y, int z, int w, int h, int d, std::span<const Rgba> texels);
    /// replace_stored from code words, for a format that stores_unorm8 (std::invalid_argument
    /// for another).
    void replace_codes(int x, int y, int z, int w, int h, int d,
                       std::span<const std::uint32_t> codes);

    static constexpr int kMaxSize = 1 << 15;

    int width() const { return width_; }   ///< w_t: without the border
    int height() const { return height_; } ///< h_t
    int depth() const { return depth_; }   ///< d_t
    int border() const { return border_; } ///< 0 or 1
    /// The specified sizes w_s, h_s, d_s: the inner size plus the border on each bordered axis.
    int stored_width() const { return width_ + 2 * bx_; }
    int stored_height() const { return height_ + 2 * by_; }
    int stored_depth() const { return depth_ + 2 * bz_; }
    bool empty() const { return width_ == 0 || height_ == 0 || depth_ == 0; }
    TextureFormat format() const { return format_; }

    /// The stored, expanded texel (i along s, j along t, k along r); throws std::out_of_range
    /// outside.
    Rgba texel(int i, int j, int k = 0) const;
    /// Unchecked access for the samplers; with a border, -1 and the inner size on a bordered
    /// axis are the border texels.
    Rgba texel_unchecked(int i, int j) const { return stored_at(index(i, j, 0)); }
    Rgba texel_unchecked(int i, int j, int k) const { return stored_at(index(i, j, k)); }

    /// The storage itself, for the fast paths: every stored texel (border included, row-major,
    /// image after image) as RGBA8 code words when the format stores_unorm8 (floats() is then
    /// empty), else as floats (codes() empty).
    std::span<const std::uint32_t> codes() const { return codes_; }
    std::span<const Rgba> floats() const { return texels_; }
    /// Whether (i, j, k) is a stored texel: inside, or on the border of a bordered image.
    bool stores(int i, int j, int k) const {
        return i >= -bx_ && i < width_ + bx_ && j >= -by_ && j < height_ + by_ && k >= -bz_ &&
               k < depth_ + bz_;
    }

  private:
    friend class Texture; // overwrite_stored / overwrite_codes hand out the storage
    std::span<Rgba> stored_floats() { return texels_; }
    std::span<std::uint32_t> stored_codes() { return codes_; }
    std::size_t index(int i, int j, int k) const {
        return static_cast<std::size_t>(
            (static_cast<std::ptrdiff_t>(k + bz_) * (height_ + 2 * by_) + (j + by_)) *
                (width_ + 2 * bx_) +
            (i + bx_));
    }
    Rgba stored_at(std::size_t at) const {
        return unorm8_ ? decode_unorm8_texel(codes_[at]) : texels_[at];
    }
    /// Stores texels already converted (as from_stored takes them), packing them for codes.
    void store(std::span<const Rgba> texels);
    /// The box check of replace_stored, then put(first, last, at) for each row of the box.
    template <class Stored, class Given, class Put>
    void replace_box(std::vector<Stored>& storage, int x, int y, int z, int w, int h, int d,
                     std::span<const Given> texels, Put put);
    /// An image of the sizes and format with no texels yet, after every check of the
    /// constructors (border_dims 0) or with_border (1 to 3); `count` texels are to come.
    static TextureImage shaped(int border_dims, int width, int height, int depth,
                               TextureFormat format, std::size_t count);

    int width_ = 0, height_ = 0, depth_ = 0;
    int border_ = 0, bx_ = 0, by_ = 0, bz_ = 0; // border width, and per axis whether it has it
    TextureFormat format_{};
    bool unorm8_ = false;              // stores_unorm8(format_): codes_ holds the texels
    std::vector<Rgba> texels_;         // every other format
    std::vector<std::uint32_t> codes_; // R | G << 8 | B << 16 | A << 24
};

/// In the priority order of spec 3.8.15 (the highest enabled target of a unit is sampled):
/// CubeMap > Texture3D > Texture2D > Texture1D.
enum class TextureTarget { Texture1D, Texture2D, Texture3D, CubeMap };
inline constexpr int kTextureTargetCount = 4;
enum class CubeFace { PositiveX, NegativeX, PositiveY, NegativeY, PositiveZ, NegativeZ };

enum class MinFilter {
    Nearest,
    Linear,
    NearestMipmapNearest,
    LinearMipmapNearest,
    NearestMipmapLinear,
    LinearMipmapLinear,
};
enum class MagFilter { Nearest, Linear };
enum class WrapMode { Repeat, Clamp, ClampToEdge, ClampToBorder, MirroredRepeat };

constexpr bool uses_mipmaps(MinFilter f) {
    return f != MinFilter::Nearest && f != MinFilter::Linear;
}

/// DEPTH_TEXTURE_MODE (ARB_depth_texture): the base format a depth texture's result takes.
enum class DepthTextureMode { Luminance, Intensity, Alpha };

/// Texture object parameters (TexParameter), with the GL initial values.
struct SamplerParams {
    MinFilter min_filter = MinFilter::NearestMipmapLinear;
    MagFilter mag_filter = MagFilter::Linear;
    WrapMode wrap_s = WrapMode::Repeat, wrap_t = WrapMode::Repeat, wrap_r = WrapMode::Repeat;
    Rgba border_color{0, 0, 0, 0}; ///< clamped to [0,1] when set (GL 2.1 TexParameter)
    float min_lod = -1000.0f, max_lod = 1000.0f;
    int base_level = 0, max_level = 1000;
    float lod_bias = 0.0f; ///< TEXTURE_LOD_BIAS of the object (GL 1.4)
    // ARB_depth_texture / ARB_shadow (depth_texture.hpp): read by depth textures only.
    DepthTextureMode depth_mode = DepthTextureMode::Luminance; ///< DEPTH_TEXTURE_MODE
    bool compare_r_to_texture = false; ///< TEXTURE_COMPARE_MODE COMPARE_R_TO_TEXTURE (else NONE)
    CompareFunc compare_func = CompareFunc::LessEqual; ///< TEXTURE_COMPARE_FUNC
};

/// Runs job(i) for every i in [0, count), in any order, possibly on several threads at once (the
/// GL layer passes the renderer's); empty: one after another on the calling thread.
using ParallelFor =
    std::function<void(std::size_t count, const std::function<void(std::size_t)>& job)>;

class Texture {
  public:
    static constexpr int kMaxLevels = 16; ///< levels 0..15: sizes up to 2^15

    explicit Texture(TextureTarget target);

    TextureTarget target() const { return target_; }
    int face_count() const { return target_ == TextureTarget::CubeMap ? 6 : 1; }

    /// TexImage1D/2D/3D: a 1D image must have height 1, 1D and 2D images depth 1. Throws
    /// std::invalid_argument for a level outside [0, kMaxLevels), a cube map target (use
    /// set_face_image), a 1D height != 1 or a 1D / 2D depth != 1.
    void set_image(int level, TextureImage image);
    /// TexImage2D on a cube face; the face images must be square (else std::invalid_argument).
    void set_face_image(CubeFace face, int level, TextureImage image);
    /// An empty image when the level was never specified (or is outside [0, kMaxLevels)).
    const TextureImage& image(int level, CubeFace face = CubeFace::PositiveX) const;
    /// TextureImage::replace_stored on an image that is specified (std::invalid_argument if not).
    void replace_stored(int level, CubeFace face, int x, int y, int z, int w, int h, int d,
                        std::span<const Rgba> texels);
    /// TextureImage::replace_codes on an image that is specified.
    void replace_codes(int level, CubeFace face, int x, int y, int z, int w, int h, int d,
                       std::span<const std::uint32_t> codes);
    /// The stored texels of a specified image (border included, row-major, image after image)
    /// to be overwritten in place with texels already stored (as from_stored takes them):
    /// glTexImage of an image of the same shape again. std::invalid_argument if not specified.
    /// For an image that stores floats (std::invalid_argument for one that keeps codes).
    std::span<Rgba> overwrite_stored(int level, CubeFace face);
    /// The same for an image whose format stores_unorm8: its code words (TextureImage::codes).
    std::span<std::uint32_t> overwrite_codes(int level, CubeFace face);

    const SamplerParams& params() const { return params_; }
    /// Throws std::invalid_argument for negative base/max levels or NaN LODs.
    void set_params(const SamplerParams& params);

    /// Spec 3.8.10: mipmap completeness (when the min filter uses mipmaps), cube completeness.
    bool complete() const { return complete_; }
    /// Why the texture is incomplete (empty when complete); for messages and tests.
    const std::string& incomplete_reason() const { return incomplete_reason_; }

    /// The base format of the level_base image (meaningful when complete).
    BaseFormat base_format() const;
    /// q = min(p, level_max) with p = floor(log2(max(w_b, h_b, d_b))) + level_base (spec 3.8.8).
    int max_level_used() const;
    /// The border colour as a texel of this texture's base format (Table 3.15 then 3.20): what
    /// border-width-0 images read outside; bordered images read their own border texels.
    const Rgba& border_texel() const { return border_texel_; }

    /// Replace levels level_base+1 .. p of every face with a 2x2 box filter of the level above
    /// (GENERATE_MIPMAP / gluBuild2DMipmaps); 3D levels of depth > 1 use a 2x2x2 box. Odd sizes
    /// drop the last source row / column / image.
    /// Throws std::logic_error when the base level is empty.
    void generate_mipmaps();
    /// The same for one face (GENERATE_MIPMAP as each cube face is loaded, as Mesa does; a
    /// texture other than a cube map has only PositiveX). Throws when that face's base is empty.
    void generate_mipmaps(CubeFace face, const ParallelFor& parallel = {});
    /// The same for one face after a change to its base texels [x0, x1) x [y0, y1): each level
    /// recomputes only the texels whose 2x2 box reaches the changed ones, with the same values
    /// generate_mipmaps gives. Images with a border, 3D images and levels not made by
    /// generate_mipmaps are generated whole.
    void generate_mipmaps(CubeFace face, int x0, int y0, int x1, int y1);

  private:
    void derive_levels(CubeFace face, const ParallelFor& parallel = {});
    TextureImage& image_to_overwrite(int level, CubeFace face, bool codes);
    TextureImage& image_to_replace(int level, CubeFace face);
    std::vector<TextureImage>& levels(CubeFace face);
    void update();

    TextureTarget target_;
    SamplerParams params_;
    std::array<std::vector<TextureImage>, 6> faces_;
    // Per face, the levels generate_mipmaps made and nothing has replaced since: only those
    // can be brought up to date region by region.
    std::array<std::array<bool, kMaxLevels>, 6> generated_{};
    bool complete_ = false;
    std::string incomplete_reason_;
    Rgba border_texel_{};
};

} // namespace candela
