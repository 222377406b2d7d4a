// ImmediateAttribute: the vertices of one Begin/End hold an attribute as a constant until a
// vertex brings another value (bit for bit), then as one value a vertex, the earlier vertices
// keeping the first value.
#include "gl/context.hpp"
#include "gl/immediate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace candela::gl {
namespace {

TEST(ImmediateAttribute, StaysAConstantWhileEveryVertexAgrees) {
    ImmediateAttribute a(4);
    for (std::size_t v = 0; v < 5; ++v) a.add(v, Vec4{0.25f, 0.5f, 0.75f, 1});
    const AttributeArray s = a.stream();
    EXPECT_EQ(s.data, nullptr);
    EXPECT_EQ(s.constant.y, 0.5f);
}

TEST(ImmediateAttribute, TheFirstDifferentVertexTurnsItIntoAnArray) {
    ImmediateAttribute a(4);
    a.add(0, Vec4{1, 2, 3, 4});
    a.add(1, Vec4{1, 2, 3, 4});
    a.add(2, Vec4{5, 6, 7, 8});
    a.add(3, Vec4{5, 6, 7, 8});
    const AttributeArray s = a.stream();
    ASSERT_NE(s.data, nullptr);
    EXPECT_EQ(s.size, 4);
    EXPECT_EQ(s.stride, 4u);
    const float want[16] = {1, 2, 3, 4, 1, 2, 3, 4, 5, 6, 7, 8, 5, 6, 7, 8};
    EXPECT_EQ(std::memcmp(s.data, want, sizeof want), 0);
    a.clear(); // the next Begin starts as a constant again
    a.add(0, Vec4{9, 9, 9, 9});
    EXPECT_EQ(a.stream().data, nullptr);
    EXPECT_EQ(a.stream().constant.x, 9.0f);
}

TEST(ImmediateAttribute, ComparesBitsAndKeepsItsComponentCount) {
    ImmediateAttribute zero(1);
    zero.add(0, Vec4{0.0f, 0, 0, 1});
    zero.add(1, Vec4{-0.0f, 0, 0, 1}); // -0 is another value
    ASSERT_NE(zero.stream().data, nullptr);
    EXPECT_EQ(zero.stream().size, 1);
    EXPECT_EQ(zero.stream().stride, 4u); // four floats a vertex
    EXPECT_TRUE(std::signbit(zero.stream().data[4]));
    ImmediateAttribute nan(1);
    const float q = std::numeric_limits<float>::quiet_NaN();
    nan.add(0, Vec4{q, 0, 0, 1});
    nan.add(1, Vec4{q, 0, 0, 1}); // the same NaN bits: still the constant
    EXPECT_EQ(nan.stream().data, nullptr);
    EXPECT_TRUE(std::isnan(nan.stream().constant.x));
    EXPECT_EQ(nan.stream().constant.w, 1.0f);
}

TEST(ImmediateAttribute, GivenComponentsAreComparedInPlaceAndTheRestIsTheFill) {
    // A normal: three floats given, w from the fill, as add() of the whole Vec4 would hold it.
    ImmediateAttribute given(4, Vec4{0, 0, 0, 0}), whole(4);
    const Vec3 normals[] = {{0, 0, 1}, {0, 0, 1}, {0.5f, -0.0f, 2}, {0.5f, -0.0f, 2}};
    for (std::size_t v = 0; v < 2; ++v) {
        given.add_given<sizeof(Vec3)>(v, &normals[v]);
        whole.add(v, Vec4{normals[v].x, normals[v].y, normals[v].z, 0});
    }
    EXPECT_EQ(given.stream().data, nullptr); // equal so far: one constant
    EXPECT_EQ(given.stream().constant.z, 1.0f);
    EXPECT_EQ(given.stream().constant.w, 0.0f);
    for (std::size_t v = 2; v < 4; ++v) {
        given.add_given<sizeof(Vec3)>(v, &normals[v]);
        whole.add(v, Vec4{normals[v].x, normals[v].y, normals[v].z, 0});
    }
    ASSERT_NE(given.stream().data, nullptr);
    ASSERT_NE(whole.stream().data, nullptr);
    EXPECT_EQ(std::memcmp(given.stream().data, whole.stream().data, 4 * 4 * sizeof(float)), 0);
    // One given float (a fog coordinate): the fill supplies (0, 0, 1) after it.
    ImmediateAttribute fog(1);
    const float c[] = {3.0f, 4.0f};
    fog.add_given<sizeof(float)>(0, &c[0]);
    fog.add_given<sizeof(float)>(1, &c[1]);
    ASSERT_NE(fog.stream().data, nullptr);
    EXPECT_EQ(fog.stream().data[4], 4.0f);
    EXPECT_EQ(fog.stream().data[7], 1.0f);
}

TEST(ImmediateAttribute, AVaryingTextureCoordinateIsKeptForVerticesThatDoNotTouchIt) {
    // add_vertex looks at the texture units only when a call touched one or one varies: once
    // unit 2 varies, every later vertex still takes its current value.
    Immediate im;
    im.begin(PrimitiveType::Points);
    CurrentAttributes c;
    c.tex_coord[2] = {1, 0, 0, 1};
    im.add_vertex({0, 0, 0, 1}, c);
    c.tex_coord[2] = {2, 0, 0, 1};
    im.touch(Immediate::kTexCoord0 << 2);
    im.add_vertex({1, 0, 0, 1}, c);
    im.add_vertex({2, 0, 0, 1}, c); // untouched: the value it holds
    c.normal = {0, 1, 0};
    im.touch(Immediate::kNormal);
    im.add_vertex({3, 0, 0, 1}, c); // another attribute touched
    const VertexStream s = im.end();
    ASSERT_EQ(s.vertex_count, 4u);
    ASSERT_NE(s.tex_coord[2].data, nullptr);
    const float* t = s.tex_coord[2].data;
    for (std::size_t v = 0; v < 4; ++v) EXPECT_EQ(t[4 * v], v == 0 ? 1.0f : 2.0f) << "vertex " << v;
    EXPECT_EQ(s.tex_coord[0].data, nullptr); // never varied: a constant
    im.begin(PrimitiveType::Points); // the next Begin: constants again, every unit looked at
    im.add_vertex({0, 0, 0, 1}, c);
    im.add_vertex({1, 0, 0, 1}, c);
    EXPECT_EQ(im.end().tex_coord[2].data, nullptr);
}

} // namespace
} // namespace candela::gl
