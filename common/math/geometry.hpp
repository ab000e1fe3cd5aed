// The geometry of course section 2.1 as plain functions: segment intersection in the plane (the
// sign test of 2.1.1) and in space (affine combinations), turns and convexity (2.1.2), the
// coplanarity rank condition (2.1), and the plane equation with front / back (2.1.3).
#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace lab::geo {

using V2 = glm::dvec2;
using V3 = glm::dvec3;

constexpr double kEps = 1e-9;

// f(x, y) = alpha x + beta y + gamma = 0: the line through p and q (2.1.1).
struct Line2 {
  double alpha, beta, gamma;
  double operator()(const V2& m) const { return alpha * m.x + beta * m.y + gamma; }
};
Line2 lineThrough(const V2& p, const V2& q);

enum class Relation {
  Disjoint,          // the lines cross, the segments do not reach the crossing
  Crossing,          // one common point inside both segments
  Touching,          // one common point that is an endpoint of one of them
  CollinearOverlap,  // on one line, sharing a segment (or a single point)
  CollinearDisjoint, // on one line, apart
  Parallel,          // parallel lines, never meet
  Skew,              // (3D) not in one plane
};
const char* relationName(Relation r);

struct Intersection {
  Relation relation = Relation::Disjoint;
  bool intersects = false;
  V3 point{0};            // the common point (Crossing / Touching)
  V3 overlapFrom{0}, overlapTo{0};  // the common segment (CollinearOverlap)
  double t = 0, s = 0;    // (1 - t) A + t B = (1 - s) C + s D
  // 2D sign test: f_CD(A), f_CD(B), f_AB(C), f_AB(D).
  double fA = 0, fB = 0, fC = 0, fD = 0;
};

Intersection intersect2d(const V2& A, const V2& B, const V2& C, const V2& D);
Intersection intersect3d(const V3& A, const V3& B, const V3& C, const V3& D);

// The z component of (Q - P) x (R - Q): > 0 a left turn at Q, < 0 right, 0 collinear.
double turn(const V2& P, const V2& Q, const V2& R);
enum class Turn { Left, Right, Straight };
std::vector<Turn> turns(const std::vector<V2>& polygon);  // the turn at each vertex P_i
bool convex(const std::vector<V2>& polygon);              // all turns the same way (no straight)
// Rule 2 of 2.1.2: the polygonal line P1 P2 ... PN P1 must not cross itself. Every pair of edges
// [Pi Pi+1], [Pj Pj+1] that are not neighbours and meet (the sign test of 2.1.1), i < j, with
// their common point. A pentagram turns the same way at every vertex and still has 5 crossings:
// the turns of rule 3 alone do not see them.
struct EdgeCrossing { int i, j; V2 point; };
std::vector<EdgeCrossing> selfCrossings(const std::vector<V2>& polygon);
// The convex hull of a set of points (course 8.2.1 (iii): a Bézier curve stays inside that of its
// control points), counter-clockwise from the lowest-leftmost point, no point on an edge kept
// (Andrew's monotone chain on the turns of 2.1.2); fewer than 3 distinct points are returned as they are.
std::vector<V2> convexHull(std::vector<V2> points);

// Rank of the 4 x N matrix of (2.1): rows 1, x, y, z. Coplanar points: rank <= 3.
int coplanarityRank(const std::vector<V3>& points);

// The plane A x + B y + C z + D = 0 through P1, P2, P3 by the determinants of 2.1.3.
struct Plane {
  double A, B, C, D;
  double operator()(const V3& p) const { return A * p.x + B * p.y + C * p.z + D; }
  V3 normal() const { return {A, B, C}; }
};
Plane planeThrough(const V3& P1, const V3& P2, const V3& P3);
enum class Side { Front, Back, On };
Side side(const Plane& plane, const V3& p);
// "4z - 4 = 0": the equation as a student writes it (zero terms dropped).
std::string equation(const Plane& plane);  // front: pi(p) > 0 (2.1.3)
const char* sideName(Side s);

double det3Rows(double a, double b, double c, double d, double e, double f, double g, double h, double i);

std::string fmt(double v);                  // shortest readable form: 2, 0.5, -1.25
// c0 v0 + c1 v1 + ... (+ a constant when c has one more entry than vars) as the notes write it:
// "2 x - 2 y - 4" (gap " ") or "2x - 2y - 4" (gap ""): zero terms left out, a coefficient of 1 or
// -1 written as the sign only, "0" when every term vanishes.
std::string linearForm(const std::vector<double>& c, const std::vector<std::string>& vars, const std::string& gap = " ");
// The noun with its article: "an ellipse", "a hyperbola", "a pair of parallel lines" (plurals).
std::string withArticle(const std::string& noun);
std::string fmt(const V2& v);
std::string fmt(const V3& v);

}  // namespace lab::geo
