// Texture rules on the CPU (common/texture) against GL's definitions worked out by hand, and CPU
// probes of the textures references.
#include <gtest/gtest.h>

#include "common/image/image.hpp"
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

namespace {
Image load(const std::string& scene) {
  Image img;
  EXPECT_TRUE(readImage(std::string(LAB_REFERENCE_DIR) + "/textures/" + scene + ".png", img).ok) << scene;
  return img;
}
glm::ivec3 px(const Image& img, int x, int y) {  // window coordinates, origin bottom-left
  const uint8_t* p = img.at(x, img.height - 1 - y);
  return {p[0], p[1], p[2]};
}
glm::ivec3 texel(const Texels& t, int i, int j) { const uint8_t* p = t.at(i, j); return {p[0], p[1], p[2]}; }
}  // namespace

TEST(TextureProbes, OneDimensionalBarsShowEachTexel) {
  Image img = load("texture1d");
  const Texels row = rainbow1D(8);
  // Top bar: x 60..740 carries s 0..1, nearest: texel i covers x in [60 + 85 i, 60 + 85 (i + 1)).
  for (int i = 0; i < 8; ++i) EXPECT_EQ(px(img, 60 + 85 * i + 42, 500), texel(row, i, 0)) << "texel " << i;
  // GL_REPEAT bar (y 350..410): s from -1 to 2: at s = -0.5 + i / 8 ... texel (i + 4) mod 8.
  for (int i = 0; i < 8; ++i) {
    const float s = -1.0f + (float(i) + 0.5f) / 8.0f;
    const int x = int(60 + 680 * (s + 1) / 3);
    EXPECT_EQ(px(img, x, 380), texel(row, nearestIndex(Repeat, s, 8), 0)) << "repeat at s=" << s;
  }
  // GL_CLAMP_TO_EDGE bar (y 230..290) at s = -0.8 and 1.8: the end texels.
  EXPECT_EQ(px(img, int(60 + 680 * 0.2f / 3), 260), texel(row, 0, 0));
  EXPECT_EQ(px(img, int(60 + 680 * 2.8f / 3), 260), texel(row, 7, 0));
}

TEST(TextureProbes, SubImageLandsAtItsOffsetFromTheBottomLeft) {
  Image img = load("subimage");
  // The 32 x 32 texture on 400 x 400 pixels from (200, 60): 12.5 pixels per texel. The block
  // (8 x 4 at (4, 20)) covers x 250..350 and y 310..360; its bottom row (y 310..322) is red.
  EXPECT_EQ(px(img, 300, 340), glm::ivec3(250, 210, 40));
  EXPECT_EQ(px(img, 300, 315), glm::ivec3(230, 60, 40));
  EXPECT_NE(px(img, 300, 370), glm::ivec3(250, 210, 40));
  EXPECT_NE(px(img, 240, 340), glm::ivec3(250, 210, 40));
}

TEST(TextureProbes, WorkedExampleUsesTwoThirdsOfTheTexture) {
  Image img = load("worked_example");
  // The top edge of ABCD (y = 530) shows texture row t = 2/3 (21.33): a content row, not black;
  // the naive quad (y 60..260, t up to 1) shows black above t = 22/32.
  EXPECT_NE(px(img, 400, 528), glm::ivec3(0, 0, 0));
  EXPECT_EQ(px(img, 400, 255), glm::ivec3(0, 0, 0));
  EXPECT_NE(px(img, 400, 180), glm::ivec3(0, 0, 0));
}
