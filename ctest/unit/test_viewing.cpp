// Chapter 4's mathematics (common/math/viewing) against values worked by hand and against GLM's
// own gluLookAt / glOrtho / glFrustum / gluPerspective (written from the same specifications).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "common/math/viewing.hpp"

using namespace lab::view;

namespace {
void expectNear(const glm::dmat4& a, const glm::dmat4& b, double eps = 1e-12) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], eps) << "row " << r << " column " << c;
}
void expectNear(const glm::dvec3& a, const glm::dvec3& b, double eps = 1e-12) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], eps) << "coordinate " << k;
}
}  // namespace

TEST(Viewing, Exercise431Frame) {
  // gluLookAt (1, 1, 1, 2, 1, 1, 0, 1, 0): N = P0 - Pref = (-1, 0, 0), n = N, u = V x n =
  // (0, 1, 0) x (-1, 0, 0) = (0, 0, 1), v = n x u = (0, 1, 0).
  const ViewFrame f = lookAtFrame({1, 1, 1}, {2, 1, 1}, {0, 1, 0});
  ASSERT_TRUE(f.ok);
  expectNear(f.n, {-1, 0, 0});
  expectNear(f.u, {0, 0, 1});
  expectNear(f.v, {0, 1, 0});
}

TEST(Viewing, RTIsGluLookAt) {
  const glm::dvec3 eye(4, 3, 6), ref(0.5, -1, 0), up(0.2, 1, 0.1);
  expectNear(viewingMatrix(lookAtFrame(eye, ref, up), eye), glm::lookAt(eye, ref, up));
  // The defaults P0 = 0, Pref = (0, 0, -1), V = (0, 1, 0): the identity.
  expectNear(viewingMatrix(lookAtFrame({0, 0, 0}, {0, 0, -1}, {0, 1, 0}), {0, 0, 0}), glm::dmat4(1.0));
}

TEST(Viewing, NotesDivideByVAndParallelVHasNoFrame) {
  // N = (4, 3, 6), V = (0, 1, 0): |V x n| = |(6, 0, -4)| / sqrt 61 = sqrt (52 / 61) = 0.92330.
  const ViewFrame f = lookAtFrame({4, 3, 6}, {0, 0, 0}, {0, 1, 0});
  EXPECT_NEAR(f.uNotesLength, std::sqrt(52.0 / 61.0), 1e-12);
  EXPECT_NEAR(glm::length(f.u), 1, 1e-12);
  // V perpendicular to N: the notes' u is a unit vector.
  EXPECT_NEAR(lookAtFrame({0, 0, 5}, {0, 0, 0}, {0, 2, 0}).uNotesLength, 1, 1e-12);
  const ViewFrame bad = lookAtFrame({0, 5, 0}, {0, 0, 0}, {0, 1, 0});
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.why.find("parallel"), std::string::npos);
  // Parallel up to float rounding (a parameter typed as 0.5, 0.25, 0.8 for N = (5, 2.5, 8)): still no frame.
  EXPECT_FALSE(lookAtFrame({5, 3, 7}, {0, 0.5, -1}, {double(0.5f), double(0.25f), double(0.8f)}).ok);
}

TEST(Viewing, OrthoIsFormula41AndExercise433) {
  expectNear(ortho(-2, 3, -1, 4, 0.5, 9), glm::ortho(-2.0, 3.0, -1.0, 4.0, 0.5, 9.0));
  // glOrtho (10, 30, 20, 40, 5, 10): 2/20 + 2/20 - 2/5 + 1 = 0.8.
  const glm::dmat4 m = ortho(10, 30, 20, 40, 5, 10);
  EXPECT_NEAR(m[0][0] + m[1][1] + m[2][2] + m[3][3], 0.8, 1e-15);
  EXPECT_NEAR(m[3][0], -2, 1e-15);  // -(30 + 10) / 20
  EXPECT_NEAR(m[3][2], -3, 1e-15);  // (z_near + z_far) / (z_near - z_far) = -15 / 5
}

TEST(Viewing, FrustumAndPerspective) {
  expectNear(frustum(-1, 2, -0.5, 1, 1, 20), glm::frustum(-1.0, 2.0, -0.5, 1.0, 1.0, 20.0));
  expectNear(perspective(50, 1.5, 0.5, 40), glm::perspective(glm::radians(50.0), 1.5, 0.5, 40.0));
  // gluPerspective (90, 2, 1, 10): top = 1 * tan 45 = 1, right = 2: glFrustum (-2, 2, -1, 1, 1, 10).
  const FrustumArgs a = perspectiveFrustum(90, 2, 1, 10);
  EXPECT_NEAR(a.top, 1, 1e-15);
  EXPECT_NEAR(a.right, 2, 1e-15);
  EXPECT_NEAR(a.left, -2, 1e-15);
  EXPECT_NEAR(a.bottom, -1, 1e-15);
}

TEST(Viewing, ObliqueShears) {
  // Depth 1 in front of the eye: moved by L (cos phi, sin phi).
  const glm::dvec4 p = obliqueShear(45, 1) * glm::dvec4(0, 0, -1, 1);
  EXPECT_NEAR(p.x, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(p.y, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(p.z, -1, 0);
  const glm::dvec4 q = obliqueShear(30, 0.5) * glm::dvec4(1, 2, -2, 1);  // cabinet: half length
  EXPECT_NEAR(q.x, 1 + std::cos(glm::radians(30.0)), 1e-15);
  EXPECT_NEAR(q.y, 2 + std::sin(glm::radians(30.0)), 1e-15);
  EXPECT_NEAR(projectorAngle(1), 45, 1e-12);
  EXPECT_NEAR(projectorAngle(0.5), 63.43494882, 1e-8);
}

TEST(Viewing, DepthPrecision) {
  // Halfway through an orthographic box is window depth 0.5; glFrustum (n 1, f 3) at d = 2:
  // z_ndc = ((f + n) d - 2 f n) / ((f - n) d) = 0.5, window depth 0.75.
  EXPECT_NEAR(windowDepth(ortho(-1, 1, -1, 1, 1, 3), 2), 0.5, 1e-15);
  EXPECT_NEAR(windowDepth(frustum(-1, 1, -1, 1, 1, 3), 2), 0.75, 1e-15);
  // Perspective depth steps grow as d^2 / n: moving near from 1 to 0.01 makes them 100 times coarser.
  const double coarse = depthResolution(perspective(45, 1, 0.01, 100), 50), fine = depthResolution(perspective(45, 1, 1, 100), 50);
  EXPECT_NEAR(coarse / fine, 100, 1.5);
}
