// CPU probes of the textures references: texels predicted by common/math/texture's wrap and
// filter rules, found where the course's texture coordinates put them.
#include <gtest/gtest.h>

#include "common/math/texture.hpp"
#include "ctest/probes/probes.hpp"

using namespace lab;
using namespace lab::tex;

namespace {
Image load(const std::string& scene) { return lab::test::reference("textures", scene); }
using lab::test::pixel;
glm::ivec3 texel(const Texels& t, int i, int j) { const uint8_t* p = t.at(i, j); return {p[0], p[1], p[2]}; }
}  // namespace

TEST(TexturesProbes, OneDimensionalBarsShowEachTexel) {
  Image img = load("texture1d");
  const Texels row = rainbow1D(8);
  // Top bar: x 60..740 carries s 0..1, nearest: texel i covers x in [60 + 85 i, 60 + 85 (i + 1)).
  for (int i = 0; i < 8; ++i) EXPECT_EQ(pixel(img, 60 + 85 * i + 42, 500), texel(row, i, 0)) << "texel " << i;
  // GL_REPEAT bar (y 350..410): s from -1 to 2: at s = -0.5 + i / 8 ... texel (i + 4) mod 8.
  for (int i = 0; i < 8; ++i) {
    const float s = -1.0f + (float(i) + 0.5f) / 8.0f;
    const int x = int(60 + 680 * (s + 1) / 3);
    EXPECT_EQ(pixel(img, x, 380), texel(row, nearestIndex(Repeat, s, 8), 0)) << "repeat at s=" << s;
  }
  // GL_CLAMP_TO_EDGE bar (y 230..290) at s = -0.8 and 1.8: the end texels.
  EXPECT_EQ(pixel(img, int(60 + 680 * 0.2f / 3), 260), texel(row, 0, 0));
  EXPECT_EQ(pixel(img, int(60 + 680 * 2.8f / 3), 260), texel(row, 7, 0));
}

TEST(TexturesProbes, SubImageLandsAtItsOffsetFromTheBottomLeft) {
  Image img = load("subimage");
  // The 32 x 32 texture on 400 x 400 pixels from (200, 60): 12.5 pixels per texel. The block
  // (8 x 4 at (4, 20)) covers x 250..350 and y 310..360; its bottom row (y 310..322) is red.
  EXPECT_EQ(pixel(img, 300, 340), glm::ivec3(250, 210, 40));
  EXPECT_EQ(pixel(img, 300, 315), glm::ivec3(230, 60, 40));
  EXPECT_NE(pixel(img, 300, 370), glm::ivec3(250, 210, 40));
  EXPECT_NE(pixel(img, 240, 340), glm::ivec3(250, 210, 40));
}

TEST(TexturesProbes, WorkedExampleUsesTwoThirdsOfTheTexture) {
  Image img = load("worked_example");
  // The top edge of ABCD (y = 530) shows texture row t = 2/3 (21.33): a content row, not black;
  // the naive quad (y 60..260, t up to 1) shows black above t = 22/32.
  EXPECT_NE(pixel(img, 400, 528), glm::ivec3(0, 0, 0));
  EXPECT_EQ(pixel(img, 400, 255), glm::ivec3(0, 0, 0));
  EXPECT_NE(pixel(img, 400, 180), glm::ivec3(0, 0, 0));
}

LAB_LABELS_IN_ROMANIAN_TEST(TexturesProbes)
