// oblique — course 4.2.2, "Proiecții paralele oblice" (a heading only in the notes): cavalier
// and cabinet projections as a shear composed with glOrtho.
//
// Concept: an oblique parallel projection keeps faces parallel to the projection plane true to
// shape and draws the receding edges at an angle phi, their length times a factor L. A point at
// depth d in front of the eye moves by d L (cos phi, sin phi): the shear
//   x' = x - z L cos phi,  y' = y - z L sin phi   (z = -d in viewing coordinates),
// loaded after glOrtho with glMultMatrixf. L = 1: cavalier (projectors at 45 degrees to the
// plane, depth at full length); L = 1/2: cabinet (projectors at atan 2 = 63.4 degrees, depth at
// half length, which looks closer to a real cube). The camera looks straight down -z at the
// cubes, so their front faces stay squares; outside, the view volume is a slanted box.
// Controls: the panel's angle and factor; drag to orbit the outside observer.
#include "labs/viewing/viewing.hpp"

#include <cstdio>

namespace viewing {

class Oblique : public ViewingScene {
public:
  void declare(lab::ParamList& l) override {
    l.add("angle", angle_, 0, 90, "phi: the angle at which receding edges are drawn (degrees)");
    l.add("factor", factor_, 0, 1.5f, "L: their length factor (1 cavalier, 0.5 cabinet)");
    declareOutside(l);
  }

protected:
  CameraSpec camera(const lab::Frame&) const override {
    CameraSpec c;
    c.eye = {2, 1.5, 8};
    c.ref = {2, 1.5, 0};
    c.projection.kind = Projection::Oblique;
    c.projection.left = -6.5;
    c.projection.right = 7;
    c.projection.bottom = -4.5;
    c.projection.top = 7.5;
    c.projection.zNear = 1;
    c.projection.zFar = 16;
    c.projection.phi = angle_;
    c.projection.factor = factor_;
    return c;
  }
  void explain(const CameraSpec& c, lab::Frame& f) const override {
    using lab::proj::num;
    const char* name = factor_ == 1 ? lab::tr("cavalier") : factor_ == 0.5f ? lab::tr("cabinet") : factor_ == 0 ? lab::tr("orthographic (L = 0)") : lab::tr("oblique");
    label(f, 12, 130, lab::fill(lab::tr("{}: phi = {}, L = {}; projectors at {} degrees to the plane"),
                                {name, num(angle_), num(factor_), num(lab::view::projectorAngle(factor_), 1)}));
    matrixLabel(f, 12, 110, lab::tr("the shear (glMultMatrixf after glOrtho):"), lab::view::obliqueShear(angle_, factor_));
    matrixLabel(f, 512, 110, lab::tr("glOrtho x shear:"), c.projection.matrix());
  }

private:
  float angle_ = 45, factor_ = 0.5f;
};

LAB_SCENE(Oblique, "oblique", "4.2.2", "Cavalier and cabinet projections: a shear after glOrtho, the slanted view volume", 1000, 600);

}  // namespace viewing
