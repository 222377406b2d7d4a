#pragma once
// Feedback and selection support (GL spec 5.2, 5.3): a draw run through transform, lighting,
// clipping and culling whose surviving primitives are handed back in window coordinates instead
// of being rasterized. The GL layer turns them into feedback tokens or selection hits.

#include "candela/color.hpp"
#include "candela/math.hpp"

#include <cstdint>
#include <vector>

namespace candela {

/// One vertex of a primitive that survived clipping and culling.
struct FeedbackVertex {
    Vec4 window;     // x, y, z window coordinates (z after the depth range); w = clip w
    Rgba color;      // the lit (or clamped current) primary colour of the primitive's face
    float index = 0; // colour index of that face
    Vec4 tex_coord;  // unit 0 coordinates after texgen and the texture matrix
};

enum class FeedbackKind : std::uint8_t {
    Point,
    Line,      // a segment continuing a strip (the stipple counter was not reset)
    LineReset, // a segment whose stipple counter was reset: strip starts, every GL_LINES segment
    Polygon,   // a clipped polygon (the assembly's triangles: quads and polygons split)
};

struct FeedbackPrimitive {
    FeedbackKind kind;
    std::uint32_t first; // into FeedbackOutput::vertices
    std::uint32_t count; // 1 point, 2 line, >= 3 polygon
};

struct FeedbackOutput {
    std::vector<FeedbackPrimitive> primitives;
    std::vector<FeedbackVertex> vertices;
    void clear() {
        primitives.clear();
        vertices.clear();
    }
};

} // namespace candela
