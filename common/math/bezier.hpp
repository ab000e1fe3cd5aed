// Bézier curves and surfaces as course 8.2.1 defines them, GL-free: the Bernstein polynomials
// B_i^n(t) = C(n, i) t^i (1 - t)^(n - i), the curve (8.2) b(t) = sum B_i^n(t) b_i, the de
// Casteljau points (8.3) b_i^r(t) = (1 - t) b_i^(r-1)(t) + t b_(i+1)^(r-1)(t), and the
// tensor-product surface s(u, v) = sum_i sum_j B_i^m(u) B_j^n(v) b_ij.
//
// Templates over the number type: double for drawing, lab::proj::Rational for the exercises'
// exact answers (b(1/3) = (8/9, 2/3), not 0.8889). The Bernstein form and de Casteljau are two
// independent computations of the same point; the tests hold them against each other.
#pragma once
#include <cmath>
#include <stdexcept>
#include <vector>

namespace lab::bezier {

template <class T>
using Point = std::vector<T>;  // a point of R^m
template <class T>
using Polygon = std::vector<Point<T>>;  // the control polygon (b_0, ..., b_n)
template <class T>
using Net = std::vector<Polygon<T>>;  // the Bézier net: row i is (b_i0, ..., b_in)

// C(n, i) = n! / (i! (n - i)!); 0 outside 0..n.
inline long long binomial(int n, int i) {
  if (i < 0 || i > n) return 0;
  long long c = 1;
  for (int k = 1; k <= i; ++k) c = c * (n - i + k) / k;  // exact at every step
  return c;
}

template <class T>
T power(T x, int k) {
  T p = T(1);
  for (int i = 0; i < k; ++i) p = p * x;
  return p;
}

// B_i^n(t); 0 when i is not in 0..n (the notes' convention).
template <class T>
T bernstein(int n, int i, T t) {
  if (i < 0 || i > n) return T(0);
  return T(binomial(n, i)) * power(t, i) * power(T(1) - t, n - i);
}

template <class T>
Point<T> combine(const Point<T>& a, T wa, const Point<T>& b, T wb) {
  Point<T> r(a.size());
  for (size_t k = 0; k < a.size(); ++k) r[k] = wa * a[k] + wb * b[k];
  return r;
}

// Formula (8.2): the curve in Bernstein form.
template <class T>
Point<T> curve(const Polygon<T>& b, T t) {
  if (b.empty()) throw std::invalid_argument("a Bézier curve needs at least one control point");
  const int n = int(b.size()) - 1;
  Point<T> p(b[0].size(), T(0));
  for (int i = 0; i <= n; ++i)
    for (size_t k = 0; k < p.size(); ++k) p[k] = p[k] + bernstein(n, i, t) * b[size_t(i)][k];
  return p;
}

// Formula (8.3): every de Casteljau point. levels[r][i] = b_i^r(t), r = 0..n, i = 0..n - r;
// levels[n][0] = b_0^n(t) = b(t) (the notes' theorem).
template <class T>
std::vector<Polygon<T>> casteljau(const Polygon<T>& b, T t) {
  if (b.empty()) throw std::invalid_argument("a Bézier curve needs at least one control point");
  std::vector<Polygon<T>> levels{b};
  const T s = T(1) - t;
  for (size_t r = 1; r < b.size(); ++r) {
    Polygon<T> next;
    const Polygon<T>& prev = levels.back();
    for (size_t i = 0; i + 1 < prev.size(); ++i) next.push_back(combine(prev[i], s, prev[i + 1], t));
    levels.push_back(next);
  }
  return levels;
}

// The tensor-product surface: s(u, v) = sum_i sum_j B_i^m(u) B_j^n(v) b_ij.
template <class T>
Point<T> surface(const Net<T>& net, T u, T v) {
  if (net.empty() || net[0].empty()) throw std::invalid_argument("a Bézier net needs at least one point");
  const int m = int(net.size()) - 1, n = int(net[0].size()) - 1;
  Point<T> p(net[0][0].size(), T(0));
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j <= n; ++j) {
      const T w = bernstein(m, i, u) * bernstein(n, j, v);
      for (size_t k = 0; k < p.size(); ++k) p[k] = p[k] + w * net[size_t(i)][size_t(j)][k];
    }
  return p;
}
// The same by de Casteljau: each row at v, then the column of row points at u.
template <class T>
Point<T> surfaceCasteljau(const Net<T>& net, T u, T v) {
  Polygon<T> column;
  for (const Polygon<T>& row : net) column.push_back(casteljau(row, v).back()[0]);
  return casteljau(column, u).back()[0];
}

// The partial derivatives of the surface (for a normal): ds/du and ds/dv, from the
// derivative of a Bézier curve b'(t) = n sum (b_(i+1) - b_i) B_i^(n-1)(t).
template <class T>
Point<T> derivative(const Polygon<T>& b, T t) {
  const int n = int(b.size()) - 1;
  if (n < 1) return Point<T>(b.at(0).size(), T(0));
  Polygon<T> d;
  for (int i = 0; i < n; ++i) d.push_back(combine(b[size_t(i) + 1], T(n), b[size_t(i)], T(-n)));
  return curve(d, t);
}
template <class T>
void surfacePartials(const Net<T>& net, T u, T v, Point<T>& du, Point<T>& dv) {
  Polygon<T> rowsAtV, rowsDv;
  for (const Polygon<T>& row : net) {
    rowsAtV.push_back(curve(row, v));
    rowsDv.push_back(derivative(row, v));
  }
  du = derivative(rowsAtV, u);
  dv = curve(rowsDv, u);
}

// The boundary curves' control polygons (8.2.1 (ii)): s(0, .), s(1, .), s(., 0), s(., 1).
template <class T>
Polygon<T> column(const Net<T>& net, size_t j) {
  Polygon<T> c;
  for (const Polygon<T>& row : net) c.push_back(row.at(j));
  return c;
}

}  // namespace lab::bezier
