// Display-list glBegin ... glEnd blocks prepared at compile time (gl/list_block.hpp) against the
// same calls made directly: the pixels, the current attributes and material after them, the
// errors and the feedback buffer must be the same, for blocks that are prepared (attributes set
// before each vertex, or never set and taken from the current values at replay, COLOR_MATERIAL
// following the last colour, flat quads) and for those that replay call by call (an attribute
// first set after a vertex, glMaterial inside, a list called inside glBegin / glEnd, a call that
// raises an error, a block split across two lists).
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace candela::test {
namespace {

constexpr int kSize = 32;

struct Outcome {
    std::vector<unsigned char> pixels;
    std::vector<GLfloat> state; // current attributes and front material after the calls
    std::vector<GLenum> errors;
    std::vector<GLfloat> feedback;
    bool operator==(const Outcome&) const = default;
};

enum class Way { Direct, Compiled, CompiledAndExecuted };

void common_state() {
    glViewport(0, 0, kSize, kSize);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat dir[4] = {0.2f, 0.4f, 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glEnable(GL_FOG);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 2);
}

void read_state(Outcome& o) {
    GLfloat v[4];
    for (const GLenum q : {GLenum{GL_CURRENT_COLOR}, GLenum{GL_CURRENT_SECONDARY_COLOR},
                           GLenum{GL_CURRENT_NORMAL}, GLenum{GL_CURRENT_TEXTURE_COORDS},
                           GLenum{GL_CURRENT_FOG_COORDINATE}, GLenum{GL_CURRENT_INDEX}}) {
        for (GLfloat& x : v) x = -99;
        glGetFloatv(q, v);
        o.state.insert(o.state.end(), v, v + 4);
    }
    glActiveTexture(GL_TEXTURE1);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, v);
    o.state.insert(o.state.end(), v, v + 4);
    glActiveTexture(GL_TEXTURE0);
    GLboolean edge = GL_FALSE;
    glGetBooleanv(GL_EDGE_FLAG, &edge);
    o.state.push_back(edge ? 1.0f : 0.0f);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    o.state.insert(o.state.end(), v, v + 4);
}

// `calls` in a context of its own after common_state(); `feedback`: in FEEDBACK mode.
Outcome in_context(const std::function<void()>& calls, bool feedback = false) {
    Outcome o;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    EXPECT_NE(ctx, nullptr);
    o.pixels.assign(kSize * kSize * 4, 0);
    EXPECT_TRUE(OSMesaMakeCurrent(ctx, o.pixels.data(), GL_UNSIGNED_BYTE, kSize, kSize));
    common_state();
    std::vector<GLfloat> fb(4096, -1);
    if (feedback) {
        glFeedbackBuffer(static_cast<GLsizei>(fb.size()), GL_3D_COLOR, fb.data());
        glRenderMode(GL_FEEDBACK);
    }
    calls();
    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) o.errors.push_back(e);
    if (feedback) {
        const GLint n = glRenderMode(GL_RENDER);
        o.feedback.assign(fb.begin(), fb.begin() + std::max(n, 0));
    }
    glFinish();
    read_state(o);
    OSMesaDestroyContext(ctx);
    return o;
}

// `body` made directly or through a display list, `calls` times, `between` before each.
Outcome run(Way way, const std::function<void()>& body, int calls = 1,
            const std::function<void(int)>& between = {}, bool feedback = false) {
    return in_context(
        [&] {
            const GLuint list = glGenLists(1);
            if (way == Way::Compiled) {
                glNewList(list, GL_COMPILE);
                body();
                glEndList();
            }
            for (int k = 0; k < calls; ++k) {
                if (between) between(k);
                if (way == Way::Direct) {
                    body();
                } else if (way == Way::CompiledAndExecuted && k == 0) { // compiled as it runs
                    glNewList(list, GL_COMPILE_AND_EXECUTE);
                    body();
                    glEndList();
                } else {
                    glCallList(list);
                }
            }
        },
        feedback);
}

void expect_same(const std::function<void()>& body, int calls = 1,
                 const std::function<void(int)>& between = {}) {
    const Outcome direct = run(Way::Direct, body, calls, between);
    const Outcome nothing = run(Way::Direct, [] {});
    EXPECT_NE(direct.pixels, nothing.pixels); // something was drawn
    EXPECT_TRUE(run(Way::Compiled, body, calls, between) == direct) << "compiled";
    EXPECT_TRUE(run(Way::CompiledAndExecuted, body, calls, between) == direct)
        << "compiled and executed";
    EXPECT_TRUE(run(Way::Compiled, body, calls, between, true) ==
                run(Way::Direct, body, calls, between, true))
        << "feedback";
}

// A strip whose every vertex sets every attribute first (prepared).
void every_attribute() {
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 8; ++i) {
        const float x = -0.9f + 0.25f * static_cast<float>(i), y = (i % 2) ? 0.6f : -0.7f;
        glColor4f(0.1f * static_cast<float>(i), 1 - 0.1f * static_cast<float>(i), 0.5f, 0.8f);
        glSecondaryColor3f(0.05f * static_cast<float>(i), 0.1f, 0.2f);
        glNormal3f(std::sin(x), std::cos(y), 1);
        glTexCoord2f(x, y);
        glMultiTexCoord3f(GL_TEXTURE1, y, x, 0.5f);
        glFogCoordf(0.2f * static_cast<float>(i));
        glEdgeFlag(i % 3 != 0);
        glVertex3f(x, y, 0.1f * x);
    }
    glEnd();
}

TEST(ListBlocks, AttributesSetBeforeEveryVertexDrawAsTheCallsDo) {
    expect_same(every_attribute);
    expect_same(every_attribute, 2); // twice: the state after the first call is the block's
}

TEST(ListBlocks, AttributesTheBlockNeverSetsTakeTheirValuesAtReplay) {
    const auto body = [] {
        glBegin(GL_TRIANGLES);
        glVertex2f(-0.9f, -0.9f);
        glVertex2f(0.9f, -0.8f);
        glVertex2f(0.0f, 0.9f);
        glEnd();
    };
    // A different colour, normal, fog coordinate and edge flag before each call.
    expect_same(body, 3, [](int k) {
        glColor3f(0.3f * static_cast<float>(k), 0.8f, 0.2f);
        glNormal3f(0.2f * static_cast<float>(k), 0.1f, 1);
        glFogCoordf(0.5f * static_cast<float>(k));
        glEdgeFlag(k != 1);
        glPolygonMode(GL_FRONT_AND_BACK, k >= 1 ? GL_LINE : GL_FILL);
    });
}

TEST(ListBlocks, SomeAttributesOnceBeforeTheFirstVertexOthersTakenAtReplay) {
    const auto body = [] {
        glNormal3f(0, 0, 1); // outside the block: a command of its own
        glBegin(GL_QUADS);
        glColor3f(0.9f, 0.2f, 0.1f);
        glVertex2f(-0.8f, -0.8f);
        glVertex2f(0.8f, -0.8f);
        glColor3f(0.1f, 0.2f, 0.9f);
        glVertex2f(0.8f, 0.8f);
        glVertex2f(-0.8f, 0.8f);
        glEnd();
    };
    expect_same(body, 2, [](int k) {
        glShadeModel(k == 0 ? GL_FLAT : GL_SMOOTH); // flat quads with varying colours
        glFogCoordf(0.7f);
    });
}

TEST(ListBlocks, BlocksThatReplayCallByCallDrawAsTheCallsDo) {
    // A colour first set after the first vertex: that vertex takes the colour current at replay.
    expect_same(
        [] {
            glBegin(GL_TRIANGLES);
            glVertex2f(-0.9f, -0.9f);
            glColor3f(0.2f, 0.9f, 0.4f);
            glVertex2f(0.9f, -0.8f);
            glVertex2f(0.0f, 0.9f);
            glEnd();
        },
        2, [](int k) { glColor3f(0.9f, 0.1f * static_cast<float>(k), 0.1f); });
    // glMaterial inside the block.
    expect_same([] {
        glBegin(GL_TRIANGLES);
        glColor3f(0.5f, 0.5f, 0.5f);
        glVertex2f(-0.9f, -0.9f);
        const GLfloat red[4] = {1, 0, 0, 1};
        glMaterialfv(GL_FRONT, GL_SPECULAR, red);
        glVertex2f(0.9f, -0.8f);
        glVertex2f(0.0f, 0.9f);
        glEnd();
    });
}

TEST(ListBlocks, ErrorsInsideABlockHappenAtReplayAsTheyWould) {
    expect_same([] {
        glBegin(GL_TRIANGLES);
        glMultiTexCoord2f(GL_TEXTURE0 + 9, 0, 0); // INVALID_ENUM
        glVertex2f(-0.9f, -0.9f);
        glVertex2f(0.9f, -0.8f);
        glVertex2f(0.0f, 0.9f);
        glEnd();
    });
}

TEST(ListBlocks, AListCalledInsideBeginEndRunsItsCalls) {
    // The list's glBegin is an error there, its vertices join the open primitive and its glEnd
    // ends it; the rest are errors or ignored, as for the calls themselves.
    const auto block = [] {
        glBegin(GL_TRIANGLES);
        glColor3f(0.9f, 0.3f, 0.1f);
        glVertex2f(0.9f, -0.8f);
        glEnd();
    };
    const auto around = [](const std::function<void()>& inside) {
        glBegin(GL_TRIANGLES);
        glVertex2f(-0.9f, -0.9f);
        glVertex2f(-0.9f, 0.9f);
        glVertex2f(0.9f, 0.9f);
        glVertex2f(-0.5f, -0.9f);
        inside();
        glVertex2f(0.0f, 0.9f);
        glEnd();
    };
    const Outcome direct = in_context([&] { around(block); });
    const Outcome listed = in_context([&] {
        glNewList(1, GL_COMPILE);
        block();
        glEndList();
        around([] { glCallList(1); });
    });
    EXPECT_FALSE(direct.errors.empty());
    EXPECT_TRUE(direct == listed);
}

TEST(ListBlocks, ABlockSplitAcrossTwoListsRunsAsItsCalls) {
    const auto first = [] {
        glBegin(GL_TRIANGLES);
        glColor3f(0.2f, 0.9f, 0.3f);
        glVertex2f(-0.9f, -0.9f);
        glVertex2f(0.9f, -0.8f);
    };
    const auto second = [] {
        glColor3f(0.9f, 0.2f, 0.3f);
        glVertex2f(0.0f, 0.9f);
        glEnd();
    };
    const Outcome direct = in_context([&] {
        first();
        second();
    });
    const Outcome listed = in_context([&] {
        glNewList(1, GL_COMPILE);
        first();
        glEndList();
        glNewList(2, GL_COMPILE);
        second();
        glEndList();
        glCallList(1);
        glCallList(2);
    });
    EXPECT_TRUE(direct == listed);
    EXPECT_NE(direct.pixels, in_context([] {}).pixels);
}

} // namespace
} // namespace candela::test
