// projective — course 3.2, Example 3.2: a 4x4 matrix whose last row is not (0, 0, 0, 1).
//
// Concept: any invertible 4x4 matrix A is a map T_A of P^3 R, X -> A X. When A's last row is
// (0, 0, 0, a) it keeps real points real; Example 3.2's A does not: it sends the real points of
// the plane x1 + x2 - x3 + 2 = 0 (its last row . [x, 1] = 0) to infinity, and brings some points
// at infinity back as real points. Left: the unit cube, P = [1, 1, 1, 1] (magenta),
// Q = [1, 3, 6, 1] (orange) on that plane (orange grid), the segment PQ, and the point at
// infinity R = [1, -1, 2, 0] (cyan). Right: the very same glVertex calls after
// glMultMatrixf (A): P' = [4, 3, 0, 3], Q' = [8, 20, 0, 0] at infinity (PQ becomes a ray to it),
// R' = [-1, 5, 1, -2], a real point. GL clips where the final w < 0, so it draws each image from
// the side of [X] with w > 0 only.
// Controls: `transpose` loads A by rows into glMultMatrixf (which reads columns: the classic
// mistake); drag to orbit the left camera.
#include "labs/transforms/transforms.hpp"

#include <cstdio>

namespace transforms {

namespace ff = lab::ff;
using lab::proj::Mat;
using lab::proj::Vec;

namespace {

const Mat kA = lab::proj::ints({{1, 2, 0, 1}, {0, 1, 3, -1}, {1, 0, 0, -1}, {1, 1, -1, 2}});
const Vec kP = lab::proj::ints({1, 1, 1, 1}), kQ = lab::proj::ints({1, 3, 6, 1}), kR = lab::proj::ints({1, -1, 2, 0});

glm::dvec4 toGlm(const Vec& v) { return {v[0].value(), v[1].value(), v[2].value(), v[3].value()}; }
glm::dmat4 toGlm(const Mat& m) {
  glm::dmat4 g(0.0);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) g[c][r] = m[size_t(r)][size_t(c)].value();  // glm: column, then row
  return g;
}

}  // namespace

class Projective : public TransformScene {
public:
  void declare(lab::ParamList& l) override {
    l.add("transpose", transpose_, "pass A's rows where glMultMatrixf expects columns (a mistake)");
    declareOrbit(l, yaw_, pitch_, LAB_TEXT("the left camera's"));
  }
  std::vector<Probe> probes(const lab::Frame&) const override {
    using lab::proj::image;
    return {{0, toGlm(kP), kMagenta, "P"},
            {0, toGlm(kQ), kOrange, "Q"},
            {0, toGlm(kR), kCyan, "R (at infinity)"},
            {1, toGlm(image(kA, kP)), kMagenta, "A P = [4, 3, 0, 3]"},
            {1, toGlm(image(kA, kQ)), kOrange, "A Q = [8, 20, 0, 0] (at infinity)"},
            {1, -toGlm(image(kA, kR)), kCyan, "A (-R) = [1, -5, -1, 2]"}};
  }

protected:
  // What both views draw: the cube, the plane sent to infinity (left only), PQ and the points.
  void content(Builder& b, bool imageSide) const {
    b.state.depthTest = true;
    cube(b, false);
    if (!imageSide) {
      b.comment(lab::tr("the real points that A sends to infinity: the plane x1 + x2 - x3 + 2 = 0"));
      b.color(1, 0.75f, 0.45f);
      b.begin(gl::Lines);
      for (int i = 0; i <= 6; ++i) {
        const float u = -1 + float(i) * 0.75f;
        b.vertex3f(u, 0, u + 2); b.vertex3f(u, 4.5f, u + 6.5f);        // x2 from 0 to 4.5
        const float w = float(i) * 0.75f;
        b.vertex3f(-1, w, w + 1); b.vertex3f(3.5f, w, w + 5.5f);        // x1 from -1 to 3.5
      }
      b.end();
    }
    b.comment(lab::tr("the segment from P to Q"));
    b.state.lineWidth = 2;
    b.color(0.3f, 0.3f, 0.3f);
    b.begin(gl::Lines);
    b.vertex3f(1, 1, 1);
    b.vertex3f(1, 3, 6);
    b.end();
    b.state.lineWidth = 1;
    marker(b, {1, 1, 1, 1}, kMagenta);
    marker(b, {1, 3, 6, 1}, kOrange);
    // R = [1, -1, 2, 0] = [-1, 1, -2, 0]: one point, two representatives. GL clips what ends with
    // w < 0, and A R = [-1, 5, 1, -2] does: the image side draws -R, whose image has w = 2.
    if (imageSide) marker(b, {-1, 1, -2, 0}, kCyan);
    else marker(b, {1, -1, 2, 0}, kCyan);
  }

  void build(Builder& b, lab::Frame& f) const override {
    newView(b, f, 0, 0, 500, 600);
    Camera left = Camera::orbit(yaw_, pitch_, 14, {1, 1.5, 3}, 60);
    left.farAtInfinity = true;
    setCamera(b.view(), left, 500.0 / 600.0);
    content(b, false);

    newView(b, f, 500, 0, 500, 600);
    b.view().clear = true;
    b.view().clearColor = {0.95f, 0.96f, 1, 1};
    Camera right = Camera::looking({0.3, -5, 1.5}, {1, 0.5, -0.5}, 70);  // below, looking up towards Q'
    right.farAtInfinity = true;
    setCamera(b.view(), right, 500.0 / 600.0);
    // glMultMatrixf reads 16 numbers column by column: A's columns, not the rows the notes print.
    const glm::dmat4 a = toGlm(kA);
    b.comment(transpose_ ? lab::tr("A's rows passed as columns: this is A transposed") : lab::tr("T_A: every vertex X becomes A X"));
    b.transform = {ff::multMatrix(glm::mat4(transpose_ ? glm::transpose(a) : a))};
    content(b, true);
    b.transform.clear();

    using lab::proj::describe;
    using lab::proj::image;
    label(f, 12, 580, lab::tr("Example 3.2: the real points of x1 + x2 - x3 + 2 = 0"));
    label(f, 12, 562, lab::tr("(orange grid) go to infinity; P, Q real, R at infinity"));
    matrixLabel(f, 12, 120, "A =", a);
    label(f, 12, 30, lab::tr("drag to orbit this camera"));
    label(f, 512, 580, lab::tr("glMultMatrixf (A), the same glVertex calls:"));
    label(f, 512, 562, "P' = " + describe(image(kA, kP)), {0.6f, 0, 0.6f, 1});
    label(f, 512, 544, "Q' = " + describe(image(kA, kQ)), {0.7f, 0.35f, 0, 1});
    label(f, 512, 526, lab::tr("R' = [-1, 5, 1, -2] = [1/2, -5/2, -1/2, 1], a real point:"), {0, 0.45f, 0.65f, 1});
    label(f, 512, 508, lab::tr("  (1/2, -5/2, -1/2); its w < 0 is clipped by GL, so R is"), {0, 0.45f, 0.65f, 1});
    label(f, 512, 490, lab::tr("  sent as [-1, 1, -2, 0] (the same point): A gives w = 2"), {0, 0.45f, 0.65f, 1});
    label(f, 512, 48, lab::tr("the segment PQ ends at infinity: its image is a ray to Q'"));
    label(f, 512, 30, transpose_ ? lab::tr("A TRANSPOSED: rows passed where GL reads columns") : lab::tr("the cube's image: a projectively distorted box"));
  }

private:
  bool transpose_ = false;
  float yaw_ = -160, pitch_ = 25;
};

LAB_SCENE(Projective, "projective", "3.2", "Example 3.2: a matrix that sends real points to infinity and brings points at infinity back", 1000, 600);

}  // namespace transforms
