// Rasterization controls through the GL: polygon offset, line and polygon stipple, smooth points
// and lines, point parameters; their enables, queries, errors, push/pop and display lists.
// Expected values are computed by hand from the spec's rules (docs/rasterization.md).
#include "gl_fixture.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace candela::test {
namespace {

class RasterOpsTest : public GlTest {
  protected:
    void SetUp() override {
        GlTest::SetUp();
        glMatrixMode(GL_PROJECTION);
        glOrtho(0, kWidth, 0, kHeight, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glDisable(GL_DITHER);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    void finish() { glFinish(); }
    bool lit(int x, int y) const { return pixel(x, y)[0] != 0; }
    std::uint32_t depth(int x, int y) const {
        GLint w = 0, h = 0, bytes = 0;
        void* d = nullptr;
        if (!OSMesaGetDepthBuffer(ctx_, &w, &h, &bytes, &d) || bytes != 4) return 0xFFFFFFFFu;
        return static_cast<const std::uint32_t*>(d)[y * w + x];
    }
    // A quad over the whole buffer whose window depth is 0.5 + 0.05 * x (dz/dx = 0.05).
    void sloped_quad() {
        glBegin(GL_QUADS);
        glVertex3f(0, 0, 0);
        glVertex3f(8, 0, -0.8f);
        glVertex3f(8, 6, -0.8f);
        glVertex3f(0, 6, 0);
        glEnd();
    }
    // A horizontal 1-wide line through row 2, from x0 to x1 (pixel columns of the centres).
    void hline(float x0, float x1) {
        glBegin(GL_LINES);
        glVertex2f(x0, 2.5f);
        glVertex2f(x1, 2.5f);
        glEnd();
    }
    std::uint32_t row_bits(int y) const {
        std::uint32_t m = 0;
        for (int x = 0; x < kWidth; ++x) m |= static_cast<std::uint32_t>(lit(x, y)) << x;
        return m;
    }
};

std::uint32_t code24(double z) {
    return static_cast<std::uint32_t>(z * 16777215.0 + 0.5);
}

// ---- enables, queries -----------------------------------------------------------------------

TEST_F(RasterOpsTest, EnablesStartOffAndRoundTrip) {
    const GLenum caps[] = {GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT,
                           GL_LINE_STIPPLE,        GL_POLYGON_STIPPLE,     GL_POINT_SMOOTH,
                           GL_LINE_SMOOTH,         GL_POLYGON_SMOOTH};
    for (GLenum c : caps) {
        EXPECT_FALSE(glIsEnabled(c)) << std::hex << c;
        glEnable(c);
        EXPECT_TRUE(glIsEnabled(c)) << std::hex << c;
        GLboolean b = GL_FALSE;
        glGetBooleanv(c, &b);
        EXPECT_EQ(b, GL_TRUE);
        // Only this one is on.
        for (GLenum o : caps)
            if (o != c) {
                EXPECT_FALSE(glIsEnabled(o));
            }
        glDisable(c);
    }
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(RasterOpsTest, StateQueriesHaveTheSpecDefaultsAndRoundTrip) {
    GLfloat f[3] = {-1, -1, -1};
    GLint i = -1;
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, f);
    EXPECT_EQ(f[0], 0.0f);
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &i);
    EXPECT_EQ(i, 0xFFFF);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &i);
    EXPECT_EQ(i, 1);
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, f);
    EXPECT_EQ(f[0], 1.0f);
    EXPECT_EQ(f[1], 0.0f);
    EXPECT_EQ(f[2], 0.0f);
    glGetFloatv(GL_POINT_FADE_THRESHOLD_SIZE, f);
    EXPECT_EQ(f[0], 1.0f);
    glGetFloatv(GL_POINT_SIZE_MIN, f);
    EXPECT_EQ(f[0], 0.0f);

    glPolygonOffset(1.5f, -2.25f);
    glLineStipple(3, 0x1C47);
    const GLfloat att[3] = {0.5f, 0.25f, 0.125f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glPointParameterf(GL_POINT_SIZE_MIN, 2.5f);
    glPointParameteri(GL_POINT_SIZE_MAX, 9);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 3.0f);
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, f);
    EXPECT_EQ(f[0], 1.5f);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, f);
    EXPECT_EQ(f[0], -2.25f);
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &i);
    EXPECT_EQ(i, 0x1C47);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &i);
    EXPECT_EQ(i, 3);
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, f);
    EXPECT_EQ(f[0], 0.5f);
    EXPECT_EQ(f[1], 0.25f);
    EXPECT_EQ(f[2], 0.125f);
    glGetFloatv(GL_POINT_SIZE_MIN, f);
    EXPECT_EQ(f[0], 2.5f);
    glGetFloatv(GL_POINT_SIZE_MAX, f);
    EXPECT_EQ(f[0], 9.0f);
    glGetFloatv(GL_POINT_FADE_THRESHOLD_SIZE, f);
    EXPECT_EQ(f[0], 3.0f);
    GLfloat range[2] = {0, 0};
    glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, range);
    EXPECT_EQ(range[0], 1.0f);
    EXPECT_GE(range[1], 64.0f);
    glGetFloatv(GL_SMOOTH_LINE_WIDTH_RANGE, range);
    EXPECT_EQ(range[0], 1.0f);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(RasterOpsTest, LineStippleFactorIsClampedTo1Through256) {
    GLint i = 0;
    glLineStipple(0, 0xF0F0);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &i);
    EXPECT_EQ(i, 1);
    glLineStipple(1000, 0xF0F0);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &i);
    EXPECT_EQ(i, 256);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(RasterOpsTest, SmoothHintsAreAcceptedAndQueried) {
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glHint(GL_POINT_SMOOTH_HINT, GL_FASTEST);
    glHint(GL_POLYGON_SMOOTH_HINT, GL_NICEST);
    GLint v = 0;
    glGetIntegerv(GL_LINE_SMOOTH_HINT, &v);
    EXPECT_EQ(v, GL_NICEST);
    glGetIntegerv(GL_POINT_SMOOTH_HINT, &v);
    EXPECT_EQ(v, GL_FASTEST);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

// ---- errors ---------------------------------------------------------------------------------

TEST_F(RasterOpsTest, PointParameterErrorsChangeNothing) {
    glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
    glPointParameterf(GL_POINT_SIZE_MIN, -1.0f);
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, -0.5f);
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    glPointParameterf(GL_POINT_SIZE_MAX, NAN);
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 2.0f); // a vector pname in a scalar form
    EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
    glPointParameterf(GL_POINT_SIZE, 2.0f);
    EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
    GLfloat f[3];
    glGetFloatv(GL_POINT_SIZE_MIN, f);
    EXPECT_EQ(f[0], 2.0f);
    glGetFloatv(GL_POINT_FADE_THRESHOLD_SIZE, f);
    EXPECT_EQ(f[0], 1.0f);
    glGetFloatv(GL_POINT_SIZE_MAX, f);
    EXPECT_GE(f[0], 64.0f);
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, f);
    EXPECT_EQ(f[0], 1.0f);
}

TEST_F(RasterOpsTest, InsideBeginEndIsInvalidOperationAndChangesNothing) {
    GLubyte pattern[128];
    std::memset(pattern, 0, sizeof pattern);
    const GLfloat att[3] = {0, 1, 0};
    glBegin(GL_POINTS);
    glPolygonOffset(3, 4);
    glLineStipple(4, 0x1234);
    glPolygonStipple(pattern);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glEnd();
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    GLfloat f = -1;
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &f);
    EXPECT_EQ(f, 0.0f);
    GLint i = 0;
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &i);
    EXPECT_EQ(i, 0xFFFF);
    GLubyte back[128];
    glGetPolygonStipple(back);
    for (GLubyte b : back) ASSERT_EQ(b, 0xFF);
    GLfloat a[3];
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, a);
    EXPECT_EQ(a[1], 0.0f);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(RasterOpsTest, NullStipplePointersAreInvalidValue) {
    glPolygonStipple(nullptr);
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
    glGetPolygonStipple(nullptr);
    EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
}

// ---- polygon offset -------------------------------------------------------------------------

TEST_F(RasterOpsTest, OffsetUnitsAddTwoCodesPerUnitLikeLlvmpipe) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0.0f, 3.0f);
    glRectf(0, 0, 8, 6); // z = 0: window depth 0.5
    finish();
    EXPECT_EQ(depth(3, 2), code24(0.5 + 3 * 2.0 / 16777215.0));
    glPolygonOffset(0.0f, -100.0f);
    glRectf(0, 0, 8, 6);
    finish();
    EXPECT_EQ(depth(5, 1), code24(0.5 - 100 * 2.0 / 16777215.0));
}

TEST_F(RasterOpsTest, OffsetFactorScalesTheMaximumDepthSlope) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    sloped_quad();
    finish();
    const std::uint32_t plain = depth(3, 2);
    EXPECT_NEAR(static_cast<double>(plain), 0.675 * 16777215.0, 2.0); // 0.5 + 0.05 * 3.5
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 0.0f); // + 2 * 0.05
    sloped_quad();
    finish();
    EXPECT_NEAR(static_cast<double>(depth(3, 2)), 0.775 * 16777215.0, 2.0);
    EXPECT_NEAR(static_cast<double>(depth(6, 4)), (0.5 + 0.05 * 6.5 + 0.1) * 16777215.0, 2.0);
}

TEST_F(RasterOpsTest, OffsetFollowsThePolygonModeEnable) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glPolygonOffset(0.0f, 1000.0f);
    glEnable(GL_POLYGON_OFFSET_LINE); // FILL is off: a filled polygon is not offset
    glRectf(0, 0, 8, 6);
    finish();
    EXPECT_EQ(depth(4, 3), code24(0.5));
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glRectf(0.5f, 0.5f, 7.5f, 5.5f); // outline through the centres of rows 0 and 5, columns 0, 7
    finish();
    EXPECT_EQ(depth(3, 0), code24(0.5 + 1000 * 2.0 / 16777215.0));
    EXPECT_EQ(depth(4, 3), code24(0.5)); // inside: untouched
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(1);
    glRectf(2.5f, 2.5f, 5.5f, 4.5f);
    finish();
    EXPECT_EQ(depth(2, 2), code24(0.5)); // POINT_OFFSET is off
    glEnable(GL_POLYGON_OFFSET_POINT);
    glRectf(2.5f, 2.5f, 5.5f, 4.5f);
    finish();
    EXPECT_EQ(depth(5, 4), code24(0.5 + 1000 * 2.0 / 16777215.0));
}

TEST(RasterOpsDepth16, OffsetUnitIsTwoCodesOfA16BitBuffer) {
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    ASSERT_NE(c, nullptr);
    std::vector<unsigned char> buf(4 * 4 * 4);
    ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 4, 4));
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0.0f, 5.0f);
    glRectf(-1, -1, 1, 1);
    glFinish();
    GLint w, h, bytes;
    void* d = nullptr;
    ASSERT_TRUE(OSMesaGetDepthBuffer(c, &w, &h, &bytes, &d));
    // 0.5 * 65535 + 10 codes, as Mesa's llvmpipe stores it (32768 + 10).
    const std::uint32_t v = bytes == 2 ? static_cast<const std::uint16_t*>(d)[5]
                                       : static_cast<const std::uint32_t*>(d)[5];
    EXPECT_EQ(v, static_cast<std::uint32_t>((0.5 + 10.0 / 65535.0) * 65535.0 + 0.5));
    OSMesaDestroyContext(c);
}

// ---- line stipple ---------------------------------------------------------------------------

TEST_F(RasterOpsTest, LineStippleBitsCountFromTheStartPoint) {
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x0013); // bits 0, 1, 4
    hline(0, 8);
    finish();
    EXPECT_EQ(row_bits(2), 0b00010011u);
    glClear(GL_COLOR_BUFFER_BIT);
    hline(8, 0); // right to left: fragment 0 is column 7
    finish();
    EXPECT_EQ(row_bits(2), 0b11001000u);
}

TEST_F(RasterOpsTest, LineStippleFactorRepeatsEachBit) {
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0005); // bits 0, 2: fragments 0,1 and 4,5
    hline(0, 8);
    finish();
    EXPECT_EQ(row_bits(2), 0b00110011u);
}

TEST_F(RasterOpsTest, StripsContinueTheCounterAndIndependentLinesRestartIt) {
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x0013);
    glBegin(GL_LINE_STRIP);
    glVertex2f(0, 2.5f);
    glVertex2f(4, 2.5f);
    glVertex2f(8, 2.5f);
    glEnd();
    finish();
    EXPECT_EQ(row_bits(2), 0b00010011u); // as one line
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);
    glVertex2f(0, 2.5f);
    glVertex2f(4, 2.5f);
    glVertex2f(4, 2.5f);
    glVertex2f(8, 2.5f);
    glEnd();
    finish();
    EXPECT_EQ(row_bits(2), 0b00110011u); // fragments 0, 1 of each segment
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINE_STRIP); // a second strip restarts too
    glVertex2f(4, 2.5f);
    glVertex2f(8, 2.5f);
    glEnd();
    finish();
    EXPECT_EQ(row_bits(2), 0b00110000u);
}

TEST_F(RasterOpsTest, WideStippledLinesShareEachColumnsBit) {
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x0013);
    glLineWidth(3);
    hline(0, 8); // rows 1, 2, 3
    finish();
    for (int y = 1; y <= 3; ++y) EXPECT_EQ(row_bits(y), 0b00010011u) << y;
    EXPECT_EQ(row_bits(0), 0u);
    EXPECT_EQ(row_bits(4), 0u);
}

TEST_F(RasterOpsTest, DisabledStippleDrawsTheWholeLine) {
    glLineStipple(1, 0x0001);
    hline(0, 8);
    finish();
    EXPECT_EQ(row_bits(2), 0xFFu);
}

// ---- polygon stipple ------------------------------------------------------------------------

TEST_F(RasterOpsTest, PolygonStippleIsWindowAlignedMsbFirst) {
    GLubyte p[128];
    for (int y = 0; y < 32; ++y)
        for (int b = 0; b < 4; ++b)
            p[y * 4 + b] = static_cast<GLubyte>(b == 0 ? (0x80u >> (y % 8)) | 0x01u : 0);
    glPolygonStipple(p);
    glEnable(GL_POLYGON_STIPPLE);
    glRectf(0, 0, 8, 6);
    finish();
    for (int y = 0; y < kHeight; ++y)
        EXPECT_EQ(row_bits(y), (1u << y) | 0x80u) << "row " << y; // byte bit 7 is pixel 0
}

TEST_F(RasterOpsTest, PolygonStippleUnpackModesAndLsbFirst) {
    // Rows of 8 bytes (ROW_LENGTH 64, alignment 1), one row skipped, 3 pixels skipped, LSB first.
    GLubyte p[33 * 8];
    std::memset(p, 0, sizeof p);
    for (int y = 0; y < 32; ++y) {
        const int bit = 3 + (y % 5); // pixel x = y % 5
        p[(y + 1) * 8 + bit / 8] |= static_cast<GLubyte>(1u << (bit % 8));
    }
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 64);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPolygonStipple(p);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glEnable(GL_POLYGON_STIPPLE);
    glRectf(0, 0, 8, 6);
    finish();
    for (int y = 0; y < kHeight; ++y) EXPECT_EQ(row_bits(y), 1u << (y % 5)) << "row " << y;
    // Read back with the default pack modes: MSB first, 4 bytes a row.
    GLubyte back[128];
    glGetPolygonStipple(back);
    EXPECT_EQ(back[0], 0x80);
    EXPECT_EQ(back[4], 0x40);
    EXPECT_EQ(back[4 * 4], 0x08);
    EXPECT_EQ(back[5 * 4], 0x80);
    EXPECT_EQ(back[1], 0x00);
}

TEST_F(RasterOpsTest, GetPolygonStipplePackModesClearTheBytesTheRowsReach) {
    GLubyte p[128];
    for (int i = 0; i < 128; ++i) p[i] = static_cast<GLubyte>(i % 4 == 0 ? 0xC1 : 0);
    glPolygonStipple(p); // pixels 0, 1 and 7 of every row
    glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    GLubyte out[32 * 8];
    std::memset(out, 0xAA, sizeof out);
    glGetPolygonStipple(out);
    // A row: 32 bits from bit 2 on, LSB first: pixels 0, 1 -> bits 2, 3; pixel 7 -> bit 9.
    // Row stride alignment 8 * ceil(32 / 64) = 8 bytes. The skipped bits 0, 1 are cleared (as
    // Mesa packs bitmaps); byte 4 holds pixels 30, 31 (clear); bytes 5..7 are not reached.
    EXPECT_EQ(out[0], 0x0C);
    EXPECT_EQ(out[1], 0x02);
    EXPECT_EQ(out[4], 0x00);
    EXPECT_EQ(out[5], 0xAA);
    EXPECT_EQ(out[8], 0x0C);
}

TEST_F(RasterOpsTest, PolygonStippleLeavesLinesAndPointsAlone) {
    GLubyte p[128];
    std::memset(p, 0, sizeof p);
    glPolygonStipple(p);
    glEnable(GL_POLYGON_STIPPLE);
    hline(0, 8);
    glBegin(GL_POINTS);
    glVertex2f(3.5f, 4.5f);
    glEnd();
    finish();
    EXPECT_EQ(row_bits(2), 0xFFu);
    EXPECT_TRUE(lit(3, 4));
}

// ---- antialiasing ---------------------------------------------------------------------------

TEST_F(RasterOpsTest, SmoothLineAlphaIsTheAreaCovered) {
    glEnable(GL_LINE_SMOOTH);
    glBegin(GL_LINES); // covers y in [2.75, 3.75]: a quarter of row 2, three quarters of row 3
    glVertex2f(1, 3.25f);
    glVertex2f(7, 3.25f);
    glEnd();
    finish();
    EXPECT_EQ(pixel(3, 2)[3], 64);
    EXPECT_EQ(pixel(3, 3)[3], 191);
    EXPECT_EQ(pixel(3, 4)[3], 0);
    EXPECT_EQ(pixel(0, 3)[3], 0); // no end caps: x in [1, 7]
    EXPECT_EQ(pixel(7, 3)[3], 0);
    EXPECT_EQ(pixel(1, 3)[3], 191);
}

TEST_F(RasterOpsTest, SmoothPointAlphaIsTheDiscArea) {
    glEnable(GL_POINT_SMOOTH);
    glPointSize(2.0f);
    glBegin(GL_POINTS); // radius 1 centred on a pixel corner: a quarter disc in each pixel
    glVertex2f(4, 3);
    glEnd();
    finish();
    const double quarter = std::acos(-1.0) / 4 * 255; // 200.3
    for (int y = 2; y <= 3; ++y)
        for (int x = 3; x <= 4; ++x) EXPECT_NEAR(pixel(x, y)[3], quarter, 3.0);
    EXPECT_EQ(pixel(2, 3)[3], 0);
    EXPECT_EQ(pixel(5, 2)[3], 0);
}

TEST_F(RasterOpsTest, PolygonSmoothDrawsAliasedAsLlvmpipe) {
    glEnable(GL_POLYGON_SMOOTH);
    glColor4f(1, 1, 1, 1);
    glRectf(1.3f, 1.3f, 6.4f, 4.4f);
    finish();
    EXPECT_EQ(pixel(1, 1)[3], 255); // centre (1.5, 1.5) inside
    EXPECT_EQ(pixel(6, 3)[3], 0);   // centre (6.5, 3.5): outside in x, no partial coverage
    EXPECT_EQ(pixel(5, 4)[3], 0);   // centre (5.5, 4.5): outside in y
    EXPECT_EQ(pixel(5, 3)[3], 255);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

// ---- point parameters -----------------------------------------------------------------------

int lit_count(const std::vector<unsigned char>& buf) {
    int n = 0;
    for (std::size_t i = 0; i < buf.size(); i += 4) n += buf[i] != 0;
    return n;
}

TEST_F(RasterOpsTest, AttenuatedPointSizeFromEyeDepthThenClamped) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 100);
    glMatrixMode(GL_MODELVIEW);
    const GLfloat att[3] = {0, 0, 1}; // size / d
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glPointSize(8);
    auto draw = [&] {
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_POINTS);
        glVertex3f(0, 0, -2);
        glEnd();
        glFinish();
        return lit_count(buffer_);
    };
    EXPECT_EQ(draw(), 16); // 8 / 2 = 4: a 4 x 4 square
    glPointParameterf(GL_POINT_SIZE_MAX, 3);
    EXPECT_EQ(draw(), 9);
    glPointParameterf(GL_POINT_SIZE_MAX, 100);
    glPointParameterf(GL_POINT_SIZE_MIN, 5);
    EXPECT_EQ(draw(), 25);
    glPointParameterf(GL_POINT_SIZE_MIN, 0);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 10); // no multisampling: no fade
    EXPECT_EQ(draw(), 16);
    EXPECT_EQ(pixel(4, 3)[3], 255);
}

// ---- push/pop, display lists -----------------------------------------------------------------

TEST_F(RasterOpsTest, PushPopRestoresEachGroup) {
    GLubyte ones[128], zeros[128], back[128];
    std::memset(ones, 0xFF, sizeof ones);
    std::memset(zeros, 0, sizeof zeros);
    glPushAttrib(GL_POLYGON_BIT | GL_LINE_BIT | GL_POINT_BIT | GL_POLYGON_STIPPLE_BIT);
    glPolygonOffset(5, 6);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glEnable(GL_POLYGON_SMOOTH);
    glLineStipple(7, 0x00FF);
    glEnable(GL_LINE_STIPPLE);
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_POINT_SMOOTH);
    glPointParameterf(GL_POINT_SIZE_MIN, 4);
    glPolygonStipple(zeros);
    glPopAttrib();
    GLfloat f;
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &f);
    EXPECT_EQ(f, 0.0f);
    EXPECT_FALSE(glIsEnabled(GL_POLYGON_OFFSET_FILL));
    EXPECT_FALSE(glIsEnabled(GL_POLYGON_SMOOTH));
    EXPECT_FALSE(glIsEnabled(GL_LINE_STIPPLE));
    EXPECT_FALSE(glIsEnabled(GL_LINE_SMOOTH));
    EXPECT_FALSE(glIsEnabled(GL_POINT_SMOOTH));
    GLint i;
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &i);
    EXPECT_EQ(i, 1);
    glGetFloatv(GL_POINT_SIZE_MIN, &f);
    EXPECT_EQ(f, 0.0f);
    glGetPolygonStipple(back);
    EXPECT_EQ(std::memcmp(back, ones, sizeof back), 0);

    // POLYGON_BIT alone keeps the pattern; ENABLE_BIT restores the enables only.
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonStipple(zeros);
    glPopAttrib();
    glGetPolygonStipple(back);
    EXPECT_EQ(back[0], 0);
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_POLYGON_STIPPLE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glLineStipple(9, 0x0F0F);
    glPopAttrib();
    EXPECT_FALSE(glIsEnabled(GL_POLYGON_STIPPLE));
    EXPECT_FALSE(glIsEnabled(GL_POLYGON_OFFSET_LINE));
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &i);
    EXPECT_EQ(i, 9);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(RasterOpsTest, DisplayListsRecordTheCommandsAndUnpackAtCompileTime) {
    GLubyte p[128];
    for (int i = 0; i < 128; ++i) p[i] = static_cast<GLubyte>(i % 4 == 0 ? 0x80 : 0);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPolygonOffset(2, 3);
    glLineStipple(4, 0x0F0F);
    glPointParameterf(GL_POINT_SIZE_MIN, 1.5f);
    glPolygonStipple(p); // unpacked now, MSB first
    GLubyte during[128];
    glGetPolygonStipple(during); // not compiled: runs now, sees the unchanged pattern
    glEndList();
    EXPECT_EQ(during[0], 0xFF);
    GLfloat f;
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &f);
    EXPECT_EQ(f, 0.0f);                     // GL_COMPILE: nothing ran
    for (int i = 0; i < 128; ++i) p[i] = 0; // the client's array changes after compiling
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glCallList(list);
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &f);
    EXPECT_EQ(f, 2.0f);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &f);
    EXPECT_EQ(f, 3.0f);
    GLint i;
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &i);
    EXPECT_EQ(i, 0x0F0F);
    glGetFloatv(GL_POINT_SIZE_MIN, &f);
    EXPECT_EQ(f, 1.5f);
    GLubyte back[128];
    glGetPolygonStipple(back);
    EXPECT_EQ(back[0], 0x80);
    EXPECT_EQ(back[1], 0x00);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

} // namespace
} // namespace candela::test
