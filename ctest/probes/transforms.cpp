// CPU probes of the transforms references: every scene names points that GL draws through its
// own calls (glTranslatef, glRotatef, glMultMatrixf, the matrix stack, glVertex4f at infinity)
// as big markers, and predicts their world position from the course's matrices
// (common/math/projective, common/math/quaternion). The view's projection and viewing matrices
// and the viewport then give the pixel, where the reference must show the marker's colour. A
// prediction made with a deliberately wrong matrix must not find it.
#include <gtest/gtest.h>

#include <cmath>

#include "common/image/image.hpp"
#include "ctest/probes/probes.hpp"
#include "labs/transforms/transforms.hpp"

using namespace lab;

using lab::test::found;
using lab::test::load;

TEST(TransformsProbes, EveryMarkerIsWhereTheMatricesSendIt) {
  const auto [scenes, probes] = lab::test::probeEveryScene("transforms");
  EXPECT_EQ(scenes, 6);
  EXPECT_GE(probes, 20);
}

TEST(TransformsProbes, WrongMatricesAreNotFound) {
  // 3.4.4: scale-then-translate where translate-then-scale was drawn (the order swapped).
  auto c = load("transforms", "composition");
  ASSERT_TRUE(c);
  const glm::dmat4 T = proj::translation({2, 3, 1}), S = proj::scaling({-1, 3, 5});
  const glm::dvec4 p(1, 1, 1, 1);
  EXPECT_TRUE(found(c->reference, lab::kit::windowOf(c->desc.views[0], T * S * p), lab::kit::kMagenta));
  EXPECT_FALSE(found(c->reference, lab::kit::windowOf(c->desc.views[0], S * T * p), lab::kit::kMagenta));
  // Example 3.2's A transposed (rows read as columns) sends P elsewhere.
  auto q = load("transforms", "projective");
  ASSERT_TRUE(q);
  const glm::dmat4 A = glm::transpose(glm::dmat4(1, 2, 0, 1, 0, 1, 3, -1, 1, 0, 0, -1, 1, 1, -1, 2));  // rows, as the notes print
  EXPECT_TRUE(found(q->reference, lab::kit::windowOf(q->desc.views[1], A * p), lab::kit::kMagenta));
  EXPECT_FALSE(found(q->reference, lab::kit::windowOf(q->desc.views[1], glm::transpose(A) * p), lab::kit::kMagenta));
  // A rotation about the wrong axis: Ox1 instead of (1, 1, 0).
  auto m = load("transforms", "matrices");
  ASSERT_TRUE(m);
  EXPECT_TRUE(found(m->reference, lab::kit::windowOf(m->desc.views[0], proj::rotation(60, {1, 1, 0}) * p), lab::kit::kMagenta));
  EXPECT_FALSE(found(m->reference, lab::kit::windowOf(m->desc.views[0], proj::rotationX(60) * p), lab::kit::kMagenta));
}

TEST(TransformsProbes, PointsAtInfinityLandOnTheVanishingPoint) {
  // 3.1: a long rail's far end approaches the vanishing point of [d, 0]: at distance s the
  // pixel converges to the point at infinity's.
  auto c = load("transforms", "homogeneous");
  ASSERT_TRUE(c);
  const double a = glm::radians(75.0);
  const glm::dvec3 d(std::cos(a), 0, -std::sin(a));
  const glm::dvec2 inf = lab::kit::windowOf(c->desc.views[0], glm::dvec4(d, 0));
  double last = 1e9;
  for (double s : {10.0, 100.0, 1000.0, 10000.0, 100000.0}) {
    const double gap = glm::length(lab::kit::windowOf(c->desc.views[0], glm::dvec4(s * d, 1)) - inf);
    EXPECT_LT(gap, last);
    last = gap;
  }
  EXPECT_LT(last, 0.05);  // about 1800 / s pixels
}

LAB_LABELS_IN_ROMANIAN_TEST(TransformsProbes)
