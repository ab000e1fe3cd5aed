// Primitive assembly of legacy GL (2.3.3, 2.3.4; GL 2.1 3.3-3.5): counts (exercise 2.4.16), provoking
// vertices, and the rules the modern renderer assembles points, lines and polygons by.
#include <gtest/gtest.h>

#include "common/math/assembly.hpp"

using namespace lab;
using namespace lab::legacy_mode;

TEST(Assembly, Exercise2416) {
  auto c = countPrimitives(Triangles, 40);
  EXPECT_EQ(c.triangles, 13);
  EXPECT_EQ(c.unused, 1);
}

TEST(Assembly, Counts) {
  EXPECT_EQ(countPrimitives(Lines, 5).lines, 2);
  EXPECT_EQ(countPrimitives(Lines, 5).unused, 1);
  EXPECT_EQ(countPrimitives(LineStrip, 5).lines, 4);
  EXPECT_EQ(countPrimitives(LineLoop, 5).lines, 5);
  EXPECT_EQ(countPrimitives(TriangleStrip, 6).triangles, 4);
  EXPECT_EQ(countPrimitives(TriangleFan, 6).triangles, 4);
  EXPECT_EQ(countPrimitives(Quads, 9).polygons, 2);
  EXPECT_EQ(countPrimitives(Quads, 9).unused, 1);
  EXPECT_EQ(countPrimitives(QuadStrip, 8).polygons, 3);
  EXPECT_EQ(countPrimitives(QuadStrip, 9).unused, 1);
  EXPECT_EQ(countPrimitives(Polygon, 6).triangles, 4);
  EXPECT_EQ(countPrimitives(Polygon, 2).polygons, 0);
}

TEST(Assembly, ProvokingVerticesOfTable212) {
  // 0-based: the GL spec's 1-based table, minus one.
  EXPECT_EQ(provokingVertex(Lines, 1, 4), 3);
  EXPECT_EQ(provokingVertex(LineStrip, 0, 4), 1);
  EXPECT_EQ(provokingVertex(LineLoop, 3, 4), 0);  // the closing segment: vertex 1
  EXPECT_EQ(provokingVertex(Triangles, 1, 6), 5);
  EXPECT_EQ(provokingVertex(TriangleStrip, 2, 6), 4);
  EXPECT_EQ(provokingVertex(TriangleFan, 0, 6), 2);
  EXPECT_EQ(provokingVertex(Quads, 1, 8), 7);
  EXPECT_EQ(provokingVertex(QuadStrip, 1, 8), 5);
  EXPECT_EQ(provokingVertex(Polygon, 0, 6), 0);
}

// The renderer's CPU assembly (common/ff/modern_assembly.cpp) takes its rules from these.
TEST(Assembly, TrianglesAndQuadsOfEachMode) {
  EXPECT_EQ(triangleVertices(Triangles, 1), (std::array<int, 3>{3, 4, 5}));
  EXPECT_EQ(triangleVertices(TriangleFan, 2), (std::array<int, 3>{0, 3, 4}));
  EXPECT_EQ(triangleVertices(TriangleStrip, 2), (std::array<int, 3>{2, 3, 4}));
  // An odd strip triangle (v1, v2, v3) is drawn v2, v1, v3: every triangle turns the same way.
  EXPECT_EQ(triangleVertices(TriangleStrip, 1), (std::array<int, 3>{2, 1, 3}));
  EXPECT_EQ(quadVertices(Quads, 1), (std::array<int, 4>{4, 5, 6, 7}));
  // Quad-strip quad 1 is v2 v3 v5 v4 (0-based), around the quad, not zig-zag.
  EXPECT_EQ(quadVertices(QuadStrip, 1), (std::array<int, 4>{2, 3, 5, 4}));
}

TEST(Assembly, PointSquaresCentreOnPixelCentresOrCorners) {
  // Odd width: the centre of the pixel the vertex is in; even width: the nearest pixel corner.
  EXPECT_EQ(pointCentre({10.3f, 20.7f}, 1), glm::vec2(10.5f, 20.5f));
  EXPECT_EQ(pointCentre({10.3f, 20.7f}, 3), glm::vec2(10.5f, 20.5f));
  EXPECT_EQ(pointCentre({10.3f, 20.7f}, 2), glm::vec2(10, 21));
  EXPECT_EQ(pointCentre({10.3f, 20.7f}, 2.4f), glm::vec2(10, 21));  // the size is rounded: 2
  EXPECT_EQ(pointCentre({10.3f, 20.7f}, 0.2f), glm::vec2(10.5f, 20.5f));  // at least one pixel
  // 99.99999 is 100 after the 1/256-pixel snap: the point lies in pixel 100, not 99.
  EXPECT_EQ(pointCentre({99.99999f, 5.2f}, 1), glm::vec2(100.5f, 5.5f));
}

TEST(Assembly, WideAndStippledLinesFollowTheMajorAxis) {
  // x-major (10 across, 3 up): the wide line's edges are half the width above and below.
  EXPECT_EQ(wideLineOffset({0, 0}, {10, 3}, 3), glm::vec2(0, 1.5f));
  EXPECT_EQ(wideLineOffset({0, 0}, {3, -10}, 4), glm::vec2(2, 0));  // y-major: left and right
  EXPECT_EQ(wideLineOffset({0, 0}, {5, 5}, 2.4f), glm::vec2(0, 1));  // a diagonal counts as x-major; width 2
  EXPECT_FLOAT_EQ(stippleLength({0, 0}, {10, -3}), 10);
  EXPECT_FLOAT_EQ(stippleLength({1, 1}, {-2, 9}), 8);
}

TEST(Assembly, FacingAndCulling) {
  const glm::vec2 ccw[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, cw[3] = {{0, 0}, {0, 2}, {2, 0}};
  EXPECT_FLOAT_EQ(signedArea(ccw, 4), 2);  // twice the unit square's area
  EXPECT_FLOAT_EQ(signedArea(cw, 3), -4);
  constexpr unsigned front = 0x0404, back = 0x0405, both = 0x0408;
  EXPECT_FALSE(culled(true, true, back));
  EXPECT_TRUE(culled(false, true, back));
  EXPECT_TRUE(culled(true, true, front));
  EXPECT_TRUE(culled(true, true, both));
  EXPECT_FALSE(culled(false, false, both));  // GL_CULL_FACE disabled: nothing is culled
}
