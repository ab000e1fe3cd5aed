// ortho — course 4.2.1, "Proiecții ortogonale": glOrtho's box and its normalisation.
//
// Concept: glOrtho (xwmin, xwmax, ywmin, ywmax, dnear, dfar) keeps what lies in the box
// xwmin <= x <= xwmax, ywmin <= y <= ywmax, z_far <= z <= z_near of viewing coordinates
// (z_near = -dnear, z_far = -dfar: in front of the eye) and scales it onto the normalised cube
// [-1, 1]^3 by the matrix (4.1); projectors are parallel, so equal cubes look equal at every depth.
// What sticks out of the box is cut: by default the near plane (dnear 8.3) cuts the nearest cube
// and the far plane (dfar 12.5) the farthest. With `normalised`, the outside view shows the world after the matrix: the
// box has become the cube [-1, 1]^3. (The notes call glOrtho (-1, 1, -1, 1, -1, 1) the default;
// it is diag (1, 1, -1, 1), a mirror in z. GL's default projection, the identity, is
// glOrtho (-1, 1, -1, 1, 1, -1): dnear = 1, dfar = -1.)
// Controls: the panel's six numbers, `normalised`; drag to orbit the outside observer.
#include "labs/viewing/viewing.hpp"

#include <cstdio>

namespace viewing {

class Ortho : public ViewingScene {
public:
  void declare(lab::ParamList& l) override {
    l.add("left", left_, -10, 10, "xwmin");
    l.add("right", right_, -10, 10, "xwmax");
    l.add("bottom", bottom_, -10, 10, "ywmin");
    l.add("top", top_, -10, 10, "ywmax");
    l.add("near", near_, -20, 30, "dnear (z_near = -dnear)");
    l.add("far", far_, -20, 30, "dfar (z_far = -dfar)");
    l.choice("call", call_, {{"glOrtho", 0}, {"glFrustum", 1}}, LAB_TEXT("the projection call with these six numbers (glFrustum: a mistake here)"));
    l.add("normalised", normalised_, "the outside view after the matrix (4.1): the box becomes [-1, 1]^3");
    declareOutside(l);
  }

protected:
  CameraSpec camera(const lab::Frame&) const override {
    CameraSpec c;
    c.eye = {3, 4, 8};
    c.ref = {0, 0.5, -1.5};
    c.projection.kind = call_ ? Projection::Frustum : Projection::Ortho;
    c.projection.left = left_;
    c.projection.right = right_;
    c.projection.bottom = bottom_;
    c.projection.top = top_;
    c.projection.zNear = near_;
    c.projection.zFar = far_;
    return c;
  }
  void outside(Builder& b, const CameraSpec& c, const lab::view::ViewFrame& fr, bool valid) const override {
    if (!normalised_ || !valid) return ViewingScene::outside(b, c, fr, valid);
    // The outside view in normalised coordinates: the world through P (R T), and the cube.
    setCamera(b.view(), Camera::orbit(yaw_, pitch_, 7, {0, 0, 0}, 45), 500.0 / 600.0);
    b.comment(lab::tr("the world after glOrtho's matrix (4.1) and R T: inside the cube [-1, 1]^3 is what is kept"));
    world(b, {ff::multMatrix(glm::mat4(c.projection.matrix() * lab::view::viewingMatrix(fr, c.eye)))});
    b.state.lineWidth = 2;
    b.color(0.55f, 0.2f, 0.7f);
    b.begin(gl::Lines);
    for (int a = 0; a < 3; ++a)
      for (int i = -1; i <= 1; i += 2)
        for (int j = -1; j <= 1; j += 2) {
          glm::vec3 p(0), q(0);
          p[a] = -1; q[a] = 1;
          p[(a + 1) % 3] = q[(a + 1) % 3] = float(i);
          p[(a + 2) % 3] = q[(a + 2) % 3] = float(j);
          b.vertex3f(p.x, p.y, p.z);
          b.vertex3f(q.x, q.y, q.z);
        }
    b.end();
    b.state.lineWidth = 1;
  }
  void explain(const CameraSpec& c, lab::Frame& f) const override {
    const glm::dmat4 m = c.projection.matrix();
    if (!c.projection.invalid().empty()) return;
    matrixLabel(f, 12, 110, call_ ? lab::tr("glFrustum's matrix (a perspective: not (4.1))") : lab::tr("(4.1), the normalisation (= glOrtho's matrix):"), m);
    char s[160];
    std::snprintf(s, sizeof s, "z_near = -dnear = %s, z_far = -dfar = %s", lab::proj::num(-near_).c_str(), lab::proj::num(-far_).c_str());
    label(f, 12, 130, s);
    if (normalised_) label(f, 512, 40, lab::tr("normalised: the box is now the cube [-1, 1]^3 (purple)"));
    else label(f, 512, 40, lab::tr("equal cubes, equal sizes: projectors are parallel"));
  }

private:
  float left_ = -4, right_ = 4, bottom_ = -3, top_ = 4, near_ = 8.3f, far_ = 12.5f;
  bool normalised_ = false;
  int call_ = 0;
};

LAB_SCENE(Ortho, "ortho", "4.2.1", "glOrtho's box seen from outside, its matrix (4.1), the normalised cube, cuts at near and far", 1000, 600);

}  // namespace viewing
