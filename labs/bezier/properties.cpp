// properties — course 8.2.1: the seven properties of a Bézier curve, each in a view.
//
// Concept: (i) b is a polynomial curve of degree <= n: its power-basis form x(t) = sum c_k t^k,
// c_k = C(n, k) Delta^k b_0 (forward differences), evaluated by Horner (dark dots) lies on the
// curve; a polygon of evenly spaced collinear points gives degree 1 < n. (ii) the curve
// interpolates the polygon's ends, so a closed polygon (b_3 = b_0) gives a closed curve; (iii)
// the curve lies in the convex hull of its control points; (iv) invariance under an affine change
// of parameter: the curve b^[alpha, beta] of the same polygon on [alpha, beta] (Bernstein in
// (u - alpha) / (beta - alpha)), at u = phi(t) = alpha + t (beta - alpha) (dots), is b(t); (v)
// affine invariance: the curve of the moved points tau(b_i) (wide, pale) is the moved curve
// tau(b(t)) (dark dots, computed point by point on the CPU); (vi) barycentric combinations: the
// curve of ((1 - a) b_i + a b~_i) (wide) is (1 - a) b(t) + a b~(t) (dots); (vii) the reversed
// polygon (b_n, ..., b_0) gives the same curve run backwards: b~(t) (wide) meets b(1 - t) (dots).
// Controls: the panel's tau (angle, scale, shift), alpha and beta of (iv), a of (vi), and the
// polygon's second point.
#include <cmath>

#include "labs/bezier/bezier.hpp"

namespace bezier {

namespace gl = lab::ff::gl;

namespace {
// (i): the power-basis coefficients c_k = C(n, k) Delta^k b_0 of one coordinate, and Horner.
std::vector<double> powerBasis(const std::vector<double>& b) {
  const int n = int(b.size()) - 1;
  std::vector<double> c, d = b;  // d: the k-th forward differences
  for (int k = 0; k <= n; ++k) {
    c.push_back(double(bz::binomial(n, k)) * d[0]);
    for (size_t i = 0; i + 1 < d.size(); ++i) d[i] = d[i + 1] - d[i];
    d.pop_back();
  }
  return c;
}
double horner(const std::vector<double>& c, double t) {
  double v = 0;
  for (size_t k = c.size(); k-- > 0;) v = v * t + c[k];
  return v;
}
std::vector<double> coordinate(const std::vector<P2>& pts, int k) {
  std::vector<double> v;
  for (const P2& p : pts) v.push_back(p[k]);
  return v;
}
// "1 + 3t + 12t^2 - 8t^3": the polynomial as the notes write one; its degree.
std::string polynomial(const std::vector<double>& c, int* degree) {
  std::string s;
  *degree = 0;
  for (size_t k = 0; k < c.size(); ++k) {
    if (std::abs(c[k]) < 1e-12) continue;
    *degree = int(k);
    const double a = std::abs(c[k]);
    std::string term = (k == 0 || a != 1) ? lab::proj::num(a, 3) : "";
    if (k > 0) term += "t" + (k > 1 ? "^" + std::to_string(k) : std::string());
    s += s.empty() ? (c[k] < 0 ? "-" + term : term) : (c[k] < 0 ? " - " : " + ") + term;
  }
  return s.empty() ? "0" : s;
}
// (iv): the curve of the polygon on [alpha, beta]: Bernstein in (u - alpha) / (beta - alpha).
P2 onInterval(const std::vector<P2>& pts, double alpha, double beta, double u) {
  const int n = int(pts.size()) - 1;
  P2 p(0);
  for (int i = 0; i <= n; ++i) {
    const double w = double(bz::binomial(n, i)) * std::pow((u - alpha) / (beta - alpha), i) * std::pow((beta - u) / (beta - alpha), n - i);
    p += w * pts[size_t(i)];
  }
  return p;
}
constexpr int kViews = 7;
// View v's lower-left corner: three columns, three rows, the last row (vii) and the text.
glm::vec2 corner(int v) { return {400.0f * float(v % 3) + 8, 800.0f - 265.0f * float(v / 3 + 1) + 2}; }
// The plane of the base views: 12 x 7 units in 384 x 224 pixels, grid lines a quarter pixel off
// the pixel edges (1 / 32 of a unit a pixel).
void basePlane(Builder& b) { plane(b, -1.5078125, 10.4921875, -0.5078125, 6.4921875); }
}  // namespace

class Properties : public KitScene {
public:
  Properties() : KitScene(Still) {}
  void declare(lab::ParamList& l) override {
    l.add("angle", angle_, -180, 180, "tau's rotation (degrees)");
    l.add("scale_x", sx_, 0.2f, 2, "tau's scaling along x (before the rotation)");
    l.add("scale_y", sy_, 0.2f, 2, "tau's scaling along y");
    l.add("shift_x", tx_, -5, 5, "tau's translation x");
    l.add("shift_y", ty_, -5, 5, "tau's translation y");
    l.add("alpha", alpha_, -10, 10, "(iv): the interval [alpha, beta] the second parametrisation runs over");
    l.add("beta", beta_, -10, 10, "(iv): the interval's end (not alpha)");
    l.add("a", a_, -1, 2, "(vi): the barycentric weight: (1 - a) b_i + a b~_i");
    l.add("x1", b1_[0], -1, 9, "b_1's x (every view)");
    l.add("y1", b1_[1], -1, 7, "b_1's y (every view)");
  }
  std::vector<P2> base() const { return {{1, 1}, {b1_[0], b1_[1]}, {7, 6}, {8, 1}}; }
  std::vector<P2> other() const { return {{0, 3}, {3, 0}, {6, 1}, {9, 4}}; }  // (vi)'s b~
  std::vector<P2> line() const { return {{2, 0.25}, {3.5, 0.25}, {5, 0.25}, {6.5, 0.25}}; }  // (i): degree 1
  P2 tau(P2 p) const {
    const double a = glm::radians(double(angle_)), x = sx_ * p.x, y = sy_ * p.y;
    return {std::cos(a) * x - std::sin(a) * y + tx_, std::sin(a) * x + std::cos(a) * y + ty_};
  }
  std::vector<P2> mix() const {
    std::vector<P2> m;
    for (size_t i = 0; i < 4; ++i) m.push_back((1.0 - a_) * base()[i] + double(a_) * other()[i]);
    return m;
  }
  bool intervalOk() const { return alpha_ != beta_; }
  static constexpr lab::Color kDots{0.05f, 0.1f, 0.35f, 1}, kWide{0.6f, 0.75f, 1, 1};
  // Points computed on the CPU from each property's other side, found on the drawn curve.
  std::vector<Probe> probes(const lab::Frame&) const override {
    std::vector<Probe> out;
    const std::vector<P2> pts = base();
    std::vector<P2> moved, rev(pts.rbegin(), pts.rend());
    for (const P2& p : pts) moved.push_back(tau(p));
    const auto cx = powerBasis(coordinate(pts, 0)), cy = powerBasis(coordinate(pts, 1));
    const std::vector<P2> b2 = other(), m = mix();
    for (int k = 0; k <= 10; ++k) {
      const double t = k / 10.0, off = t + 0.05 > 1 ? t - 0.05 : t + 0.05;  // between two dots
      out.push_back({0, glm::dvec4(horner(cx, off), horner(cy, off), 0, 1), kWide, "(i) the power-basis form"});
      if (intervalOk())
        out.push_back({3, glm::dvec4(onInterval(pts, alpha_, beta_, alpha_ + off * (beta_ - alpha_)), 0, 1), kWide, "(iv) b^[alpha, beta](phi(t))"});
      out.push_back({4, glm::dvec4(tau(at(pts, t)), 0, 1), kDots, "tau(b(t))"});
      out.push_back({4, glm::dvec4(at(moved, off), 0, 1), kWide, "the curve of tau(b_i)"});
      out.push_back({5, glm::dvec4((1.0 - a_) * at(pts, off) + double(a_) * at(b2, off), 0, 1), kWide, "(vi) (1 - a) b + a b~"});
      out.push_back({6, glm::dvec4(at(pts, 1 - t), 0, 1), kDots, "b(1 - t)"});
    }
    std::vector<P2> closed = pts;
    closed.back() = closed.front();
    out.push_back({1, glm::dvec4(closed.front(), 0, 1), kPoint, "b(0) = b(1) = b_0"});
    return out;
  }

protected:
  void wideCurve(Builder& b, const std::vector<P2>& pts) const { drawCurve(b, pts, 100, kWide, 7); }
  void dots(Builder& b, const std::vector<P2>& at) const {
    b.state.pointSize = 6;
    b.color(kDots[0], kDots[1], kDots[2]);
    b.begin(gl::Points);
    for (const P2& p : at) b.vertex2f(float(p.x), float(p.y));
    b.end();
    b.state.pointSize = 1;
  }
  void build(Builder& b, lab::Frame& f) const override {
    const std::vector<P2> pts = base();
    using lab::proj::num;
    std::string titles[kViews] = {lab::tr("(i) degree <= n"), lab::tr("(ii) a closed polygon: a closed curve"),
                                  lab::tr("(iii) in the convex hull (its ends on its boundary)"), lab::tr("(iv) an affine change of parameter"),
                                  lab::tr("(v) affine invariance: curve of tau(b_i) = tau(curve)"),
                                  lab::tr("(vi) barycentric combinations"), lab::tr("(vii) reversed: b~(t) = b(1 - t)")};
    for (int v = 0; v < kViews; ++v) {
      const glm::vec2 o = corner(v);
      newView(b, f, o.x, o.y, 384, 224);
      b.view().clear = true;
      b.view().clearColor = {1, 1, 1, 1};
      if (v == 0) {
        basePlane(b);
        drawPolygon(b, pts);
        wideCurve(b, pts);
        const auto cx = powerBasis(coordinate(pts, 0)), cy = powerBasis(coordinate(pts, 1));
        std::vector<P2> image;
        for (int k = 0; k <= 10; ++k) image.push_back({horner(cx, k / 10.0), horner(cy, k / 10.0)});
        b.comment(lab::tr("(x(t), y(t)) from the power-basis polynomials, t = 0, 0.1, ..., 1 (Horner)"));
        dots(b, image);
        b.comment(lab::tr("evenly spaced collinear control points: a curve of degree 1 < n = 3"));
        drawPolygon(b, line());
        drawCurve(b, line(), 100, kCurve);
        int dx = 0, dy = 0, lx = 0, ly = 0;
        const std::string px = polynomial(cx, &dx), py = polynomial(cy, &dy);
        polynomial(powerBasis(coordinate(line(), 0)), &lx);
        polynomial(powerBasis(coordinate(line(), 1)), &ly);
        titles[0] = lab::fill(lab::tr("(i) degree <= n = 3: {} here, {} for the line below"),
                              {std::to_string(std::max(dx, dy)), std::to_string(std::max(lx, ly))});
        label(f, o.x + 2, o.y + 228, "x = " + px + ", y = " + py, {0.3f, 0.3f, 0.3f, 1});
      } else if (v == 1) {
        std::vector<P2> closed = pts;
        closed.back() = closed.front();
        basePlane(b);
        drawPolygon(b, closed);
        drawCurve(b, closed, 100, kCurve);
        dot(b, closed.front(), kPoint, 11);
        label(f, o.x + 2, o.y + 228, "b_3 = b_0: b(0) = b(1) = b_0 (magenta)", {0.3f, 0.3f, 0.3f, 1});
      } else if (v == 2) {
        basePlane(b);
        drawHull(b, pts);
        drawPolygon(b, pts);
        drawCurve(b, pts, 100, kCurve);
        label(f, o.x + 2, o.y + 228, lab::tr("pale blue: the hull of b_0 .. b_3"), {0.3f, 0.3f, 0.3f, 1});
      } else if (v == 3) {
        basePlane(b);
        drawPolygon(b, pts);
        wideCurve(b, pts);
        if (intervalOk()) {
          std::vector<P2> image;
          for (int k = 0; k <= 10; ++k) image.push_back(onInterval(pts, alpha_, beta_, alpha_ + k / 10.0 * (beta_ - alpha_)));
          b.comment(lab::tr("b^[alpha, beta](u) at u = alpha + t (beta - alpha), t = 0, 0.1, ..., 1"));
          dots(b, image);
        }
        label(f, o.x + 2, o.y + 228, intervalOk() ? lab::fill(lab::tr("dots: b^[{}, {}](phi(t)), phi(t) = {} + {} t"),
                                                                  {num(alpha_, 2), num(beta_, 2), num(alpha_, 2), num(beta_ - alpha_, 2)})
                                                  : std::string(lab::tr("alpha = beta: no interval (choose beta != alpha)")),
              intervalOk() ? lab::Color{0.3f, 0.3f, 0.3f, 1} : lab::Color{0.8f, 0, 0, 1});
      } else if (v == 4) {
        std::vector<P2> moved;
        for (const P2& p : pts) moved.push_back(tau(p));
        plane(b, -6, 12, -4.5, 6);
        b.comment(lab::tr("tau(b_i): the moved control polygon, and its curve (wide)"));
        drawPolygon(b, moved);
        wideCurve(b, moved);
        std::vector<P2> image;
        for (int k = 0; k <= 10; ++k) image.push_back(tau(at(pts, k / 10.0)));
        b.comment(lab::tr("tau(b(t)) for t = 0, 0.1, ..., 1: the original curve's points, moved"));
        dots(b, image);
        label(f, o.x + 2, o.y + 228, lab::fill(lab::tr("tau: rotate {}, scale ({}, {}), shift ({}, {})"),
                                               {num(angle_, 1), num(sx_, 2), num(sy_, 2), num(tx_, 2), num(ty_, 2)}), {0.3f, 0.3f, 0.3f, 1});
      } else if (v == 5) {
        const std::vector<P2> b2 = other(), m = mix();
        basePlane(b);
        b.comment(lab::tr("b (the base polygon's curve) and b~ (the second polygon's), thin"));
        drawCurve(b, pts, 100, kPolygon, 1);
        drawCurve(b, b2, 100, kPolygon, 1);
        b.comment(lab::tr("the combined polygon (1 - a) b_i + a b~_i and its curve (wide)"));
        drawPolygon(b, m);
        wideCurve(b, m);
        std::vector<P2> image;
        for (int k = 0; k <= 10; ++k) image.push_back((1.0 - a_) * at(pts, k / 10.0) + double(a_) * at(b2, k / 10.0));
        b.comment(lab::tr("(1 - a) b(t) + a b~(t) for t = 0, 0.1, ..., 1"));
        dots(b, image);
        label(f, o.x + 2, o.y + 228, lab::fill(lab::tr("a = {}; grey: b, b~; dots: (1 - a) b + a b~"), {num(a_, 2)}), {0.3f, 0.3f, 0.3f, 1});
      } else {
        std::vector<P2> rev(pts.rbegin(), pts.rend());
        basePlane(b);
        drawPolygon(b, rev);
        wideCurve(b, rev);
        std::vector<P2> image;
        for (int k = 0; k <= 10; ++k) image.push_back(at(pts, 1 - k / 10.0));
        b.comment(lab::tr("b(1 - t) for t = 0, 0.1, ..., 1 (the original polygon's curve)"));
        dots(b, image);
        label(f, o.x + 2, o.y + 228, lab::tr("wide: the curve of (b_3, b_2, b_1, b_0)"), {0.3f, 0.3f, 0.3f, 1});
      }
      label(f, o.x + 2, o.y + 244, titles[v]);
    }
    label(f, 416, 200, lab::tr("In every view the wide pale curve is drawn by de Casteljau (8.2.1)"));
    label(f, 416, 182, lab::tr("from its control polygon (grey); the dark dots are the same curve"));
    label(f, 416, 164, lab::tr("computed from the property's other side, on the CPU."));
    label(f, 416, 128, "b_0 = (1, 1), b_1 = (" + num(b1_[0], 2) + ", " + num(b1_[1], 2) + "), b_2 = (7, 6), b_3 = (8, 1)", {0.3f, 0.3f, 0.3f, 1});
    label(f, 416, 110, "(vi): b~ = (0, 3), (3, 0), (6, 1), (9, 4)", {0.3f, 0.3f, 0.3f, 1});
  }

private:
  float angle_ = 30, sx_ = 1.2f, sy_ = 0.7f, tx_ = -2, ty_ = -1;
  float alpha_ = 2, beta_ = 5, a_ = 0.5f;
  float b1_[2] = {2, 6};
};

LAB_SCENE(Properties, "properties", "8.2.1", "The curve's seven properties: degree, ends, convex hull, change of parameter, affine and barycentric invariance, reversal", 1200, 800);

}  // namespace bezier
