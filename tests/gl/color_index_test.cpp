// Colour-index mode through the GL and OSMesa (OSMESA_COLOR_INDEX): the context and its queries,
// clears with glClearIndex / glIndexMask, the index logic op, glReadPixels(GL_COLOR_INDEX), the
// errors of the mode, push/pop, and lighting and fog checked against the spec formulas computed
// here in double precision (2.14.5, 3.10).
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

namespace {

class GlIndexTest : public ::testing::Test {
  protected:
    static constexpr int kWidth = 8, kHeight = 6;

    void SetUp() override {
        ctx_ = OSMesaCreateContextExt(OSMESA_COLOR_INDEX, 16, 0, 16, nullptr);
        ASSERT_NE(ctx_, nullptr);
        buffer_.assign(kWidth * kHeight, 0xAB);
        ASSERT_TRUE(OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kWidth, kHeight));
        ASSERT_EQ(glGetError(), GL_NO_ERROR);
        glDisable(GL_DITHER); // exact indices unless a test asks for dithering
    }
    void TearDown() override { OSMesaDestroyContext(ctx_); }

    /// The index OSMesa delivered for pixel (x, y), y from the bottom, after glFinish.
    unsigned at(int x, int y) {
        glFinish();
        return buffer_[static_cast<std::size_t>(y * kWidth + x)];
    }
    /// A window-filling quad at eye depth z (orthographic, near 0, far 10), normal +z.
    static void quad(float z) {
        glBegin(GL_QUADS);
        glNormal3f(0, 0, 1);
        glVertex3f(-1, -1, z);
        glVertex3f(1, -1, z);
        glVertex3f(1, 1, z);
        glVertex3f(-1, 1, z);
        glEnd();
    }
    static void ortho() {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-1, 1, -1, 1, 0, 10);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
    }

    OSMesaContext ctx_ = nullptr;
    std::vector<unsigned char> buffer_;
};

TEST_F(GlIndexTest, ContextReportsIndexModeAndItsBits) {
    GLboolean index_mode = GL_FALSE, rgba_mode = GL_TRUE;
    glGetBooleanv(GL_INDEX_MODE, &index_mode);
    glGetBooleanv(GL_RGBA_MODE, &rgba_mode);
    EXPECT_EQ(index_mode, GL_TRUE);
    EXPECT_EQ(rgba_mode, GL_FALSE);
    GLint bits[6] = {-1, -1, -1, -1, -1, -1};
    glGetIntegerv(GL_INDEX_BITS, &bits[0]);
    glGetIntegerv(GL_RED_BITS, &bits[1]);
    glGetIntegerv(GL_GREEN_BITS, &bits[2]);
    glGetIntegerv(GL_BLUE_BITS, &bits[3]);
    glGetIntegerv(GL_ALPHA_BITS, &bits[4]);
    glGetIntegerv(GL_ACCUM_RED_BITS, &bits[5]); // asked for 16: accumulation is RGBA only
    EXPECT_EQ(bits[0], 8);
    for (int i = 1; i < 6; ++i) EXPECT_EQ(bits[i], 0) << i;
    GLint depth = 0;
    glGetIntegerv(GL_DEPTH_BITS, &depth);
    EXPECT_EQ(depth, 16);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST(GlIndexContext, MakeCurrentTakesOnlyUnsignedBytes) {
    OSMesaContext c = OSMesaCreateContext(OSMESA_COLOR_INDEX, nullptr);
    ASSERT_NE(c, nullptr);
    std::vector<float> f(16);
    EXPECT_FALSE(OSMesaMakeCurrent(c, f.data(), GL_FLOAT, 2, 2));
    EXPECT_FALSE(OSMesaMakeCurrent(c, f.data(), GL_UNSIGNED_SHORT, 2, 2));
    std::vector<unsigned char> b(4, 0);
    EXPECT_TRUE(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_BYTE, 2, 2));
    GLint format = 0;
    OSMesaGetIntegerv(OSMESA_FORMAT, &format);
    EXPECT_EQ(format, OSMESA_COLOR_INDEX);
    OSMesaDestroyContext(c);
}

TEST_F(GlIndexTest, ClearIndexIsKeptAsGivenAndStoredMasked) {
    glClearIndex(300.0f); // 300 & 255 = 44
    GLfloat v = 0;
    glGetFloatv(GL_INDEX_CLEAR_VALUE, &v);
    EXPECT_EQ(v, 300.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_EQ(at(0, 0), 44u);
    EXPECT_EQ(at(kWidth - 1, kHeight - 1), 44u);
}

TEST_F(GlIndexTest, IndexMaskSelectsTheBitsClearAndDrawingChange) {
    glClearIndex(0x3C);
    glClear(GL_COLOR_BUFFER_BIT);
    glIndexMask(0x0F);
    GLint mask = 0;
    glGetIntegerv(GL_INDEX_WRITEMASK, &mask);
    EXPECT_EQ(mask, 0x0F);
    glClearIndex(0xA5);
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_EQ(at(1, 1), 0x35u); // (0x3C & 0xF0) | (0xA5 & 0x0F)
    glIndexMask(0xF0);
    ortho();
    glIndexi(0x96);
    quad(-1);
    EXPECT_EQ(at(2, 3), 0x95u); // (0x35 & 0x0F) | (0x96 & 0xF0)
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlIndexTest, AllSixteenLogicOpsApplyToIndices) {
    const unsigned s = 0x5A, d = 0x3C; // asymmetric: every op gives a different value
    const std::array<std::pair<GLenum, unsigned>, 16> expected{{
        {GL_CLEAR, 0x00},
        {GL_AND, s & d},
        {GL_AND_REVERSE, s & ~d},
        {GL_COPY, s},
        {GL_AND_INVERTED, ~s & d},
        {GL_NOOP, d},
        {GL_XOR, s ^ d},
        {GL_OR, s | d},
        {GL_NOR, ~(s | d)},
        {GL_EQUIV, ~(s ^ d)},
        {GL_INVERT, ~d},
        {GL_OR_REVERSE, s | ~d},
        {GL_COPY_INVERTED, ~s},
        {GL_OR_INVERTED, ~s | d},
        {GL_NAND, ~(s & d)},
        {GL_SET, 0xFF},
    }};
    ortho();
    for (const auto& [op, want] : expected) {
        glDisable(GL_INDEX_LOGIC_OP);
        glClearIndex(static_cast<float>(d));
        glClear(GL_COLOR_BUFFER_BIT);
        glEnable(GL_LOGIC_OP); // GL 1.0's name for INDEX_LOGIC_OP
        EXPECT_EQ(glIsEnabled(GL_INDEX_LOGIC_OP), GL_TRUE);
        glLogicOp(op);
        glIndexi(static_cast<GLint>(s));
        quad(-1);
        EXPECT_EQ(at(4, 2), want & 0xFFu) << "logic op 0x" << std::hex << op;
    }
    // COLOR_LOGIC_OP is the RGBA enable: it does not touch indices.
    glDisable(GL_INDEX_LOGIC_OP);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(-1);
    EXPECT_EQ(at(4, 2), s);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlIndexTest, ReadPixelsColorIndexReturnsRawIndices) {
    glClearIndex(0xC7);
    glClear(GL_COLOR_BUFFER_BIT);
    GLubyte ub[2] = {0, 0};
    glReadPixels(3, 2, 2, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, ub);
    EXPECT_EQ(ub[0], 0xC7);
    EXPECT_EQ(ub[1], 0xC7);
    GLfloat f = 0;
    glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_FLOAT, &f);
    EXPECT_EQ(f, 199.0f); // the index, not a normalized value
    GLbyte b = 0;
    glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_BYTE, &b);
    EXPECT_EQ(b, 0x47); // masked with 2^7 - 1 (Table 4.8)
    GLushort us = 0;
    glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_SHORT, &us);
    EXPECT_EQ(us, 0xC7);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlIndexTest, RgbaOnlyCommandsAreInvalidOperations) {
    GLubyte rgba[4];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    glAccum(GL_LOAD, 1.0f); // no accumulation buffer in colour-index mode
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    glBegin(GL_TRIANGLES);
    glClearIndex(3.0f); // not allowed inside Begin/End
    glEnd();
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    glBegin(GL_TRIANGLES);
    glIndexMask(3);
    glEnd();
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
}

TEST(GlIndexRgba, ReadPixelsColorIndexNeedsAnIndexBuffer) {
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    ASSERT_NE(c, nullptr);
    std::vector<unsigned char> b(16, 0);
    ASSERT_TRUE(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_BYTE, 2, 2));
    GLubyte i = 0;
    glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, &i);
    EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
    GLint bits = -1;
    glGetIntegerv(GL_INDEX_BITS, &bits);
    EXPECT_EQ(bits, 0);
    OSMesaDestroyContext(c);
}

TEST_F(GlIndexTest, PushPopColorBufferBitRestoresIndexState) {
    glClearIndex(7.0f);
    glIndexMask(0x3F);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glClearIndex(9.0f);
    glIndexMask(0x0C);
    glEnable(GL_INDEX_LOGIC_OP);
    glPopAttrib();
    GLfloat clear = 0;
    GLint mask = 0;
    glGetFloatv(GL_INDEX_CLEAR_VALUE, &clear);
    glGetIntegerv(GL_INDEX_WRITEMASK, &mask);
    EXPECT_EQ(clear, 7.0f);
    EXPECT_EQ(mask, 0x3F);
    EXPECT_EQ(glIsEnabled(GL_INDEX_LOGIC_OP), GL_FALSE);
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

// Spec 3.10 in double: I = i + (1 - f) * FOG_INDEX, masked to 8 bits, then rounded to nearest.
unsigned fogged_index(double i, double f, double fog_index) {
    const double v = std::fmod(i + (1.0 - f) * fog_index, 256.0);
    return static_cast<unsigned>(std::floor(v + 0.5)) & 0xFFu;
}

TEST_F(GlIndexTest, FogAtKnownDepthsFollowsTheIndexFormula) {
    ortho();
    glClearIndex(0);
    glEnable(GL_FOG);
    glFogi(GL_FOG_INDEX, 37);
    struct Case {
        GLenum mode;
        float index, z_eye;
        double f;
    };
    const Case cases[] = {
        {GL_LINEAR, 20, -4, (10.0 - 4.0) / (10.0 - 2.0)}, // 20 + 0.25 * 37 = 29.25
        {GL_LINEAR, 20, -7, (10.0 - 7.0) / (10.0 - 2.0)}, // 20 + 0.625 * 37 = 43.125
        {GL_EXP, 20, -4, std::exp(-0.1 * 4.0)},           // 32.198
        {GL_EXP2, 20, -6, std::exp(-(0.1 * 6.0) * (0.1 * 6.0))},
        {GL_LINEAR, 250, -4, 0.75}, // 259.25 wraps to 3.25
    };
    glFogf(GL_FOG_START, 2);
    glFogf(GL_FOG_END, 10);
    glFogf(GL_FOG_DENSITY, 0.1f);
    for (const GLenum hint : {GL_NICEST, GL_FASTEST}) { // per fragment, then per vertex
        glHint(GL_FOG_HINT, hint);
        for (const Case& c : cases) {
            glClear(GL_COLOR_BUFFER_BIT);
            glFogi(GL_FOG_MODE, static_cast<GLint>(c.mode));
            glIndexf(c.index);
            quad(c.z_eye);
            EXPECT_EQ(at(3, 3), fogged_index(c.index, c.f, 37.0))
                << "mode 0x" << std::hex << c.mode << std::dec << " z " << c.z_eye << " hint 0x"
                << std::hex << hint;
        }
    }
}

// Spec 2.14.5 in double, one directional light, infinite viewer, n = +z.
double lit_index(std::array<double, 3> light_dir, std::array<double, 3> diffuse,
                 std::array<double, 3> specular, double shininess, double am, double dm,
                 double sm) {
    const double len = std::sqrt(light_dir[0] * light_dir[0] + light_dir[1] * light_dir[1] +
                                 light_dir[2] * light_dir[2]);
    const double vp[3] = {light_dir[0] / len, light_dir[1] / len, light_dir[2] / len};
    const double h[3] = {vp[0], vp[1], vp[2] + 1.0};
    const double hl = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    const double n_vp = std::max(vp[2], 0.0), n_h = std::max(h[2] / hl, 0.0);
    const double dl = 0.30 * diffuse[0] + 0.59 * diffuse[1] + 0.11 * diffuse[2];
    const double sl = 0.30 * specular[0] + 0.59 * specular[1] + 0.11 * specular[2];
    const double s = n_vp > 0 ? sl * std::pow(n_h, shininess) : 0.0;
    const double d = dl * n_vp;
    const double s1 = std::min(s, 1.0);
    const double c = am + d * (1.0 - s1) * (dm - am) + s1 * (sm - am);
    return std::min(c, sm);
}

TEST_F(GlIndexTest, LightingFollowsTheIndexEquation) {
    ortho();
    const float diffuse[4] = {0.9f, 0.5f, 0.2f, 1}, specular[4] = {0.2f, 0.4f, 0.7f, 1};
    const float position[4] = {0.3f, 0.6f, 0.8f, 0}; // directional (w = 0)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    struct Case {
        float shininess, am, dm, sm;
    };
    const Case cases[] = {{10, 16, 64, 79}, {40, 80, 128, 143}, {3, 5, 200, 250}};
    for (const Case& c : cases) {
        const float idx[3] = {c.am, c.dm, c.sm};
        glMaterialfv(GL_FRONT, GL_COLOR_INDEXES, idx);
        glMaterialf(GL_FRONT, GL_SHININESS, c.shininess);
        glClear(GL_COLOR_BUFFER_BIT);
        quad(-1);
        const double want = lit_index({0.3, 0.6, 0.8}, {0.9, 0.5, 0.2}, {0.2, 0.4, 0.7},
                                      c.shininess, c.am, c.dm, c.sm);
        const double frac = want - std::floor(want);
        ASSERT_GT(std::fabs(frac - 0.5), 0.01) << "the case must not sit on a rounding tie";
        EXPECT_EQ(at(2, 2), static_cast<unsigned>(std::floor(want + 0.5)))
            << "shininess " << c.shininess << ": lit index " << want;
    }
    EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GlIndexTest, FlatShadingTakesTheProvokingIndexSmoothInterpolates) {
    ortho();
    glClearIndex(0);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glBegin(GL_QUADS); // provoking vertex: the last (4i)
    glIndexi(10);
    glVertex3f(-1, -1, -1);
    glIndexi(20);
    glVertex3f(1, -1, -1);
    glIndexi(30);
    glVertex3f(1, 1, -1);
    glIndexi(41);
    glVertex3f(-1, 1, -1);
    glEnd();
    EXPECT_EQ(at(0, 0), 41u);
    EXPECT_EQ(at(7, 5), 41u);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS); // 10 at the left, 90 at the right: pixel centre x = (i + 0.5) / 8
    glIndexi(10);
    glVertex3f(-1, -1, -1);
    glIndexi(90);
    glVertex3f(1, -1, -1);
    glVertex3f(1, 1, -1);
    glIndexi(10);
    glVertex3f(-1, 1, -1);
    glEnd();
    for (int x = 0; x < kWidth; ++x) {
        const double want = 10.0 + 80.0 * (x + 0.5) / kWidth; // 15, 25, ...: away from ties
        EXPECT_EQ(at(x, 2), static_cast<unsigned>(std::floor(want + 0.5))) << x;
    }
}

TEST_F(GlIndexTest, DitherRoundsFractionalIndicesUpOrDown) {
    ortho();
    glEnable(GL_DITHER);
    glIndexf(10.25f);
    quad(-1);
    int ups = 0;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const unsigned v = at(x, y);
            EXPECT_TRUE(v == 10u || v == 11u) << v;
            ups += v == 11u ? 1 : 0;
        }
    EXPECT_EQ(ups, 4); // a quarter of the 4x4 block rounds up
}

} // namespace
