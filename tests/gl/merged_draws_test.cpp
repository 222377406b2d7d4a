// Consecutive small glBegin/glEnd primitives merged into one draw (Context::end_primitive)
// against the same calls with merging off (each primitive drawn at its glEnd as its own stream)
// and, to mix in flushes, a query after some glEnds:
// the pixels, depth, errors, occlusion counts and state must be the same, for points, lines,
// triangles and quads (incomplete ones, clipped quads cut as their own draw would be, flat quads
// with and without per-vertex colours), colours and other attributes between the primitives,
// COLOR_MATERIAL, glMaterial inside a primitive, a texture changed between two draws, two
// contexts drawing in turn, OSMesaGetColorBuffer, feedback mode and display lists.
#include "gl/context.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <vector>

namespace candela::test {
namespace {

constexpr int kSize = 48;

struct Outcome {
    std::vector<unsigned char> pixels;
    std::vector<GLuint> depth;
    std::vector<GLenum> errors;
    std::vector<GLfloat> state;
    bool operator==(const Outcome&) const = default;
};

// Merging on or off in the current context.
void set_merging(bool on) {
    gl::vertex_context()->merge_primitives = on;
}

// A query, as every command other than the vertex ones: it draws what is kept merged.
void query() {
    (void)glIsEnabled(GL_LIGHTING);
}

// `program(after_end)` in a fresh context, after_end called after each glEnd; `merged` false:
// merging off.
Outcome run(const std::function<void(const std::function<void()>&)>& program, bool merged) {
    Outcome o;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    EXPECT_NE(ctx, nullptr);
    o.pixels.assign(kSize * kSize * 4, 0);
    EXPECT_TRUE(OSMesaMakeCurrent(ctx, o.pixels.data(), GL_UNSIGNED_BYTE, kSize, kSize));
    set_merging(merged);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    int ends = 0; // a query after every seventh glEnd: flushes amid merged runs
    program([&ends] {
        if (++ends % 7 == 0) query();
    });
    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) o.errors.push_back(e);
    o.depth.resize(kSize * kSize);
    glReadPixels(0, 0, kSize, kSize, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, o.depth.data());
    GLfloat v[4];
    glGetFloatv(GL_CURRENT_COLOR, v);
    o.state.assign(v, v + 4);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    o.state.insert(o.state.end(), v, v + 4);
    glFinish();
    OSMesaDestroyContext(ctx);
    return o;
}

void expect_same(const std::function<void(const std::function<void()>&)>& program) {
    const Outcome each = run(program, false);
    EXPECT_TRUE(run(program, true) == each);
    Outcome blank = run([](const std::function<void()>&) {}, false);
    EXPECT_NE(each.pixels, blank.pixels); // something was drawn
}

// Small primitives of `type` all over the view (some beyond its edges), a colour outside each
// glBegin/glEnd and, every third one, per-vertex colours inside.
void scatter(GLenum type, int count, int vertices, const std::function<void()>& after_end,
             unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> at(-1.2f, 1.2f), size(0.02f, 0.15f), c(0, 1);
    for (int k = 0; k < count; ++k) {
        const float x = at(rng), y = at(rng), s = size(rng);
        glColor3f(c(rng), c(rng), c(rng));
        glBegin(type);
        for (int v = 0; v < vertices; ++v) {
            if (k % 3 == 0) glColor3f(c(rng), c(rng), c(rng));
            const float corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            glVertex3f(x + s * corner[v % 4][0] + 0.01f * static_cast<float>(v / 4),
                       y + s * corner[v % 4][1], at(rng) * 0.5f);
        }
        glEnd();
        after_end();
    }
}

TEST(MergedDraws, QuadsTrianglesLinesAndPointsDrawAsTheirOwnDraws) {
    for (const GLenum shade : {GLenum{GL_SMOOTH}, GLenum{GL_FLAT}}) {
        expect_same([shade](const std::function<void()>& after_end) {
            glEnable(GL_DEPTH_TEST);
            glShadeModel(shade);
            scatter(GL_QUADS, 300, 4, after_end, 1);
            scatter(GL_QUADS, 50, 9, after_end, 2); // two quads and an incomplete one
            scatter(GL_TRIANGLES, 200, 3, after_end, 3);
            scatter(GL_TRIANGLES, 50, 5, after_end, 4); // one triangle and two extra vertices
            scatter(GL_LINES, 200, 2, after_end, 5);
            scatter(GL_POINTS, 200, 1, after_end, 6);
            // Types alternating, and strips (never merged) between them.
            for (int k = 0; k < 20; ++k) {
                scatter(GL_POINTS, 3, 2, after_end, 10u + static_cast<unsigned>(k));
                scatter(GL_TRIANGLE_STRIP, 1, 4, after_end, 40u + static_cast<unsigned>(k));
                scatter(GL_LINES, 2, 2, after_end, 70u + static_cast<unsigned>(k));
            }
        });
    }
}

TEST(MergedDraws, LightingColorMaterialAndMaterialsInsideAPrimitive) {
    expect_same([](const std::function<void()>& after_end) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_DEPTH_TEST);
        glEnable(GL_COLOR_MATERIAL); // glColor between primitives changes the material
        scatter(GL_TRIANGLES, 100, 3, after_end, 7);
        glDisable(GL_COLOR_MATERIAL);
        scatter(GL_QUADS, 50, 4, after_end, 8);
        glBegin(GL_TRIANGLES); // per-vertex material: drawn on its own
        glVertex2f(-0.5f, -0.5f);
        const GLfloat red[4] = {1, 0, 0, 1};
        glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
        glVertex2f(0.5f, -0.5f);
        glVertex2f(0, 0.5f);
        glEnd();
        after_end();
        scatter(GL_QUADS, 50, 4, after_end, 9);
    });
}

TEST(MergedDraws, StateChangesAndTexturesBetweenPrimitives) {
    expect_same([](const std::function<void()>& after_end) {
        GLuint tex = 0;
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        const unsigned char a[4] = {255, 0, 0, 255}, b[4] = {0, 0, 255, 255};
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, a);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glEnable(GL_TEXTURE_2D);
        scatter(GL_QUADS, 40, 4, after_end, 11);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, b);
        scatter(GL_QUADS, 40, 4, after_end, 12);
        glDisable(GL_TEXTURE_2D);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glColor4f(1, 1, 1, 0.5f);
        scatter(GL_TRIANGLES, 40, 3, after_end, 13);
        glPointSize(3);
        scatter(GL_POINTS, 40, 1, after_end, 14);
    });
}

TEST(MergedDraws, OcclusionQueriesCountEveryMergedPrimitive) {
    GLuint counts[2] = {0, 0};
    for (int merged = 0; merged < 2; ++merged) {
        run(
            [&](const std::function<void()>& after_end) {
                GLuint q = 0;
                glGenQueries(1, &q);
                glBeginQuery(GL_SAMPLES_PASSED, q);
                scatter(GL_QUADS, 100, 4, after_end, 15);
                glEndQuery(GL_SAMPLES_PASSED);
                glGetQueryObjectuiv(q, GL_QUERY_RESULT, &counts[merged]);
            },
            merged != 0);
    }
    EXPECT_GT(counts[0], 0u);
    EXPECT_EQ(counts[0], counts[1]);
}

TEST(MergedDraws, TwoContextsInTurnAndTheColorBufferQueryDrawWhatIsKept) {
    // Each context keeps its primitives merged while the other is current; making the other
    // current, and OSMesaGetColorBuffer, draw them into the buffer they were given for.
    std::vector<unsigned char> buffers[2][2]; // [merged][context]
    for (int merged = 0; merged < 2; ++merged) {
        OSMesaContext ctx[2];
        for (int i = 0; i < 2; ++i) {
            ctx[i] = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
            buffers[merged][i].assign(kSize * kSize * 4, 0);
        }
        for (int round = 0; round < 4; ++round)
            for (int i = 0; i < 2; ++i) {
                ASSERT_TRUE(OSMesaMakeCurrent(ctx[i], buffers[merged][i].data(), GL_UNSIGNED_BYTE,
                                              kSize, kSize));
                set_merging(merged != 0);
                scatter(
                    GL_QUADS, 20, 4, [] {}, static_cast<unsigned>(100 + 10 * round + i));
            }
        GLint w = 0, h = 0, format = 0;
        void* pixels = nullptr;
        EXPECT_TRUE(OSMesaGetColorBuffer(ctx[1], &w, &h, &format, &pixels));
        for (int i = 0; i < 2; ++i) OSMesaDestroyContext(ctx[i]);
    }
    EXPECT_EQ(buffers[0][0], buffers[1][0]);
    EXPECT_EQ(buffers[0][1], buffers[1][1]);
    EXPECT_NE(buffers[0][0], std::vector<unsigned char>(kSize * kSize * 4, 0));
}

TEST(MergedDraws, FeedbackAndDisplayListsDrawAsTheCalls) {
    expect_same([](const std::function<void()>& after_end) {
        glNewList(1, GL_COMPILE_AND_EXECUTE);
        scatter(GL_QUADS, 30, 4, after_end, 16);
        glEndList();
        glTranslatef(0.1f, 0.1f, 0);
        glCallList(1);
        std::vector<GLfloat> fb(20000);
        glFeedbackBuffer(static_cast<GLsizei>(fb.size()), GL_3D, fb.data());
        glRenderMode(GL_FEEDBACK);
        scatter(GL_TRIANGLES, 30, 3, after_end, 17);
        const GLint n = glRenderMode(GL_RENDER);
        // The feedback values, as a colour: the outcome then differs if they do.
        glBegin(GL_POINTS);
        for (GLint i = 0; i < n; ++i) {
            glColor3f(fb[static_cast<std::size_t>(i)] / 64.0f, 0.5f, 0.5f);
            glVertex2f(-1 + 2.0f * static_cast<float>(i % kSize) / kSize,
                       -1 + 2.0f * static_cast<float>(i / kSize) / kSize);
        }
        glEnd();
        after_end();
    });
}

} // namespace
} // namespace candela::test
