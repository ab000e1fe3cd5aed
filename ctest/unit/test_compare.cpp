// The comparator's metrics on small synthetic images: each failure rule fires on its own
// evidence and not on rasterizer-sized differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/image/compare.hpp"

using namespace lab;

static Image white(int w = 64, int h = 48) { return Image::blank(w, h, 0xffffffff); }
static void set(Image& img, int x, int y, uint8_t r, uint8_t g, uint8_t b) {
  uint8_t* p = img.at(x, y);
  p[0] = r; p[1] = g; p[2] = b; p[3] = 255;
}
static Image lineAt(int y, int w = 200, int h = 100) {
  Image img = white(w, h);
  for (int x = 20; x < 180; ++x) set(img, x, y, 0, 0, 255);
  return img;
}

TEST(Compare, IdenticalPasses) {
  Image a = lineAt(50);
  auto r = compareImages(a, a);
  EXPECT_EQ(r.verdict, CompareResult::Verdict::Pass);
  EXPECT_EQ(r.bad, 0);
  EXPECT_EQ(r.differing, 0);
  EXPECT_EQ(r.content, 160);
  EXPECT_EQ(r.psnr, 99.0);
}

TEST(Compare, OnePixelShiftIsForgiven) {
  auto r = compareImages(lineAt(50), lineAt(51));
  EXPECT_EQ(r.verdict, CompareResult::Verdict::Pass);
  EXPECT_EQ(r.bad, 0);
  EXPECT_EQ(r.forgiven, 320);
}

TEST(Compare, ThinLineMovedByFourPixelsFailsInAnEmptyPicture) {
  // 320 changed pixels of 20000 (1.6% of the image) but 100% of the drawn content.
  auto r = compareImages(lineAt(50), lineAt(54));
  EXPECT_EQ(r.verdict, CompareResult::Verdict::Fail);
  EXPECT_EQ(r.bad, 320);
  EXPECT_EQ(r.content, 320);
  EXPECT_NEAR(r.badFraction, 320.0 / 400.0, 1e-12);  // the minContent floor is 400
  EXPECT_EQ(r.largestCluster.pixels, 160);
  EXPECT_EQ(r.largestCluster.x0, 20);
  EXPECT_EQ(r.largestCluster.x1, 179);
}

TEST(Compare, PlusMinusOneNoisePasses) {
  Image a = white(), b = white();
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      set(a, x, y, uint8_t(100 + x), uint8_t(50 + y), 30);
      int n = (x * 7 + y * 3) % 3 - 1;  // -1, 0, +1
      set(b, x, y, uint8_t(100 + x + n), uint8_t(50 + y - n), uint8_t(30 + n));
    }
  auto r = compareImages(a, b);
  EXPECT_EQ(r.verdict, CompareResult::Verdict::Pass);
  EXPECT_EQ(r.bad, 0);
  EXPECT_EQ(r.channel[0].maxAbs, 1);
  EXPECT_LT(std::fabs(r.channel[0].meanSigned), 0.75);
}

TEST(Compare, SmallGlobalShiftFailsOnTheMeanAlone) {
  // +2 on red everywhere: within the per-pixel threshold, but a systematic shift.
  Image a = white(), b = white();
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) { set(a, x, y, 120, 80, 40); set(b, x, y, 122, 80, 40); }
  auto r = compareImages(a, b);
  EXPECT_EQ(r.bad, 0);
  EXPECT_EQ(r.content, 0);  // every pixel is the (shifted) background
  EXPECT_DOUBLE_EQ(r.channel[0].meanSignedAll, 2.0);
  EXPECT_EQ(r.verdict, CompareResult::Verdict::Fail);
  EXPECT_NE(r.reason.find("mean R shift +2.00 levels over the whole image"), std::string::npos) << r.reason;
}

TEST(Compare, EightLevelsOnOneChannelFails) {
  Image a = white(), b = white();
  for (int y = 10; y < 30; ++y)
    for (int x = 10; x < 50; ++x) { set(a, x, y, 200, 100, 50); set(b, x, y, 200, 108, 50); }
  auto r = compareImages(a, b);
  EXPECT_EQ(r.verdict, CompareResult::Verdict::Fail);
  EXPECT_EQ(r.bad, 800);
  EXPECT_EQ(r.channel[1].maxAbs, 8);
}

TEST(Compare, DenseWindowFailsWhereTheFractionWouldNot) {
  // A large busy picture with 30 scattered-but-close bad pixels in one 16x16 window.
  CompareOptions o;
  o.maxBadFraction = 1.0;  // switch the fraction rule off: only the window can decide
  o.maxCluster = 1000;
  Image a = Image::blank(400, 400, 0x808080ff), b = a;
  for (int i = 0; i < 30; ++i) set(b, 100 + (i % 6) * 2, 100 + (i / 6) * 2, 255, 0, 0);
  auto r = compareImages(a, b, o);
  EXPECT_EQ(r.worstWindowBad, 30);
  EXPECT_EQ(r.largestCluster.pixels, 1);  // isolated pixels: no cluster
  EXPECT_EQ(r.verdict, CompareResult::Verdict::Fail);
}

TEST(Compare, IsolatedSpeckWarnsButPasses) {
  Image a = Image::blank(100, 100, 0x808080ff), b = a;
  set(b, 50, 50, 255, 255, 255);
  CompareOptions o;
  o.minContent = 1000;
  auto r = compareImages(a, b, o);
  EXPECT_EQ(r.bad, 1);
  EXPECT_EQ(r.verdict, CompareResult::Verdict::Warn);
}

TEST(Compare, SizeMismatchFailsWithItsOwnReason) {
  auto r = compareImages(white(64, 48), white(48, 64));
  EXPECT_TRUE(r.sizeMismatch);
  EXPECT_EQ(r.verdict, CompareResult::Verdict::Fail);
  EXPECT_NE(r.reason.find("size mismatch"), std::string::npos);
}

TEST(Compare, AlphaIsNotCompared) {
  Image a = lineAt(50), b = a;
  for (size_t i = 3; i < b.pixels.size(); i += 4) b.pixels[i] = 0;
  EXPECT_EQ(compareImages(a, b).verdict, CompareResult::Verdict::Pass);
}

TEST(Compare, DiffImageMarksBrighterRedAndDarkerBlue) {
  Image a = white(), b = white();
  for (int x = 0; x < 20; ++x) set(a, x, 10, 0, 0, 0);  // the test misses a black line: brighter
  for (int x = 0; x < 20; ++x) set(b, x, 30, 0, 0, 0);  // and has one where none was: darker
  auto r = compareImages(a, b);
  Image d = diffImage(a, b, r);
  EXPECT_EQ(d.width, 3 * a.width);
  const uint8_t* red = d.at(2 * a.width + 5, 10);
  const uint8_t* blue = d.at(2 * a.width + 5, 30);
  EXPECT_EQ(red[0], 230);
  EXPECT_EQ(red[2], 0);
  EXPECT_EQ(blue[2], 255);
}

TEST(Compare, RmseAndPsnr) {
  Image a = Image::blank(10, 10, 0x000000ff), b = Image::blank(10, 10, 0x0a0a0aff);
  auto r = compareImages(a, b);
  EXPECT_NEAR(r.rmse, 10.0, 1e-9);
  EXPECT_NEAR(r.psnr, 20 * std::log10(25.5), 1e-9);
}

TEST(CompareOptions, LoadsOverridesAndRejectsUnknownKeys) {
  auto p = std::filesystem::temp_directory_path() / "lab_tol_test.tolerance";
  { std::ofstream(p) << "# comment\nthreshold = 5\nmax_cluster=20\n"; }
  CompareOptions o;
  EXPECT_EQ(o.load(p.string()), "");
  EXPECT_EQ(o.threshold, 5);
  EXPECT_EQ(o.maxCluster, 20);
  { std::ofstream(p) << "thresold = 5\n"; }
  EXPECT_NE(o.load(p.string()).find("unknown key 'thresold'"), std::string::npos);
  { std::ofstream(p) << "threshold = five\n"; }
  EXPECT_NE(o.load(p.string()).find("not a number"), std::string::npos);
  std::filesystem::remove(p);
}

// The densest window and the clusters, counted the slow, obvious way over the comparator's own
// mask (every window position, a flood fill with a label image), must equal what the comparator
// reports for random blobs of bad pixels on a picture wider than tall and on one taller than wide.
TEST(Compare, WindowAndClustersEqualBruteForce) {
  uint32_t seed = 7;
  auto rnd = [&seed](int n) { seed = seed * 1664525u + 1013904223u; return int((seed >> 8) % uint32_t(n)); };
  for (auto [w, h] : {std::pair{90, 40}, std::pair{33, 70}}) {
    for (int round = 0; round < 6; ++round) {
      Image a = Image::blank(w, h, 0x808080ff), b = a;
      const int blobs = 3 + rnd(10);
      for (int k = 0; k < blobs; ++k) {
        const int cx = rnd(w), cy = rnd(h), s = 1 + rnd(5);
        for (int j = 0; j < s; ++j)
          for (int i = 0; i < s; ++i)
            if (cx + i < w && cy + j < h && rnd(3)) set(b, cx + i, cy + j, 255, 0, 0);
      }
      CompareOptions o;
      o.window = 5 + round;
      auto r = compareImages(a, b, o);
      auto bad = [&](int x, int y) { return r.mask[size_t(y) * size_t(w) + size_t(x)] >= 2; };
      for (unsigned char m : r.mask) ASSERT_LE(m, 3);  // no working bits left behind
      int best = 0, bx = 0, by = 0;
      const int win = std::min({o.window, w, h});
      for (int y = 0; y + win <= h; ++y)
        for (int x = 0; x + win <= w; ++x) {
          int n = 0;
          for (int j = 0; j < win; ++j)
            for (int i = 0; i < win; ++i) n += bad(x + i, y + j);
          if (n > best) { best = n; bx = x; by = y; }
        }
      EXPECT_EQ(r.worstWindowBad, best);
      if (best) {
        EXPECT_EQ(r.worstWindowX, bx);
        EXPECT_EQ(r.worstWindowY, by);
      }
      std::vector<int> label(size_t(w) * size_t(h), 0);
      int clusters = 0, largest = 0;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          if (!bad(x, y) || label[size_t(y) * size_t(w) + size_t(x)]) continue;
          ++clusters;
          int size = 0;
          std::vector<std::pair<int, int>> todo{{x, y}};
          label[size_t(y) * size_t(w) + size_t(x)] = clusters;
          while (!todo.empty()) {
            auto [px, py] = todo.back();
            todo.pop_back();
            ++size;
            for (int dy = -1; dy <= 1; ++dy)
              for (int dx = -1; dx <= 1; ++dx) {
                const int qx = px + dx, qy = py + dy;
                if (qx < 0 || qy < 0 || qx >= w || qy >= h || !bad(qx, qy)) continue;
                int& l = label[size_t(qy) * size_t(w) + size_t(qx)];
                if (!l) { l = clusters; todo.push_back({qx, qy}); }
              }
          }
          largest = std::max(largest, size);
        }
      EXPECT_EQ(r.clusters, clusters);
      EXPECT_EQ(r.largestCluster.pixels, largest);
      EXPECT_GT(r.bad, 0);
    }
  }
}

// A program's picture has no labels: the reference's label boxes are left out, and only they.
TEST(Compare, IgnoredBoxesAreNeitherBadNorDrawn) {
  Image ref = lineAt(50), test = lineAt(50);
  for (int y = 10; y < 20; ++y)  // a "label" in the reference only
    for (int x = 30; x < 90; ++x) set(ref, x, y, 0, 0, 0);
  EXPECT_EQ(compareImages(ref, test).verdict, CompareResult::Verdict::Fail);
  CompareOptions o;
  Box label;
  label.x0 = 30; label.y0 = 10; label.x1 = 89; label.y1 = 19;
  o.ignore = {label};
  auto r = compareImages(ref, test, o);
  EXPECT_EQ(r.verdict, CompareResult::Verdict::Pass) << r.reason;
  EXPECT_EQ(r.bad, 0);
  EXPECT_EQ(r.content, 160);  // the line; the label is not drawn content
  EXPECT_EQ(r.ignoredPixels, 600);
  EXPECT_NE(r.reason.find("1 label box (600 pixels) not compared"), std::string::npos) << r.reason;
  // A box one pixel too small leaves a column of the label: that column is bad.
  o.ignore[0].x1 = 88;
  r = compareImages(ref, test, o);
  EXPECT_EQ(r.bad, 10);
  // A mistake outside the box still fails, and says what was left out.
  o.ignore[0].x1 = 89;
  auto moved = compareImages(ref, lineAt(54), o);
  EXPECT_EQ(moved.verdict, CompareResult::Verdict::Fail);
  EXPECT_EQ(moved.bad, 320);
  EXPECT_NE(moved.reason.find("(1 label box, 600 pixels, not compared)"), std::string::npos) << moved.reason;
  // Boxes are clipped to the picture; overlapping boxes count their pixels once.
  Box big;
  big.x0 = 150; big.y0 = 90; big.x1 = 5000; big.y1 = 5000;
  o.ignore = {label, label, big};
  r = compareImages(ref, test, o);
  EXPECT_EQ(r.ignoredPixels, 600 + 50 * 10);
  EXPECT_EQ(r.ignored.back().x1, 199);
  EXPECT_NE(r.reason.find("3 label boxes (1100 pixels) not compared"), std::string::npos) << r.reason;
  // The diff image hatches them grey in its third panel.
  const Image d = diffImage(ref, lineAt(54), moved);
  const uint8_t* p = d.at(2 * 200 + 40, 15);
  EXPECT_EQ(p[0], p[1]);
  EXPECT_EQ(p[1], p[2]);
  EXPECT_TRUE(p[0] == 110 || p[0] == 150);
}

// A verdict decided before any pixel (no mask: unreadable label boxes) draws a diff without marks.
TEST(Compare, DiffImageOfAVerdictWithoutAMask) {
  Image a = lineAt(50), b = lineAt(54);
  CompareResult r;
  r.verdict = CompareResult::Verdict::Fail;
  r.width = a.width;
  r.height = a.height;
  const Image d = diffImage(a, b, r);
  EXPECT_EQ(d.width, 3 * a.width);
}

TEST(Compare, LabelBoxesRoundTripAndBadTextIsNamed) {
  std::vector<Box> boxes;
  EXPECT_EQ(parseBoxes("21,17,304,27;162,370,236,378", boxes), "");
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_EQ(boxes[1].x0, 162);
  EXPECT_EQ(boxes[1].y1, 378);
  EXPECT_EQ(boxes[0].pixels, 284 * 11);
  EXPECT_EQ(formatBoxes(boxes), "21,17,304,27;162,370,236,378");
  EXPECT_EQ(parseBoxes("", boxes), "");
  EXPECT_TRUE(boxes.empty());
  for (const char* bad : {"1,2,3", "1,2,3,4,5", "5,0,4,9", "-1,0,3,3", "1,2,3,4x", "0,0,99999,1", "a,b,c,d"})
    EXPECT_NE(parseBoxes(bad, boxes).find("is not x0,y0,x1,y1"), std::string::npos) << bad;
}
