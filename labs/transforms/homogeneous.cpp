// homogeneous — course 3.1, "Coordonate omogene": the real projective space P^3 R.
//
// Concept: a point of P^3 R is a class [X1, X2, X3, X0] of proportional non-zero vectors. The
// real points (X0 != 0) are the points (X1/X0, X2/X0, X3/X0) of space; the points at infinity
// (X0 = 0) are the directions [v1, v2, v3, 0] of lines, one per class of parallel lines. GL takes
// homogeneous coordinates as they are (glVertex4f), so it can draw a point at infinity: it lands
// where every line of that direction vanishes in a perspective view.
//   Left: two parallel rails on the ground, each drawn from a real point to their common point at
//   infinity [cos a, 0, -sin a, 0]: they meet there, at the vanishing point (magenta).
//   Right: Example 3.1: the line d (x1 - x2 - x3 - 4 = 0, 3 x1 - x2 + x3 + 2 = 0) through
//   (0, -1, -3) and a parallel line, both drawn towards d's point at infinity [1, 2, -1, 0]
//   (orange), which `lambda` rescales: [lambda, 2 lambda, -lambda, 0] is the same point.
// The projection has its far plane at infinity (gluPerspective's limit as far -> infinity): with
// any finite far plane a point at infinity would lie beyond it and be clipped.
// Controls: the panel's rail angle, gauge and lambda; drag to orbit the rails' camera.
#include "labs/transforms/transforms.hpp"

#include <cmath>
#include <cstdio>

namespace transforms {

class Homogeneous : public TransformScene {
public:
  void declare(lab::ParamList& l) override {
    l.add("angle", angle_, 20, 160, "the rails' direction in the ground plane, degrees from Ox1 (towards -Ox3)");
    l.add("gauge", gauge_, 0.5f, 4, "the distance between the rails");
    l.add("lambda", lambda_, 0.1f, 5, "rescales d's point at infinity: [lambda, 2 lambda, -lambda, 0]");
    l.add("yaw", yaw_, -60, 60, "the left camera's yaw (degrees)");
    l.add("pitch", pitch_, 2, 60, "the left camera's height above the ground (degrees)");
  }

  std::vector<Probe> probes(const lab::Frame&) const override {
    return {{0, glm::dvec4(direction(), 0), kMagenta, "the rails' vanishing point"},
            {1, glm::dvec4(1, 2, -1, 0), kOrange, "d's point at infinity [1, 2, -1, 0]"}};
  }

protected:
  glm::dvec3 direction() const {
    const double a = glm::radians(double(angle_));
    return {std::cos(a), 0, -std::sin(a)};
  }
  Camera railCamera() const {
    Camera c = Camera::orbit(yaw_, pitch_, 9, {0, 0, -2}, 50);
    c.farAtInfinity = true;
    return c;
  }
  static Camera lineCamera() {
    // Behind the two lines and above them, looking ahead along their direction u = (1, 2, -1):
    // the lines rise from the bottom of the view towards the centre, where they vanish.
    const glm::dvec3 u = glm::normalize(glm::dvec3(1, 2, -1)), mid(1, -1, -3);
    const glm::dvec3 up = glm::normalize(glm::cross(glm::cross(u, glm::dvec3(0, 1, 0)), u));
    Camera c = Camera::looking(mid - 3.0 * u + 2.0 * up, mid + 6.0 * u, 60);
    c.farAtInfinity = true;
    return c;
  }

  void build(Builder& b, lab::Frame& f) const override {
    // ---- Left: parallel rails and their common point at infinity.
    newView(b, f, 0, 0, 600, 600);
    setCamera(b.view(), railCamera(), 1.0);
    b.state.depthTest = true;
    const glm::dvec3 d = direction(), across(-d.z, 0, d.x);  // across the rails, in the ground plane
    b.comment(lab::tr("two rails: from a real point [x1, 0, x3, 1] to their common point at infinity [d1, 0, d3, 0]"));
    b.state.lineWidth = 3;
    b.color(0.25f, 0.25f, 0.3f);
    b.begin(gl::Lines);
    for (double side : {-0.5, 0.5}) {
      const glm::dvec3 p = -4.0 * d + side * double(gauge_) * across;
      b.vertex3f(float(p.x), 0, float(p.z));
      b.vertex4f(float(d.x), 0, float(d.z), 0);
    }
    b.end();
    b.state.lineWidth = 2;
    b.comment(lab::tr("sleepers: equal lengths, shorter with distance"));
    b.color(0.55f, 0.4f, 0.25f);
    b.begin(gl::Lines);
    for (int k = 0; k < 24; ++k) {
      const glm::dvec3 c = (-4.0 + 1.2 * k) * d;
      const glm::dvec3 l = c - 0.7 * double(gauge_) * across, r = c + 0.7 * double(gauge_) * across;
      b.vertex3f(float(l.x), 0, float(l.z));
      b.vertex3f(float(r.x), 0, float(r.z));
    }
    b.end();
    b.state.lineWidth = 1;
    b.comment(lab::tr("the vanishing point: glVertex4f with X0 = 0"));
    marker(b, glm::vec4(glm::vec3(d), 0), kMagenta, 11);

    // ---- Right: Example 3.1's line d and a parallel line, towards [1, 2, -1, 0].
    newView(b, f, 600, 0, 400, 600);
    b.view().clear = true;
    b.view().clearColor = {0.96f, 0.96f, 0.93f, 1};
    setCamera(b.view(), lineCamera(), 400.0 / 600.0);
    b.state.lineWidth = 2;
    b.comment(lab::tr("d through (0, -1, -3), and its parallel through (2, -1, -3), to [1, 2, -1, 0]"));
    b.begin(gl::Lines);
    b.color(0.8f, 0.35f, 0.1f);
    b.vertex3f(0, -1, -3);
    b.vertex4f(1, 2, -1, 0);
    b.color(0.3f, 0.3f, 0.3f);
    b.vertex3f(2, -1, -3);
    b.vertex4f(1, 2, -1, 0);
    b.end();
    b.state.lineWidth = 1;
    marker(b, {0, -1, -3, 1}, {0.8f, 0.35f, 0.1f, 1}, 6);
    marker(b, {lambda_, 2 * lambda_, -lambda_, 0}, kOrange, 11);

    // ---- The numbers.
    char t[200];
    label(f, 12, 580, lab::tr("3.1: parallel lines meet at their common point at infinity"));
    label(f, 12, 562, lab::fill(lab::tr("direction of the rails: [{}, 0, {}, 0] (X0 = 0)"), {lab::proj::num(d.x), lab::proj::num(d.z)}));
    const glm::dvec2 vp = windowOf(b.frame().views[0], glm::dvec4(d, 0));
    std::snprintf(t, sizeof t, "%.0f, %.0f", vp.x, vp.y);
    label(f, 12, 544, lab::fill(lab::tr("vanishing point (magenta) at pixel ({})"), {t}));
    label(f, 12, 40, lab::tr("a real point [X1, X2, X3, X0], X0 != 0, is (X1/X0, X2/X0, X3/X0);"));
    label(f, 12, 22, lab::tr("[1, 2, 3, -5] = [2, 4, 6, -10]: proportional vectors name one point"));
    label(f, 612, 580, lab::tr("Example 3.1: d:  x1 - x2 - x3 - 4 = 0"));
    label(f, 612, 562, lab::tr("               3x1 - x2 + x3 + 2 = 0"));
    label(f, 612, 544, lab::tr("homogenised, with X0 = 0: [1, 2, -1, 0]"));
    label(f, 612, 526, lab::fill(lab::tr("drawn as [{}, {}, {}, 0] (lambda = {}):"),
                                 {lab::proj::num(lambda_), lab::proj::num(2 * lambda_), lab::proj::num(-lambda_), lab::proj::num(lambda_)}));
    label(f, 612, 508, lab::tr("the same point (orange), whatever lambda"));
    label(f, 612, 40, lab::tr("GL draws only lambda > 0: [-1, -2, 1, 0] names the"));
    label(f, 612, 22, lab::tr("same point, but lies behind the eye (clip w < 0)"));
  }

private:
  float angle_ = 75, gauge_ = 1.5f, lambda_ = 1, yaw_ = 0, pitch_ = 12;
};

LAB_SCENE(Homogeneous, "homogeneous", "3.1", "Points at infinity: parallel rails meet at [d, 0]; Example 3.1's [1, 2, -1, 0]", 1000, 600);

}  // namespace transforms
