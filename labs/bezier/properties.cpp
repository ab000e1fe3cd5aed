// properties — course 8.2.1: the properties of a Bézier curve, each in a view.
//
// Concept: (ii) the curve interpolates the polygon's ends, so a closed polygon (b_3 = b_0) gives
// a closed curve; (iii) the curve lies in the convex hull of its control points; (v) affine
// invariance: the curve of the moved points tau(b_i) (wide, pale) is the moved curve tau(b(t))
// (dark dots, computed point by point on the CPU); (vii) the reversed polygon (b_n, ..., b_0)
// gives the same curve run backwards: b~(t) (wide) meets b(1 - t) (dots).
// Controls: the panel's tau (angle, scale, shift) and the polygon's second point.
#include <cmath>

#include "labs/bezier/bezier.hpp"

namespace bezier {

namespace gl = lab::ff::gl;

class Properties : public KitScene {
public:
  Properties() : KitScene(Still) {}
  void declare(lab::ParamList& l) override {
    l.add("angle", angle_, -180, 180, "tau's rotation (degrees)");
    l.add("scale_x", sx_, 0.2f, 2, "tau's scaling along x (before the rotation)");
    l.add("scale_y", sy_, 0.2f, 2, "tau's scaling along y");
    l.add("shift_x", tx_, -5, 5, "tau's translation x");
    l.add("shift_y", ty_, -5, 5, "tau's translation y");
    l.add("x1", b1_[0], -1, 9, "b_1's x (every view)");
    l.add("y1", b1_[1], -1, 7, "b_1's y (every view)");
  }
  std::vector<P2> base() const { return {{1, 1}, {b1_[0], b1_[1]}, {7, 6}, {8, 1}}; }
  P2 tau(P2 p) const {
    const double a = glm::radians(double(angle_)), x = sx_ * p.x, y = sy_ * p.y;
    return {std::cos(a) * x - std::sin(a) * y + tx_, std::sin(a) * x + std::cos(a) * y + ty_};
  }
  static constexpr lab::Color kDots{0.05f, 0.1f, 0.35f, 1}, kWide{0.6f, 0.75f, 1, 1};
  std::vector<Probe> probes(const lab::Frame&) const override {
    std::vector<Probe> out;
    const std::vector<P2> pts = base();
    std::vector<P2> moved, rev(pts.rbegin(), pts.rend());
    for (const P2& p : pts) moved.push_back(tau(p));
    for (int k = 0; k <= 10; ++k) {
      const double t = k / 10.0;
      out.push_back({2, glm::dvec4(tau(at(pts, t)), 0, 1), kDots, "tau(b(t))"});
      out.push_back({2, glm::dvec4(at(moved, t + 0.05 > 1 ? t - 0.05 : t + 0.05), 0, 1), kWide, "the curve of tau(b_i)"});
      out.push_back({3, glm::dvec4(at(pts, 1 - t), 0, 1), kDots, "b(1 - t)"});
    }
    std::vector<P2> closed = pts;
    closed.back() = closed.front();
    out.push_back({0, glm::dvec4(closed.front(), 0, 1), kPoint, "b(0) = b(1) = b_0"});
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
    const char* titles[4] = {"(ii) a closed polygon: a closed curve", "(iii) inside the convex hull",
                             "(v) affine invariance: curve of tau(b_i) = tau(curve)", "(vii) reversed: b~(t) = b(1 - t)"};
    for (int v = 0; v < 4; ++v) {
      const float x = 500.0f * float(v % 2), y = v < 2 ? 355.0f : 10.0f;
      newView(b, f, x + 10, y, 480, 310);
      b.view().clear = true;
      b.view().clearColor = {1, 1, 1, 1};
      label(f, x + 12, y + 318, titles[v]);
      if (v == 0) {
        std::vector<P2> closed = pts;
        closed.back() = closed.front();
        plane(b, -1.50625, 10.49375, -1.00625, 6.74375);  // grid lines a quarter pixel off the pixel edges
        drawPolygon(b, closed);
        drawCurve(b, closed, 100, kCurve);
        dot(b, closed.front(), kPoint, 11);
      } else if (v == 1) {
        plane(b, -1.50625, 10.49375, -1.00625, 6.74375);  // grid lines a quarter pixel off the pixel edges
        drawHull(b, pts);
        drawPolygon(b, pts);
        drawCurve(b, pts, 100, kCurve);
      } else if (v == 2) {
        std::vector<P2> moved;
        for (const P2& p : pts) moved.push_back(tau(p));
        plane(b, -6, 12, -4.5, 7.125);
        b.comment("tau(b_i): the moved control polygon, and its curve (wide)");
        drawPolygon(b, moved);
        wideCurve(b, moved);
        std::vector<P2> image;
        for (int k = 0; k <= 10; ++k) image.push_back(tau(at(pts, k / 10.0)));
        b.comment("tau(b(t)) for t = 0, 0.1, ..., 1: the original curve's points, moved");
        dots(b, image);
      } else {
        std::vector<P2> rev(pts.rbegin(), pts.rend());
        plane(b, -1.50625, 10.49375, -1.00625, 6.74375);  // grid lines a quarter pixel off the pixel edges
        drawPolygon(b, rev);
        wideCurve(b, rev);
        std::vector<P2> image;
        for (int k = 0; k <= 10; ++k) image.push_back(at(pts, 1 - k / 10.0));
        b.comment("b(1 - t) for t = 0, 0.1, ..., 1 (the original polygon's curve)");
        dots(b, image);
      }
    }
    using lab::proj::num;
    label(f, 16, 16, "tau: rotate " + num(angle_, 1) + " deg after scaling (" + num(sx_, 2) + ", " + num(sy_, 2) + "), shift (" +
                           num(tx_, 2) + ", " + num(ty_, 2) + ")", {0.4f, 0.4f, 0.4f, 1});
  }

private:
  float angle_ = 30, sx_ = 1.2f, sy_ = 0.7f, tx_ = -2, ty_ = -1;
  float b1_[2] = {2, 6};
};

LAB_SCENE(Properties, "properties", "8.2.1", "The curve's properties: ends and closed polygons, convex hull, affine invariance, reversal", 1000, 700);

}  // namespace bezier
