// Chapter 3's mathematics (common/math/projective, common/math/quaternion) against values
// worked out by hand from the course's examples and exercises.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "common/math/projective.hpp"
#include "common/math/quaternion.hpp"

using namespace lab::proj;
using lab::quat::Quat;

namespace {
void expectNear(const glm::dmat4& a, const glm::dmat4& b, double eps = 1e-12) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], eps) << "row " << r << " column " << c;
}
}  // namespace

TEST(Rational, ArithmeticInLowestTerms) {
  EXPECT_EQ(Rational(4, -6).str(), "-2/3");
  EXPECT_EQ((Rational(1, 2) + Rational(1, 3)).str(), "5/6");
  EXPECT_EQ((Rational(4, 3) * Rational(3)).str(), "4");
  EXPECT_THROW(Rational(1) / Rational(0), std::domain_error);
}

TEST(Projective, SamePointUpToAScalar) {
  // 3.1: [1, 2, 3, -5] = [2, 4, 6, -10].
  Rational l;
  EXPECT_TRUE(samePoint(ints({1, 2, 3, -5}), ints({2, 4, 6, -10}), &l));
  EXPECT_EQ(l, Rational(2));
  EXPECT_FALSE(samePoint(ints({1, 2, 3, -5}), ints({2, 4, 6, 10})));
  EXPECT_FALSE(samePoint(ints({0, 0, 0, 0}), ints({0, 0, 0, 0})));  // the zero vector is no point
}

TEST(Projective, Example31PointAtInfinity) {
  // x1 - x2 - x3 - 4 = 0, 3 x1 - x2 + x3 + 2 = 0, homogenised, with X0 = 0: [1, 2, -1, 0].
  const auto basis = nullSpace(ints({{1, -1, -1, -4}, {3, -1, 1, 2}, {0, 0, 0, 1}}));
  ASSERT_EQ(basis.size(), 1u);
  EXPECT_EQ(str(basis[0]), "[1, 2, -1, 0]");
}

TEST(Projective, Exercise342PointAtInfinity) {
  // 2 x1 + x2 + 2 x3 = 6, -x1 + x2 - 3 x3 = -2: direction (2,1,2) x (-1,1,-3) = (-5, 4, 3).
  const auto basis = nullSpace(ints({{2, 1, 2, -6}, {-1, 1, -3, 2}, {0, 0, 0, 1}}));
  ASSERT_EQ(basis.size(), 1u);
  EXPECT_TRUE(samePoint(basis[0], ints({-5, 4, 3, 0})));
  EXPECT_EQ(str(basis[0]), "[5, -4, -3, 0]");  // primitive: first entry positive
}

TEST(Projective, Example32Images) {
  const Mat A = ints({{1, 2, 0, 1}, {0, 1, 3, -1}, {1, 0, 0, -1}, {1, 1, -1, 2}});
  EXPECT_EQ(str(image(A, ints({1, 1, 1, 1}))), "[4, 3, 0, 3]");
  EXPECT_EQ(str(affine(image(A, ints({1, 1, 1, 1})))), "[4/3, 1, 0]");
  EXPECT_EQ(str(image(A, ints({1, 3, 6, 1}))), "[8, 20, 0, 0]");
  EXPECT_EQ(str(image(A, ints({1, -1, 2, 0}))), "[-1, 5, 1, -2]");
  EXPECT_EQ(str(affine(image(A, ints({1, -1, 2, 0})))), "[1/2, -5/2, -1/2]");
  // Invertible (so T_A is a projective map): det A = 1 * 6 + (-1) * (-1) * 2 = 8, expanded by hand
  // along row 3.
  EXPECT_EQ(det(A), Rational(8));
  // The points at infinity kept at infinity: X0 = 0 and X1 + X2 - X3 = 0, a projective line.
  const auto kept = nullSpace(ints({{1, 1, -1, 2}, {0, 0, 0, 1}}));
  ASSERT_EQ(kept.size(), 2u);
  for (const Vec& k : kept) EXPECT_TRUE(atInfinity(image(A, k)));
}

TEST(Projective, EliminationRecordsRowOperations) {
  const Elimination e = eliminate(ints({{2, 4}, {1, 3}}), {"a", "b"});
  EXPECT_EQ(e.rank(), 2);
  EXPECT_EQ(e.steps[1].substr(0, e.steps[1].find(':')), "R1 <- (1/2) R1, R2 <- R2 - R1");
}

TEST(Matrices, RotationAboutAnAxisIsGlRotate) {
  // glRotate's matrix equals GLM's rotate (written from the same man page formula), and the
  // coordinate rotations are its special cases.
  expectNear(rotation(30, {1, 2, 2}), glm::rotate(glm::dmat4(1), glm::radians(30.0), glm::normalize(glm::dvec3(1, 2, 2))));
  expectNear(rotation(90, {1, 0, 0}), rotationX(90));
  expectNear(rotation(-40, {0, 1, 0}), rotationY(-40), 1e-15);
  expectNear(rotation(25, {0, 0, 3}), rotationZ(25), 1e-15);
  // Rotating e1 by 90 degrees about Ox3 gives e2 (counter-clockwise), exactly.
  EXPECT_EQ(rotationZ(90) * glm::dvec4(1, 0, 0, 1), glm::dvec4(0, 1, 0, 1));
}

TEST(Matrices, Exercise344BothOrders) {
  const glm::dmat4 T = translation({2, 3, 1}), S = scaling({-1, 3, 5});
  // Translate first, then scale: x -> S (x + t) = S x + (-2, 9, 5).
  EXPECT_EQ((S * T)[3], glm::dvec4(-2, 9, 5, 1));
  // Scale first, then translate: x -> S x + t.
  EXPECT_EQ((T * S)[3], glm::dvec4(2, 3, 1, 1));
  EXPECT_EQ(rows(S * T)[0], "[ -1  0  0 -2 ]");
}

TEST(Quaternions, Exercise345Product) {
  const Quat q1{1, -2, -2, -4}, q2{2, 1, 3, -1};
  const Quat p = q1 * q2, r = q2 * q1;
  EXPECT_EQ(p.str(), "6 + 11i - 7j - 13k");
  EXPECT_EQ(r.str(), "6 - 17i + 5j - 5k");
  // |q1 q2| = |q1| |q2|: 375 = 25 * 15.
  EXPECT_NEAR(lab::quat::dot(p, p), 375, 1e-12);
}

TEST(Quaternions, MatrixEqualsGlRotate) {
  for (double deg : {0.0, 30.0, 90.0, 135.0, -70.0}) {
    const glm::dvec3 axis(0.3, -1, 2);
    expectNear(lab::quat::matrix(lab::quat::fromAxisAngle(deg, axis)), rotation(deg, axis), 1e-12);
  }
}

TEST(Quaternions, SlerpHasConstantSpeedAndEndsRight) {
  const Quat a = lab::quat::fromAxisAngle(0, {0, 0, 1}), b = lab::quat::fromAxisAngle(120, {0, 0, 1});
  const Quat m = lab::quat::slerp(a, b, 0.25);
  expectNear(lab::quat::matrix(m), rotationZ(30), 1e-12);
  // -b is the same rotation: slerp takes the short way either way.
  expectNear(lab::quat::matrix(lab::quat::slerp(a, -1.0 * b, 0.25)), rotationZ(30), 1e-12);
}

TEST(Quaternions, EulerMatchesItsQuaternionAndLocksAtPitch90) {
  using lab::quat::Euler;
  const Euler e{40, 25, -60};
  expectNear(lab::quat::matrix(lab::quat::fromEuler(e)), lab::quat::matrix(e), 1e-12);
  // Gimbal lock: with pitch 90, (yaw + d, roll + d) is the same orientation as (yaw, roll): yaw
  // and roll turn about one axis, so one degree of freedom is gone.
  expectNear(lab::quat::matrix(Euler{30, 90, 10}), lab::quat::matrix(Euler{50, 90, 30}), 1e-12);
}
