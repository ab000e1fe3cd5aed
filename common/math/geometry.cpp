#include "common/math/geometry.hpp"

#include "common/i18n/i18n.hpp"  // LAB_TEXT only: lab::math translates nothing

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lab::geo {

std::string fmt(double v) {
  if (std::fabs(v) < 1e-12) v = 0;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
std::string fmt(const V2& v) { return "(" + fmt(v.x) + ", " + fmt(v.y) + ")"; }
std::string fmt(const V3& v) { return "(" + fmt(v.x) + ", " + fmt(v.y) + ", " + fmt(v.z) + ")"; }

const char* relationName(Relation r) {
  switch (r) {
    // The answers' identifiers (--json); marked for the catalogue, where a picture shows them.
    case Relation::Disjoint: return LAB_TEXT("disjoint");
    case Relation::Crossing: return LAB_TEXT("crossing");
    case Relation::Touching: return LAB_TEXT("touching");
    case Relation::CollinearOverlap: return LAB_TEXT("collinear-overlap");
    case Relation::CollinearDisjoint: return LAB_TEXT("collinear-disjoint");
    case Relation::Parallel: return LAB_TEXT("parallel");
    case Relation::Skew: return LAB_TEXT("skew");
  }
  return "?";
}

Line2 lineThrough(const V2& p, const V2& q) {
  // f(x, y) = (y_q - y_p) x - (x_q - x_p) y + (x_q y_p - x_p y_q): zero at p and q.
  return {q.y - p.y, -(q.x - p.x), q.x * p.y - p.x * q.y};
}

static int sgn(double v) { return v > kEps ? 1 : v < -kEps ? -1 : 0; }

// For collinear segments: the parameter of each point along AB, and the overlap.
static Intersection collinear(const V3& A, const V3& B, const V3& C, const V3& D, Intersection r) {
  const V3 d = B - A;
  double len2 = glm::dot(d, d);
  auto param = [&](const V3& p) { return len2 > 0 ? glm::dot(p - A, d) / len2 : 0.0; };
  double c = param(C), e = param(D);
  double lo = std::max(0.0, std::min(c, e)), hi = std::min(1.0, std::max(c, e));
  if (lo <= hi + kEps) {
    r.relation = Relation::CollinearOverlap;
    r.intersects = true;
    r.overlapFrom = A + lo * d;
    r.overlapTo = A + hi * d;
    r.point = r.overlapFrom;
  } else {
    r.relation = Relation::CollinearDisjoint;
  }
  return r;
}

Intersection intersect2d(const V2& A, const V2& B, const V2& C, const V2& D) {
  Intersection r;
  const Line2 cd = lineThrough(C, D), ab = lineThrough(A, B);
  r.fA = cd(A); r.fB = cd(B); r.fC = ab(C); r.fD = ab(D);
  const int sA = sgn(r.fA), sB = sgn(r.fB), sC = sgn(r.fC), sD = sgn(r.fD);
  const V3 A3(A, 0), B3(B, 0), C3(C, 0), D3(D, 0);
  if (sA == 0 && sB == 0) return collinear(A3, B3, C3, D3, r);  // all four on one line
  // Solve (1 - t) A + t B = (1 - s) C + s D.
  const V2 u = B - A, v = D - C, w = C - A;
  const double den = u.x * v.y - u.y * v.x;
  if (std::fabs(den) < kEps) { r.relation = Relation::Parallel; return r; }
  r.t = (w.x * v.y - w.y * v.x) / den;
  r.s = (w.x * u.y - w.y * u.x) / den;
  r.point = V3(A + r.t * u, 0);
  // The sign test of 2.1.1: A, B on opposite sides of CD, and C, D on opposite sides of AB.
  if (sA * sB < 0 && sC * sD < 0) { r.relation = Relation::Crossing; r.intersects = true; }
  else if (sA * sB <= 0 && sC * sD <= 0) { r.relation = Relation::Touching; r.intersects = true; }
  else r.relation = Relation::Disjoint;
  return r;
}

Intersection intersect3d(const V3& A, const V3& B, const V3& C, const V3& D) {
  Intersection r;
  const V3 u = B - A, v = D - C, w = C - A;
  const V3 n = glm::cross(u, v);
  if (glm::length(n) < kEps) {
    // Parallel directions: collinear when C lies on the line AB.
    if (glm::length(glm::cross(u, w)) < kEps) return collinear(A, B, C, D, r);
    r.relation = Relation::Parallel;
    return r;
  }
  if (std::fabs(glm::dot(w, n)) > kEps * std::max(1.0, glm::length(n) * glm::length(w))) {
    r.relation = Relation::Skew;  // (1 - t) A + t B = (1 - s) C + s D has no solution
    return r;
  }
  // Coplanar, crossing lines: t from (w x v) . n / |n|^2, s from (w x u) . n / |n|^2.
  const double nn = glm::dot(n, n);
  r.t = glm::dot(glm::cross(w, v), n) / nn;
  r.s = glm::dot(glm::cross(w, u), n) / nn;
  r.point = A + r.t * u;
  auto inside = [](double x) { return x > kEps && x < 1 - kEps; };
  auto within = [](double x) { return x >= -kEps && x <= 1 + kEps; };
  if (inside(r.t) && inside(r.s)) { r.relation = Relation::Crossing; r.intersects = true; }
  else if (within(r.t) && within(r.s)) { r.relation = Relation::Touching; r.intersects = true; }
  else r.relation = Relation::Disjoint;
  return r;
}

double turn(const V2& P, const V2& Q, const V2& R) {
  const V2 a = Q - P, b = R - Q;
  return a.x * b.y - a.y * b.x;
}

std::vector<Turn> turns(const std::vector<V2>& poly) {
  std::vector<Turn> out;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    double z = turn(poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
    out.push_back(z > kEps ? Turn::Left : z < -kEps ? Turn::Right : Turn::Straight);
  }
  return out;
}

bool convex(const std::vector<V2>& poly) {
  if (poly.size() < 3) return false;
  auto t = turns(poly);
  bool allLeft = std::all_of(t.begin(), t.end(), [](Turn x) { return x == Turn::Left; });
  bool allRight = std::all_of(t.begin(), t.end(), [](Turn x) { return x == Turn::Right; });
  return allLeft || allRight;
}

std::vector<EdgeCrossing> selfCrossings(const std::vector<V2>& poly) {
  std::vector<EdgeCrossing> out;
  const int n = int(poly.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a vertex
      const Intersection r = intersect2d(poly[size_t(i)], poly[size_t((i + 1) % n)], poly[size_t(j)], poly[size_t((j + 1) % n)]);
      if (r.intersects) out.push_back({i, j, {r.point.x, r.point.y}});
    }
  return out;
}

int coplanarityRank(const std::vector<V3>& pts) {
  // Gaussian elimination with partial pivoting on the 4 x N matrix (rows 1, x, y, z).
  const size_t n = pts.size();
  std::vector<std::vector<double>> m(4, std::vector<double>(n));
  double scale = 1;
  for (size_t j = 0; j < n; ++j) {
    m[0][j] = 1; m[1][j] = pts[j].x; m[2][j] = pts[j].y; m[3][j] = pts[j].z;
    scale = std::max({scale, std::fabs(pts[j].x), std::fabs(pts[j].y), std::fabs(pts[j].z)});
  }
  int rank = 0;
  for (size_t col = 0; col < n && rank < 4; ++col) {
    size_t best = size_t(rank);
    for (size_t r = size_t(rank); r < 4; ++r)
      if (std::fabs(m[r][col]) > std::fabs(m[best][col])) best = r;
    if (std::fabs(m[best][col]) < 1e-9 * scale) continue;
    std::swap(m[best], m[size_t(rank)]);
    for (size_t r = 0; r < 4; ++r) {
      if (r == size_t(rank)) continue;
      double f = m[r][col] / m[size_t(rank)][col];
      for (size_t c = col; c < n; ++c) m[r][c] -= f * m[size_t(rank)][c];
    }
    ++rank;
  }
  return rank;
}

double det3Rows(double a, double b, double c, double d, double e, double f, double g, double h, double i) {
  return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

Plane planeThrough(const V3& p1, const V3& p2, const V3& p3) {
  // The four determinants of section 2.1.3, written exactly as the notes print them.
  Plane pl;
  pl.A = det3Rows(p1.y, p1.z, 1, p2.y, p2.z, 1, p3.y, p3.z, 1);
  pl.B = -det3Rows(p1.x, p1.z, 1, p2.x, p2.z, 1, p3.x, p3.z, 1);
  pl.C = det3Rows(p1.x, p1.y, 1, p2.x, p2.y, 1, p3.x, p3.y, 1);
  pl.D = -det3Rows(p1.x, p1.y, p1.z, p2.x, p2.y, p2.z, p3.x, p3.y, p3.z);
  return pl;
}

Side side(const Plane& plane, const V3& p) {
  double v = plane(p);
  return v > kEps ? Side::Front : v < -kEps ? Side::Back : Side::On;
}

std::string linearForm(const std::vector<double>& c, const std::vector<std::string>& vars, const std::string& gap) {
  std::string out;
  for (size_t i = 0; i < c.size(); ++i) {
    const double v = c[i];
    if (std::fabs(v) < kEps) continue;
    const bool term = i < vars.size();
    const std::string mag = (std::fabs(std::fabs(v) - 1) < kEps && term) ? "" : fmt(std::fabs(v));
    const std::string var = term ? (mag.empty() ? vars[i] : gap + vars[i]) : "";
    if (out.empty()) out += (v < 0 ? "-" : "") + mag + var;
    else out += std::string(v < 0 ? " - " : " + ") + mag + var;
  }
  return out.empty() ? "0" : out;
}

std::string withArticle(const std::string& noun) {
  if (noun.empty()) return noun;
  const bool plural = noun.size() > 1 && noun.back() == 's' && noun.compare(noun.size() - 2, 2, "ss") != 0;
  if (plural) return "a pair of " + noun;
  return (std::string("aeiou").find(noun[0]) != std::string::npos ? "an " : "a ") + noun;
}

std::string equation(const Plane& pl) { return linearForm({pl.A, pl.B, pl.C, pl.D}, {"x", "y", "z"}, "") + " = 0"; }

const char* sideName(Side s) {
  switch (s) {
    case Side::Front: return LAB_TEXT("front");
    case Side::Back: return LAB_TEXT("back");
    case Side::On: return LAB_TEXT("on the plane");
  }
  return "?";
}

std::vector<V2> convexHull(std::vector<V2> pts) {
  std::sort(pts.begin(), pts.end(), [](V2 a, V2 c) { return a.x < c.x || (a.x == c.x && a.y < c.y); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  // (a - o) x (c - o) > 0: o, a, c turn left (2.1.2); the lower chain, then the upper one.
  auto cross = [](V2 o, V2 a, V2 c) { return (a.x - o.x) * (c.y - o.y) - (a.y - o.y) * (c.x - o.x); };
  std::vector<V2> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace lab::geo
