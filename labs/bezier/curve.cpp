// curve — course 8.2.1: a Bézier curve from its control polygon, and de Casteljau's
// algorithm at a parameter t with every intermediate point.
//
// Concept: b(t) = sum B_i^n(t) b_i (8.2) is drawn (blue) over its control polygon (grey) and the
// polygon's convex hull (pale blue): the curve never leaves the hull, starts at b_0 and ends at
// b_n. At t, de Casteljau (8.2.1) interpolates each leg of the polygon at ratio t : (1 - t)
// (level r = 1, green), then the legs of that polygon (r = 2, orange), ... down to one point,
// b_0^n(t) = b(t) (magenta), which the Bernstein form gives too (both printed). t runs with the
// clock (`animate`). `reversed` takes the polygon backwards: the same curve, b~(t) = b(1 - t);
// `closed` makes b_n = b_0: the curve closes.
// Controls: N selects a control point, left-drag moves it; the panel's points, count, t.
#include <cmath>
#include <cstdio>

#include "labs/bezier/bezier.hpp"

namespace bezier {

class Curve : public KitScene {
public:
  Curve() : KitScene(Still) {}
  void declare(lab::ParamList& l) override {
    l.add("count", count_, 2, 6, "control points b_0 .. b_n (n + 1 of them: the degree is n)");
    for (int i = 0; i < 6; ++i) {  // the panel shows b_i only while it is one of the count
      l.add("x" + std::to_string(i), p_[i][0], -1, 11, lab::fill(lab::tr("b_{}'s x"), {std::to_string(i)})).shown = [this, i] { return i < count_; };
      l.add("y" + std::to_string(i), p_[i][1], -1, 8, lab::fill(lab::tr("b_{}'s y"), {std::to_string(i)})).shown = [this, i] { return i < count_; };
    }
    l.add("selected", selected_, 0, 5, "the control point the mouse drags");
    l.add("t", t_, 0, 1, "de Casteljau's parameter (where `animate` starts)").inEffect = [this](double time) {
      return animate_ ? lab::proj::num(tAt(time), 3) + " (animated)" : std::string();
    };
    l.add("animate", animate_, "t runs from its value with the clock (0.1 per second)");
    l.add("reversed", reversed_, "the polygon taken backwards: (b_n, ..., b_0)");
    l.add("closed", closed_, "b_n moved onto b_0: a closed polygon");
  }
  std::vector<lab::SceneKey> keys() const override { return {{'N', "selected", LAB_TEXT("select the next control point")}}; }
  std::vector<lab::SceneDrag> drags() const override {
    const std::string i = std::to_string(selected_);
    return {{0, "x" + i, "y" + i, 12.0 / 640, LAB_TEXT("move the selected control point")}};
  }
  std::vector<P2> points() const {
    std::vector<P2> pts;
    for (int i = 0; i < count_; ++i) pts.push_back({p_[i][0], p_[i][1]});
    if (closed_) pts.back() = pts.front();
    if (reversed_) std::reverse(pts.begin(), pts.end());
    return pts;
  }
  double tAt(double time) const {
    if (!animate_) return t_;
    const double t = t_ + 0.1 * time;
    return t - std::floor(t);
  }
  std::vector<Probe> probes(const lab::Frame& f) const override {
    std::vector<Probe> out;
    const std::vector<P2> pts = points();
    const double t = tAt(f.time);
    for (int k = 1; k < 20; ++k) {
      const double s = k / 20.0;
      if (std::abs(s - t) < 0.08) continue;  // de Casteljau's points sit there
      out.push_back({0, glm::dvec4(at(pts, s), 0, 1), kCurve, "b(t) by the Bernstein form"});
    }
    out.push_back({0, glm::dvec4(at(pts, t), 0, 1), kPoint, "b(t), de Casteljau's last point"});
    return out;
  }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    const std::vector<P2> pts = points();
    const double t = tAt(f.time);
    newView(b, f, 20, 100, 640, 480);
    plane(b, -1, 11, -1, 8);
    drawHull(b, pts);
    drawPolygon(b, pts);
    drawCurve(b, pts, 120, kCurve);
    drawCasteljau(b, pts, t);
    // The selected point, ringed.
    const int sel = std::min(selected_, count_ - 1);
    dot(b, {p_[sel][0], p_[sel][1]}, {0.2f, 0.2f, 0.2f, 1}, 12);
    dot(b, {p_[sel][0], p_[sel][1]}, {1, 1, 1, 1}, 8);
    dot(b, {p_[sel][0], p_[sel][1]}, kPolygon, 6);
    for (size_t i = 0; i < pts.size(); ++i) {
      const glm::dvec2 w = windowOf(b.view(), glm::dvec4(pts[i], 0, 1));
      f.label(float(w.x) + 6, float(w.y) + 6, "b" + std::to_string(i), {0.2f, 0.2f, 0.2f, 1});
    }
    // The numbers.
    float y = 580;
    auto line = [&](const std::string& s, lab::Color c = {0, 0, 0, 1}) { label(f, 680, y, s, c); y -= 17; };
    using lab::proj::num;
    line("n = " + std::to_string(pts.size() - 1) + (reversed_ ? lab::tr(" (reversed)") : "") + (closed_ ? lab::tr(" (closed)") : ""));
    for (size_t i = 0; i < pts.size(); ++i) line("b" + std::to_string(i) + " = (" + num(pts[i].x, 2) + ", " + num(pts[i].y, 2) + ")", kPolygon);
    y -= 6;
    line("t = " + num(t, 3) + (animate_ ? lab::tr(" (animated)") : ""));
    const auto levels = bz::casteljau(polygon(pts), t);
    for (size_t r = 1; r < levels.size(); ++r) {
      std::string s = "r = " + std::to_string(r) + ":";
      for (const auto& p : levels[r]) s += " (" + num(p[0], 2) + ", " + num(p[1], 2) + ")";
      line(s, r + 1 == levels.size() ? kPoint : levelColour(int(r)));
    }
    const P2 bern = at(pts, t);
    line("Bernstein (8.2): b(t) = (" + num(bern.x, 4) + ", " + num(bern.y, 4) + ")", kCurve);
    y -= 6;
    line(lab::tr("b(0) = b0, b(1) = bn: the ends interpolated"));
    line(lab::tr("the curve stays in the hull (pale blue)"));
    if (reversed_) {
      const P2 fwd = at(std::vector<P2>(pts.rbegin(), pts.rend()), 1 - t);
      line(lab::fill(lab::tr("reversed: b~(t) = b(1 - t) = ({}, {})"), {num(fwd.x, 4), num(fwd.y, 4)}));
    }
    if (closed_) line(lab::tr("closed polygon: b(0) = b(1), a closed curve"));
    label(f, 20, 70, lab::fill(lab::tr("N: select the next point (now b{}), drag: move it"), {std::to_string(sel)}), {0.4f, 0.4f, 0.4f, 1});
    label(f, 20, 52, lab::tr("green, orange, ...: de Casteljau's levels b_i^r(t) (8.2.1); magenta: b_0^n(t) = b(t)"), {0.4f, 0.4f, 0.4f, 1});
  }

private:
  int count_ = 4, selected_ = 1;
  float p_[6][2] = {{1, 1}, {2, 6}, {7, 7}, {9, 2}, {6, 0.5f}, {4, 3}};
  float t_ = 0.4f;
  bool animate_ = true, reversed_ = false, closed_ = false;
};

LAB_SCENE(Curve, "curve", "8.2.1", "A Bezier curve from a dragged control polygon, its convex hull, and de Casteljau's points at t, animated", 1000, 600);

}  // namespace bezier
