// attenuation — course 5.4: the attenuation factor 1 / (a0 + a1 d + a2 d^2) of a point light.
//
// Concept: five equal spheres at growing distance d from a point light on the left (marked in
// yellow). With GL's defaults (a0 = 1, a1 = a2 = 0) all would be as bright; here a1 and a2 dim
// the far ones. Directional lights are never attenuated.
// Controls: the panel's constant / linear / quadratic.
#include "labs/lighting/lighting.hpp"

namespace lighting {

class Attenuation : public LitScene {
public:
  void declare(lab::ParamList& l) override {
    l.add("constant", a0_, 0.01f, 10, "GL_CONSTANT_ATTENUATION a0");
    l.add("linear", a1_, 0, 5, "GL_LINEAR_ATTENUATION a1");
    l.add("quadratic", a2_, 0, 5, "GL_QUADRATIC_ATTENUATION a2");
    declareCommon(l, {"light0.constant", "light0.linear", "light0.quadratic"});
  }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    s.camera.eye = {0, 0, 11};
    s.model.ambient = {0.05f, 0.05f, 0.05f, 1};
    Light& L = s.lights[0];
    L.enabled = true;
    L.position = {-3.6f, 0.8f, 1.5f, 1};
    L.constantAttenuation = a0_;
    L.linearAttenuation = a1_;
    L.quadraticAttenuation = a2_;
    for (int i = 0; i < 5; ++i) {
      s.objects.push_back(sphereAt(glm::vec3(centre(i), 0, 0), 0.55f, material({0.95f, 0.85f, 0.7f})));
    }
    s.objects.push_back(lampMarker(glm::vec3(L.position), 0.1f, 12, 8));
    return s;
  }
  void labels(const Setup& s, lab::Frame& f) const override {
    char b[160];
    std::snprintf(b, sizeof b, "1 / (%g + %g d + %g d^2)", double(a0_), double(a1_), double(a2_));
    label(f, 20, 575, lab::fill(lab::tr("attenuation = {}"), {b}), kWhite);
    // What d is: GL takes each vertex's own distance to the light; the numbers below take the
    // point of each sphere nearest the lamp (its brightest), not its centre.
    label(f, 20, 557, lab::tr("d: from the lamp (yellow) to each sphere's nearest point, where it is brightest;"), kWhite);
    label(f, 20, 539, lab::tr("GL attenuates every vertex by its own distance, so each sphere darkens away from the lamp"), kWhite);
    for (int i = 0; i < 5; ++i) {
      const glm::vec3 c(centre(i), 0, 0);
      const float d = glm::length(glm::vec3(s.lights[0].position) - c) - 0.55f;  // to the nearest point
      std::snprintf(b, sizeof b, "d=%.1f: %.2f", double(d), double(1 / (a0_ + a1_ * d + a2_ * d * d)));
      const glm::vec2 w = toWindow(s, f, c - glm::vec3(0, 0.9f, 0));
      f.label(w.x - 40, w.y, b, {1, 1, 1, 1});
    }
  }

private:
  static float centre(int i) { return float(-2.3 + 1.3 * i); }  // in double: 0.3, not 0.29999995
  float a0_ = 1, a1_ = 0.25f, a2_ = 0.05f;
};

LAB_SCENE(Attenuation, "attenuation", "5.4", "A point light's attenuation 1 / (a0 + a1 d + a2 d^2) over five spheres", 800, 600);

}  // namespace lighting
