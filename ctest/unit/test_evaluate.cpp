// GL's evaluators on the CPU (common/ff/evaluate, course 8.2.2; OpenGL 2.1, 5.1): the blocks a
// glEvalCoord or glEvalMesh draw makes, with values worked out by hand.
#include <gtest/gtest.h>

#include "common/ff/evaluate.hpp"

using namespace lab::ff;

namespace {
// glMap1f (GL_MAP1_VERTEX_3, 0, 1, 3, order, points).
Map curve(std::vector<float> points, int order) {
  Map m;
  m.target = gl::Map1Vertex3;
  m.uorder = order;
  m.points = std::move(points);
  return m;
}
}  // namespace

TEST(Evaluate, QuadraticCurveAtItsMiddle) {
  // B(1/2) of (0,0) (1,2) (2,0) is (1/4)(0,0) + (1/2)(1,2) + (1/4)(2,0) = (1, 1).
  Evaluator e;
  e.maps = {curve({0, 0, 0, 1, 2, 0, 2, 0, 0}, 3)};
  e.grid = false;
  e.mode = gl::Points;
  e.coords = {{0.5f, 0}};
  const Evaluated r = evaluate(e);
  ASSERT_EQ(r.blocks.size(), 1u);
  EXPECT_EQ(r.blocks[0].mode, gl::Points);
  ASSERT_EQ(r.blocks[0].vertices.size(), 1u);
  EXPECT_FLOAT_EQ(r.blocks[0].vertices[0].position.x, 1);
  EXPECT_FLOAT_EQ(r.blocks[0].vertices[0].position.y, 1);
  EXPECT_FLOAT_EQ(r.blocks[0].vertices[0].position.w, 1);
  EXPECT_FALSE(r.color || r.normal || r.tex);
}

TEST(Evaluate, MapGrid1StepsTheParameter) {
  // glMapGrid1f (4, 0, 1); glEvalMesh1 (GL_LINE, 0, 4) over the segment (0,0,0)-(2,0,0): one line
  // strip through x = 0, 0.5, 1, 1.5, 2; glEvalMesh1 (GL_POINT, 1, 3): three points.
  Evaluator e;
  e.maps = {curve({0, 0, 0, 2, 0, 0}, 2)};
  e.nu = 4;
  e.meshMode = gl::Line;
  Evaluated r = evaluate(e);
  ASSERT_EQ(r.blocks.size(), 1u);
  EXPECT_EQ(r.blocks[0].mode, gl::LineStrip);
  ASSERT_EQ(r.blocks[0].vertices.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_FLOAT_EQ(r.blocks[0].vertices[size_t(i)].position.x, 0.5f * float(i));
  e.meshMode = gl::Point;
  e.i1 = 1;
  e.i2 = 3;
  r = evaluate(e);
  ASSERT_EQ(r.blocks[0].vertices.size(), 3u);
  EXPECT_EQ(r.blocks[0].mode, gl::Points);
  EXPECT_FLOAT_EQ(r.blocks[0].vertices[0].position.x, 0.5f);
}

TEST(Evaluate, SurfaceMeshAndAutoNormal) {
  // The bilinear patch (0,0,0) (2,0,0) / (0,2,0) (2,2,0): u along x, v along y, so
  // GL_AUTO_NORMAL's dp/du x dp/dv points along +z. glEvalMesh2 (GL_FILL) on a 1 x 1 grid is one
  // triangle strip: (u0,v0), (u0,v1), (u1,v0), (u1,v1).
  Evaluator e;
  Map m;
  m.target = gl::Map2Vertex3;
  m.uorder = 2;
  m.vorder = 2;
  m.points = {0, 0, 0, 0, 2, 0, 2, 0, 0, 2, 2, 0};  // u-major: P(u0,v0) P(u0,v1) P(u1,v0) P(u1,v1)
  e.maps = {m};
  e.autoNormal = true;
  e.nu = e.nv = 1;
  e.meshMode = gl::Fill;
  const Evaluated r = evaluate(e);
  ASSERT_EQ(r.blocks.size(), 1u);
  EXPECT_EQ(r.blocks[0].mode, gl::TriangleStrip);
  ASSERT_EQ(r.blocks[0].vertices.size(), 4u);
  EXPECT_TRUE(r.normal);
  const glm::vec4 want[4] = {{0, 0, 0, 1}, {0, 2, 0, 1}, {2, 0, 0, 1}, {2, 2, 0, 1}};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(r.blocks[0].vertices[i].position, want[i]) << i;
    EXPECT_EQ(r.blocks[0].vertices[i].normal, glm::vec3(0, 0, 1)) << i;
  }
}

TEST(Evaluate, NoVertexMapDrawsNothing) {
  Evaluator e;
  Map c;
  c.target = gl::Map1Color4;
  c.points = {1, 0, 0, 1, 0, 0, 1, 1};
  e.maps = {c};
  EXPECT_TRUE(evaluate(e).blocks.empty());
}
