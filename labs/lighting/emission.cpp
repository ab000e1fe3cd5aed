// emission — course 5.3: GL_EMISSION, the material's own light.
//
// Concept: emission is the first term of formula 5.1, added whatever the lights do; it lights
// nothing else. Four spheres with emission 0, 0.2, 0.45, 0.8 (times the colour) under a dim
// light: the brightest looks like a lamp, yet the floor around it stays dark.
// Controls: the panel's emission colour.
#include "labs/lighting/lighting.hpp"

namespace lighting {

class Emission : public LitScene {
public:
  void declare(lab::ParamList& l) override {
    l.color("emission", emission_, "GL_EMISSION colour (scaled 0, 0.2, 0.45, 0.8 across)");
    declareCommon(l);
  }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    s.camera.eye = {0, 2.5f, 8};
    s.camera.center = {0, 0.3f, 0};
    s.model.ambient = {0.1f, 0.1f, 0.1f, 1};
    s.lights[0].enabled = true;
    s.lights[0].diffuse = {0.35f, 0.35f, 0.35f, 1};
    s.lights[0].position = {-1, 2, 2, 0};
    s.objects.push_back(groundGrid(4, 8, material({0.5f, 0.5f, 0.55f}), -0.7f));
    const float k[4] = {0, 0.2f, 0.45f, 0.8f};
    for (int i = 0; i < 4; ++i) {
      Object o = sphereAt(glm::vec3(float(-2.4 + 1.6 * i), 0, 0), 0.65f, material({0.6f, 0.6f, 0.6f}));
      o.front.emission = o.back.emission = glm::vec4(float(double(k[i]) * emission_[0]), float(double(k[i]) * emission_[1]), float(double(k[i]) * emission_[2]), 1);
      s.objects.push_back(o);
    }
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 20, 575, lab::tr("GL_EMISSION = 0, 0.2, 0.45, 0.8 x colour: added to the colour, lights nothing else"), kWhite);
  }

private:
  lab::Color emission_{1, 0.8f, 0.3f, 1};
};

LAB_SCENE(Emission, "emission", "5.3", "Emission: the material's own colour, lighting nothing else", 800, 600);

}  // namespace lighting
