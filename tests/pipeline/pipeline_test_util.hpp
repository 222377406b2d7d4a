#pragma once
// Shared helpers for the pipeline tests: window-aligned projections, small vertex streams, and
// PNG output for looking at a result.

#include "candela/framebuffer.hpp"
#include "candela/pipeline.hpp"

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace candela::test {

/// glOrtho(l, r, b, t, n, f).
inline Mat4 ortho(float l, float r, float b, float t, float n, float f) {
    Mat4 m;
    m(0, 0) = 2 / (r - l);
    m(1, 1) = 2 / (t - b);
    m(2, 2) = -2 / (f - n);
    m(0, 3) = -(r + l) / (r - l);
    m(1, 3) = -(t + b) / (t - b);
    m(2, 3) = -(f + n) / (f - n);
    return m;
}

/// glFrustum(l, r, b, t, n, f).
inline Mat4 frustum(float l, float r, float b, float t, float n, float f) {
    Mat4 m;
    m(0, 0) = 2 * n / (r - l);
    m(1, 1) = 2 * n / (t - b);
    m(0, 2) = (r + l) / (r - l);
    m(1, 2) = (t + b) / (t - b);
    m(2, 2) = -(f + n) / (f - n);
    m(3, 2) = -1;
    m(2, 3) = -2 * f * n / (f - n);
    m(3, 3) = 0;
    return m;
}

inline Mat4 translate(float x, float y, float z) {
    Mat4 m;
    m(0, 3) = x;
    m(1, 3) = y;
    m(2, 3) = z;
    return m;
}

/// A state whose object x, y are window pixel coordinates: glOrtho(0, w, 0, h, -1, 1), so object
/// z in [-1, 1] maps to window depth (1 - z) / 2. Dithering is off (GL's initial state has it
/// on): these tests compare exact round-to-nearest values; the dither tests turn it back on.
inline RenderState window_state(int w, int h) {
    RenderState s;
    s.fragment.dither = false;
    s.transform.projection = ortho(0, static_cast<float>(w), 0, static_cast<float>(h), -1, 1);
    return s;
}

/// Vertex arrays owned by the test, turned into a VertexStream.
struct Mesh {
    std::vector<float> pos;   // xyzw per vertex
    std::vector<float> color; // rgba per vertex (optional)
    std::vector<float> normal;
    std::vector<std::uint32_t> indices;

    // push_back, not insert of an initializer list: GCC 12 reports a false stringop-overflow
    // for the latter once the caller is inlined.
    void vertex(float x, float y, float z = 0, float w = 1) {
        for (const float v : {x * w, y * w, z * w, w}) pos.push_back(v);
    }
    void vertex(float x, float y, float z, Rgba c) {
        vertex(x, y, z);
        color.insert(color.end(), {c.r, c.g, c.b, c.a});
    }
    VertexStream stream() const {
        VertexStream s;
        s.vertex_count = pos.size() / 4;
        s.position = AttributeArray::array(pos.data(), 4);
        if (!color.empty()) s.color = AttributeArray::array(color.data(), 4);
        if (!normal.empty()) s.normal = AttributeArray::array(normal.data(), 3);
        if (!indices.empty()) s.indices = indices;
        return s;
    }
};

inline std::filesystem::path output_dir() {
    std::filesystem::path p = std::filesystem::path(CANDELA_BINARY_DIR) / "test-output";
    std::filesystem::create_directories(p);
    return p;
}

inline void save(const Framebuffer& fb, const std::string& name) {
    write_png(output_dir() / (name + ".png"), fb.to_image());
}

/// Number of pixels whose colour differs from `background`.
inline int count_not(const Framebuffer& fb, Rgba8 background) {
    int n = 0;
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x) n += fb.pixel(x, y) == background ? 0 : 1;
    return n;
}

} // namespace candela::test
