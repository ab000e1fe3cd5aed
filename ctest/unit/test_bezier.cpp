// Course 8.2.1 and exercises 8.3: the Bernstein polynomials, the notes' example curve (1 - t^2, 2t) with
// b(1/3) = (8/9, 2/3) and b(1/4) = (15/16, 1/2) exactly, de Casteljau's points of exercise 8.3.2
// worked by hand, the bilinear surface s(u, v) = (v, u, uv), exercise 8.3.3's s(1/2, 1/2) = (1, 1,
// 0), the properties (endpoints, reversal, affine invariance), and the Bernstein form, de
// Casteljau and GL's evaluator arithmetic (common/math/evaluator) against each other.
#include <gtest/gtest.h>

#include <random>

#include "common/math/bezier.hpp"
#include "common/math/evaluator.hpp"
#include "common/math/projective.hpp"

using namespace lab::bezier;
using lab::proj::Rational;
using Q = Rational;

namespace {
Polygon<Q> exampleCurve() { return {{1, 0}, {1, 1}, {0, 2}}; }
}  // namespace

TEST(Bezier, BinomialsAndBernstein) {
  EXPECT_EQ(binomial(4, 2), 6);
  EXPECT_EQ(binomial(10, 3), 120);
  EXPECT_EQ(binomial(3, 4), 0);
  EXPECT_EQ(bernstein(2, 1, Q(1, 3)), Q(4, 9));  // 2 (1/3)(2/3)
  EXPECT_EQ(bernstein(3, -1, Q(1, 2)), Q(0));    // the notes' convention outside 0..n
  for (int n = 1; n <= 6; ++n) {
    Q sum = 0;
    for (int i = 0; i <= n; ++i) sum = sum + bernstein(n, i, Q(2, 7));
    EXPECT_EQ(sum, Q(1)) << n;  // the partition of unity, exactly
  }
}

TEST(Bezier, TheNotesExampleCurve) {
  EXPECT_EQ(curve(exampleCurve(), Q(1, 3)), (Point<Q>{Q(8, 9), Q(2, 3)}));
  EXPECT_EQ(curve(exampleCurve(), Q(1, 4)), (Point<Q>{Q(15, 16), Q(1, 2)}));
  for (int k = 0; k <= 8; ++k) {  // (1 - t^2, 2t)
    const Q t(k, 8);
    EXPECT_EQ(curve(exampleCurve(), t), (Point<Q>{Q(1) - t * t, Q(2) * t}));
    EXPECT_EQ(casteljau(exampleCurve(), t).back()[0], curve(exampleCurve(), t));
  }
}

TEST(Bezier, Exercise832ByHand) {
  const Polygon<Q> b{{2, 4}, {4, 2}, {4, 0}};
  auto half = casteljau(b, Q(1, 2));
  EXPECT_EQ(half[1][0], (Point<Q>{3, 3}));
  EXPECT_EQ(half[1][1], (Point<Q>{4, 1}));
  EXPECT_EQ(half[2][0], (Point<Q>{Q(7, 2), 2}));
  auto quarter = casteljau(b, Q(1, 4));
  EXPECT_EQ(quarter[1][0], (Point<Q>{Q(5, 2), Q(7, 2)}));
  EXPECT_EQ(quarter[1][1], (Point<Q>{4, Q(3, 2)}));
  EXPECT_EQ(quarter[2][0], (Point<Q>{Q(23, 8), 3}));
}

TEST(Bezier, Exercise831ByHand) {
  const Polygon<Q> b{{1, 1}, {2, 0}, {0, 0}};  // printed as b0, b2, b3: a quadratic's b0, b1, b2
  EXPECT_EQ(curve(b, Q(1, 3)), (Point<Q>{Q(4, 3), Q(4, 9)}));
}

TEST(Bezier, SurfacesBilinearAndExercise833) {
  const Net<Q> notes{{{0, 0, 0}, {1, 0, 0}}, {{0, 1, 0}, {1, 1, 1}}};
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j) {
      const Q u(i, 4), v(j, 4);
      EXPECT_EQ(surface(notes, u, v), (Point<Q>{v, u, u * v}));
      EXPECT_EQ(surfaceCasteljau(notes, u, v), surface(notes, u, v));
    }
  const Net<Q> ex{{{0, 0, 0}, {2, 0, 0}}, {{0, 2, 0}, {2, 2, 0}}};
  EXPECT_EQ(surface(ex, Q(1, 2), Q(1, 2)), (Point<Q>{1, 1, 0}));
}

TEST(Bezier, PropertiesOfTheNotes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-3, 3);
  Polygon<double> b;
  for (int i = 0; i < 5; ++i) b.push_back({d(rng), d(rng)});
  Polygon<double> rev(b.rbegin(), b.rend());
  // endpoints, reversal, affine invariance (tau x = M x + c)
  EXPECT_EQ(curve(b, 0.0), b.front());
  EXPECT_EQ(curve(b, 1.0), b.back());
  const double M[2][2] = {{1.5, -0.4}, {0.3, 0.8}}, cx = 2, cy = -1;
  auto tau = [&](const Point<double>& p) { return Point<double>{M[0][0] * p[0] + M[0][1] * p[1] + cx, M[1][0] * p[0] + M[1][1] * p[1] + cy}; };
  Polygon<double> moved;
  for (const auto& p : b) moved.push_back(tau(p));
  for (int k = 0; k <= 20; ++k) {
    const double t = k / 20.0;
    const auto p = curve(b, t), r = curve(rev, 1 - t), a = curve(moved, t), ta = tau(p);
    EXPECT_NEAR(p[0], r[0], 1e-12);
    EXPECT_NEAR(p[1], r[1], 1e-12);
    EXPECT_NEAR(a[0], ta[0], 1e-12);
    EXPECT_NEAR(a[1], ta[1], 1e-12);
    const auto c = casteljau(b, t).back()[0];
    EXPECT_NEAR(c[0], p[0], 1e-12);
    EXPECT_NEAR(c[1], p[1], 1e-12);
    // GL's evaluator arithmetic (Horner in Bernstein form, single precision) agrees
    std::vector<float> cp;
    for (const auto& q : b) cp.insert(cp.end(), {float(q[0]), float(q[1])});
    float out[2];
    lab::eval::curve(cp.data(), 2, int(b.size()), float(t), out);
    EXPECT_NEAR(out[0], p[0], 1e-4);
    EXPECT_NEAR(out[1], p[1], 1e-4);
  }
}

TEST(Bezier, SurfacePartialsByDifferences) {
  const Net<double> net{{{0, 0, 0}, {1, 0, 1}, {2, 0, 0}}, {{0, 1, 1}, {1, 1, 2}, {2, 1, 0}}, {{0, 2, 0}, {1, 2, -1}, {2, 2, 1}}};
  Point<double> du, dv;
  surfacePartials(net, 0.3, 0.6, du, dv);
  const double h = 1e-6;
  const auto pu = surface(net, 0.3 + h, 0.6), mu = surface(net, 0.3 - h, 0.6), pv = surface(net, 0.3, 0.6 + h), mv = surface(net, 0.3, 0.6 - h);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(du[size_t(k)], (pu[size_t(k)] - mu[size_t(k)]) / (2 * h), 1e-6);
    EXPECT_NEAR(dv[size_t(k)], (pv[size_t(k)] - mv[size_t(k)]) / (2 * h), 1e-6);
  }
}
