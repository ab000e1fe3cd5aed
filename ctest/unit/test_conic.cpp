// Course 8.1.1: the five conic examples' delta, Delta, r, R worked by hand (the notes print
// delta = 12, Delta = -140 for (ii); by hand det a = 2*10 - 4*4 = 4 and det A = -40), their
// centres, Proposition 8.1's types, the quadrics table (with its misprinted hyperbolic
// paraboloid), and the drawn points satisfying the equation.
#include <gtest/gtest.h>

#include <cmath>

#include "common/math/conic.hpp"
#include "common/math/geometry.hpp"

using namespace lab::conic;
using lab::proj::Rational;

namespace {
Equation example(int k) {
  switch (k) {
    case 1: return conic(Rational(1, 9), 0, Rational(1, 25), 0, 0, -1);
    case 2: return conic(2, 4, 10, -1, 1, -5);
    case 3: return conic(1, -1, -1, 2, 0, -4);
    case 4: return conic(0, 0, 1, -3, 0, 0);
    default: return conic(1, 1, 1, 0, 0, -4);
  }
}
}  // namespace

TEST(Conic, TheExamplesInvariantsByHand) {
  struct Want { Rational delta, Delta; int r, R; const char* type; };
  const Want want[] = {{Rational(1, 225), Rational(-1, 225), 2, 3, "ellipse"},
                       {4, -40, 2, 3, "ellipse"},
                       {-2, 12, 2, 3, "hyperbola"},
                       {0, -9, 1, 3, "parabola"},
                       {0, 0, 1, 2, "parallel lines"}};
  for (int k = 1; k <= 5; ++k) {
    const Invariants inv = invariants(example(k));
    const Want& w = want[k - 1];
    EXPECT_EQ(inv.delta, w.delta) << k << ": " << inv.delta.str();
    EXPECT_EQ(inv.Delta, w.Delta) << k << ": " << inv.Delta.str();
    EXPECT_EQ(inv.r, w.r) << k;
    EXPECT_EQ(inv.R, w.R) << k;
    const Canonical c = canonical(example(k));
    EXPECT_EQ(c.r(), w.r) << k;
    EXPECT_EQ(c.R(), w.R) << k;
    EXPECT_EQ(type(c), w.type) << k;
  }
  EXPECT_NE(invariants(example(2)).delta, Rational(12));  // what the notes print
}

TEST(Conic, TheExamplesCentres) {
  EXPECT_EQ(centres(example(1)).text, "the point (0, 0)");
  EXPECT_EQ(centres(example(2)).text, "the point (7/2, -3/2)");  // 2x + 4y - 1 = 0, 4x + 10y + 1 = 0
  EXPECT_EQ(centres(example(3)).text, "the point (-1, 1)");
  EXPECT_EQ(centres(example(4)).dimension, -1);  // -3 = 0: no centre
  const Centres v = centres(example(5));
  EXPECT_EQ(v.dimension, 1);
  // the direction solves x + y = 0
  EXPECT_EQ(v.directions[0][0] + v.directions[0][1], Rational(0));
}

TEST(Conic, TheEquationPrintsAsTheNotesWriteIt) {
  EXPECT_EQ(example(2).text(), "2 x1^2 + 8 x1 x2 + 10 x2^2 - 2 x1 + 2 x2 - 5 = 0");
  EXPECT_EQ(example(4).text(), "x2^2 - 6 x1 = 0");
  EXPECT_EQ(example(1).text(), "1/9 x1^2 + 1/25 x2^2 - 1 = 0");
}

TEST(Conic, ApproximatesPanelValuesAsFractions) {
  EXPECT_EQ(approx(double(0.1111111f)), Rational(1, 9));
  EXPECT_EQ(approx(0.04), Rational(1, 25));
  EXPECT_EQ(approx(-2.5), Rational(-5, 2));
  EXPECT_EQ(approx(7), Rational(7));
}

TEST(Conic, EveryTypeOfProposition81) {
  const std::pair<Equation, const char*> table[] = {
      {conic(1, 0, 1, 0, 0, -1), "ellipse"},        {conic(1, 0, -1, 0, 0, -1), "hyperbola"},
      {conic(-1, 0, -1, 0, 0, -1), "imaginary ellipse"}, {conic(1, 0, 0, 0, -1, 0), "parabola"},
      {conic(1, 0, 1, 0, 0, 0), "double point"},    {conic(1, 0, -1, 0, 0, 0), "secant lines"},
      {conic(1, 0, 0, 0, 0, -1), "parallel lines"}, {conic(-1, 0, 0, 0, 0, -1), "imaginary parallel lines"},
      {conic(1, 0, 0, 0, 0, 0), "double line"}};
  for (const auto& [e, name] : table) {
    EXPECT_EQ(type(canonical(e)), name) << e.text();
    const Canonical scaled = canonical(conic(Rational(-3) * e.A[0][0], Rational(-3) * e.A[0][1], Rational(-3) * e.A[1][1],
                                             Rational(-3) * e.A[0][2], Rational(-3) * e.A[1][2], Rational(-3) * e.A[2][2]));
    EXPECT_EQ(type(scaled), name) << "times -3: " << e.text();  // the equation times a constant
  }
}

// typeWithArticle's table (one message per type, for Romanian's genders) says in English what
// withArticle says, for every type Proposition 8.1 names, conics and quadrics, except where
// withArticle's rule (a plural takes "a pair of") misreads "sheets"; an unknown name falls back to
// withArticle.
TEST(Conic, TypeWithArticleIsWithArticleInEnglish) {
  for (const char* t : {"ellipse", "imaginary ellipse", "hyperbola", "parabola", "double point", "secant lines", "parallel lines",
                        "imaginary parallel lines", "double line", "ellipsoid", "hyperboloid of one sheet",
                        "imaginary ellipsoid", "elliptic paraboloid", "hyperbolic paraboloid", "imaginary cone", "cone",
                        "elliptic cylinder", "hyperbolic cylinder", "imaginary cylinder", "parabolic cylinder", "secant planes",
                        "parallel planes", "imaginary parallel planes", "double plane", "unheard-of curves"})
    EXPECT_EQ(typeWithArticle(t), lab::geo::withArticle(t)) << t;
  EXPECT_EQ(typeWithArticle("hyperboloid of two sheets"), "a hyperboloid of two sheets");
  EXPECT_EQ(typeWithArticle("secant lines"), "a pair of secant lines");
}

// Proposition 8.1 (i) as printed says delta, Delta, r, R do not change under an affine change of
// coordinates. By hand for (ii), 2 x1^2 + 8 x1 x2 + 10 x2^2 - 2 x1 + 2 x2 - 5 = 0 (delta = 4,
// Delta = -40), with x1 = 2 x1' + x2', x2 = x2' + 1 (det M = 2): delta' = 16, Delta' = -160; r and R
// stay. The equation times lambda = -3: delta times 9, Delta times -27.
TEST(Conic, DeltaAndBigDeltaScaleByDetMSquared) {
  const Equation e = example(2);
  const Equation moved = affineChange(e, lab::proj::ints({{2, 1}, {0, 1}}), {0, 1});
  const Invariants before = invariants(e), after = invariants(moved);
  EXPECT_EQ(before.delta, Rational(4));
  EXPECT_EQ(before.Delta, Rational(-40));
  EXPECT_EQ(after.delta, Rational(16));
  EXPECT_EQ(after.Delta, Rational(-160));
  EXPECT_EQ(after.r, before.r);
  EXPECT_EQ(after.R, before.R);
  EXPECT_EQ(type(canonical(moved)), type(canonical(e)));
  // The moved equation is the old one read in x': F'(x') = F(M x' + t) at any point.
  for (const auto& p : {glm::dvec2(0, 0), glm::dvec2(1, -2), glm::dvec2(0.5, 3)}) {
    const double x1 = 2 * p.x + p.y, x2 = p.y + 1;
    EXPECT_NEAR(moved.value({p.x, p.y}), e.value({x1, x2}), 1e-12);
  }
  // det M = -1 (a reflection) keeps them.
  EXPECT_EQ(invariants(affineChange(e, lab::proj::ints({{0, 1}, {1, 0}}), {3, -2})).Delta, Rational(-40));
  const Invariants scaled = invariants(conic(-6, -12, -30, 3, -3, 15));  // (ii) times -3
  EXPECT_EQ(scaled.delta, Rational(36));
  EXPECT_EQ(scaled.Delta, Rational(1080));
}

TEST(Conic, TheQuadricsTable) {
  const std::pair<Equation, const char*> table[] = {
      {quadric(1, 1, 1, 0, 0, 0, 0, 0, 0, -1), "ellipsoid"},
      {quadric(1, 1, -1, 0, 0, 0, 0, 0, 0, -1), "hyperboloid of one sheet"},
      {quadric(1, -1, -1, 0, 0, 0, 0, 0, 0, -1), "hyperboloid of two sheets"},
      {quadric(1, -1, 0, 0, 0, 0, 0, 0, -1, 0), "hyperbolic paraboloid"},  // x1^2 - x2^2 - 2 x3
      {quadric(1, 1, -1, 0, 0, 0, 0, 0, 0, 0), "cone"},
      {quadric(1, 1, 0, 0, 0, 0, 0, 0, 0, -1), "elliptic cylinder"},
      {quadric(1, -1, 0, 0, 0, 0, 0, 0, 0, -1), "hyperbolic cylinder"},
      {quadric(1, 0, 0, 0, 0, 0, 0, -1, 0, 0), "parabolic cylinder"},
      {quadric(1, 1, 0, 0, 0, 0, 0, 0, 0, 0), "double line"},
      {quadric(1, -1, 0, 0, 0, 0, 0, 0, 0, 0), "secant planes"},
      {quadric(1, 0, 0, 0, 0, 0, 0, 0, 0, -1), "parallel planes"},
      {quadric(1, 0, 0, 0, 0, 0, 0, 0, 0, 0), "double plane"},
      {quadric(1, 1, 0, 0, 0, 0, 0, 0, -1, 0), "elliptic paraboloid"}};
  const int rR[][2] = {{3, 4}, {3, 4}, {3, 4}, {2, 4}, {3, 3}, {2, 3}, {2, 3}, {1, 3}, {2, 2}, {2, 2}, {1, 2}, {1, 1}, {2, 4}};
  int k = 0;
  for (const auto& [e, name] : table) {
    const Invariants inv = invariants(e);
    EXPECT_EQ(inv.r, rR[k][0]) << name;
    EXPECT_EQ(inv.R, rR[k][1]) << name;
    EXPECT_EQ(type(canonical(e)), name) << e.text();
    ++k;
  }
  // The notes print the hyperbolic paraboloid as x1^2 - x3^2 - 2 x3 = 0: its A has a zero row
  // (x2 is absent), so R = 3, and it is (x1)^2 - (x3 + 1)^2 + 1 = 0, a hyperbolic cylinder.
  const Equation printed = quadric(1, 0, -1, 0, 0, 0, 0, 0, -1, 0);
  EXPECT_EQ(invariants(printed).R, 3);
  EXPECT_EQ(type(canonical(printed)), "hyperbolic cylinder");
}

TEST(Conic, DrawnPointsLieOnTheCurve) {
  for (int k = 1; k <= 5; ++k) {
    const Equation e = example(k);
    const Curve c = curve(canonical(e), {0, 0}, 8, 0.002);
    ASSERT_FALSE(c.pieces.empty()) << k;
    size_t n = 0;
    for (const auto& piece : c.pieces)
      for (const glm::dvec2& p : piece) {
        // |F| / |grad F| is the distance to the curve to first order
        const double f = e.value({p.x, p.y});
        const double gx = 2 * (e.at(0, 0) * p.x + e.at(0, 1) * p.y + e.at(0, 2)), gy = 2 * (e.at(1, 0) * p.x + e.at(1, 1) * p.y + e.at(1, 2));
        EXPECT_LT(std::abs(f) / std::hypot(gx, gy), 1e-9) << k << " at (" << p.x << ", " << p.y << ")";
        ++n;
      }
    if (k < 5) EXPECT_GT(n, 50u) << k;
    else EXPECT_EQ(c.pieces.size(), 2u);  // (v): the lines x1 + x2 = 2 and x1 + x2 = -2
  }
  // the hyperbola (iii): both branches, in two pieces at least
  EXPECT_GE(curve(canonical(example(3)), {0, 0}, 8, 0.01).pieces.size(), 2u);
  // a tilted, very thin ellipse: no chord strays more than the tolerance at its sharp ends
  const Equation thin = conic(1, Rational(99, 100), 1, 0, 0, Rational(-1, 100));
  const Curve c = curve(canonical(thin), {0, 0}, 2, 0.001);
  ASSERT_EQ(c.pieces.size(), 1u);
  for (size_t i = 1; i < c.pieces[0].size(); ++i) {
    const glm::dvec2 m = 0.5 * (c.pieces[0][i] + c.pieces[0][i - 1]);
    EXPECT_LT(std::abs(thin.value({m.x, m.y})), 0.01) << i;
  }
}

TEST(Conic, SurfacePointsLieOnTheQuadric) {
  const Equation tilted = quadric(2, 1, 3, Rational(1, 2), 0, Rational(-1, 2), 1, 0, -1, -4);  // an ellipsoid
  const Canonical c = canonical(tilted);
  EXPECT_EQ(type(c), "ellipsoid");
  const Surface s = surface(tilted, c, {0, 0, 0}, 4, 12);
  ASSERT_GT(s.positions.size(), 300u);
  for (const glm::dvec3& p : s.positions) EXPECT_NEAR(tilted.value({p.x, p.y, p.z}), 0, 1e-9);
  const Equation saddle = quadric(1, -1, 0, 0, 0, 0, 0, 0, -1, 0);
  const Surface h = surface(saddle, canonical(saddle), {0, 0, 0}, 2, 12);
  ASSERT_GT(h.positions.size(), 300u);
  int cut = 0;
  for (const glm::dvec3& p : h.positions) {
    // points where the cube's faces cut a triangle lie on its chord: near the surface only
    const bool onBox = std::abs(std::abs(p.x) - 2) < 1e-9 || std::abs(std::abs(p.y) - 2) < 1e-9 || std::abs(std::abs(p.z) - 2) < 1e-9;
    cut += onBox;
    EXPECT_NEAR(saddle.value({p.x, p.y, p.z}), 0, onBox ? 0.05 : 1e-9);
    EXPECT_LE(std::abs(p.x), 2 + 1e-9);
    EXPECT_LE(std::abs(p.z), 2 + 1e-9);
  }
  EXPECT_GT(cut, 20);  // the saddle leaves the cube through its faces
}
