// The accumulation buffer (include/candela/accum_buffer.hpp), GL 2.1 section 4.2.4.

#include "candela/accum_buffer.hpp"

#include "framebuffer/accum_kernel.hpp"

#include <algorithm>

#include <cmath>
#include <stdexcept>
#include <string>

namespace candela {

namespace {

using Cell = std::array<std::int16_t, 4>;

Rgba decode_cell(const Cell& c) {
    return {AccumBuffer::decode(c[0]), AccumBuffer::decode(c[1]), AccumBuffer::decode(c[2]),
            AccumBuffer::decode(c[3])};
}

Cell encode_cell(Rgba v) {
    return {AccumBuffer::encode(v.r), AccumBuffer::encode(v.g), AccumBuffer::encode(v.b),
            AccumBuffer::encode(v.a)};
}

std::string rect_text(PixelRect r) {
    return "(" + std::to_string(r.x) + ", " + std::to_string(r.y) + ") " + std::to_string(r.width) +
           "x" + std::to_string(r.height);
}

} // namespace

AccumBuffer::AccumBuffer(int width, int height) : width_(width), height_(height) {
    if (width < 0 || height < 0)
        throw std::invalid_argument("AccumBuffer: negative size " + std::to_string(width) + "x" +
                                    std::to_string(height));
    values_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), Cell{});
}

std::int16_t AccumBuffer::encode(float v) {
    if (!(v == v)) return 0; // NaN
    // round(clamp(v, -1, 1) * 32767), ties up: the product and the + 0.5 are exact in double,
    // and floor is the truncation stepped down for negative non-integers (no libm calls).
    const double c = static_cast<double>(v < -1.0f ? -1.0f : v > 1.0f ? 1.0f : v) * kOne + 0.5;
    auto t = static_cast<std::int32_t>(c);
    if (static_cast<double>(t) > c) --t;
    return static_cast<std::int16_t>(t);
}

std::size_t AccumBuffer::index(int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_)
        throw std::out_of_range("AccumBuffer: pixel (" + std::to_string(x) + ", " +
                                std::to_string(y) + ") outside " + std::to_string(width_) + "x" +
                                std::to_string(height_));
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
}

void AccumBuffer::check_rect(PixelRect r, const char* what) const {
    if (r.width < 0 || r.height < 0 || r.x < 0 || r.y < 0 || r.x > width_ - r.width ||
        r.y > height_ - r.height)
        throw std::out_of_range(std::string("AccumBuffer::") + what + ": rectangle " +
                                rect_text(r) + " is not inside " + std::to_string(width_) + "x" +
                                std::to_string(height_));
}

void AccumBuffer::clear(Rgba color, PixelRect rect) {
    check_rect(rect, "clear");
    if (rect.width == 0 || rect.height == 0) return;
    const Cell cell = encode_cell(color);
    for (int y = rect.y; y < rect.y + rect.height; ++y) {
        Cell* row = values_.data() + index(rect.x, y);
        std::fill(row, row + rect.width, cell);
    }
}

namespace {
void check_colors(std::span<const Rgba> colors, PixelRect r, const char* what) {
    const std::size_t need = static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height);
    if (colors.size() != need)
        throw std::invalid_argument(std::string("AccumBuffer::") + what + ": " +
                                    std::to_string(colors.size()) + " colours for a rectangle of " +
                                    std::to_string(need) + " pixels");
}
} // namespace

// ACCUM and LOAD from float colours (any colour buffer): the reference the 8-bit runs repeat.
void AccumBuffer::accum(float value, std::span<const Rgba> colors, PixelRect rect) {
    check_rect(rect, "accum");
    check_colors(colors, rect, "accum");
    if (rect.width == 0) return;
    std::size_t k = 0;
    for (int y = rect.y; y < rect.y + rect.height; ++y) {
        Cell* row = values_.data() + index(rect.x, y);
        for (int x = 0; x < rect.width; ++x, ++k) {
            const Rgba a = decode_cell(row[x]), c = colors[k];
            row[x] = encode_cell(
                {a.r + value * c.r, a.g + value * c.g, a.b + value * c.b, a.a + value * c.a});
        }
    }
}

void AccumBuffer::load(float value, std::span<const Rgba> colors, PixelRect rect) {
    check_rect(rect, "load");
    check_colors(colors, rect, "load");
    if (rect.width == 0) return;
    std::size_t k = 0;
    for (int y = rect.y; y < rect.y + rect.height; ++y) {
        Cell* row = values_.data() + index(rect.x, y);
        for (int x = 0; x < rect.width; ++x, ++k) {
            const Rgba c = colors[k];
            row[x] = encode_cell({value * c.r, value * c.g, value * c.b, value * c.a});
        }
    }
}

void AccumBuffer::accum_unorm8(AccumOp op, float value, PixelRect rect, const std::uint8_t* colors,
                               std::ptrdiff_t row_pitch) {
    if (op != AccumOp::Accum && op != AccumOp::Load)
        throw std::invalid_argument("AccumBuffer::accum_unorm8: the op is ACCUM or LOAD");
    check_rect(rect, "accum_unorm8");
    if (rect.width == 0) return;
    const auto channels = static_cast<std::size_t>(rect.width) * 4;
    for (int y = 0; y < rect.height; ++y)
        accum_kernel::accumulate_unorm8(row_cells(rect.x, rect.y + y), colors + y * row_pitch,
                                        channels, value, op == AccumOp::Load);
}

// ADD and MULT: encode(decode(c) + value) and encode(decode(c) * value), channel by channel.
void AccumBuffer::add(float value, PixelRect rect) {
    check_rect(rect, "add");
    for (int y = rect.y; y < rect.y + rect.height && rect.width > 0; ++y)
        accum_kernel::add_or_mult(row_cells(rect.x, y), static_cast<std::size_t>(rect.width) * 4,
                                  value, false);
}

void AccumBuffer::mult(float value, PixelRect rect) {
    check_rect(rect, "mult");
    for (int y = rect.y; y < rect.y + rect.height && rect.width > 0; ++y)
        accum_kernel::add_or_mult(row_cells(rect.x, y), static_cast<std::size_t>(rect.width) * 4,
                                  value, true);
}

void AccumBuffer::return_unorm8(float value, PixelRect rect, std::uint8_t* out,
                                std::ptrdiff_t row_pitch) const {
    check_rect(rect, "return_unorm8");
    for (int y = 0; y < rect.height && rect.width > 0; ++y)
        accum_kernel::return_unorm8(row_cells(rect.x, rect.y + y), out + y * row_pitch,
                                    static_cast<std::size_t>(rect.width) * 4, value);
}

std::vector<Rgba> AccumBuffer::return_colors(float value, PixelRect rect) const {
    check_rect(rect, "return_colors");
    std::vector<Rgba> out;
    out.reserve(static_cast<std::size_t>(rect.width) * static_cast<std::size_t>(rect.height));
    for (int y = rect.y; y < rect.y + rect.height; ++y) {
        const Cell* row = values_.data() +
                          static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                          static_cast<std::size_t>(rect.x);
        for (int x = 0; x < rect.width; ++x) {
            const Rgba a = decode_cell(row[x]);
            out.push_back(clamp01(Rgba{value * a.r, value * a.g, value * a.b, value * a.a}));
        }
    }
    return out;
}

void AccumBuffer::apply(AccumOp op, float value, std::span<const Rgba> colors, PixelRect rect) {
    switch (op) {
    case AccumOp::Accum:
        return accum(value, colors, rect);
    case AccumOp::Load:
        return load(value, colors, rect);
    case AccumOp::Add:
        return add(value, rect);
    case AccumOp::Mult:
        return mult(value, rect);
    case AccumOp::Return:
        throw std::invalid_argument(
            "AccumBuffer::apply: RETURN writes the colour buffers; use return_colors");
    }
    throw std::invalid_argument("AccumBuffer::apply: unknown AccumOp");
}

Rgba AccumBuffer::value_at(int x, int y) const {
    return decode_cell(values_[index(x, y)]);
}

std::array<std::int16_t, 4> AccumBuffer::raw_at(int x, int y) const {
    return values_[index(x, y)];
}

} // namespace candela
