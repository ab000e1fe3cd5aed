// CPU probes of the bezier references: points of each curve by the Bernstein form (the drawing
// uses de Casteljau), b(t) itself, the Bernstein polynomials at their peaks, the boundary curves
// of the surface, tau(b(t)) on the moved curve and b(1 - t) on the reversed one, and the
// evaluators' vertices with GL_MAP1_COLOR_4's colour. Predictions for a moved control point or a
// curve of the wrong degree are not found.
#include <gtest/gtest.h>

#include "ctest/probes/probes.hpp"
#include "labs/bezier/bezier.hpp"

using namespace lab;

TEST(BezierProbes, EveryPredictedPointIsInTheReference) {
  const auto [scenes, probes] = lab::test::probeEveryScene("bezier", 12);
  EXPECT_EQ(scenes, 5);
  EXPECT_GE(probes, 80);
}

TEST(BezierProbes, AMovedPointOrTheWrongDegreeIsNotFound) {
  auto c = lab::test::load("bezier", "curve");
  ASSERT_TRUE(c);
  const std::vector<::bezier::P2> right{{1, 1}, {2, 6}, {7, 7}, {9, 2}}, moved{{1, 1}, {2.8, 6}, {7, 7}, {9, 2}},
      quadratic{{1, 1}, {2, 6}, {7, 7}};
  int found = 0, missedMoved = 0, missedDegree = 0;
  for (int k = 2; k < 20; ++k) {
    const double t = k / 20.0;
    if (std::abs(t - 0.4) < 0.08) continue;
    auto hit = [&](const std::vector<::bezier::P2>& pts) {
      return lab::test::found(c->reference, kit::windowOf(c->desc.views[0], glm::dvec4(::bezier::at(pts, t), 0, 1)), ::bezier::kCurve, 12);
    };
    found += hit(right);
    missedMoved += !hit(moved);
    missedDegree += !hit(quadratic);
  }
  EXPECT_GE(found, 14);
  EXPECT_GE(missedMoved, 6);
  EXPECT_GE(missedDegree, 10);
}

LAB_LABELS_IN_ROMANIAN_TEST(BezierProbes)
