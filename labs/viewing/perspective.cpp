// perspective — course 4.2.3, "Proiecții perspective": glFrustum and gluPerspective.
//
// Concept: glFrustum (xwmin, xwmax, ywmin, ywmax, dnear, dfar) keeps the truncated pyramid from
// the eye through the rectangle [xwmin, xwmax] x [ywmin, ywmax] of the near plane z = -dnear, out
// to z = -dfar; the rectangle need not be centred (an asymmetric frustum, as here by default).
// gluPerspective (theta, aspect, dnear, dfar) is the symmetric special case: ywmax = dnear
// tan(theta / 2) = -ywmin, xwmax = aspect ywmax = -xwmin, so four numbers fix the six. Equal
// cubes at different depths shrink as 1 / depth (foreshortening): their heights are printed.
// Controls: `mode` (glFrustum, gluPerspective, or glOrtho with the same six numbers), the panel's
// numbers; drag to orbit the outside observer.
#include "labs/viewing/viewing.hpp"

#include <cmath>
#include <cstdio>

namespace viewing {

class Perspective : public ViewingScene {
public:
  enum Mode { Frustum, Persp, OrthoMode };
  void declare(lab::ParamList& l) override {
    l.choice("mode", mode_, {{"glFrustum", Frustum}, {"gluPerspective", Persp}, {"glOrtho", OrthoMode}}, LAB_TEXT("the projection call"));
    l.add("left", left_, -5, 5, "glFrustum's xwmin (on the near plane)");
    l.add("right", right_, -5, 5, "glFrustum's xwmax");
    l.add("bottom", bottom_, -5, 5, "glFrustum's ywmin");
    l.add("top", top_, -5, 5, "glFrustum's ywmax");
    l.add("near", near_, -5, 20, "dnear (both calls)");
    l.add("far", far_, -5, 60, "dfar (both calls)");
    l.add("theta", theta_, 1, 179, "gluPerspective's field of view in y (degrees)");
    l.add("aspect", aspect_, 0.1f, 4, "gluPerspective's width / height");
    declareOutside(l);
  }
  std::vector<lab::SceneKey> keys() const override { return {{'M', "mode", LAB_TEXT("glFrustum / gluPerspective / glOrtho")}}; }

protected:
  CameraSpec camera(const lab::Frame&) const override {
    CameraSpec c;
    c.eye = {0, 2.5, 9};
    c.ref = {0, 0.5, -2};
    Projection& p = c.projection;
    p.kind = mode_ == Frustum ? Projection::Frustum : mode_ == Persp ? Projection::Perspective : Projection::Ortho;
    p.left = left_; p.right = right_; p.bottom = bottom_; p.top = top_;
    p.zNear = near_; p.zFar = far_;
    p.fovy = theta_; p.aspect = aspect_;
    return c;
  }
  void explain(const CameraSpec& c, lab::Frame& f) const override {
    using lab::proj::num;
    if (!c.projection.invalid().empty()) return;
    char s[220];
    if (mode_ == Persp) {
      const lab::view::FrustumArgs a = lab::view::perspectiveFrustum(theta_, aspect_, near_, far_);
      label(f, 12, 130, lab::tr("= the symmetric frustum: ywmax = dnear tan(theta/2), xwmax = aspect ywmax:"));
      std::snprintf(s, sizeof s, "  glFrustum (%s, %s, %s, %s, %s, %s)", num(a.left).c_str(), num(a.right).c_str(), num(a.bottom).c_str(),
                    num(a.top).c_str(), num(a.zNear).c_str(), num(a.zFar).c_str());
      label(f, 12, 112, s);
    } else if (mode_ == Frustum) {
      const bool symmetric = left_ == -right_ && bottom_ == -top_;
      if (symmetric) {
        std::snprintf(s, sizeof s, "symmetric: = gluPerspective (%s, %s, %s, %s)",
                      num(2 * glm::degrees(std::atan(double(top_) / near_)), 2).c_str(), num(double(right_) / top_, 4).c_str(),
                      num(near_).c_str(), num(far_).c_str());
        label(f, 12, 130, s);
      } else {
        label(f, 12, 130, lab::tr("asymmetric (xwmin != -xwmax or ywmin != -ywmax):"));
        label(f, 12, 112, lab::tr("  no gluPerspective call gives this volume"));
      }
    } else {
      label(f, 12, 130, lab::tr("glOrtho with the same numbers: a box, no foreshortening"));
    }
    // Foreshortening: the on-screen height of each cube's front edge, by the matrices.
    const lab::view::ViewFrame fr = lab::view::lookAtFrame(c.eye, c.ref, c.up);
    const glm::dmat4 pv = c.projection.matrix() * lab::view::viewingMatrix(fr, c.eye);
    float y = 84;
    for (const glm::dvec3& cube : kCubes) {
      const glm::dvec4 a = pv * glm::dvec4(cube + glm::dvec3(1, 0, 1), 1), b = pv * glm::dvec4(cube + glm::dvec3(1, 1, 1), 1);
      const double h = (b.y / b.w - a.y / a.w) * 0.5 * 600, depth = glm::dot(c.eye - (cube + glm::dvec3(1, 0.5, 1)), fr.n);
      label(f, 12, y, lab::fill(lab::tr("cube at depth {}: its front edge {} px high"), {num(depth, 2), num(h, 1)}));
      y -= 18;
    }
    matrixLabel(f, 512, 110, lab::tr("the projection matrix:"), c.projection.matrix());
  }

private:
  int mode_ = Frustum;
  float left_ = -1.2f, right_ = 0.6f, bottom_ = -0.9f, top_ = 0.6f, near_ = 1.5f, far_ = 16;
  float theta_ = 45, aspect_ = 0.8333f;
};

LAB_SCENE(Perspective, "perspective", "4.2.3", "glFrustum (asymmetric too) and gluPerspective's equivalent frustum, seen from outside; foreshortening", 1000, 600);

}  // namespace viewing
