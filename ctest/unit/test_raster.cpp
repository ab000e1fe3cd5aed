// Section 2.2: the three line algorithms in every octant and both directions, degenerate
// segments, figure 2.2, and the midpoint circle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>

#include "common/math/raster.hpp"

using namespace lab::raster;

static std::vector<Pixel> P(std::initializer_list<std::pair<int, int>> l) {
  std::vector<Pixel> v;
  for (auto& p : l) v.push_back({p.first, p.second});
  return v;
}

TEST(Bresenham, Figure22ByHand) {
  // (10,20) -> (20,28): dx = 10, dy = 8, p0 = 6; decisions 6 2 -2 14 10 6 2 -2 14 10.
  std::vector<Step> steps;
  auto px = lineBresenham(10, 20, 20, 28, &steps);
  EXPECT_EQ(px, P({{10, 20}, {11, 21}, {12, 22}, {13, 22}, {14, 23}, {15, 24}, {16, 25}, {17, 26}, {18, 26}, {19, 27}, {20, 28}}));
  std::vector<long> expected = {6, 2, -2, 14, 10, 6, 2, -2, 14, 10};
  for (size_t k = 0; k < expected.size(); ++k) EXPECT_EQ(steps[k].decision, expected[k]) << k;
}

TEST(DDA, Figure22) {
  // y_k = 20 + 0.8 k rounded half up: 20 21 22 22 23 24 25 26 26 27 28.
  auto px = lineDDA(10, 20, 20, 28);
  std::vector<int> ys;
  for (auto& p : px) ys.push_back(p.y);
  EXPECT_EQ(ys, (std::vector<int>{20, 21, 22, 22, 23, 24, 25, 26, 26, 27, 28}));
}

TEST(Lines, SinglePointHorizontalVerticalDiagonal) {
  for (auto a : {Algorithm::Direct, Algorithm::DDA, Algorithm::Bresenham}) {
    EXPECT_EQ(line(a, 3, 4, 3, 4), P({{3, 4}})) << algorithmName(a);
    EXPECT_EQ(line(a, 0, 2, 4, 2), P({{0, 2}, {1, 2}, {2, 2}, {3, 2}, {4, 2}})) << algorithmName(a);
    EXPECT_EQ(line(a, 1, 3, 1, 0), P({{1, 3}, {1, 2}, {1, 1}, {1, 0}})) << algorithmName(a);
    EXPECT_EQ(line(a, 0, 0, -3, 3), P({{0, 0}, {-1, 1}, {-2, 2}, {-3, 3}})) << algorithmName(a);
  }
}

// Every octant and both directions: the pixel count is max(|dx|, |dy|) + 1, consecutive pixels
// are 8-neighbours stepping once along the major axis, the ends are exact, and every pixel is
// within half a pixel of the ideal line along the minor axis.
TEST(Lines, AllOctantsBothDirections) {
  const int ends[][2] = {{7, 3}, {3, 7}, {-3, 7}, {-7, 3}, {-7, -3}, {-3, -7}, {3, -7}, {7, -3}, {9, 9}, {-9, 4}};
  for (auto a : {Algorithm::Direct, Algorithm::DDA, Algorithm::Bresenham}) {
    for (const auto& e : ends) {
      for (int rev = 0; rev < 2; ++rev) {
        int x0 = 2, y0 = -1, x1 = 2 + e[0], y1 = -1 + e[1];
        if (rev) { std::swap(x0, x1); std::swap(y0, y1); }
        auto px = line(a, x0, y0, x1, y1);
        const int dx = x1 - x0, dy = y1 - y0, n = std::max(std::abs(dx), std::abs(dy));
        ASSERT_EQ(int(px.size()), n + 1) << algorithmName(a);
        EXPECT_EQ(px.front(), (Pixel{x0, y0}));
        EXPECT_EQ(px.back(), (Pixel{x1, y1}));
        const bool xMajor = std::abs(dx) >= std::abs(dy);
        for (size_t k = 0; k < px.size(); ++k) {
          if (k) {
            EXPECT_LE(std::abs(px[k].x - px[k - 1].x), 1);
            EXPECT_LE(std::abs(px[k].y - px[k - 1].y), 1);
            EXPECT_EQ(xMajor ? std::abs(px[k].x - px[k - 1].x) : std::abs(px[k].y - px[k - 1].y), 1);
          }
          double err = xMajor ? std::fabs(px[k].y - (y0 + double(dy) * (px[k].x - x0) / dx))
                              : std::fabs(px[k].x - (x0 + double(dx) * (px[k].y - y0) / dy));
          EXPECT_LE(err, 0.5 + 1e-9) << algorithmName(a) << " " << x0 << "," << y0 << " -> " << x1 << "," << y1;
        }
      }
    }
  }
}

TEST(Lines, ThreeAlgorithmsAgreeAwayFromTies) {
  // Where the ideal line is never exactly between two pixels, all three choose the same pixels.
  EXPECT_EQ(lineDirect(0, 0, 7, 3), lineBresenham(0, 0, 7, 3));
  EXPECT_EQ(lineDDA(0, 0, 7, 3), lineBresenham(0, 0, 7, 3));
  EXPECT_EQ(lineDirect(0, 0, -3, -7), lineBresenham(0, 0, -3, -7));
}

TEST(Lines, ReversedDirectionCoversTheSameLineAwayFromTies) {
  auto f = lineBresenham(0, 0, 7, 3), b = lineBresenham(7, 3, 0, 0);
  std::reverse(b.begin(), b.end());
  EXPECT_EQ(f, b);
}

TEST(Circle, MidpointRadius5ByHand) {
  // Octant from (0,5): p0 = -4 -> (1,5); p = -1 -> (2,5); p = 4 -> (3,4); then x > y stops.
  std::vector<Step> oct;
  auto px = circleMidpoint(0, 0, 5, &oct);
  ASSERT_EQ(oct.size(), 4u);
  EXPECT_EQ(oct[0].decision, -4);
  EXPECT_EQ(oct[1].decision, -1);
  EXPECT_EQ(oct[2].decision, 4);
  EXPECT_EQ(oct[3].pixel, (Pixel{3, 4}));
  std::set<std::pair<int, int>> s;
  for (auto& p : px) {
    s.insert({p.x, p.y});
    EXPECT_NEAR(std::hypot(p.x, p.y), 5.0, 0.5 + 1e-9);
  }
  EXPECT_EQ(s.size(), px.size());  // no pixel twice
  EXPECT_TRUE(s.count({5, 0}) && s.count({0, -5}) && s.count({-4, 3}) && s.count({3, -4}));
}
