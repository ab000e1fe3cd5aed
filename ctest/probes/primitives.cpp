// CPU probes: pixels of the committed reference images, predicted from the course's formulas
// and OpenGL's rasterization rules without any GL. A reference that drifts fails here even if
// someone re-blessed it.
#include <gtest/gtest.h>

#include <cmath>

#include "common/math/assembly.hpp"
#include "ctest/probes/probes.hpp"
#include "common/math/raster.hpp"

using namespace lab;

namespace {
using lab::test::pixel;
Image load(const std::string& scene) { return lab::test::reference("primitives", scene); }
glm::ivec3 c255(float r, float g, float b) {
  return {int(std::lround(r * 255)), int(std::lround(g * 255)), int(std::lround(b * 255))};
}
const glm::ivec3 kWhite{255, 255, 255};
// GL leaves the float-to-8-bit rounding of an exact half (0.3 * 255 = 76.5) to the
// implementation: colours are compared within one level.
bool near(const glm::ivec3& a, const glm::ivec3& b) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(a[i] - b[i]) > 1) return false;
  return true;
}
// A line along y = Y (an integer: a pixel edge) lights row Y - 1 or row Y, by the rasterizer's
// tie rule; probe both.
bool inkAt(const Image& img, int x, int y, const glm::ivec3& ink) {
  return near(pixel(img, x, y), ink) || near(pixel(img, x, y - 1), ink);
}
}  // namespace

TEST(PrimitivesProbes, IntroPointsAndLines) {
  Image img = load("intro");
  ASSERT_EQ(img.width, 1200);
  ASSERT_EQ(img.height, 700);
  // gluOrtho2D(0, 1200, 0, 700) is one unit per pixel: a size-1 point at (x, y) lights pixel (x, y).
  for (auto p : {std::pair{20, 20}, {21, 21}, {22, 22}, {23, 23}, {24, 24}, {27, 27}, {100, 100}})
    EXPECT_EQ(pixel(img, p.first, p.second), (glm::ivec3(0, 0, 255))) << p.first;
  EXPECT_EQ(pixel(img, 25, 25), kWhite);  // no point there
  // The red strip passes (100, 50) on its first segment y = x / 2; the green segment (500, 450).
  EXPECT_EQ(pixel(img, 100, 50), (glm::ivec3(255, 0, 0)));
  EXPECT_EQ(pixel(img, 500, 450), (glm::ivec3(0, 255, 0)));
  // GL_LINES joins P1P2 and P3P4 only: nothing on the would-be middle segment (600,500)-(700,520).
  EXPECT_EQ(pixel(img, 650, 510), kWhite);
}

TEST(PrimitivesProbes, RasterCellsAreBresenhamsPixels) {
  Image img = load("raster");
  // rasterGrid for figure 2.2 on 800x600: 13 x 11 cells of 44 px, origin so the grid is centred.
  const int cols = 13, rows = 11, top = 60, bottom = 50;
  const int cell = std::min((800 - 40) / cols, (600 - top - bottom) / rows);
  ASSERT_EQ(cell, 44);
  const int originX = (800 - cell * cols) / 2 - 9 * cell, originY = bottom + ((600 - top - bottom) - cell * rows) / 2 - 19 * cell;
  auto chosen = raster::lineBresenham(10, 20, 20, 28);
  const auto red = c255(0.95f, 0.25f, 0.2f);
  for (int x = 10; x <= 20; ++x)
    for (int y = 20; y <= 28; ++y) {
      bool on = std::find(chosen.begin(), chosen.end(), raster::Pixel{x, y}) != chosen.end();
      // Probe a quarter of the way into the cell: away from the grid lines and the ideal segment.
      auto c = pixel(img, originX + x * cell + cell / 4, originY + y * cell + 3 * cell / 4);
      if (on) EXPECT_EQ(c, red) << x << "," << y;
      else EXPECT_NE(c, red) << x << "," << y;
    }
}

TEST(PrimitivesProbes, PolygonsFlatColoursFollowTheProvokingVertex) {
  Image img = load("polygons");
  // GL_TRIANGLE_STRIP panel at (260, 270): vertices (20 + 40 i, i odd ? 140 : 50). Triangle k's
  // colour is palette[k]; probe each centroid.
  const glm::ivec3 palette[4] = {c255(0.85f, 0.2f, 0.2f), c255(0.2f, 0.6f, 0.9f), c255(0.3f, 0.75f, 0.3f),
                                         c255(0.95f, 0.7f, 0.1f)};
  for (int k = 0; k < 4; ++k) {
    double cx = 0, cy = 0;
    for (int i = k; i < k + 3; ++i) { cx += 20 + 40 * i; cy += i % 2 ? 140 : 50; }
    EXPECT_TRUE(near(pixel(img, 260 + int(cx / 3), 270 + int(cy / 3)), palette[k])) << "strip triangle " << k;
  }
  // 40 vertices in GL_TRIANGLES would make 13 triangles (the label is drawn from the same count).
  EXPECT_EQ(countPrimitives(legacy_mode::Triangles, 40).triangles, 13);
}

TEST(PrimitivesProbes, ShadingFlatQuadsAndPolygon) {
  Image img = load("shading");
  // GL_QUADS: the provoking vertex is the 4th: quad 1 is yellow, quad 2 green; GL_POLYGON: the 1st (red).
  EXPECT_TRUE(near(pixel(img, 510, 130), c255(0.95f, 0.8f, 0)));
  EXPECT_TRUE(near(pixel(img, 520, 245), c255(0, 0.75f, 0)));
  EXPECT_TRUE(near(pixel(img, 760, 190), c255(1, 0, 0)));
}

TEST(PrimitivesProbes, FacesFrontFilledBackOutlined) {
  Image img = load("faces");
  const auto blue = c255(0.2f, 0.45f, 0.85f);
  EXPECT_TRUE(near(pixel(img, 80, 120), blue));     // CCW square: front, GL_FILL
  EXPECT_EQ(pixel(img, 480, 120), kWhite);          // CW square: back, GL_LINE: hollow
  EXPECT_TRUE(near(pixel(img, 460, 200), blue));    // ... but its edge x = 460 is drawn (2 px wide)
}

TEST(PrimitivesProbes, LineStippleBitsComeLowestFirst) {
  Image img = load("stipple");
  // Row 0: glLineStipple(1, 0x00FF) on the strip from (330, 350): fragments 0-7 on, 8-15 off.
  const auto ink = c255(0.1f, 0.1f, 0.5f);
  for (int s = 0; s < 16; ++s) EXPECT_EQ(inkAt(img, 330 + s, 350, ink), s < 8) << "fragment " << s;
  // Row 1 (y = 288): factor 2 doubles each bit: 16 on, 16 off.
  EXPECT_TRUE(inkAt(img, 330 + 15, 288, ink));
  EXPECT_FALSE(inkAt(img, 330 + 16, 288, ink));
  // Row 2: 0x0C0F = bits 0-3 and 10-11: fragments 0-3 on, 4-9 off, 10-11 on, 12-15 off.
  for (int s = 0; s < 16; ++s) EXPECT_EQ(inkAt(img, 330 + s, 226, ink), s < 4 || s == 10 || s == 11) << "0x0C0F fragment " << s;
}

TEST(PrimitivesProbes, PolygonStippleFollowsWindowCoordinates) {
  Image img = load("polygon_stipple");
  // The checker mask: bit set where (row / 4 + col / 4) is even; the rectangle spans 360..600.
  const auto fill = c255(0.8f, 0.3f, 0.1f);
  for (int y = 100; y < 108; ++y)
    for (int x = 400; x < 408; ++x) {
      bool on = ((y % 32) / 4 + (x % 32) / 4) % 2 == 0;
      EXPECT_EQ(near(pixel(img, x, y), fill), on) << x << "," << y;
    }
}

TEST(PrimitivesProbes, PointSizesCoverSquares) {
  Image img = load("points");
  // glPointSize(10) at (600, 220): an even size is centred at (floor(x + 1/2), floor(y + 1/2)),
  // so it covers x in [595, 604] and y in [215, 224].
  const glm::ivec3 blue{0, 0, 255};
  EXPECT_EQ(pixel(img, 595, 215), blue);
  EXPECT_EQ(pixel(img, 604, 224), blue);
  EXPECT_EQ(pixel(img, 594, 220), kWhite);
  EXPECT_EQ(pixel(img, 605, 220), kWhite);
  // glPointSize(5) at (400, 220): odd, centred at (400.5, 220.5): x in [398, 402].
  EXPECT_EQ(pixel(img, 398, 220), blue);
  EXPECT_EQ(pixel(img, 402, 220), blue);
  EXPECT_EQ(pixel(img, 397, 220), kWhite);
}

TEST(PrimitivesProbes, NonconvexPiecesAreGlsPromiseAndTheFanIsMesas) {
  Image img = load("nonconvex");
  ASSERT_EQ(img.width, 1000);
  ASSERT_EQ(img.height, 520);
  const auto blue = c255(0.55f, 0.7f, 0.95f), orange = c255(0.95f, 0.7f, 0.3f), green = c255(0.5f, 0.8f, 0.5f);
  // The dart (0,0) (3,1) (6,0) (3,4), 32 px a unit, from (30, 260) and, in pieces, from (280, 260):
  // P2 = (376, 292) is its reflex vertex. (376, 272) lies in the notch under P2, outside the dart:
  // the convex pieces leave it white.
  EXPECT_EQ(pixel(img, 376, 272), kWhite);
  // The pieces (P1 P2 P4) orange and (P2 P3 P4) green, probed at their centroids (344, 313), (408, 313).
  EXPECT_TRUE(near(pixel(img, 344, 313), orange));
  EXPECT_TRUE(near(pixel(img, 408, 313), green));
  // The same notch on the left, in the GL_POLYGON: Mesa's fan from P1 covers (P1 P3 P4), so it is
  // filled. GL does not promise this pixel; the reference is Mesa's (llvmpipe and softpipe agree).
  EXPECT_TRUE(near(pixel(img, 126, 272), blue));
  // The pentagram of radius 100 about (865, 330), P1 at the top: its inner pentagon's centre green,
  // the top tip's triangle (865, 430), (865 +- 22.45, 360.9) orange at its centroid (865, 384).
  EXPECT_TRUE(near(pixel(img, 865, 330), green));
  EXPECT_TRUE(near(pixel(img, 865, 384), orange));
  // Outside the star between two tips (60 px from the centre, straight down and at 126 degrees;
  // the inner vertices are 38.2 px out): white in the pieces.
  EXPECT_EQ(pixel(img, 865, 270), kWhite);
  EXPECT_EQ(pixel(img, 830, 378), kWhite);
  // Mesa's fan of the left star: triangles (P1 P2 P3), (P1 P3 P4), (P1 P4 P5) cover the notch at
  // 126 degrees but not the one straight down.
  EXPECT_TRUE(near(pixel(img, 590, 378), blue));
  EXPECT_EQ(pixel(img, 625, 270), kWhite);
  EXPECT_TRUE(near(pixel(img, 625, 330), blue));
}

// Every KitScene::probes() point found in its reference: vertex_forms' 24 cells each show Example
// 2.2's three points where their own gluOrtho2D (30, 110, 70, 160) puts them, whatever the form.
TEST(PrimitivesProbes, EveryScenesProbesAreInTheirReferences) {
  const auto [scenes, probes] = lab::test::probeEveryScene("primitives");
  EXPECT_EQ(scenes, 13);
  EXPECT_EQ(probes, 24 * 3);
}

LAB_LABELS_IN_ROMANIAN_TEST(PrimitivesProbes)
