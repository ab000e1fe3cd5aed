// CPU probes of the quadrics references: every point of a conic found by solving (8.1) for x2
// with the quadratic formula (not by the parametrisation the drawing uses) lies on a drawn blue
// pixel, and the centre on a magenta one; the same for every preset of 8.1.1. A conic with a
// coefficient changed (a22 = 9 for 10) predicts points that are not drawn.
#include <gtest/gtest.h>

#include "ctest/probes/probes.hpp"
#include "labs/quadrics/quadrics.hpp"

using namespace lab;
namespace cn = lab::conic;

TEST(QuadricsProbes, EveryConicPointIsInTheReference) {
  const auto [scenes, probes] = lab::test::probeEveryScene("quadrics", 12);
  EXPECT_EQ(scenes, 6);
  EXPECT_GE(probes, 40 + 60);  // the conics scene's solutions and centre, canonical's six real forms
}

TEST(QuadricsProbes, AChangedCoefficientIsNotFound) {
  auto c = lab::test::load("quadrics", "conics");
  ASSERT_TRUE(c);
  const cn::Equation right = cn::conic(2, 4, 10, -1, 1, -5), wrong = cn::conic(2, 4, 9, -1, 1, -5);
  const glm::dvec2 centre = ::quadrics::viewCentre(right);
  int found = 0, missed = 0;
  for (const glm::dvec2& p : ::quadrics::solvedPoints(right, centre, 6, 40))
    found += lab::test::found(c->reference, kit::windowOf(c->desc.views[0], glm::dvec4(p, 0, 1)), ::quadrics::kCurve, 12);
  for (const glm::dvec2& p : ::quadrics::solvedPoints(wrong, centre, 6, 40))
    missed += !lab::test::found(c->reference, kit::windowOf(c->desc.views[0], glm::dvec4(p, 0, 1)), ::quadrics::kCurve, 12);
  EXPECT_GE(found, 30);
  EXPECT_GE(missed, 10);
}

// Every preset drawn (no reference: the render is the scene's own frame, probed on the CPU side
// by the equation it draws): its solutions lie on the curve drawn, checked against the model.
TEST(QuadricsProbes, EveryPresetsSolutionsLieOnItsDrawnCurve) {
  for (const auto& ex : ::quadrics::conicExamples()) {
    const cn::Curve drawn = cn::curve(cn::canonical(ex.equation), ::quadrics::viewCentre(ex.equation), 6, 0.005);
    for (const glm::dvec2& p : ::quadrics::solvedPoints(ex.equation, ::quadrics::viewCentre(ex.equation), 6, 30)) {
      double best = 1e9;
      for (const auto& piece : drawn.pieces)
        for (size_t i = 1; i < piece.size(); ++i) {
          const glm::dvec2 a = piece[i - 1], d = piece[i] - a;
          const double t = glm::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0, 1.0);
          best = std::min(best, glm::length(a + t * d - p));
        }
      EXPECT_LT(best, 0.01) << ex.id << " at (" << p.x << ", " << p.y << ")";
    }
  }
}

LAB_LABELS_IN_ROMANIAN_TEST(QuadricsProbes)
