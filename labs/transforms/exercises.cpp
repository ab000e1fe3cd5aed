// Chapter 3's examples (3.1, 3.2) and exercises (3.4.1-3.4.5), computed by common/math/projective
// (exact fractions, row operations recorded as a student writes them) and common/math/quaternion.
#include <cmath>
#include <cstdio>

#include "common/app/scene.hpp"
#include "common/i18n/i18n.hpp"
#include "common/math/projective.hpp"
#include "common/math/quaternion.hpp"

namespace transforms {

using namespace lab;
using namespace lab::proj;

namespace {

Json json(const Vec& v) {
  Json j = Json::array();
  for (const Rational& x : v) j.push_back(x.value());
  return j;
}
Json json(const Mat& m) {
  Json j = Json::array();
  for (const Vec& r : m) j.push_back(json(r));
  return j;
}
// The point at infinity of the line given by two implicit equations a . (x, 1) = 0: the
// homogenised system with X0 = 0 added, solved by elimination.
Vec pointAtInfinity(const Mat& equations, std::vector<std::string>& steps) {
  Mat system = equations;
  system.push_back(ints({0, 0, 0, 1}));
  steps.push_back(tr("Homogenise (x_i = X_i / X0) and add X0 = 0, the plane at infinity:"));
  const Elimination e = eliminate(system, {"X1", "X2", "X3", "X0"});
  for (const std::string& s : e.steps) steps.push_back(s);
  const std::vector<Vec> basis = nullSpace(system);
  steps.push_back(fill(tr("Rank {}, so one free unknown: the solutions are the multiples of {}, one point of P^3 R."),
                       {std::to_string(e.rank()), str(basis.at(0))}));
  return basis.at(0);
}
Vec cross(const Vec& a, const Vec& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
std::string mat(const Mat& m) { return str(m); }

const Mat kA = ints({{1, 2, 0, 1}, {0, 1, 3, -1}, {1, 0, 0, -1}, {1, 1, -1, 2}});

std::string rowTimes(const Vec& row, const Vec& x) {
  std::string s;
  for (size_t i = 0; i < row.size(); ++i) {
    const auto paren = [](const Rational& r) { return r.n < 0 ? "(" + r.str() + ")" : r.str(); };
    s += (i ? " + " : "") + paren(row[i]) + "*" + paren(x[i]);
  }
  return s + " = " + dot(row, x).str();
}

}  // namespace

LAB_EXAMPLE("3.1", "Find the point at infinity of the line d: x1 - x2 - x3 - 4 = 0, 3 x1 - x2 + x3 + 2 = 0.") {
  Answer a;
  const Mat eq = ints({{1, -1, -1, -4}, {3, -1, 1, 2}});
  const Vec p = pointAtInfinity(eq, a.steps);
  const Vec d = cross(Vec(eq[0].begin(), eq[0].end() - 1), Vec(eq[1].begin(), eq[1].end() - 1));
  a.steps.push_back(fill(tr("Check: a direction of d is n1 x n2 = (1, -1, -1) x (3, -1, 1) = {}, proportional to {}: the point at "
                            "infinity is the class of d's direction."),
                         {str(d, "(", ")"), str(Vec(p.begin(), p.end() - 1), "(", ")")}));
  a.steps.push_back(tr("The notes print [1, 2, -1, 0]: the same."));
  a.answer = json(p);
  return a;
}

LAB_EXAMPLE("3.2", "Apply T_A (Example 3.2's matrix A) to P = [1, 1, 1, 1], Q = [1, 3, 6, 1] and R = [1, -1, 2, 0].") {
  Answer a;
  a.steps.push_back("A =\n" + mat(kA));
  a.steps.push_back(fill(tr("det A = {} != 0: A is invertible, so T_A is a map of P^3 R."), {det(kA).str()}));
  Json j = Json::object();
  const std::pair<const char*, Vec> points[] = {{"P", ints({1, 1, 1, 1})}, {"Q", ints({1, 3, 6, 1})}, {"R", ints({1, -1, 2, 0})}};
  for (const auto& [name, x] : points) {
    const Vec y = image(kA, x);
    std::string rows;
    for (const Vec& r : kA) rows += "\n  " + rowTimes(r, x);
    a.steps.push_back(std::string("A ") + name + " = A " + str(x) + ":" + rows);
    a.steps.push_back(fill((atInfinity(x) ? tr("{} is at infinity; its image is {}.") : tr("{} is real; its image is {}.")), {name, describe(y)}));
    j[name] = json(y);
  }
  a.steps.push_back(tr("Real points go to infinity exactly when the last row gives 0: X1 + X2 - X3 + 2 X0 = 0, i.e. the plane "
                       "x1 + x2 - x3 + 2 = 0 (Q is on it)."));
  a.steps.push_back(tr("The notes print [4, 3, 0, 3] = [4/3, 1, 0, 1], [8, 20, 0, 0] and [-1, 5, 1, -2] = [1/2, -5/2, -1/2, 1]: all "
                       "three agree. (Where the notes say such maps send real points to 'puncte imaginare', they mean points at "
                       "infinity.)"));
  j[LAB_TEXT("plane_to_infinity")] = json(kA[3]);
  a.answer = j;
  return a;
}

LAB_EXERCISE("3.4.1", "Find lambda such that [1, 2, 3] = [2, 4, lambda^2 - lambda] in the projective plane P^2 R.") {
  Answer a;
  const Vec u = ints({1, 2}), v = ints({2, 4});
  Rational k;
  samePoint(u, v, &k);
  a.steps.push_back(tr("[1, 2, 3] = [2, 4, c] means (2, 4, c) = k (1, 2, 3) for one k != 0."));
  a.steps.push_back(fill(tr("The first coordinates give k = 2 / 1 = {}; the second agree: 4 = {} * 2."), {k.str(), k.str()}));
  const Rational c = k * Rational(3);
  a.steps.push_back(fill(tr("So c = lambda^2 - lambda = {} * 3 = {}: lambda^2 - lambda - {} = 0."), {k.str(), c.str(), c.str()}));
  // lambda = (1 +- sqrt(1 + 4c)) / 2; the discriminant is a perfect square here.
  const long long disc = 1 + 4 * c.n;
  const long long r = std::llround(std::sqrt(double(disc)));
  a.steps.push_back(fill(tr("The discriminant is 1 + 4 * {} = {} = {}^2."), {c.str(), std::to_string(disc), std::to_string(r)}));
  const Rational l1 = Rational(1 + r, 2), l2 = Rational(1 - r, 2);
  a.steps.push_back(fill(tr("lambda = (1 +- {}) / 2: lambda = {} or lambda = {}."), {std::to_string(r), l1.str(), l2.str()}));
  for (const Rational& l : {l1, l2})
    a.steps.push_back(fill((samePoint(ints({1, 2, 3}), Vec{2, 4, l * l - l}) ? tr("Check lambda = {}: lambda^2 - lambda = {}, and [2, 4, {}] = 2 [1, 2, 3] holds.")
                                                                            : tr("Check lambda = {}: lambda^2 - lambda = {}, and [2, 4, {}] = 2 [1, 2, 3] FAILS.")),
                           {l.str(), (l * l - l).str(), (l * l - l).str()}));
  a.answer = Json::array({l1.value(), l2.value()});
  return a;
}

LAB_EXERCISE("3.4.2", "Find the point at infinity of the line d: 2 x1 + x2 + 2 x3 - 6 = 0, -x1 + x2 - 3 x3 + 2 = 0.") {
  Answer a;
  const Mat eq = ints({{2, 1, 2, -6}, {-1, 1, -3, 2}});
  const Vec p = pointAtInfinity(eq, a.steps);
  const Vec d = cross(Vec(eq[0].begin(), eq[0].end() - 1), Vec(eq[1].begin(), eq[1].end() - 1));
  a.steps.push_back(fill(tr("Check: n1 x n2 = (2, 1, 2) x (-1, 1, -3) = {}, a direction of d, proportional to {}."),
                         {str(d, "(", ")"), str(Vec(p.begin(), p.end() - 1), "(", ")")}));
  a.steps.push_back(fill(tr("The point at infinity: {} (= {})."), {str(p), str(Vec{-p[0], -p[1], -p[2], p[3]})}));
  a.answer = json(p);
  return a;
}

LAB_EXERCISE("3.4.3", "For Example 3.2's T_A, give more real points sent to infinity and points at infinity sent to real points; find all points at infinity sent to infinity, and the dimension of that set.") {
  Answer a;
  const Vec last = kA[3];
  a.steps.push_back(tr("The notes say 'the transformation T_A of exercise 3.2': they mean Example 3.2's matrix A."));
  a.steps.push_back(tr("The image A X is at infinity exactly when its last coordinate, (last row of A) . X = X1 + X2 - X3 + 2 X0, is 0."));
  a.steps.push_back(tr("Real points (X0 = 1) sent to infinity: the plane x1 + x2 - x3 + 2 = 0, i.e. x3 = x1 + x2 + 2. Examples:"));
  Json toInf = Json::array();
  for (const auto& xy : {std::pair<long long, long long>{0, 0}, {1, 0}, {0, 1}, {-2, 0}, {1, 3}}) {
    const Vec x = {xy.first, xy.second, Rational(xy.first + xy.second + 2), 1};
    const Vec y = image(kA, x);
    a.steps.push_back("  A " + str(x) + " = " + describe(y));
    toInf.push_back(json(x));
  }
  a.steps.push_back(tr("Points at infinity [v1, v2, v3, 0] sent to real points: v1 + v2 - v3 != 0. Examples:"));
  Json toReal = Json::array();
  for (const Vec& x : {ints({1, 0, 0, 0}), ints({0, 1, 0, 0}), ints({0, 0, 1, 0}), ints({1, -1, 2, 0})}) {
    a.steps.push_back("  A " + str(x) + " = " + describe(image(kA, x)));
    toReal.push_back(json(x));
  }
  const Mat kept = {last, ints({0, 0, 0, 1})};
  a.steps.push_back(tr("Points at infinity sent to infinity: X0 = 0 and X1 + X2 - X3 + 2 X0 = 0:"));
  const Elimination e = eliminate(kept, {"X1", "X2", "X3", "X0"});
  for (const std::string& s : e.steps) a.steps.push_back(s);
  const std::vector<Vec> basis = nullSpace(kept);
  std::string b;
  for (const Vec& v : basis) b += (b.empty() ? "" : tr(" and ")) + str(v);
  a.steps.push_back(fill(tr("Rank {} in 4 unknowns: a 2-dimensional space of solutions, spanned by {}: the points [X1, X2, X1 + X2, 0]."),
                         {std::to_string(e.rank()), b}));
  for (const Vec& v : basis) a.steps.push_back(fill(tr("  check: A {} = {}"), {str(v), describe(image(kA, v))}));
  const int dim = int(basis.size()) - 1;
  a.steps.push_back(fill(tr("A 2-dimensional space of vectors is a projective line: the locus has dimension {}. It is the line at "
                            "infinity of the planes parallel to x1 + x2 - x3 = 0 (among them the plane sent to infinity)."),
                         {std::to_string(dim)}));
  a.answer = Json{{LAB_TEXT("real_to_infinity"), toInf}, {LAB_TEXT("infinity_to_real"), toReal},
                  {LAB_TEXT("kept_at_infinity_basis"), json(Mat(basis.begin(), basis.end()))}, {LAB_TEXT("dimension"), dim}};
  return a;
}

LAB_EXERCISE("3.4.4", "Find the matrix of the composition of the translation by t = (2, 3, 1) and the scaling by (-1, 3, 5). What if the two are applied in the reverse order?") {
  Answer a;
  const Mat T = ints({{1, 0, 0, 2}, {0, 1, 0, 3}, {0, 0, 1, 1}, {0, 0, 0, 1}});
  const Mat S = ints({{-1, 0, 0, 0}, {0, 3, 0, 0}, {0, 0, 5, 0}, {0, 0, 0, 1}});
  a.steps.push_back(fill(tr("In homogeneous coordinates (3.2), T =\n{}\nand S =\n{}"), {mat(T), mat(S)}));
  const Mat st = multiply(S, T), ts = multiply(T, S);
  a.steps.push_back(fill(tr("Translate first, then scale: x -> S (x + t), matrix S T =\n{}\nthat is x -> (-x1 - 2, 3 x2 + 9, 5 x3 + 5). "
                            "In GL: glScalef (-1, 3, 5); glTranslatef (2, 3, 1); (the call written last acts first)."),
                         {mat(st)}));
  a.steps.push_back(fill(tr("Scale first, then translate: x -> S x + t, matrix T S =\n{}\nthat is x -> (-x1 + 2, 3 x2 + 3, 5 x3 + 1). "
                            "In GL: glTranslatef (2, 3, 1); glScalef (-1, 3, 5);"),
                         {mat(ts)}));
  const Vec p = ints({1, 1, 1, 1});
  a.steps.push_back(fill(tr("They differ: (1, 1, 1) goes to {} under S T but to {} under T S. Matrix products do not commute."),
                         {str(affine(image(st, p)), "(", ")"), str(affine(image(ts, p)), "(", ")")}));
  a.answer = Json{{LAB_TEXT("translate_then_scale"), json(st)}, {LAB_TEXT("scale_then_translate"), json(ts)}};
  return a;
}

LAB_EXERCISE("3.4.5", "Find the product of the quaternions q1 = 1 - 2i - 2j - 4k and q2 = 2 + i + 3j - k.") {
  Answer a;
  using lab::quat::Quat;
  const Quat q1{1, -2, -2, -4}, q2{2, 1, 3, -1};
  a.steps.push_back(tr("Write q = a + v (scalar, vector): q1 = 1 + (-2, -2, -4), q2 = 2 + (1, 3, -1)."));
  a.steps.push_back("q1 q2 = a1 a2 - v1 . v2 + a1 v2 + a2 v1 + v1 x v2 (i^2 = j^2 = k^2 = ijk = -1).");
  const glm::dvec3 v1 = q1.vec(), v2 = q2.vec(), c = glm::cross(v1, v2);
  const double d = glm::dot(v1, v2);
  char s[240];
  std::snprintf(s, sizeof s, "a1 a2 - v1 . v2 = 2 - (%s) = %s", num(d).c_str(), num(2 - d).c_str());
  a.steps.push_back(s);
  std::snprintf(s, sizeof s, "a1 v2 + a2 v1 + v1 x v2 = (1, 3, -1) + (-4, -4, -8) + (%s, %s, %s)", num(c.x).c_str(), num(c.y).c_str(),
                num(c.z).c_str());
  a.steps.push_back(s);
  const Quat p = q1 * q2, r = q2 * q1;
  a.steps.push_back("q1 q2 = " + p.str());
  a.steps.push_back(fill(tr("Not commutative: q2 q1 = {} (the cross product changes sign)."), {r.str()}));
  a.steps.push_back(fill(tr("Check: |q1|^2 |q2|^2 = 25 * 15 = 375 = |q1 q2|^2 = {}."), {num(lab::quat::dot(p, p))}));
  a.answer = Json::array({p.w, p.x, p.y, p.z});
  return a;
}

}  // namespace transforms
