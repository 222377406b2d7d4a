// The rasterization controls' building blocks against hand-computed values: antialiasing
// coverage (disc and segment areas), the line stipple bit rule and the window-aligned polygon
// stipple mask, and the Renderer's polygon offset and stipple on small images.
#include "pipeline/raster.hpp"
#include "pipeline_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace candela {
namespace {

using namespace pipeline;
using namespace test;

TEST(Coverage, DiscAreaInsideAPixel) {
    const double pi = std::acos(-1.0);
    // Radius 1 around the pixel's lower-left corner: a quarter of the disc, pi/4 of the pixel.
    EXPECT_NEAR(disc_coverage(0, 0, 0.0, 0.0, 1.0), pi / 4, 0.012);
    // A disc of radius 0.25 in the middle: its area pi/16.
    EXPECT_NEAR(disc_coverage(3, 5, 3.5, 5.5, 0.25), pi / 16, 0.012);
    EXPECT_EQ(disc_coverage(3, 5, 3.5, 5.5, 0.75), 1.0f); // covers every sample
    EXPECT_EQ(disc_coverage(4, 5, 3.5, 5.5, 0.45), 0.0f); // the neighbour
}

TEST(Coverage, SegmentAreaIsExactForAxisAlignedEdges) {
    // Horizontal line y = 3.25, half width 0.5: y in [2.75, 3.75].
    EXPECT_FLOAT_EQ(segment_coverage(4, 2, 1, 3.25, 7, 3.25, 0.5), 0.25f);
    EXPECT_FLOAT_EQ(segment_coverage(4, 3, 1, 3.25, 7, 3.25, 0.5), 0.75f);
    EXPECT_FLOAT_EQ(segment_coverage(4, 4, 1, 3.25, 7, 3.25, 0.5), 0.0f);
    // No caps: the rectangle ends at x = 1 and x = 6.5.
    EXPECT_FLOAT_EQ(segment_coverage(0, 3, 1, 3.25, 6.5, 3.25, 0.5), 0.0f);
    EXPECT_FLOAT_EQ(segment_coverage(6, 3, 1, 3.25, 6.5, 3.25, 0.5), 0.75f * 0.5f);
    // Vertical, width 3: x in [0.5, 3.5] covers half of pixel 0 and all of pixel 2.
    EXPECT_FLOAT_EQ(segment_coverage(0, 4, 2, 0, 2, 9, 1.5), 0.5f);
    EXPECT_FLOAT_EQ(segment_coverage(2, 4, 2, 0, 2, 9, 1.5), 1.0f);
}

TEST(Coverage, DiagonalStripThroughAPixelCentre) {
    // The 45-degree line through (0,0)-(8,8), half width sqrt(2)/4: the band |x - y| <= 1/2
    // covers 3/4 of pixel (3,3) (two corner triangles of area 1/8 each lie outside).
    const double hw = std::sqrt(2.0) / 4;
    EXPECT_NEAR(segment_coverage(3, 3, 0, 0, 8, 8, hw), 0.75, 1e-6);
    // Pixel (4,3): the band covers the triangle of area 1/8 near its upper-left corner.
    EXPECT_NEAR(segment_coverage(4, 3, 0, 0, 8, 8, hw), 0.125, 1e-6);
    // A sloped line's exact area: y = x / 4 + 1 through pixel (2, 1), half width 0.2. Its band
    // stays inside the pixel's rows, with vertical thickness 0.4 * sqrt(1 + 1/16): the area.
    EXPECT_NEAR(segment_coverage(2, 1, 0, 1, 8, 3, 0.2), 0.4 * std::sqrt(1.0625), 1e-6);
}

TEST(Stipple, LineBitsWithFactor) {
    LineStippleState st;
    st.enabled = true;
    st.pattern = 0x8013; // bits 0, 1, 4, 15
    st.factor = 1;
    EXPECT_TRUE(line_stipple_passes(st, 0));
    EXPECT_TRUE(line_stipple_passes(st, 1));
    EXPECT_FALSE(line_stipple_passes(st, 2));
    EXPECT_TRUE(line_stipple_passes(st, 4));
    EXPECT_TRUE(line_stipple_passes(st, 15));
    EXPECT_TRUE(line_stipple_passes(st, 16)); // wraps: bit 0 again
    EXPECT_FALSE(line_stipple_passes(st, 18));
    st.factor = 3;                            // fragment s uses bit floor(s / 3)
    EXPECT_TRUE(line_stipple_passes(st, 5));  // bit 1
    EXPECT_FALSE(line_stipple_passes(st, 6)); // bit 2
    EXPECT_TRUE(line_stipple_passes(st, 12)); // bit 4
    EXPECT_TRUE(line_stipple_passes(st, 47)); // bit 15
    EXPECT_TRUE(line_stipple_passes(st, 48)); // bit 0
    st.factor = 256;
    EXPECT_TRUE(line_stipple_passes(st, 511));
    EXPECT_FALSE(line_stipple_passes(st, 512));
}

TEST(Stipple, PolygonMaskIsWindowAligned) {
    PolygonStippleState st;
    st.rows.fill(0);
    st.rows[3] = 1u << 5 | 1u << 6;
    st.rows[4] = 1u << 31;
    // Quad at (4, 2): lanes (4,2) (5,2) (4,3) (5,3): only (5,3) is set.
    EXPECT_EQ(polygon_stipple_mask(st, 4, 2), 0b1000u);
    // Quad at (6, 3): (6,3) set, (7,3) no, (6,4) (7,4) no.
    EXPECT_EQ(polygon_stipple_mask(st, 6, 3), 0b0001u);
    // Repeats every 32 pixels in x and y, also at negative window coordinates.
    EXPECT_EQ(polygon_stipple_mask(st, 36, 34), 0b1000u);
    EXPECT_EQ(polygon_stipple_mask(st, -2, 3), 0b1000u); // lane 3 = (-1, 4): bit 31 of row 4
}

TEST(RasterOpsRender, OffsetMovesDepthAndStippleMasksFragments) {
    Framebuffer fb(FramebufferConfig{8, 8});
    RenderState s = window_state(8, 8);
    s.depth.test_enabled = true;
    s.depth.func = CompareFunc::Always;
    s.raster_ops.offset.fill = true;
    s.raster_ops.offset.units = 4; // 8 codes of the 24-bit buffer
    s.raster_ops.polygon_stipple.enabled = true;
    s.raster_ops.polygon_stipple.rows.fill(0);
    s.raster_ops.polygon_stipple.rows[2] = 0b1010u;
    Mesh m;
    m.vertex(0, 0, 0, Rgba{1, 0.5f, 0.25f, 1});
    m.vertex(8, 0, 0, Rgba{1, 0.5f, 0.25f, 1});
    m.vertex(0, 8, 0, Rgba{1, 0.5f, 0.25f, 1});
    m.vertex(8, 8, 0, Rgba{1, 0.5f, 0.25f, 1});
    Renderer r(RendererOptions{1});
    r.draw(s, PrimitiveType::TriangleStrip, m.stream(), fb);
    int drawn = 0;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) drawn += fb.pixel(x, y).r != 0;
    EXPECT_EQ(drawn, 2);
    EXPECT_EQ(fb.pixel(1, 2).r, 255);
    EXPECT_EQ(fb.pixel(3, 2).r, 255);
    EXPECT_EQ(fb.depth_row(2)[1], depth_to_fixed(0.5 + 8.0 / kDepthMax));
}

} // namespace
} // namespace candela
