// spot — course 5.4: the spotlight effect, cutoff and exponent.
//
// Concept: a light at (0, 3, 0) aimed down. Outside the cone (v_obj . v_light < cos cutoff) it
// gives nothing; inside, (v_obj . v_light)^exponent: the exponent concentrates the light
// towards the axis. The ground is a fine grid, because fixed-function GL lights vertices.
// Controls: the panel's cutoff, exponent and direction.
#include "labs/lighting/lighting.hpp"

namespace lighting {

class Spot : public LitScene {
public:
  void declare(lab::ParamList& l) override {
    l.add("cutoff", cutoff_, 0, 90, "GL_SPOT_CUTOFF in degrees (the notes' theta_l)");
    l.add("exponent", exponent_, 0, 128, "GL_SPOT_EXPONENT (the notes' a_l)");
    l.vec3("direction", direction_, -1, 1, "GL_SPOT_DIRECTION");
    declareCommon(l, {"light0.spot_cutoff", "light0.spot_exponent", "light0.spot_direction"});
  }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    s.camera.eye = {0, 5.5f, 7.5f};
    s.camera.center = {0, 0, 0};
    s.model.ambient = {0.08f, 0.08f, 0.08f, 1};
    Light& L = s.lights[0];
    L.enabled = true;
    L.position = {0, 3, 0, 1};
    L.spotDirection = {direction_[0], direction_[1], direction_[2]};
    L.spotCutoff = cutoff_;
    L.spotExponent = exponent_;
    s.objects.push_back(groundGrid(3.5f, 70, material({0.8f, 0.8f, 0.8f})));
    s.objects.push_back(sphereAt(glm::vec3(0.9f, 0.6f, 0.4f), 0.6f, material({0.9f, 0.4f, 0.2f}, {0.6f, 0.6f, 0.6f}, 40)));
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    auto g = [](float v) {
      char b[32];
      std::snprintf(b, sizeof b, "%g", double(v));
      return std::string(b);
    };
    label(f, 20, 575,
          lab::fill(lab::tr("spot: cutoff {} degrees, exponent {}, direction ({}, {}, {})"),
                    {g(cutoff_), g(exponent_), g(direction_[0]), g(direction_[1]), g(direction_[2])}),
          kWhite);
    label(f, 20, 557, lab::tr("0 outside the cone; (v_obj . v_light)^exponent inside"), kWhite);
  }

private:
  float cutoff_ = 35, exponent_ = 8;
  lab::Vec3 direction_{0, -1, 0};
};

LAB_SCENE(Spot, "spot", "5.4", "A spot light: cutoff and exponent on a finely tessellated floor", 800, 600);

}  // namespace lighting
