#pragma once
// Screen tiles and the primitives binned into them. The framebuffer is cut into kTileSize squares;
// each set-up primitive is appended, in submission order, to the bin of every tile its box
// touches. One worker draws one tile's bin from start to end, so primitives never race and the
// result does not depend on how many workers there are.

#include "fragment.hpp"
#include "setup.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace candela::pipeline {

inline constexpr int kTileSize = 64;

/// Tiles keep their worker from draw to draw: vertical strips of whole tile columns
/// (renderer.cpp), so a tile's pixels stay in one core's caches.
inline int tile_owner(int tile_x, int tiles_x, int workers) {
    return static_cast<int>(static_cast<long long>(tile_x) * workers / tiles_x);
}

enum class PrimitiveKind : std::uint32_t { Triangle = 0, Line = 1, Point = 2 };

struct PrimitiveBatch {
    std::vector<TriangleSetup> triangles;
    std::vector<LineSetup> lines;
    std::vector<PointSetup> points;
    std::size_t size() const { return triangles.size() + lines.size() + points.size(); }
    void clear() {
        triangles.clear();
        lines.clear();
        points.clear();
    }
};

class TileBins {
  public:
    void reset(int width, int height) {
        const int tx = (width + kTileSize - 1) / kTileSize;
        const int ty = (height + kTileSize - 1) / kTileSize;
        if (tx != tiles_x_ || ty != tiles_y_) { // another grid: every bin starts empty
            tiles_x_ = tx, tiles_y_ = ty;
            bins_.resize(static_cast<std::size_t>(tiles_x_ * tiles_y_));
            for (auto& b : bins_) b.clear();
            touched_.clear();
        }
        clear();
    }
    /// Empties the bins that hold something: a draw's cost does not grow with the tile count.
    void clear() {
        for (const std::uint32_t t : touched_) bins_[t].clear();
        touched_.clear();
        box_area_ = 0;
    }
    /// The tiles whose bins are not empty, in the order they first received a primitive.
    std::span<const std::uint32_t> touched() const { return touched_; }
    /// The summed bounding-box area of the primitives binned since clear(): an upper bound of
    /// the pixels they cover, which tells whether the work is worth other threads.
    std::uint64_t box_area() const { return box_area_; }
    void add(PrimitiveKind kind, std::size_t index, const PixelRect& box) {
        box_area_ += static_cast<std::uint64_t>(box.x1 - box.x0) *
                     static_cast<std::uint64_t>(box.y1 - box.y0);
        const std::uint32_t entry =
            static_cast<std::uint32_t>(kind) << 30 | static_cast<std::uint32_t>(index);
        for (int ty = box.y0 / kTileSize; ty <= (box.y1 - 1) / kTileSize; ++ty)
            for (int tx = box.x0 / kTileSize; tx <= (box.x1 - 1) / kTileSize; ++tx) {
                const auto t = static_cast<std::uint32_t>(ty * tiles_x_ + tx);
                std::vector<std::uint32_t>& b = bins_[t];
                if (b.empty()) touched_.push_back(t);
                b.push_back(entry);
            }
    }
    int tiles_x() const { return tiles_x_; }
    int tiles_y() const { return tiles_y_; }
    const std::vector<std::uint32_t>& bin(std::size_t tile) const { return bins_[tile]; }
    std::size_t tile_count() const { return bins_.size(); }
    PixelRect rect(std::size_t tile) const {
        const int tx = static_cast<int>(tile) % tiles_x_, ty = static_cast<int>(tile) / tiles_x_;
        return {tx * kTileSize, ty * kTileSize, (tx + 1) * kTileSize, (ty + 1) * kTileSize};
    }

  private:
    int tiles_x_ = 0, tiles_y_ = 0;
    std::vector<std::vector<std::uint32_t>> bins_;
    std::vector<std::uint32_t> touched_;
    std::uint64_t box_area_ = 0;
};

} // namespace candela::pipeline
