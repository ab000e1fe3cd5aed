// Conics and quadrics, course 8.1.1, GL-free: the equation (8.1) a11 x1^2 + 2 a12 x1 x2 + a22 x2^2
// + 2 a13 x1 + 2 a23 x2 + a33 = 0 (and its analogue in x1, x2, x3), its matrices a and A, the
// numbers delta = det a, Delta = det A, r = rank a, R = rank A (exact fractions), the centres
// (solutions of a x + b = 0: none, a point, a line or a plane), the affine type from Proposition
// 8.1's tables, and the real points of the curve or surface for drawing.
//
// Drawing goes through the canonical form: a = Q diag(lambda) Q^T (Jacobi), then completing the
// squares moves the origin to a centre (or a vertex) and leaves
//     sum lambda_i z_i^2 + k = 0        or        sum lambda_i z_i^2 + 2 beta w = 0,
// which Proposition 8.1 reduces further by scaling. Each type has an exact parametrisation in z
// (cos / sin for ellipses, cosh / sinh for both branches of a hyperbola, a graph for a
// parabola), sampled adaptively so that no chord strays from the curve by more than a tolerance:
// no gaps where the curvature is high, degenerate cases as lines or a point.
#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/math/projective.hpp"

namespace lab::conic {

using lab::proj::Mat;
using lab::proj::Rational;

// The equation as its extended matrix A ((n + 1) x (n + 1), symmetric); n = 2 (a conic) or 3.
struct Equation {
  int n = 2;
  Mat A;
  Mat a() const;  // the top-left n x n block
  double at(int i, int j) const { return A[size_t(i)][size_t(j)].value(); }
  // The left-hand side at x (n coordinates).
  double value(const std::vector<double>& x) const;
  std::string text() const;  // "2 x1^2 + 8 x1 x2 + 10 x2^2 - 2 x1 + 2 x2 - 5 = 0"
};
// (8.1) from its six coefficients, in the notes' order.
Equation conic(Rational a11, Rational a12, Rational a22, Rational a13, Rational a23, Rational a33);
// The quadric a11 x1^2 + a22 x2^2 + a33 x3^2 + 2 a12 x1 x2 + 2 a13 x1 x3 + 2 a23 x2 x3
//   + 2 a14 x1 + 2 a24 x2 + 2 a34 x3 + a44 = 0.
Equation quadric(Rational a11, Rational a22, Rational a33, Rational a12, Rational a13, Rational a23, Rational a14,
                 Rational a24, Rational a34, Rational a44);
// The nearest fraction with a denominator up to 10000 (a panel's 0.1111111 is 1/9).
Rational approx(double v);

// The same curve in new coordinates x' where x = M x' + t (M invertible, n x n; t n entries):
// A' = T^T A T with T = [M t; 0 1]. delta' = det(M)^2 delta and Delta' = det(M)^2 Delta, so
// delta and Delta change under an affine change unless det M = +-1 (the notes' Proposition 8.1
// (i) says they do not); r, R and the sign of delta stay.
Equation affineChange(const Equation& e, const Mat& M, const std::vector<Rational>& t);

struct Invariants {
  Rational delta, Delta;
  int r = 0, R = 0;
};
Invariants invariants(const Equation& e);

// The centres: the solutions of a x = -b (b: A's last column without its last entry).
struct Centres {
  int dimension = -1;                 // -1 none, 0 a point, 1 a line, 2 a plane
  std::vector<Rational> point;        // one centre (dimension >= 0)
  std::vector<std::vector<Rational>> directions;  // a basis of the directions of the set
  std::string text;                   // "the point (1, -1/2)", "the line (0, 0) + s (1, -1)", "none"
};
Centres centres(const Equation& e, std::vector<std::string>* steps = nullptr);
// The centres in the language of the run (text is English: it is the answer's JSON).
std::string centresInWords(const Centres& c);

// The affine canonical form (numerical): x = origin + sum z_i axes_i + w linearAxis + sum f_j free_j.
struct Canonical {
  int n = 2;
  std::vector<double> lambda;        // the squared terms' coefficients
  std::vector<glm::dvec3> axes;      // their directions (unit, in x coordinates)
  bool linear = false;               // a term 2 beta w remains (parabola, paraboloids)
  double beta = 0;
  glm::dvec3 linearAxis{0};
  double k = 0;                      // the constant (0 when linear)
  std::vector<glm::dvec3> free;      // directions the equation does not see (cylinders, planes)
  glm::dvec3 origin{0};
  int r() const { return int(lambda.size()); }
  int R() const { return r() + (linear ? 2 : (k != 0 ? 1 : 0)); }
  std::string form() const;          // "1 z1^2 - 0.5 z2^2 + 3 = 0" with the numbers
};
Canonical canonical(const Equation& e);

// Proposition 8.1's name (conics) or the quadrics table's name (quadrics), from the canonical
// signs: "ellipse", "hyperbola", "imaginary ellipse", "parabola", "double point", "secant lines",
// "parallel lines", "imaginary parallel lines", "double line"; for quadrics "ellipsoid",
// "hyperboloid of one sheet", "hyperboloid of two sheets", "imaginary ellipsoid", "elliptic
// paraboloid", "hyperbolic paraboloid", "cone", "imaginary cone" (a point), "elliptic cylinder",
// "hyperbolic cylinder", "imaginary cylinder", "parabolic cylinder", "secant planes",
// "double line" (two imaginary planes meeting in a real line), "parallel planes", "imaginary
// parallel planes", "double plane". `canonicalForm` gets the table's canonical equation.
std::string type(const Canonical& c, std::string* canonicalForm = nullptr);
// "an ellipse", "a pair of secant lines": lab::geo::withArticle of a type, in the language of the run
// (type() itself stays English: it is an identity; lab::tr(type) names it in a label).
std::string typeWithArticle(const std::string& type);
bool realPointsExist(const Canonical& c);

// The real curve of a conic inside the square [centre - half, centre + half]^2: polylines whose
// chords stay within `tolerance` of the curve, and isolated points (a double point).
struct Curve {
  std::vector<std::vector<glm::dvec2>> pieces;
  std::vector<glm::dvec2> points;
};
Curve curve(const Canonical& c, glm::dvec2 centre, double half, double tolerance);

// One parametrised piece of a quadric's surface: x(u, v) = o + terms along e[0], e[1], e[2] (the
// canonical axes, or a plane's directions) with the numbers s (semi-axes; for the paraboloids
// lambda_1, lambda_2 and beta), sampled on an nu x nv grid of [u0, u1] x [v0, v1]:
//   Ellipsoid           o + s0 sin v cos u e0 + s1 sin v sin u e1 + s2 cos v e2
//   OneSheet            o + s0 cosh v cos u e0 + s1 cosh v sin u e1 + s2 sinh v e2
//   TwoSheets           o + s0 cosh v e0 + s1 sinh v cos u e1 + s2 sinh v sin u e2  (s0 < 0: the other sheet)
//   Cone                o + v (s0 e0 + s1 cos u e1 + s2 sin u e2)
//   Paraboloid          o + u e0 + v e1 - (s0 u^2 + s1 v^2) / (2 s2) e2
//   EllipticCylinder    o + s0 cos u e0 + s1 sin u e1 + v e2
//   HyperbolicCylinder  o + s0 cosh u e0 + s1 sinh u e1 + v e2  (s0 < 0: the other branch)
//   ParabolicCylinder   o + u e0 - s0 u^2 / (2 s2) e1 + v e2
//   Plane               o + u e0 + v e1
// An exported program evaluates the same expressions in C (labs/quadrics).
struct Patch {
  enum Form { Ellipsoid, OneSheet, TwoSheets, Cone, Paraboloid, EllipticCylinder, HyperbolicCylinder, ParabolicCylinder, Plane };
  Form form = Plane;
  glm::dvec3 o{0}, e[3] = {glm::dvec3(0), glm::dvec3(0), glm::dvec3(0)};
  double s[3] = {0, 0, 0};
  double u0 = 0, u1 = 1, v0 = 0, v1 = 1;
  int nu = 1, nv = 1;
};
glm::dvec3 point(const Patch& p, double u, double v);

// The real surface of a quadric inside the cube [centre - half, centre + half]^3 as triangles,
// with the gradient's direction as normal; lines (a double line) and points (imaginary cone).
// The triangles are the patches' grids, each grid triangle clipped by the cube's six planes.
struct Surface {
  std::vector<glm::dvec3> positions, normals;  // three per triangle
  std::vector<std::vector<glm::dvec3>> lines;
  std::vector<glm::dvec3> points;
  std::vector<Patch> patches;
};
Surface surface(const Equation& e, const Canonical& c, glm::dvec3 centre, double half, int resolution);

}  // namespace lab::conic
