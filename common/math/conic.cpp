#include "common/math/conic.hpp"

#include "common/i18n/i18n.hpp"  // the worked steps' words; the types stay English (they are identities)
#include "common/math/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace lab::conic {

using lab::proj::det;
using lab::proj::eliminate;
using lab::proj::Vec;

namespace {

std::vector<std::string> unknowns(int n, bool constant) {
  std::vector<std::string> u;
  for (int i = 1; i <= n; ++i) u.push_back("x" + std::to_string(i));
  if (constant) u.push_back("1");
  return u;
}

// A term of the equation as the notes print it: "+ 8 x1 x2", "- x1", "+ 1/9 x1^2".
void term(std::string& s, const Rational& c, const std::string& monomial) {
  if (c.isZero()) return;
  const bool neg = c.n < 0;
  const Rational m = neg ? -c : c;
  std::string coef = (m == Rational(1) && !monomial.empty()) ? "" : m.str();
  if (!s.empty()) s += neg ? " - " : " + ";
  else if (neg) s += "-";
  s += coef + (coef.empty() || monomial.empty() ? "" : " ") + monomial;
}

// Jacobi's method for a symmetric n x n matrix (n <= 3): eigenvalues and unit eigenvectors.
void jacobi(int n, double m[3][3], double values[3], glm::dvec3 vectors[3]) {
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int sweep = 0; sweep < 60; ++sweep) {
    double off = 0;
    for (int p = 0; p < n; ++p)
      for (int q = p + 1; q < n; ++q) off += m[p][q] * m[p][q];
    if (off < 1e-30) break;
    for (int p = 0; p < n; ++p)
      for (int q = p + 1; q < n; ++q) {
        if (std::abs(m[p][q]) < 1e-300) continue;
        const double theta = (m[q][q] - m[p][p]) / (2 * m[p][q]);
        const double t = (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < n; ++k) {  // columns p, q of m J
          const double mkp = m[k][p], mkq = m[k][q];
          m[k][p] = c * mkp - s * mkq;
          m[k][q] = s * mkp + c * mkq;
        }
        for (int k = 0; k < n; ++k) {  // rows p, q of J^T (m J)
          const double mpk = m[p][k], mqk = m[q][k];
          m[p][k] = c * mpk - s * mqk;
          m[q][k] = s * mpk + c * mqk;
        }
        for (int k = 0; k < n; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  for (int i = 0; i < n; ++i) {
    values[i] = m[i][i];
    vectors[i] = glm::dvec3(v[0][i], n > 1 ? v[1][i] : 0, n > 2 ? v[2][i] : 0);
  }
}

std::string signedNum(double v, bool first) {
  v = std::round(v * 1e4) / 1e4;  // 4 decimals; whole numbers without any
  const std::string s = lab::proj::num(std::abs(v), 4);
  if (first) return (v < 0 ? "-" : "") + s;
  return (v < 0 ? " - " : " + ") + s;
}

}  // namespace

Mat Equation::a() const {
  Mat m;
  for (int i = 0; i < n; ++i) m.push_back(Vec(A[size_t(i)].begin(), A[size_t(i)].begin() + n));
  return m;
}

double Equation::value(const std::vector<double>& x) const {
  std::vector<double> h(x);
  h.push_back(1);
  double s = 0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) s += h[size_t(i)] * at(i, j) * h[size_t(j)];
  return s;
}

std::string Equation::text() const {
  std::string s;
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) {
      const std::string xi = "x" + std::to_string(i + 1), xj = "x" + std::to_string(j + 1);
      term(s, i == j ? A[size_t(i)][size_t(i)] : Rational(2) * A[size_t(i)][size_t(j)], i == j ? xi + "^2" : xi + " " + xj);
    }
  for (int i = 0; i < n; ++i) term(s, Rational(2) * A[size_t(i)][size_t(n)], "x" + std::to_string(i + 1));
  term(s, A[size_t(n)][size_t(n)], "");
  return (s.empty() ? "0" : s) + " = 0";
}

Equation conic(Rational a11, Rational a12, Rational a22, Rational a13, Rational a23, Rational a33) {
  return {2, {{a11, a12, a13}, {a12, a22, a23}, {a13, a23, a33}}};
}

Equation quadric(Rational a11, Rational a22, Rational a33, Rational a12, Rational a13, Rational a23, Rational a14,
                 Rational a24, Rational a34, Rational a44) {
  return {3, {{a11, a12, a13, a14}, {a12, a22, a23, a24}, {a13, a23, a33, a34}, {a14, a24, a34, a44}}};
}

Rational approx(double v) {
  // Continued fractions: the convergents p/q of v until q passes 10000 or v is matched.
  if (!std::isfinite(v)) throw std::invalid_argument("not a number");
  const double sign = v < 0 ? -1 : 1;
  double x = std::abs(v);
  long long p0 = 0, q0 = 1, p1 = 1, q1 = 0;
  for (int i = 0; i < 40; ++i) {
    const double a = std::floor(x);
    const long long p2 = (long long)a * p1 + p0, q2 = (long long)a * q1 + q0;
    if (q2 > 10000) break;
    p0 = p1, q0 = q1, p1 = p2, q1 = q2;
    if (std::abs(double(p1) / double(q1) - std::abs(v)) < 1e-6 * std::max(1.0, std::abs(v))) break;
    const double frac = x - a;
    if (frac < 1e-12) break;
    x = 1 / frac;
  }
  return Rational((long long)sign * p1, q1);
}

Equation affineChange(const Equation& e, const Mat& M, const std::vector<Rational>& t) {
  const size_t n = size_t(e.n);
  if (M.size() != n || t.size() != n) throw std::invalid_argument("affineChange: M must be n x n and t have n entries");
  Mat T(n + 1, std::vector<Rational>(n + 1, Rational(0)));
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) T[i][j] = M[i][j];
    T[i][n] = t[i];
  }
  T[n][n] = 1;
  Mat Tt(n + 1, std::vector<Rational>(n + 1));
  for (size_t i = 0; i <= n; ++i)
    for (size_t j = 0; j <= n; ++j) Tt[i][j] = T[j][i];
  Equation out = e;
  out.A = lab::proj::multiply(Tt, lab::proj::multiply(e.A, T));
  return out;
}

Invariants invariants(const Equation& e) {
  Invariants inv;
  inv.delta = det(e.a());
  inv.Delta = det(e.A);
  inv.r = eliminate(e.a(), unknowns(e.n, false)).rank();
  inv.R = eliminate(e.A, unknowns(e.n, true)).rank();
  return inv;
}

// The centres in words: English (the answers' JSON, Centres::text) or in the language of the run.
static std::string centresText(const Centres& c, bool translated) {
  auto say = [&](const char* english) { return std::string(translated ? lab::tr(english) : english); };
  if (c.dimension < 0) return say(LAB_TEXT("none (the system is incompatible)"));
  const std::string p = lab::proj::str(c.point, "(", ")");
  if (c.dimension == 0) return lab::fill(say(LAB_TEXT("the point {}")), {p});
  const std::string d0 = lab::proj::str(c.directions[0], "(", ")");
  if (c.dimension == 1) return lab::fill(say(LAB_TEXT("the line {} + s {}")), {p, d0});
  return lab::fill(say(LAB_TEXT("the plane {} + s {} + t {}")), {p, d0, lab::proj::str(c.directions[1], "(", ")")});
}

Centres centres(const Equation& e, std::vector<std::string>* steps) {
  Centres c;
  Mat system;  // a x + b = 0 as the rows (a_i1 .. a_in | a_i,n+1)
  for (int i = 0; i < e.n; ++i) system.push_back(Vec(e.A[size_t(i)].begin(), e.A[size_t(i)].end()));
  const auto el = eliminate(system, unknowns(e.n, true));
  if (steps) {
    steps->push_back(lab::fill(lab::tr("The centres solve a x + b = 0 (the first {} rows of A, the last column as the constant):"),
                               {std::to_string(e.n)}));
    for (const std::string& s : el.steps) steps->push_back(s);
  }
  if (std::find(el.pivots.begin(), el.pivots.end(), e.n) != el.pivots.end()) {
    c.text = centresText(c, false);
    return c;
  }
  c.point.assign(size_t(e.n), Rational(0));
  for (size_t row = 0; row < el.pivots.size(); ++row) c.point[size_t(el.pivots[row])] = -el.reduced[row][size_t(e.n)];
  c.directions = lab::proj::nullSpace(e.a());
  c.dimension = int(c.directions.size());
  c.text = centresText(c, false);
  return c;
}

std::string centresInWords(const Centres& c) { return centresText(c, true); }

std::string typeWithArticle(const std::string& type) {
  // withArticle's English, each one a message of its own: Romanian nouns have genders.
  static const char* const kWith[][2] = {
      {"ellipse", LAB_TEXT("an ellipse")},
      {"imaginary ellipse", LAB_TEXT("an imaginary ellipse")},
      {"hyperbola", LAB_TEXT("a hyperbola")},
      {"parabola", LAB_TEXT("a parabola")},
      {"double point", LAB_TEXT("a double point")},
      {"secant lines", LAB_TEXT("a pair of secant lines")},
      {"parallel lines", LAB_TEXT("a pair of parallel lines")},
      {"imaginary parallel lines", LAB_TEXT("a pair of imaginary parallel lines")},
      {"double line", LAB_TEXT("a double line")},
      {"ellipsoid", LAB_TEXT("an ellipsoid")},
      {"hyperboloid of one sheet", LAB_TEXT("a hyperboloid of one sheet")},
      {"hyperboloid of two sheets", LAB_TEXT("a hyperboloid of two sheets")},
      {"imaginary ellipsoid", LAB_TEXT("an imaginary ellipsoid")},
      {"elliptic paraboloid", LAB_TEXT("an elliptic paraboloid")},
      {"hyperbolic paraboloid", LAB_TEXT("a hyperbolic paraboloid")},
      {"imaginary cone", LAB_TEXT("an imaginary cone")},
      {"cone", LAB_TEXT("a cone")},
      {"elliptic cylinder", LAB_TEXT("an elliptic cylinder")},
      {"hyperbolic cylinder", LAB_TEXT("a hyperbolic cylinder")},
      {"imaginary cylinder", LAB_TEXT("an imaginary cylinder")},
      {"parabolic cylinder", LAB_TEXT("a parabolic cylinder")},
      {"secant planes", LAB_TEXT("a pair of secant planes")},
      {"parallel planes", LAB_TEXT("a pair of parallel planes")},
      {"imaginary parallel planes", LAB_TEXT("a pair of imaginary parallel planes")},
      {"double plane", LAB_TEXT("a double plane")},
  };
  for (const auto& w : kWith)
    if (type == w[0]) return lab::tr(w[1]);
  return lab::geo::withArticle(type);
}

Canonical canonical(const Equation& e) {
  Canonical c;
  c.n = e.n;
  const int n = e.n;
  double m[3][3] = {}, values[3] = {};
  glm::dvec3 vectors[3];
  double scale = 0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) scale = std::max(scale, std::abs(e.at(i, j)));
  if (scale == 0) throw std::invalid_argument("every coefficient is 0: not an equation of degree 2");
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m[i][j] = e.at(i, j);
  jacobi(n, m, values, vectors);
  const double eps = 1e-9 * scale;
  glm::dvec3 b(0);
  for (int i = 0; i < n; ++i) b[i] = e.at(i, n);
  // y = Q^T x: sum lambda_i y_i^2 + 2 sum beta_i y_i + c.
  double constant = e.at(n, n);
  glm::dvec3 origin(0), g(0);  // g: the linear part left in the zero eigenspace
  std::vector<glm::dvec3> zero;
  for (int i = 0; i < n; ++i) {
    const double beta = glm::dot(vectors[i], b);
    if (std::abs(values[i]) > eps) {
      c.lambda.push_back(values[i]);
      c.axes.push_back(vectors[i]);
      origin -= beta / values[i] * vectors[i];  // y_i = z_i - beta_i / lambda_i
      constant -= beta * beta / values[i];
    } else {
      zero.push_back(vectors[i]);
      g += beta * vectors[i];
    }
  }
  const double gl = glm::length(g);
  if (gl > eps) {
    c.linear = true;
    c.beta = gl;
    c.linearAxis = g / gl;
    origin -= constant / (2 * gl) * c.linearAxis;  // the constant goes into the shift along w
    for (const glm::dvec3& z : zero) {  // the free directions: the zero eigenspace without g
      glm::dvec3 f = z - glm::dot(z, c.linearAxis) * c.linearAxis;
      for (const glm::dvec3& prev : c.free) f -= glm::dot(f, prev) * prev;
      if (glm::length(f) > 1e-6) c.free.push_back(glm::normalize(f));
    }
  } else {
    c.k = std::abs(constant) > eps ? constant : 0;
    c.free = zero;
  }
  c.origin = origin;
  return c;
}

std::string Canonical::form() const {
  std::string s;
  for (size_t i = 0; i < lambda.size(); ++i) s += signedNum(lambda[i], s.empty()) + " z" + std::to_string(i + 1) + "^2";
  if (linear) s += signedNum(2 * beta, false) + " w";
  else if (k != 0) s += signedNum(k, false);
  return s + " = 0";
}

namespace {
// Signs normalised so that the constant is negative: (positive lambdas, negative lambdas).
std::pair<int, int> signs(const Canonical& c) {
  int pos = 0, neg = 0;
  const double flip = c.k > 0 ? -1 : 1;
  for (double l : c.lambda) (l * flip > 0 ? pos : neg)++;
  return {pos, neg};
}
}  // namespace

std::string type(const Canonical& c, std::string* form) {
  const auto [pos, neg] = signs(c);
  const int r = c.r(), R = c.R();
  auto name = [&](const char* n, const char* f) {
    if (form) *form = f;
    return std::string(n);
  };
  if (c.n == 2) {
    if (R == 3 && r == 2) {
      if (pos == 2) return name(LAB_TEXT("ellipse"), "x1^2 + x2^2 - 1 = 0");
      if (neg == 2) return name(LAB_TEXT("imaginary ellipse"), "-x1^2 - x2^2 - 1 = 0");
      return name(LAB_TEXT("hyperbola"), "x1^2 - x2^2 - 1 = 0");
    }
    if (R == 3 && r == 1) return name(LAB_TEXT("parabola"), "x1^2 - 2 x2 = 0");
    if (R == 2 && r == 2) return (pos == 2 || neg == 2) ? name(LAB_TEXT("double point"), "x1^2 + x2^2 = 0") : name(LAB_TEXT("secant lines"), "x1^2 - x2^2 = 0");
    if (R == 2 && r == 1) return pos == 1 ? name(LAB_TEXT("parallel lines"), "x1^2 - 1 = 0") : name(LAB_TEXT("imaginary parallel lines"), "-x1^2 - 1 = 0");
    return name(LAB_TEXT("double line"), "x1^2 = 0");
  }
  if (R == 4 && r == 3) {
    if (pos == 3) return name(LAB_TEXT("ellipsoid"), "x1^2 + x2^2 + x3^2 - 1 = 0");
    if (pos == 2) return name(LAB_TEXT("hyperboloid of one sheet"), "x1^2 + x2^2 - x3^2 - 1 = 0");
    if (pos == 1) return name(LAB_TEXT("hyperboloid of two sheets"), "x1^2 - x2^2 - x3^2 - 1 = 0");
    return name(LAB_TEXT("imaginary ellipsoid"), "-x1^2 - x2^2 - x3^2 - 1 = 0");
  }
  if (R == 4 && r == 2)
    return (pos == 2 || neg == 2) ? name(LAB_TEXT("elliptic paraboloid"), "x1^2 + x2^2 - 2 x3 = 0")
                                  : name(LAB_TEXT("hyperbolic paraboloid"), "x1^2 - x2^2 - 2 x3 = 0");
  if (R == 3 && r == 3)
    return (pos == 3 || neg == 3) ? name(LAB_TEXT("imaginary cone"), "x1^2 + x2^2 + x3^2 = 0") : name(LAB_TEXT("cone"), "x1^2 + x2^2 - x3^2 = 0");
  if (R == 3 && r == 2) {
    if (pos == 2) return name(LAB_TEXT("elliptic cylinder"), "x1^2 + x2^2 - 1 = 0");
    if (pos == 1) return name(LAB_TEXT("hyperbolic cylinder"), "x1^2 - x2^2 - 1 = 0");
    return name(LAB_TEXT("imaginary cylinder"), "-x1^2 - x2^2 - 1 = 0");
  }
  if (R == 3 && r == 1) return name(LAB_TEXT("parabolic cylinder"), "x1^2 - 2 x2 = 0");
  if (R == 2 && r == 2) return (pos == 2 || neg == 2) ? name(LAB_TEXT("double line"), "x1^2 + x2^2 = 0") : name(LAB_TEXT("secant planes"), "x1^2 - x2^2 = 0");
  if (R == 2 && r == 1) return pos == 1 ? name(LAB_TEXT("parallel planes"), "x1^2 - 1 = 0") : name(LAB_TEXT("imaginary parallel planes"), "-x1^2 - 1 = 0");
  return name(LAB_TEXT("double plane"), "x1^2 = 0");
}

bool realPointsExist(const Canonical& c) {
  const std::string t = type(c);
  return t.find("imaginary") == std::string::npos || t == "imaginary cone";
}

// ---- drawing ----------------------------------------------------------------------------------

namespace {

using Param2 = std::function<glm::dvec2(double)>;

// Samples p over [t0, t1], halving every interval whose midpoint strays more than `tol` from its
// chord, until no chord does (at least 16 intervals, at most 2^14).
// The curve's parameters t0 < ... < t1, subdivided until no chord strays more than tol from it.
void sample(const Param2& p, double t0, double t1, double tol, std::vector<double>& out) {
  std::function<void(double, glm::dvec2, double, glm::dvec2, int)> rec = [&](double a, glm::dvec2 pa, double b, glm::dvec2 pb, int depth) {
    const double m = 0.5 * (a + b);
    const glm::dvec2 pm = p(m);
    const double dev = glm::length(pm - 0.5 * (pa + pb));
    if (depth < 14 && (depth < 4 || dev > tol)) {
      rec(a, pa, m, pm, depth + 1);
      rec(m, pm, b, pb, depth + 1);
    } else {
      out.push_back(b);
    }
  };
  out.push_back(t0);
  rec(t0, p(t0), t1, p(t1), 0);
}

// Keeps the runs of the curve inside the square, each run ending where the curve itself crosses
// the square's edge (found by bisection on the parameter), so the line reaches the edge and stops.
void clipInto(const Param2& p, const std::vector<double>& ts, glm::dvec2 centre, double half, Curve& out) {
  auto inside = [&](double t) {
    const glm::dvec2 q = p(t);
    return std::abs(q.x - centre.x) <= half && std::abs(q.y - centre.y) <= half;
  };
  auto edge = [&](double in, double outside) {  // the crossing between an inside and an outside parameter
    for (int k = 0; k < 60; ++k) {
      const double m = 0.5 * (in + outside);
      (inside(m) ? in : outside) = m;
    }
    return p(in);
  };
  std::vector<glm::dvec2> run;
  for (size_t i = 0; i < ts.size(); ++i) {
    const bool in = inside(ts[i]);
    if (in) {
      if (run.empty() && i > 0) run.push_back(edge(ts[i], ts[i - 1]));
      run.push_back(p(ts[i]));
    }
    if (!in && !run.empty()) run.push_back(edge(ts[i - 1], ts[i]));
    if (!in || i + 1 == ts.size()) {
      if (run.size() >= 2) out.pieces.push_back(run);
      run.clear();
    }
  }
}

glm::dvec2 xy(const glm::dvec3& v) { return {v.x, v.y}; }

}  // namespace

Curve curve(const Canonical& c, glm::dvec2 centre, double half, double tol) {
  if (c.n != 2) throw std::invalid_argument("curve() draws conics");
  Curve out;
  const glm::dvec2 o = xy(c.origin);
  const double D = glm::length(o - centre) + half * std::sqrt(2.0) + 1;  // reaches every corner
  auto add = [&](const Param2& p, double t0, double t1) {
    std::vector<double> ts;
    sample(p, t0, t1, tol, ts);
    clipInto(p, ts, centre, half, out);
  };
  const std::string t = type(c);
  const double flip = c.k > 0 ? -1 : 1;  // normalise to k < 0
  if (t == "ellipse") {
    const double s1 = std::sqrt(-c.k * flip / (c.lambda[0] * flip)), s2 = std::sqrt(-c.k * flip / (c.lambda[1] * flip));
    const glm::dvec2 a1 = xy(c.axes[0]), a2 = xy(c.axes[1]);
    add([=](double th) { return o + s1 * std::cos(th) * a1 + s2 * std::sin(th) * a2; }, 0, 2 * M_PI);
  } else if (t == "hyperbola") {
    int ip = c.lambda[0] * flip > 0 ? 0 : 1, in = 1 - ip;  // the transverse axis is the positive one
    const double sp = std::sqrt(-c.k * flip / (c.lambda[size_t(ip)] * flip)), sn = std::sqrt(c.k * flip / (c.lambda[size_t(in)] * flip));
    const glm::dvec2 ap = xy(c.axes[size_t(ip)]), an = xy(c.axes[size_t(in)]);
    const double U = std::max(std::acosh(std::max(1.0, D / sp)), std::asinh(D / sn));
    for (double branch : {1.0, -1.0})
      add([=](double u) { return o + branch * sp * std::cosh(u) * ap + sn * std::sinh(u) * an; }, -U, U);
  } else if (t == "parabola") {
    const glm::dvec2 a = xy(c.axes[0]), w = xy(c.linearAxis);
    const double l = c.lambda[0], beta = c.beta;
    const double Z = std::max(D, std::sqrt(2 * beta * D / std::abs(l)));
    add([=](double z) { return o + z * a - (l * z * z) / (2 * beta) * w; }, -Z, Z);
  } else if (t == "double point") {
    out.points.push_back(o);
  } else if (t == "secant lines") {
    const double s1 = 1 / std::sqrt(std::abs(c.lambda[0])), s2 = 1 / std::sqrt(std::abs(c.lambda[1]));
    for (double sg : {1.0, -1.0}) {
      const glm::dvec2 d = glm::normalize(s1 * xy(c.axes[0]) + sg * s2 * xy(c.axes[1]));
      add([=](double s) { return o + s * d; }, -D, D);
    }
  } else if (t == "parallel lines" || t == "double line") {
    const double z = t == "double line" ? 0 : std::sqrt(-c.k / c.lambda[0]);
    const glm::dvec2 a = xy(c.axes[0]), f = xy(c.free.at(0));
    for (double sg : (z == 0 ? std::vector<double>{1.0} : std::vector<double>{1.0, -1.0}))
      add([=](double s) { return o + sg * z * a + s * f; }, -D, D);
  }
  return out;  // imaginary types: no real points
}

namespace {

// A patch's grid of (nu + 1) x (nv + 1) parameter points, as triangles, each clipped by the cube.
void grid(Surface& out, const Equation& e, const Patch& patch, glm::dvec3 centre, double half) {
  const double u0 = patch.u0, u1 = patch.u1, v0 = patch.v0, v1 = patch.v1;
  const int nu = patch.nu, nv = patch.nv;
  out.patches.push_back(patch);
  auto inside = [&](glm::dvec3 q) {
    return std::abs(q.x - centre.x) <= half * 1.0001 && std::abs(q.y - centre.y) <= half * 1.0001 && std::abs(q.z - centre.z) <= half * 1.0001;
  };
  auto normal = [&](glm::dvec3 q) {  // the gradient of the left-hand side: 2 (a x + b)
    glm::dvec3 g(0);
    for (int i = 0; i < 3; ++i) g[i] = e.at(i, 0) * q.x + e.at(i, 1) * q.y + e.at(i, 2) * q.z + e.at(i, 3);
    const double l = glm::length(g);
    return l > 0 ? g / l : glm::dvec3(0, 0, 1);
  };
  std::vector<glm::dvec3> pts(size_t((nu + 1) * (nv + 1)));
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) pts[size_t(i * (nv + 1) + j)] = point(patch, u0 + (u1 - u0) * i / nu, v0 + (v1 - v0) * j / nv);
  auto emit = [&](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    const glm::dvec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) < 1e-14) return;  // collapsed (at a pole, or cut to a sliver)
    // Counter-clockwise seen from the gradient's side: that side is the front face (GL_CCW).
    if (glm::dot(n, normal((a + b + c) / 3.0)) < 0) std::swap(b, c);
    for (const glm::dvec3& q : {a, b, c}) {
      out.positions.push_back(q);
      out.normals.push_back(normal(q));
    }
  };
  // Each triangle clipped by the cube's six planes (Sutherland-Hodgman), so the surface ends
  // cleanly at the box; the pieces are fanned back into triangles.
  auto tri = [&](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    if (inside(a) && inside(b) && inside(c)) return emit(a, b, c);
    std::vector<glm::dvec3> poly{a, b, c};
    for (int axis = 0; axis < 3 && !poly.empty(); ++axis)
      for (double sgn : {-1.0, 1.0}) {
        std::vector<glm::dvec3> kept;
        for (size_t i = 0; i < poly.size(); ++i) {
          const glm::dvec3 p = poly[i], q = poly[(i + 1) % poly.size()];
          const double dp = sgn * (p[axis] - centre[axis]) - half, dq = sgn * (q[axis] - centre[axis]) - half;
          if (dp <= 0) kept.push_back(p);
          if ((dp <= 0) != (dq <= 0)) kept.push_back(p + (q - p) * (dp / (dp - dq)));
        }
        poly = kept;
        if (poly.empty()) break;
      }
    for (size_t k = 1; k + 1 < poly.size(); ++k) emit(poly[0], poly[k], poly[k + 1]);
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const glm::dvec3 a = pts[size_t(i * (nv + 1) + j)], b = pts[size_t((i + 1) * (nv + 1) + j)],
                       c = pts[size_t((i + 1) * (nv + 1) + j + 1)], d = pts[size_t(i * (nv + 1) + j + 1)];
      tri(a, b, c);
      tri(a, c, d);
    }
}

}  // namespace

glm::dvec3 point(const Patch& p, double u, double v) {
  const glm::dvec3 &o = p.o, &e0 = p.e[0], &e1 = p.e[1], &e2 = p.e[2];
  const double s0 = p.s[0], s1 = p.s[1], s2 = p.s[2];
  switch (p.form) {
    case Patch::Ellipsoid: return o + s0 * std::sin(v) * std::cos(u) * e0 + s1 * std::sin(v) * std::sin(u) * e1 + s2 * std::cos(v) * e2;
    case Patch::OneSheet: return o + s0 * std::cosh(v) * std::cos(u) * e0 + s1 * std::cosh(v) * std::sin(u) * e1 + s2 * std::sinh(v) * e2;
    case Patch::TwoSheets: return o + s0 * std::cosh(v) * e0 + s1 * std::sinh(v) * std::cos(u) * e1 + s2 * std::sinh(v) * std::sin(u) * e2;
    case Patch::Cone: return o + v * (s0 * e0 + s1 * std::cos(u) * e1 + s2 * std::sin(u) * e2);
    case Patch::Paraboloid: return o + u * e0 + v * e1 - (s0 * u * u + s1 * v * v) / (2 * s2) * e2;
    case Patch::EllipticCylinder: return o + s0 * std::cos(u) * e0 + s1 * std::sin(u) * e1 + v * e2;
    case Patch::HyperbolicCylinder: return o + s0 * std::cosh(u) * e0 + s1 * std::sinh(u) * e1 + v * e2;
    case Patch::ParabolicCylinder: return o + u * e0 - s0 * u * u / (2 * s2) * e1 + v * e2;
    case Patch::Plane: return o + u * e0 + v * e1;
  }
  return o;
}

Surface surface(const Equation& e, const Canonical& c, glm::dvec3 centre, double half, int res) {
  if (c.n != 3) throw std::invalid_argument("surface() draws quadrics");
  Surface out;
  const glm::dvec3 o = c.origin;
  const double D = glm::length(o - centre) + half * std::sqrt(3.0) + 1;
  const std::string t = type(c);
  const double flip = c.k > 0 ? -1 : 1;
  std::vector<size_t> pos, neg;  // axes by the sign of lambda (normalised to k < 0)
  for (size_t i = 0; i < c.lambda.size(); ++i) (c.lambda[i] * flip > 0 ? pos : neg).push_back(i);
  auto s = [&](size_t i) { return c.k != 0 ? std::sqrt(std::abs(c.k / c.lambda[i])) : 1 / std::sqrt(std::abs(c.lambda[i])); };
  const double pi = M_PI;
  auto ax = [&](size_t i) { return c.axes[i]; };
  using F = Patch::Form;
  auto patch = [&](F form, glm::dvec3 origin, glm::dvec3 e0, glm::dvec3 e1, glm::dvec3 e2, double s0, double s1, double s2,
                   double u0, double u1, double v0, double v1, int nu, int nv) {
    Patch p;
    p.form = form;
    p.o = origin;
    p.e[0] = e0; p.e[1] = e1; p.e[2] = e2;
    p.s[0] = s0; p.s[1] = s1; p.s[2] = s2;
    p.u0 = u0; p.u1 = u1; p.v0 = v0; p.v1 = v1;
    p.nu = nu; p.nv = nv;
    grid(out, e, p, centre, half);
  };
  const glm::dvec3 none(0);
  if (t == "ellipsoid") {
    patch(F::Ellipsoid, o, ax(0), ax(1), ax(2), s(0), s(1), s(2), 0, 2 * pi, 0, pi, 2 * res, res);
  } else if (t == "hyperboloid of one sheet") {
    const size_t a = pos[0], b = pos[1], w = neg[0];
    const double V = std::asinh(D / s(w));
    patch(F::OneSheet, o, ax(a), ax(b), ax(w), s(a), s(b), s(w), 0, 2 * pi, -V, V, 2 * res, 4 * res);
  } else if (t == "hyperboloid of two sheets") {
    const size_t w = pos[0], a = neg[0], b = neg[1];
    const double V = std::acosh(std::max(1.0, D / s(w))) + std::asinh(D / std::min(s(a), s(b)));
    for (double sheet : {1.0, -1.0})
      patch(F::TwoSheets, o, ax(w), ax(a), ax(b), sheet * s(w), s(a), s(b), 0, 2 * pi, 0, V, 2 * res, 4 * res);
  } else if (t == "cone") {
    const bool fewPos = pos.size() == 1;
    const size_t w = fewPos ? pos[0] : neg[0];
    const size_t a = fewPos ? neg[0] : pos[0], b = fewPos ? neg[1] : pos[1];
    const double V = D / s(w);
    patch(F::Cone, o, ax(w), ax(a), ax(b), s(w), s(a), s(b), 0, 2 * pi, -V, V, 2 * res, 4 * res);
  } else if (t == "elliptic paraboloid" || t == "hyperbolic paraboloid") {
    const double l0 = c.lambda[0], l1 = c.lambda[1], beta = c.beta;
    const double Z = std::max(D, std::sqrt(2 * beta * D / std::min(std::abs(l0), std::abs(l1))));
    patch(F::Paraboloid, o, c.axes[0], c.axes[1], c.linearAxis, l0, l1, beta, -Z, Z, -Z, Z, 4 * res, 4 * res);
  } else if (t == "elliptic cylinder") {
    patch(F::EllipticCylinder, o, ax(0), ax(1), c.free.at(0), s(0), s(1), 0, 0, 2 * pi, -D, D, 2 * res, 2 * res);
  } else if (t == "hyperbolic cylinder") {
    const size_t a = pos[0], b = neg[0];
    const double U = std::max(std::acosh(std::max(1.0, D / s(a))), std::asinh(D / s(b)));
    for (double branch : {1.0, -1.0})
      patch(F::HyperbolicCylinder, o, ax(a), ax(b), c.free.at(0), branch * s(a), s(b), 0, -U, U, -D, D, 4 * res, 2 * res);
  } else if (t == "parabolic cylinder") {
    const double l = c.lambda[0], beta = c.beta;
    const double Z = std::max(D, std::sqrt(2 * beta * D / std::abs(l)));
    patch(F::ParabolicCylinder, o, c.axes[0], c.linearAxis, c.free.at(0), l, 0, beta, -Z, Z, -D, D, 4 * res, 2 * res);
  } else if (t == "secant planes") {
    for (double sg : {1.0, -1.0}) {
      const glm::dvec3 d = glm::normalize(s(0) * ax(0) + sg * s(1) * ax(1));
      patch(F::Plane, o, d, c.free.at(0), none, 0, 0, 0, -D, D, -D, D, 2 * res, 2 * res);
    }
  } else if (t == "parallel planes" || t == "double plane") {
    const double z = t == "double plane" ? 0 : std::sqrt(-c.k / c.lambda[0]);
    for (double sg : (z == 0 ? std::vector<double>{1.0} : std::vector<double>{1.0, -1.0}))
      patch(F::Plane, o + sg * z * ax(0), c.free.at(0), c.free.at(1), none, 0, 0, 0, -D, D, -D, D, 2 * res, 2 * res);
  } else if (t == "double line") {
    const glm::dvec3 f = c.free.at(0);
    double t0 = -D, t1 = D;  // the part of the line o + t f inside the cube (slab by slab)
    for (int i = 0; i < 3; ++i) {
      if (std::abs(f[i]) < 1e-12) {
        if (std::abs(o[i] - centre[i]) > half) t1 = t0 - 1;
        continue;
      }
      double a = (centre[i] - half - o[i]) / f[i], b = (centre[i] + half - o[i]) / f[i];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    if (t1 > t0) out.lines.push_back({o + t0 * f, o + t1 * f});
  } else if (t == "imaginary cone") {
    out.points.push_back(o);
  }
  return out;
}

}  // namespace lab::conic
