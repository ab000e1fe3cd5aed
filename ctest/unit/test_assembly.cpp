// Primitive assembly of legacy GL (2.3.3, 2.3.4): counts (exercise 2.4.16) and provoking vertices.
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
