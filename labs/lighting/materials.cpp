// materials — course 5.3: a grid of materials, shininess across, specular colour down.
//
// Concept: the specular term (n . H)^shininess * specular_light * specular_material. Across,
// GL_SHININESS 5, 20, 60, 128: the highlight narrows. Down, GL_SPECULAR 0.15, 0.5, 1.0: it
// brightens. Diffuse and ambient stay the same.
// Controls: the panel's diffuse colour.
#include "labs/lighting/lighting.hpp"

namespace lighting {

class Materials : public LitScene {
public:
  void declare(lab::ParamList& l) override {
    l.color("diffuse", diffuse_, "GL_DIFFUSE of every sphere");
    declareCommon(l, {"material.diffuse"});
  }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    s.camera.eye = {0, 0, 10};
    s.lights[0].enabled = true;
    s.lights[0].position = {1, 1, 1, 0};
    const float shininess[4] = {5, 20, 60, 128}, specular[3] = {1.0f, 0.5f, 0.15f};
    // The places in double, then in float: -0.9, where -2.7f + 1.8f is -0.9000001.
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) {
        const Material m = material({diffuse_[0], diffuse_[1], diffuse_[2]}, glm::vec3(specular[r]), shininess[c]);
        s.objects.push_back(sphereAt(glm::vec3(float(-2.7 + 1.8 * c), float(1.75 - 1.75 * r), 0), 0.7f, m));
      }
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 20, 575, lab::tr("GL_SHININESS 5, 20, 60, 128 (across); GL_SPECULAR 1.0, 0.5, 0.15 (down)"), kWhite);
  }

private:
  lab::Color diffuse_{0.7f, 0.15f, 0.15f, 1};
};

LAB_SCENE(Materials, "materials", "5.3", "A material grid: shininess across, specular colour down", 800, 600);

}  // namespace lighting
