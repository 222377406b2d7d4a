#include "candela/framebuffer.hpp"

#include "candela/dither.hpp"

#include <algorithm>
#include <cstring>
#include <string>

namespace candela {

namespace {

void check_config(const FramebufferConfig& c) {
    if (c.width < 1 || c.height < 1 || c.width > Framebuffer::kMaxDimension ||
        c.height > Framebuffer::kMaxDimension)
        throw FramebufferError("Framebuffer: size " + std::to_string(c.width) + "x" +
                               std::to_string(c.height) + " is outside 1.." +
                               std::to_string(Framebuffer::kMaxDimension));
    if (c.depth_bits != 0 && c.depth_bits != 16 && c.depth_bits != 24 && c.depth_bits != 32)
        throw FramebufferError("Framebuffer: depth_bits " + std::to_string(c.depth_bits) +
                               " is not 0, 16, 24 or 32 (float)");
    if (c.index_bits != 0 && c.index_bits != 8 && c.index_bits != 12)
        throw FramebufferError("Framebuffer: index_bits " + std::to_string(c.index_bits) +
                               " is not 0 (RGBA), 8 or 12");
    if (c.index_bits != 0 && c.accum_bits != 0)
        throw FramebufferError("Framebuffer: a colour-index buffer has no accumulation buffer "
                               "(accumulation is RGBA only, spec 4.2.4)");
    if (c.stencil_bits != 0 && c.stencil_bits != 8)
        throw FramebufferError("Framebuffer: stencil_bits " + std::to_string(c.stencil_bits) +
                               " is not 0 or 8");
    if (c.accum_bits != 0 && c.accum_bits != 16)
        throw FramebufferError("Framebuffer: accum_bits " + std::to_string(c.accum_bits) +
                               " is not 0 or 16");
}

} // namespace

ViewportRect clip_to(const ViewportRect& r, int width, int height) {
    const long long x0 = std::max<long long>(r.x, 0), y0 = std::max<long long>(r.y, 0);
    const long long x1 = std::min<long long>(static_cast<long long>(r.x) + r.width, width);
    const long long y1 = std::min<long long>(static_cast<long long>(r.y) + r.height, height);
    if (x1 <= x0 || y1 <= y0) return {0, 0, 0, 0};
    return {static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(x1 - x0),
            static_cast<int>(y1 - y0)};
}

Rgba dither_for_format(const PixelFormatInfo& info, Rgba c, int x, int y) {
    if (info.type != ChannelType::Unorm || info.srgb) return c;
    const float t = dither_threshold(true, x, y);
    float v[4] = {c.r, c.g, c.b, c.a};
    for (int i = 0; i < 4; ++i) {
        const int bits = info.channels[static_cast<std::size_t>(i)].bits;
        if (!dithers_channel(bits)) continue;
        const std::uint32_t code = quantize_unorm(v[i], bits, t);
        v[i] = static_cast<float>(code) / static_cast<float>((1u << bits) - 1u);
    }
    return {v[0], v[1], v[2], v[3]};
}

Framebuffer::Framebuffer(int width, int height) : Framebuffer(FramebufferConfig{width, height}) {}

Framebuffer::Framebuffer(const FramebufferConfig& config) : Framebuffer(config, ExternalColor{}) {}

Framebuffer::Framebuffer(const FramebufferConfig& config, ExternalColor external)
    : config_(config), info_(&pixel_format_info(config.color)) {
    check_config(config);
    const std::size_t n =
        static_cast<std::size_t>(config.width) * static_cast<std::size_t>(config.height);
    if (config.index_bits > 0) {
        if (external.row0)
            throw FramebufferError("Framebuffer: a colour-index buffer keeps its own indices "
                                   "(no external colour memory)");
        index_.emplace(config.width, config.height, config.index_bits);
        palette_ = Palette::grayscale(config.index_bits);
    } else {
        rgba8_ = config.color == PixelFormat::Rgba8;
        if (external.row0) {
            attach_color(external);
        } else {
            color_owned_.assign(n * static_cast<std::size_t>(info_->bytes_per_pixel), std::byte{0});
            color_row0_ = color_owned_.data();
            color_pitch_ = static_cast<std::ptrdiff_t>(row_bytes());
            if (!rgba8_) clear_color({0, 0, 0, 0}); // the packed encoding of zero (alpha 1)
        }
    }
    if (config.depth_bits > 0) {
        depth_max_ = config.depth_bits == 32 ? kDepth32FMax : (1u << config.depth_bits) - 1u;
        depth_.assign(n, depth_max_); // GL's initial depth clear value is 1.0
    }
    if (config.stencil_bits > 0) stencil_.assign(n, 0);
    if (config.accum_bits > 0) accum_.emplace(config.width, config.height);
}

Framebuffer::Framebuffer(const Framebuffer& other)
    : config_(other.config_), info_(other.info_), depth_max_(other.depth_max_),
      rgba8_(other.rgba8_), depth_(other.depth_), stencil_(other.stencil_), accum_(other.accum_),
      index_(other.index_), palette_(other.palette_) {
    own_color_copy(other);
}

Framebuffer& Framebuffer::operator=(const Framebuffer& other) {
    if (this != &other) *this = Framebuffer(other);
    return *this;
}

void Framebuffer::own_color_copy(const Framebuffer& from) {
    if (from.index_) {
        color_owned_.clear();
        color_row0_ = nullptr, color_pitch_ = 0;
        return;
    }
    std::vector<std::byte> rows(row_bytes() * static_cast<std::size_t>(height()));
    for (int y = 0; y < height(); ++y)
        std::memcpy(rows.data() + static_cast<std::size_t>(y) * row_bytes(),
                    from.color_row_bytes(y), row_bytes());
    color_owned_ = std::move(rows);
    color_row0_ = color_owned_.data();
    color_pitch_ = static_cast<std::ptrdiff_t>(row_bytes());
}

void Framebuffer::attach_color(ExternalColor external) {
    if (index_) not_index();
    if (!external.row0)
        throw FramebufferError("Framebuffer::attach_color: no memory (null row pointer)");
    const auto row = static_cast<std::ptrdiff_t>(row_bytes());
    if (external.pitch < row && external.pitch > -row)
        throw FramebufferError("Framebuffer::attach_color: rows of " +
                               std::to_string(external.pitch) + " bytes cannot hold " +
                               std::to_string(row) + "-byte rows");
    color_row0_ = external.row0;
    color_pitch_ = external.pitch;
    color_owned_ = {};
}

void Framebuffer::detach_color() {
    if (index_ || !color_attached()) return;
    own_color_copy(*this);
}

void Framebuffer::not_index() const {
    throw FramebufferError("Framebuffer: colour-index access on an RGBA colour buffer");
}

std::uint32_t Framebuffer::index(int x, int y) const {
    if (!index_) not_index();
    checked(x, y);
    return index_->load(x, y);
}

void Framebuffer::set_index(int x, int y, std::uint32_t value, std::uint32_t write_mask) {
    if (!index_) not_index();
    checked(x, y);
    index_->write(x, y, value, write_mask);
}

const Palette& Framebuffer::palette() const {
    if (!palette_) not_index();
    return *palette_;
}

void Framebuffer::set_palette(const Palette& p) {
    if (!palette_) not_index();
    if (p.bits() != config_.index_bits)
        throw FramebufferError("Framebuffer::set_palette: a " + std::to_string(p.bits()) +
                               "-bit palette for a " + std::to_string(config_.index_bits) +
                               "-bit colour-index buffer");
    palette_ = p;
}

IndexPlane& Framebuffer::index_plane() {
    if (!index_) not_index();
    return *index_;
}

void Framebuffer::wrong_format() const {
    throw FramebufferError(std::string("Framebuffer: direct RGBA8 rows need an RGBA8 colour "
                                       "buffer, this one is ") +
                           std::string(info_->name));
}

std::size_t Framebuffer::checked(int x, int y) const {
    if (x < 0 || y < 0 || x >= width() || y >= height())
        throw FramebufferError("Framebuffer: pixel (" + std::to_string(x) + ", " +
                               std::to_string(y) + ") is outside " + std::to_string(width()) + "x" +
                               std::to_string(height()));
    return static_cast<std::size_t>(y) * stride() + static_cast<std::size_t>(x);
}

Rgba Framebuffer::read_color(int x, int y) const {
    checked(x, y);
    if (rgba8_) {
        const Rgba8 p = color_row(y)[x];
        return {p.r / 255.0f, p.g / 255.0f, p.b / 255.0f, p.a / 255.0f};
    }
    if (index_) return palette_->at(index_->load(x, y));
    const auto bpp = static_cast<std::size_t>(info_->bytes_per_pixel);
    return unpack(config_.color, std::span<const std::byte>(color_bytes(x, y), bpp));
}

void Framebuffer::store_color(int x, int y, Rgba c, bool clamp) {
    checked(x, y);
    if (index_)
        throw FramebufferError("Framebuffer::store_color: the colour buffer holds colour indices");
    if (rgba8_) {
        color_row(y)[x] = to_rgba8(c);
        return;
    }
    const auto bpp = static_cast<std::size_t>(info_->bytes_per_pixel);
    pack(config_.color, c, std::span<std::byte>(color_bytes(x, y), bpp), PackOptions{clamp});
}

Rgba8 Framebuffer::pixel(int x, int y) const {
    checked(x, y);
    if (rgba8_) return color_row(y)[x];
    if (index_) return to_rgba8(palette_->at(index_->load(x, y)));
    if (info_->srgb) { // the encoded bytes, as a display shows them
        const std::byte* p = color_bytes(x, y);
        return {static_cast<std::uint8_t>(p[0]), static_cast<std::uint8_t>(p[1]),
                static_cast<std::uint8_t>(p[2]), static_cast<std::uint8_t>(p[3])};
    }
    return to_rgba8(read_color(x, y));
}

void Framebuffer::set_pixel(int x, int y, Rgba8 c) {
    checked(x, y);
    if (!rgba8_) wrong_format();
    color_row(y)[x] = c;
}

std::uint32_t Framebuffer::depth(int x, int y) const {
    const std::size_t i = checked(x, y);
    if (depth_.empty()) throw FramebufferError("Framebuffer: no depth buffer");
    return depth_[i];
}

void Framebuffer::set_depth(int x, int y, std::uint32_t d) {
    const std::size_t i = checked(x, y);
    if (depth_.empty()) throw FramebufferError("Framebuffer: no depth buffer");
    depth_[i] = std::min(d, depth_max_);
}

std::uint32_t Framebuffer::stencil(int x, int y) const {
    const std::size_t i = checked(x, y);
    if (stencil_.empty()) throw FramebufferError("Framebuffer: no stencil buffer");
    return stencil_[i];
}

void Framebuffer::set_stencil(int x, int y, std::uint32_t s) {
    const std::size_t i = checked(x, y);
    if (stencil_.empty()) throw FramebufferError("Framebuffer: no stencil buffer");
    stencil_[i] = static_cast<std::uint8_t>(s & 0xFFu);
}

const AccumBuffer& Framebuffer::accum_buffer() const {
    if (!accum_) throw FramebufferError("Framebuffer: no accumulation buffer");
    return *accum_;
}

void Framebuffer::fill_color(const ViewportRect& r, Rgba c, ColorMask mask, bool dither) {
    if (mask.none() || r.width <= 0) return;
    if (!mask.all()) {
        for (int y = r.y; y < r.y + r.height; ++y)
            for (int x = r.x; x < r.x + r.width; ++x) {
                const Rgba v = dither ? dither_for_format(*info_, c, x, y) : c;
                store_color(x, y, apply_color_mask(mask, v, read_color(x, y)));
            }
        return;
    }
    // The dithered clear colour depends only on (x mod 4, y mod 4): pack the 16 pixels once,
    // spread them over 4 rows of the rectangle's width, and copy those rows.
    const auto bpp = static_cast<std::size_t>(info_->bytes_per_pixel);
    const int phases = dither ? 4 : 1;
    std::vector<std::byte> pattern(static_cast<std::size_t>(phases * 4) * bpp);
    for (int j = 0; j < phases; ++j)
        for (int i = 0; i < 4; ++i) {
            const Rgba v = dither ? dither_for_format(*info_, c, i, j) : c;
            const std::span<std::byte> out(
                pattern.data() + static_cast<std::size_t>(j * 4 + i) * bpp, bpp);
            if (rgba8_) {
                const Rgba8 p = to_rgba8(v);
                const std::uint8_t b[4] = {p.r, p.g, p.b, p.a};
                std::memcpy(out.data(), b, 4);
            } else {
                pack(config_.color, v, out);
            }
        }
    const std::size_t span = static_cast<std::size_t>(r.width) * bpp;
    std::vector<std::byte> rows(static_cast<std::size_t>(phases) * span);
    for (int j = 0; j < phases; ++j)
        for (int x = 0; x < r.width; ++x)
            std::memcpy(rows.data() + static_cast<std::size_t>(j) * span +
                            static_cast<std::size_t>(x) * bpp,
                        pattern.data() + static_cast<std::size_t>(j * 4 + ((r.x + x) & 3)) * bpp,
                        bpp);
    for (int y = r.y; y < r.y + r.height; ++y)
        std::memcpy(color_bytes(r.x, y), rows.data() + static_cast<std::size_t>(y % phases) * span,
                    span);
}

void Framebuffer::clear_color(Rgba c) {
    if (index_)
        throw FramebufferError("Framebuffer::clear_color: the colour buffer holds colour indices "
                               "(clear it with ClearRequest::index_value)");
    fill_color(ViewportRect{0, 0, width(), height()}, c, ColorMask{}, false);
}

void Framebuffer::clear_depth(double z) {
    std::fill(depth_.begin(), depth_.end(), depth_to_fixed(z, depth_max_));
}

void Framebuffer::clear(const ClearRequest& q) {
    const ViewportRect r =
        clip_to(q.scissor.value_or(ViewportRect{0, 0, width(), height()}), width(), height());
    if (r.width <= 0) return;
    const bool whole = r.x == 0 && r.y == 0 && r.width == width() && r.height == height();
    if (q.color && index_) {
        const std::uint32_t v = index_to_bits(q.index_value, config_.index_bits);
        if (whole) {
            index_->clear(v, q.index_mask);
        } else {
            for (int y = r.y; y < r.y + r.height; ++y)
                for (int x = r.x; x < r.x + r.width; ++x) index_->write(x, y, v, q.index_mask);
        }
    } else if (q.color) {
        if (whole && q.color_mask.all() && !q.dither)
            clear_color(q.color_value);
        else
            fill_color(r, q.color_value, q.color_mask, q.dither);
    }
    if (q.depth && has_depth() && q.depth_mask) {
        const std::uint32_t d = depth_to_fixed(q.depth_value, depth_max_);
        for (int y = r.y; y < r.y + r.height; ++y) std::fill_n(depth_row(y) + r.x, r.width, d);
    }
    if (q.stencil && has_stencil()) {
        const std::uint32_t m = q.stencil_mask & 0xFFu;
        const auto v = static_cast<std::uint32_t>(q.stencil_value) & 0xFFu; // low s bits (4.2.3)
        for (int y = r.y; y < r.y + r.height; ++y) {
            std::uint8_t* row = stencil_row(y);
            for (int x = r.x; x < r.x + r.width; ++x)
                row[x] = static_cast<std::uint8_t>((v & m) | (row[x] & ~m));
        }
    }
    if (q.accum && accum_) accum_->clear(q.accum_value, PixelRect{r.x, r.y, r.width, r.height});
}

void Framebuffer::accum(AccumOp op, float value, std::optional<ViewportRect> scissor,
                        ColorMask mask, bool dither) {
    if (!accum_) throw FramebufferError("Framebuffer::accum: no accumulation buffer");
    const ViewportRect r =
        clip_to(scissor.value_or(ViewportRect{0, 0, width(), height()}), width(), height());
    if (r.width <= 0) return;
    const PixelRect pr{r.x, r.y, r.width, r.height};
    switch (op) {
    case AccumOp::Accum:
    case AccumOp::Load: {
        if (rgba8_) { // read_color's k / 255, straight from the rows in SIMD
            accum_->accum_unorm8(op, value, pr,
                                 reinterpret_cast<const std::uint8_t*>(color_row(r.y) + r.x),
                                 color_pitch_);
            return;
        }
        std::vector<Rgba> colors;
        colors.reserve(static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height));
        for (int y = r.y; y < r.y + r.height; ++y)
            for (int x = r.x; x < r.x + r.width; ++x) colors.push_back(clamp01(read_color(x, y)));
        accum_->apply(op, value, colors, pr);
        return;
    }
    case AccumOp::Add:
    case AccumOp::Mult:
        accum_->apply(op, value, {}, pr);
        return;
    case AccumOp::Return: {
        if (mask.none()) return;
        // 8-bit channels are not dithered (dithers_channel): store_color's rounding, in SIMD.
        if (rgba8_ && mask.all() && !dithers_channel(8)) {
            accum_->return_unorm8(value, pr, reinterpret_cast<std::uint8_t*>(color_row(r.y) + r.x),
                                  color_pitch_);
            return;
        }
        const std::vector<Rgba> out = accum_->return_colors(value, pr);
        std::size_t i = 0;
        for (int y = r.y; y < r.y + r.height; ++y)
            for (int x = r.x; x < r.x + r.width; ++x, ++i) {
                const Rgba c = dither ? dither_for_format(*info_, out[i], x, y) : out[i];
                const Rgba v = mask.all() ? c : apply_color_mask(mask, c, read_color(x, y));
                store_color(x, y, v);
            }
        return;
    }
    }
    throw FramebufferError("Framebuffer::accum: unknown operation");
}

Image Framebuffer::to_image() const {
    Image img(width(), height(), 4, 8);
    for (int y = 0; y < height(); ++y)
        for (int x = 0; x < width(); ++x) {
            const Rgba8 p = pixel(x, height() - 1 - y);
            img.at(x, y, 0) = p.r;
            img.at(x, y, 1) = p.g;
            img.at(x, y, 2) = p.b;
            img.at(x, y, 3) = p.a;
        }
    return img;
}

} // namespace candela
