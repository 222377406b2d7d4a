#pragma once
// The framebuffer: a colour plane in any PixelFormat (RGBA8 rows reachable as Rgba8 arrays for
// the fast path; the plane is its own memory or memory the client lends, ExternalColor), an
// optional 16- or 24-bit depth plane, an optional 8-bit stencil plane and an
// optional accumulation buffer. Rows are stored bottom to top like GL window coordinates (row 0 is
// y = 0, the bottom of the image); to_image() flips them for viewing. Clears honour the scissor
// box and the write masks (spec 4.2.3); accum() is glAccum (4.2.4).

#include "candela/accum_buffer.hpp"
#include "candela/color.hpp"
#include "candela/color_plane.hpp"
#include "candela/fixed/unorm.hpp"
#include "candela/image_io.hpp"
#include "candela/pixel_format.hpp"
#include "candela/viewport_rect.hpp"
#include "candela/write_mask.hpp"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

namespace candela {

/// One stored RGBA8 pixel (components 0..255; 255 represents 1.0).
struct Rgba8 {
    std::uint8_t r = 0, g = 0, b = 0, a = 0;
    friend constexpr bool operator==(Rgba8, Rgba8) = default;
};

/// Float to unorm8 per spec 2.14.9: the fixed module's rule (round to nearest of clamp(f)*255,
/// ties up, NaN gives 0).
constexpr std::uint8_t to_unorm8(float f) {
    return static_cast<std::uint8_t>(Unorm<8>::from_float(f).bits_value());
}
constexpr Rgba8 to_rgba8(Rgba c) {
    return {to_unorm8(c.r), to_unorm8(c.g), to_unorm8(c.b), to_unorm8(c.a)};
}

/// Depth is stored as n-bit unsigned normalized (n = 16 or 24): d = round(clamp(z) * (2^n - 1)),
/// ties up, NaN -> 0 (the unorm rule). Taken from the double the rasterizer interpolates: going
/// through float first could move d by one code.
inline constexpr int kDepthBits = 24;
inline constexpr std::uint32_t kDepthMax = (1u << kDepthBits) - 1u;
/// DEPTH32F (depth_bits 32) stores the binary32 bits of clamp(z) (depth_format.hpp): the bits of
/// non-negative floats order like the floats, so tests compare stored words as for unorm. Its
/// largest stored value, the bits of 1.0f, is the `max` that selects the float encoding below (no
/// unorm depth_max equals it: those are 2^16 - 1 and 2^24 - 1).
inline constexpr std::uint32_t kDepth32FMax = std::bit_cast<std::uint32_t>(1.0f);
constexpr std::uint32_t depth_to_fixed(double z, std::uint32_t max = kDepthMax) {
    if (!(z > 0.0)) return 0;
    if (z >= 1.0) return max;
    if (max == kDepth32FMax) return std::bit_cast<std::uint32_t>(static_cast<float>(z));
    return static_cast<std::uint32_t>(z * max + 0.5); // product exact to 2^-29
}
constexpr double depth_from_fixed(std::uint32_t d, std::uint32_t max = kDepthMax) {
    if (max == kDepth32FMax) return std::bit_cast<float>(d);
    return static_cast<double>(d) / max;
}

/// Raised for invalid framebuffer configurations, out-of-range pixel access and operations on a
/// buffer the framebuffer does not have.
struct FramebufferError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

/// Memory the client owns that the colour plane renders into instead of its own (OSMesa's
/// render in place): row y (0 = the bottom row) starts at row0 + y * pitch bytes, so a negative
/// pitch stores the rows top to bottom. Pixels are packed in the colour format's layout.
struct ExternalColor {
    std::byte* row0 = nullptr;
    std::ptrdiff_t pitch = 0;
};

struct FramebufferConfig {
    int width = 0, height = 0;
    PixelFormat color = PixelFormat::Rgba8;
    int depth_bits = 24;  ///< 0, 16, 24 or 32 (32: DEPTH32F, float depth)
    int stencil_bits = 0; ///< 0 or 8
    int accum_bits = 0;   ///< 0 or 16 (signed 16 bits per channel, AccumBuffer)
    /// 0: an RGBA colour buffer in `color`. 8 or 12: a colour-index buffer of that many bits
    /// (`color` is then unused) shown through a palette; no accumulation buffer (RGBA only).
    int index_bits = 0;
};

/// glClear: which buffers, their clear values, and the state that restricts the clear (scissor
/// box, colour mask, depth mask, stencil write mask; spec 4.2.3). The accumulation buffer ignores
/// the masks (only the scissor applies).
struct ClearRequest {
    bool color = false, depth = false, stencil = false, accum = false;
    Rgba color_value;
    double depth_value = 1;
    int stencil_value = 0;
    Rgba accum_value;
    ColorMask color_mask;
    bool depth_mask = true;
    std::uint32_t stencil_mask = ~0u;
    std::optional<ViewportRect> scissor;
    /// Clears are dithered like fragments (4.1.9 applies to Clear); false by default because the
    /// cleared colour is usually representable, where dithering changes nothing.
    bool dither = false;
    /// Colour-index buffers: glClearIndex's value (rounded to the nearest integer, its low
    /// index_bits bits kept) written through glIndexMask's mask.
    float index_value = 0;
    std::uint32_t index_mask = ~0u;
};

class Framebuffer {
  public:
    /// Largest width or height accepted (also the largest viewport, GL MAX_VIEWPORT_DIMS).
    static constexpr int kMaxDimension = 16384;

    /// RGBA8 colour and a 24-bit depth buffer. Throws FramebufferError unless
    /// 1 <= width, height <= kMaxDimension.
    Framebuffer(int width, int height);
    /// Any configuration; throws FramebufferError for a bad size or bit count.
    explicit Framebuffer(const FramebufferConfig& config);
    /// The same with the colour plane in `external` from the start (nothing of its own is
    /// allocated); the memory's content is the image. Throws as attach_color does.
    Framebuffer(const FramebufferConfig& config, ExternalColor external);
    /// A copy owns its colour plane (a copy of the pixels), whoever owned the original's.
    Framebuffer(const Framebuffer& other);
    Framebuffer& operator=(const Framebuffer& other);
    Framebuffer(Framebuffer&&) noexcept = default;
    Framebuffer& operator=(Framebuffer&&) noexcept = default;
    ~Framebuffer() = default;

    /// Renders into `external` from now on: its content is the image (nothing is copied), and
    /// the memory must outlive the attachment. Throws FramebufferError on a colour-index
    /// buffer, for a null pointer, or when |pitch| is shorter than a row.
    void attach_color(ExternalColor external);
    /// Back to a plane of its own, holding a copy of the attached image.
    void detach_color();
    bool color_attached() const { return color_owned_.empty() && !index_; }

    int width() const { return config_.width; }
    int height() const { return config_.height; }
    const FramebufferConfig& config() const { return config_; }
    const PixelFormatInfo& format_info() const { return *info_; }
    bool has_depth() const { return config_.depth_bits > 0; }
    bool has_stencil() const { return config_.stencil_bits > 0; }
    bool has_accum() const { return config_.accum_bits > 0; }
    /// The largest stored depth value, 2^depth_bits - 1 (0 without a depth buffer).
    std::uint32_t depth_max() const { return depth_max_; }

    /// Clear whole planes (no scissor, no mask).
    void clear_color(Rgba c);
    void clear_depth(double z);
    /// glClear with the scissor box and the masks. Throws FramebufferError when a requested
    /// buffer is missing (depth, stencil and accum requests on a framebuffer without them are
    /// ignored by GL, which clears only the buffers that exist: so are they here).
    void clear(const ClearRequest& request);
    /// glAccum (spec 4.2.4) inside the scissor box. ACCUM and LOAD read the colour buffer, ADD and
    /// MULT change the accumulation buffer only, RETURN writes value * acc through the colour
    /// mask, dithered to the colour buffer's bits when `dither` (DITHER enabled, 4.1.9 applies to
    /// the values RETURN writes). Throws FramebufferError without an accumulation buffer (GL:
    /// INVALID_OPERATION).
    void accum(AccumOp op, float value, std::optional<ViewportRect> scissor, ColorMask mask,
               bool dither = false);
    const AccumBuffer& accum_buffer() const; ///< throws FramebufferError without one

    /// The stored colour as RGBA8: the bytes for RGBA8 and SRGB8_ALPHA8 (encoded values), else
    /// round(clamp(read_color) * 255); for a colour-index buffer the palette entry of the index.
    Rgba8 pixel(int x, int y) const;
    /// The stored colour decoded to float (linear for sRGB; beyond [0,1] for float formats; the
    /// palette entry for colour index).
    Rgba read_color(int x, int y) const;
    /// Stores through the format: unorm formats clamp and round; float formats clamp when
    /// `clamp` is set (fragment colour clamping). Throws FramebufferError on a colour-index buffer.
    void store_color(int x, int y, Rgba c, bool clamp = true);

    // Colour-index buffers (config().index_bits 8 or 12); every call below but index_mode()
    // throws FramebufferError on an RGBA buffer.
    bool index_mode() const { return config_.index_bits > 0; }
    int index_bits() const { return config_.index_bits; }
    std::uint32_t index(int x, int y) const; ///< the stored index
    /// Stores the low index_bits bits of `value` through `write_mask` (glIndexMask).
    void set_index(int x, int y, std::uint32_t value, std::uint32_t write_mask = ~0u);
    /// The colour map used for display (pixel(), to_image()): initially a grey ramp, entry k =
    /// k / (2^n - 1). set_palette throws unless the palette has index_bits bits.
    const Palette& palette() const;
    void set_palette(const Palette& p);
    /// The index plane for the fragment stage (unchecked row access lives in IndexPlane).
    IndexPlane& index_plane();
    std::uint32_t depth(int x, int y) const;   ///< throws without a depth buffer
    std::uint32_t stencil(int x, int y) const; ///< throws without a stencil buffer
    void set_pixel(int x, int y, Rgba8 c);     ///< RGBA8 only
    void set_depth(int x, int y, std::uint32_t d);
    void set_stencil(int x, int y, std::uint32_t s);

    /// Unchecked row access for the rasterizer (row 0 = bottom). color_row exists for RGBA8
    /// only (FramebufferError otherwise); depth_row / stencil_row are null without the plane.
    Rgba8* color_row(int y) {
        if (!rgba8_) wrong_format();
        return reinterpret_cast<Rgba8*>(color_row_bytes(y));
    }
    const Rgba8* color_row(int y) const {
        if (!rgba8_) wrong_format();
        return reinterpret_cast<const Rgba8*>(color_row_bytes(y));
    }
    /// Any RGBA format: the bytes of row y, unchecked (width() * bytes_per_pixel of them).
    std::byte* color_row_bytes(int y) { return color_row0_ + y * color_pitch_; }
    const std::byte* color_row_bytes(int y) const { return color_row0_ + y * color_pitch_; }
    std::uint32_t* depth_row(int y) {
        return depth_.empty() ? nullptr : depth_.data() + static_cast<std::size_t>(y) * stride();
    }
    std::uint8_t* stencil_row(int y) {
        return stencil_.empty() ? nullptr
                                : stencil_.data() + static_cast<std::size_t>(y) * stride();
    }
    /// Any format: the bytes of pixel (x, y), unchecked (bytes_per_pixel of format_info()).
    std::byte* color_bytes(int x, int y) {
        return color_row_bytes(y) + static_cast<std::ptrdiff_t>(x) * info_->bytes_per_pixel;
    }
    const std::byte* color_bytes(int x, int y) const {
        return color_row_bytes(y) + static_cast<std::ptrdiff_t>(x) * info_->bytes_per_pixel;
    }

    /// The colour plane as an 8-bit RGBA image (pixel() per pixel), top row first.
    Image to_image() const;

  private:
    std::size_t stride() const { return static_cast<std::size_t>(config_.width); }
    std::size_t checked(int x, int y) const;
    [[noreturn]] void wrong_format() const;
    void fill_color(const ViewportRect& r, Rgba c, ColorMask mask, bool dither);
    std::size_t row_bytes() const {
        return static_cast<std::size_t>(config_.width) *
               static_cast<std::size_t>(info_->bytes_per_pixel);
    }
    void own_color_copy(const Framebuffer& from);

    FramebufferConfig config_;
    const PixelFormatInfo* info_;
    std::uint32_t depth_max_ = 0;
    bool rgba8_ = false;                 // an RGBA8 colour plane (color_row applies)
    std::vector<std::byte> color_owned_; // the plane's own rows, when not attached
    std::byte* color_row0_ = nullptr;    // row 0 of the colour plane (owned or external)
    std::ptrdiff_t color_pitch_ = 0;     // bytes from row y to row y + 1
    std::vector<std::uint32_t> depth_;
    std::vector<std::uint8_t> stencil_;
    std::optional<AccumBuffer> accum_;
    std::optional<IndexPlane> index_; // colour-index mode only
    std::optional<Palette> palette_;
    [[noreturn]] void not_index() const;
};

/// The colour a unorm channel of `bits` bits stores for v with the ordered dither at (x, y)
/// (dither.hpp), as the float code / (2^bits - 1), for the channels dithers_channel() selects;
/// other channels, sRGB and float formats are returned unchanged.
Rgba dither_for_format(const PixelFormatInfo& info, Rgba c, int x, int y);

/// `r` intersected with the framebuffer [0, width) x [0, height); empty when they do not overlap.
ViewportRect clip_to(const ViewportRect& r, int width, int height);

} // namespace candela
