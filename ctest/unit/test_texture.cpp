// Texture rules on the CPU (common/math/texture) against GL's definitions worked out by hand (the
// textures references' probes are ctest/probes/textures.cpp).
#include <gtest/gtest.h>

#include "common/math/texture.hpp"

using namespace lab;
using namespace lab::tex;

TEST(Wrap, NearestIndices) {
  // 8 texels: s = 1.3 -> floor(10.4) = 10 -> repeat 2, mirrored 5 (10 mod 16 = 10 -> 15 - 10),
  // clamp-to-edge 7, clamp-to-border: the border (-1), GL_CLAMP: s clamped to 1 -> texel 7.
  EXPECT_EQ(nearestIndex(Repeat, 1.3f, 8), 2);
  EXPECT_EQ(nearestIndex(MirroredRepeat, 1.3f, 8), 5);
  EXPECT_EQ(nearestIndex(ClampToEdge, 1.3f, 8), 7);
  EXPECT_EQ(nearestIndex(ClampToBorder, 1.3f, 8), -1);
  EXPECT_EQ(nearestIndex(Clamp, 1.3f, 8), 7);
  EXPECT_EQ(nearestIndex(Repeat, -0.3f, 8), 5);  // floor(-2.4) = -3 -> 5
  EXPECT_EQ(nearestIndex(Clamp, -0.3f, 8), 0);
}

TEST(Wrap, LinearClampBlendsHalfTheBorderAtTheEdge) {
  // GL_CLAMP at s >= 1: u = 8 - 0.5 = 7.5: taps 7 and 8 (the border), weight 0.5.
  LinearTaps t = linearTaps(Clamp, 1.7f, 8);
  EXPECT_EQ(t.i0, 7);
  EXPECT_EQ(t.i1, -1);
  EXPECT_FLOAT_EQ(t.beta, 0.5f);
  Texels row = Texels::filled(8, 1, {200, 100, 50, 255});
  glm::vec4 c = sample(row, Clamp, Clamp, Linear, {1.7f, 0.5f}, {0, 0, 0, 1});
  EXPECT_NEAR(c.r, 100.0f / 255.0f, 1e-5f);
  // GL_CLAMP_TO_EDGE never sees the border.
  EXPECT_NEAR(sample(row, ClampToEdge, ClampToEdge, Linear, {1.7f, 0.5f}).r, 200.0f / 255.0f, 1e-5f);
}

TEST(Mipmaps, LevelsHalveToOneTexel) {
  auto levels = mipmaps(checker(8, 4, 8, {255, 255, 255, 255}, {0, 0, 0, 255}));
  ASSERT_EQ(levels.size(), 4u);  // 8x4, 4x2, 2x1, 1x1
  EXPECT_EQ(levels[1].width, 4);
  EXPECT_EQ(levels[1].height, 2);
  EXPECT_EQ(levels.back().width, 1);
  EXPECT_EQ(levels.back().height, 1);
  EXPECT_EQ(levels[1].at(0, 0)[0], 128);  // (255 + 0 + 0 + 255 + 2) / 4
}

TEST(Affine, Exercise742) {
  // Solved by hand: s = -0.075 x + 0.0625 y + 0.3625, t = -0.1 x + 0.05 y + 0.85.
  const glm::dvec2 model[3] = {{8, 7}, {6, 11}, {13, 13}}, tex[3] = {{0.2, 0.4}, {0.6, 0.8}, {0.2, 0.2}};
  Affine2 m;
  ASSERT_TRUE(affineFromPoints(model, tex, m));
  glm::dvec2 st = m({10, 11});
  EXPECT_NEAR(st.x, 0.3, 1e-12);
  EXPECT_NEAR(st.y, 0.4, 1e-12);
  EXPECT_NEAR(m.m[0][0], -0.075, 1e-12);
  EXPECT_NEAR(m.m[2][1], 0.85, 1e-12);
  const glm::dvec2 collinear[3] = {{0, 0}, {1, 1}, {2, 2}};
  EXPECT_FALSE(affineFromPoints(collinear, tex, m));
}
