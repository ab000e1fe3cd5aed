#include "common/math/projective.hpp"

#include "common/i18n/i18n.hpp"  // the worked steps' words

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace lab::proj {

Rational::Rational(long long num, long long den) {
  if (den == 0) throw std::domain_error("a fraction with denominator 0");
  const long long g = std::gcd(num, den);
  n = num / (g ? g : 1);
  d = den / (g ? g : 1);
  if (d < 0) { n = -n; d = -d; }
}

std::string Rational::str() const { return d == 1 ? std::to_string(n) : std::to_string(n) + "/" + std::to_string(d); }

Rational operator+(Rational a, Rational b) { return {a.n * b.d + b.n * a.d, a.d * b.d}; }
Rational operator-(Rational a, Rational b) { return {a.n * b.d - b.n * a.d, a.d * b.d}; }
Rational operator*(Rational a, Rational b) { return {a.n * b.n, a.d * b.d}; }
Rational operator/(Rational a, Rational b) {
  if (b.n == 0) throw std::domain_error("division by 0");
  return {a.n * b.d, a.d * b.n};
}
Rational operator-(Rational a) { return {-a.n, a.d}; }
bool operator==(Rational a, Rational b) { return a.n == b.n && a.d == b.d; }

std::string str(const Vec& v, const char* open, const char* close) {
  std::string s = open;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i].str();
  return s + close;
}

std::string str(const Mat& m) {
  size_t w = 1;
  for (const Vec& r : m)
    for (const Rational& x : r) w = std::max(w, x.str().size());
  std::string s;
  for (size_t i = 0; i < m.size(); ++i) {
    s += i ? "\n| " : "| ";
    for (const Rational& x : m[i]) {
      const std::string t = x.str();
      s += std::string(w - t.size(), ' ') + t + " ";
    }
    s += "|";
  }
  return s;
}

Vec ints(std::initializer_list<long long> v) { return Vec(v.begin(), v.end()); }
Mat ints(std::initializer_list<std::initializer_list<long long>> rows) {
  Mat m;
  for (const auto& r : rows) m.push_back(ints(r));
  return m;
}

Rational dot(const Vec& a, const Vec& b) {
  Rational s = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) s = s + a[i] * b[i];
  return s;
}

Vec image(const Mat& a, const Vec& x) {
  Vec y;
  for (const Vec& r : a) y.push_back(dot(r, x));
  return y;
}

Mat multiply(const Mat& a, const Mat& b) {
  Mat c(a.size(), Vec(b.empty() ? 0 : b[0].size()));
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < c[i].size(); ++j)
      for (size_t k = 0; k < b.size(); ++k) c[i][j] = c[i][j] + a[i][k] * b[k][j];
  return c;
}

Rational det(const Mat& m) {
  Mat a = m;
  const size_t n = a.size();
  Rational d = 1;
  for (size_t c = 0; c < n; ++c) {
    size_t p = c;
    while (p < n && a[p][c].isZero()) ++p;
    if (p == n) return 0;
    if (p != c) { std::swap(a[p], a[c]); d = -d; }
    d = d * a[c][c];
    for (size_t r = c + 1; r < n; ++r) {
      const Rational f = a[r][c] / a[c][c];
      for (size_t k = c; k < n; ++k) a[r][k] = a[r][k] - f * a[c][k];
    }
  }
  return d;
}

static std::string coef(const Rational& f) { return f == 1 ? "" : (f.d == 1 ? f.str() : "(" + f.str() + ")") + " "; }

Elimination eliminate(Mat a, const std::vector<std::string>& unknowns) {
  Elimination e;
  const size_t rowsN = a.size(), cols = a.empty() ? 0 : a[0].size();
  std::string header = lab::tr("unknowns");
  for (const std::string& u : unknowns) header += " " + u;
  e.steps.push_back(header + ":\n" + str(a));
  size_t r = 0;
  for (size_t c = 0; c < cols && r < rowsN; ++c) {
    size_t p = r;
    while (p < rowsN && a[p][c].isZero()) ++p;
    if (p == rowsN) continue;  // no pivot in this column: its unknown is free
    std::vector<std::string> ops;
    if (p != r) {
      std::swap(a[p], a[r]);
      ops.push_back("R" + std::to_string(r + 1) + " <-> R" + std::to_string(p + 1));
    }
    if (a[r][c] != 1) {
      const Rational inv = Rational(1) / a[r][c];
      for (Rational& x : a[r]) x = x * inv;
      ops.push_back("R" + std::to_string(r + 1) + " <- " + coef(inv) + "R" + std::to_string(r + 1));
    }
    for (size_t k = 0; k < rowsN; ++k) {
      if (k == r || a[k][c].isZero()) continue;
      const Rational f = a[k][c];
      for (size_t j = 0; j < cols; ++j) a[k][j] = a[k][j] - f * a[r][j];
      const bool neg = f.n < 0;
      ops.push_back("R" + std::to_string(k + 1) + " <- R" + std::to_string(k + 1) + (neg ? " + " : " - ") +
                    coef(neg ? -f : f) + "R" + std::to_string(r + 1));
    }
    if (!ops.empty()) {
      std::string s;
      for (size_t i = 0; i < ops.size(); ++i) s += (i ? ", " : "") + ops[i];
      e.steps.push_back(s + ":\n" + str(a));
    }
    e.pivots.push_back(int(c));
    ++r;
  }
  e.reduced = a;
  return e;
}

Vec primitive(const Vec& v) {
  long long l = 1;
  for (const Rational& x : v) l = std::lcm(l, x.d);
  Vec w;
  long long g = 0;
  for (const Rational& x : v) {
    w.push_back(x * Rational(l));
    g = std::gcd(g, w.back().n);
  }
  if (g == 0) return v;
  long long sign = 1;
  for (const Rational& x : w)
    if (!x.isZero()) { sign = x.n < 0 ? -1 : 1; break; }
  for (Rational& x : w) x = Rational(x.n / g * sign);
  return w;
}

std::vector<Vec> nullSpace(const Mat& a) {
  const size_t cols = a.empty() ? 0 : a[0].size();
  std::vector<std::string> names(cols, "x");
  const Elimination e = eliminate(a, names);
  std::vector<Vec> basis;
  for (size_t free = 0; free < cols; ++free) {
    if (std::find(e.pivots.begin(), e.pivots.end(), int(free)) != e.pivots.end()) continue;
    Vec x(cols, Rational(0));
    x[free] = 1;
    for (size_t r = 0; r < e.pivots.size(); ++r) x[size_t(e.pivots[r])] = -e.reduced[r][free];
    basis.push_back(primitive(x));
  }
  return basis;
}

bool samePoint(const Vec& a, const Vec& b, Rational* lambda) {
  if (a.size() != b.size()) return false;
  size_t i = 0;
  while (i < a.size() && a[i].isZero()) ++i;
  if (i == a.size() || b[i].isZero()) return false;  // the zero vector names no point
  const Rational l = b[i] / a[i];
  for (size_t k = 0; k < a.size(); ++k)
    if (b[k] != l * a[k]) return false;
  if (lambda) *lambda = l;
  return true;
}

Vec affine(const Vec& p) {
  if (atInfinity(p)) throw std::domain_error("a point at infinity has no affine coordinates");
  Vec x;
  for (size_t i = 0; i + 1 < p.size(); ++i) x.push_back(p[i] / p.back());
  return x;
}

std::string describe(const Vec& p) {
  if (atInfinity(p)) {
    Vec dir(p.begin(), p.end() - 1);
    return lab::fill(lab::tr("{}, a point at infinity (the direction {})"), {str(p), str(dir, "(", ")")});
  }
  Vec scaled;
  for (const Rational& x : p) scaled.push_back(x / p.back());
  std::string s = str(p);
  if (p.back() != 1) s += " = " + str(scaled);
  return lab::fill(lab::tr("{}, the real point {}"), {s, str(affine(p), "(", ")")});
}

// ---- matrices --------------------------------------------------------------------------------

glm::dmat4 translation(const glm::dvec3& t) {
  glm::dmat4 m(1.0);
  m[3] = glm::dvec4(t, 1);
  return m;
}

static double cosd(double deg) {
  // Exact at multiples of 90 degrees, so that printed matrices show 0 and 1, not 6e-17.
  const double r = std::fmod(deg, 360.0);
  if (r == 0) return 1;
  if (std::fabs(std::fabs(r) - 180) == 0) return -1;
  if (std::fabs(std::fabs(r) - 90) == 0 || std::fabs(std::fabs(r) - 270) == 0) return 0;
  return std::cos(deg * 3.14159265358979323846 / 180.0);
}
static double sind(double deg) { return cosd(deg - 90); }

glm::dmat4 rotationX(double deg) {
  glm::dmat4 m(1.0);
  const double c = cosd(deg), s = sind(deg);
  m[1][1] = c; m[1][2] = s;   // column 1: the image of e2
  m[2][1] = -s; m[2][2] = c;  // column 2: the image of e3
  return m;
}
glm::dmat4 rotationY(double deg) {
  glm::dmat4 m(1.0);
  const double c = cosd(deg), s = sind(deg);
  m[0][0] = c; m[0][2] = -s;
  m[2][0] = s; m[2][2] = c;
  return m;
}
glm::dmat4 rotationZ(double deg) {
  glm::dmat4 m(1.0);
  const double c = cosd(deg), s = sind(deg);
  m[0][0] = c; m[0][1] = s;
  m[1][0] = -s; m[1][1] = c;
  return m;
}

glm::dmat4 rotation(double deg, const glm::dvec3& axis) {
  // The glRotate man page's matrix: with u = axis / |axis|, c = cos, s = sin,
  //   R = u u^T (1 - c) + c I + s [u]x   where [u]x is the cross-product matrix of u.
  const double len = glm::length(axis);
  if (len == 0) return glm::dmat4(1.0);
  const glm::dvec3 u = axis / len;
  const double c = cosd(deg), s = sind(deg), t = 1 - c;
  glm::dmat4 m(1.0);
  m[0] = {u.x * u.x * t + c, u.y * u.x * t + u.z * s, u.z * u.x * t - u.y * s, 0};
  m[1] = {u.x * u.y * t - u.z * s, u.y * u.y * t + c, u.z * u.y * t + u.x * s, 0};
  m[2] = {u.x * u.z * t + u.y * s, u.y * u.z * t - u.x * s, u.z * u.z * t + c, 0};
  return m;
}

glm::dmat4 scaling(const glm::dvec3& s) {
  glm::dmat4 m(1.0);
  m[0][0] = s.x;
  m[1][1] = s.y;
  m[2][2] = s.z;
  return m;
}

glm::dmat4 affineMap(const glm::dmat3& a, const glm::dvec3& b) {
  glm::dmat4 m(a);
  m[3] = glm::dvec4(b, 1);
  return m;
}

glm::dmat4 infinitePerspective(double fovy, double aspect, double zNear, double e) {
  const double f = 1.0 / std::tan(fovy * 3.14159265358979323846 / 360.0);
  glm::dmat4 m(0.0);
  m[0][0] = f / aspect;
  m[1][1] = f;
  m[2][2] = e - 1;
  m[2][3] = -1;
  m[3][2] = (e - 2) * zNear;
  return m;
}

std::string num(double v, int decimals) {
  if (std::fabs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0;  // no "-0.000"
  char b[48];
  if (v == std::round(v) && std::fabs(v) < 1e12) std::snprintf(b, sizeof b, "%.0f", v);
  else std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::vector<std::string> rows(const glm::dmat4& m, int decimals) {
  std::string cell[4][4];
  size_t w = 1;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      cell[r][c] = num(m[c][r], decimals);
      w = std::max(w, cell[r][c].size());
    }
  std::vector<std::string> out;
  for (int r = 0; r < 4; ++r) {
    std::string s = "[";
    for (int c = 0; c < 4; ++c) s += " " + std::string(w - cell[r][c].size(), ' ') + cell[r][c];
    out.push_back(s + " ]");
  }
  return out;
}

}  // namespace lab::proj
