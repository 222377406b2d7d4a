#pragma once
// The vertex stage's output: structure of arrays, one array of `count` floats per VertexLayout
// slot, and a clip code a vertex. Reused across draws so steady-state drawing allocates nothing.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace candela::pipeline {

class VertexBuffer {
  public:
    void reset(std::size_t count, int slots) {
        count_ = count;
        slots_ = slots;
        const std::size_t need = count * static_cast<std::size_t>(slots);
        if (data_.size() < need) data_.resize(need);
        if (codes_.size() < count) codes_.resize(count);
    }
    std::size_t count() const { return count_; }
    int slots() const { return slots_; }
    float* slot(int s) { return data_.data() + static_cast<std::size_t>(s) * count_; }
    const float* slot(int s) const { return data_.data() + static_cast<std::size_t>(s) * count_; }
    float get(int s, std::size_t i) const { return slot(s)[i]; }
    /// Per vertex, its clip code (clipper.hpp, store_clip_codes): which planes it is outside
    /// of, and whether a slot is not finite. Written by the vertex stage with the slots.
    std::uint32_t* codes() { return codes_.data(); }
    const std::uint32_t* codes() const { return codes_.data(); }

  private:
    std::size_t count_ = 0;
    int slots_ = 0;
    std::vector<float> data_;
    std::vector<std::uint32_t> codes_;
};

} // namespace candela::pipeline
