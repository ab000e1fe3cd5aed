// The mathematics of course chapter 3, GL-free: the real projective space P^n R of 3.1 (points
// as classes [X1, ..., Xn, X0] of proportional vectors, real points X0 != 0 and points at
// infinity X0 = 0), homogeneous linear systems solved exactly (the implicit equations of a line
// or a plane, with the steps a student writes), the 4x4 matrices of 3.2 (translation, the
// rotations about Ox1, Ox2, Ox3 and about any axis as glRotate builds it, scaling, an affine
// map (3.1)), and the projective map T_A of a 4x4 matrix.
//
// Exact arithmetic: the course's examples have small integer entries, so solutions are printed
// as the fractions a student writes (4/3, not 1.3333).
#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace lab::proj {

// A fraction n / d in lowest terms, d > 0.
struct Rational {
  long long n = 0, d = 1;
  Rational() = default;
  Rational(long long v) : n(v), d(1) {}  // NOLINT: integers are rationals
  Rational(long long num, long long den);
  double value() const { return double(n) / double(d); }
  bool isZero() const { return n == 0; }
  std::string str() const;  // "4/3", "-2", "0"
};
Rational operator+(Rational a, Rational b);
Rational operator-(Rational a, Rational b);
Rational operator*(Rational a, Rational b);
Rational operator/(Rational a, Rational b);  // throws std::domain_error on division by zero
Rational operator-(Rational a);
bool operator==(Rational a, Rational b);
inline bool operator!=(Rational a, Rational b) { return !(a == b); }

using Vec = std::vector<Rational>;
using Mat = std::vector<Vec>;  // rows

std::string str(const Vec& v, const char* open = "[", const char* close = "]");
std::string str(const Mat& m);  // one row per line, columns aligned
Vec ints(std::initializer_list<long long> v);
Mat ints(std::initializer_list<std::initializer_list<long long>> rows);

Vec image(const Mat& a, const Vec& x);  // A . x: the image of x under T_A
Mat multiply(const Mat& a, const Mat& b);
Rational det(const Mat& a);             // square matrices, exact
Rational dot(const Vec& a, const Vec& b);

// ---- Homogeneous linear systems A X = 0 --------------------------------------------------------

// The reduced row echelon form of `a` by Gauss-Jordan elimination, recording each row operation
// as a student writes it ("R2 <- R2 - 3 R1").
struct Elimination {
  Mat reduced;
  std::vector<int> pivots;           // the pivot column of each non-zero row
  std::vector<std::string> steps;    // the row operations, each followed by the matrix
  int rank() const { return int(pivots.size()); }
};
Elimination eliminate(Mat a, const std::vector<std::string>& unknowns);
// A basis of { X : A X = 0 }, one vector per free unknown (that unknown set to 1, the others 0),
// each scaled to integers with no common factor.
std::vector<Vec> nullSpace(const Mat& a);
// `v` scaled to integers with no common factor and its first non-zero entry positive.
Vec primitive(const Vec& v);

// ---- The projective space (3.1) -----------------------------------------------------------------

// Both name the same point of P^n R: b = lambda a for some lambda != 0 (set in *lambda).
bool samePoint(const Vec& a, const Vec& b, Rational* lambda = nullptr);
// The last coordinate is X0: a point is at infinity when X0 = 0.
inline bool atInfinity(const Vec& p) { return p.back().isZero(); }
// A real point [X1, X2, X3, X0] as (X1 / X0, X2 / X0, X3 / X0) (throws at infinity).
Vec affine(const Vec& p);
// "[4, 3, 0, 3] = [4/3, 1, 0, 1], the real point (4/3, 1, 0)" or "[8, 20, 0, 0], a point at
// infinity (the direction (8, 20, 0))".
std::string describe(const Vec& p);

// ---- The matrices of 3.2 (double precision, glm's column-major layout) --------------------------

glm::dmat4 translation(const glm::dvec3& t);
glm::dmat4 rotationX(double degrees);
glm::dmat4 rotationY(double degrees);
glm::dmat4 rotationZ(double degrees);  // the notes' rotation about Ox3
// glRotate's matrix: a rotation by `degrees` about the axis (x, y, z) (normalised first), the
// right-hand rule (counter-clockwise looking from the axis' tip towards the origin).
glm::dmat4 rotation(double degrees, const glm::dvec3& axis);
glm::dmat4 scaling(const glm::dvec3& s);
// An affine map (3.1): x -> a x + b as its 4x4 matrix M_f.
glm::dmat4 affineMap(const glm::dmat3& a, const glm::dvec3& b);

// gluPerspective's matrix with the far plane moved to infinity (the limit zFar -> infinity):
//   [ f/aspect 0  0    0     ]
//   [ 0        f  0    0     ]      f = cot(fovy / 2)
//   [ 0        0 e-1  (e-2) zNear ]
//   [ 0        0 -1    0     ]
// A point at infinity [d, 0] in front of the eye lands at depth 1 - e instead of beyond the far
// plane, so GL draws it: where parallel lines vanish (3.1). e = 0 is the exact limit, where a
// point at infinity sits on the far plane itself and float rounding decides whether it is
// clipped; the small e > 0 (Lengyel's tweak) keeps it safely inside.
glm::dmat4 infinitePerspective(double fovyDegrees, double aspect, double zNear, double e = 1e-5);

// Rows of a matrix as text, for the screen and the steps: "[ 1  0  0  2 ]".
std::vector<std::string> rows(const glm::dmat4& m, int decimals = 3);
// One number as the course prints it: integers without decimals, others with `decimals`.
std::string num(double v, int decimals = 3);

}  // namespace lab::proj
