// coloured_lights — course 5.4: several lights; formula 5.1 sums their terms.
//
// Concept: up to eight positional lights of different colours on an arc around a white sphere
// and its floor. Every light adds its own ambient, diffuse and specular term; where two overlap
// the colours add (red + green = yellow). Lights 1-7 start black in GL: each is given a colour.
// Controls: N number of lights.
#include "labs/lighting/lighting.hpp"

namespace lighting {

class ColouredLights : public LitScene {
public:
  void declare(lab::ParamList& l) override {
    l.add("count", count_, 1, 8, "how many lights (GL_LIGHT0 ... GL_LIGHT7)");
    declareCommon(l, {"light0.position"});
  }
  std::vector<lab::SceneKey> keys() const override { return {{'N', "count", LAB_TEXT("one more light")}}; }
  Setup setup(const lab::Frame&) const override {
    static const glm::vec3 colours[8] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}, {1, 0.5f, 0}, {0.5f, 0.5f, 1}};
    Setup s;
    s.camera.eye = {0, 3.5f, 8};
    s.camera.center = {0, 0.4f, 0};
    s.model.ambient = {0.05f, 0.05f, 0.05f, 1};
    for (int i = 0; i < count_; ++i) {
      Light& L = s.lights[size_t(i)];
      L.enabled = true;
      // On an arc in front of the sphere (the camera's side): a light behind it would put
      // grazing highlights on the silhouette, where n . L crosses 0 and specular switches on.
      const float a = 3.1415927f * (0.12f + 0.76f * (count_ > 1 ? float(i) / float(count_ - 1) : 0.5f));
      L.position = {3.2f * std::cos(a), 2.4f, 3.2f * std::sin(a), 1};
      L.diffuse = glm::vec4(colours[i] * 0.8f, 1);
      L.specular = glm::vec4(colours[i], 1);
      L.linearAttenuation = 0.1f;
    }
    s.objects.push_back(groundGrid(3.5f, 40, material({0.8f, 0.8f, 0.8f})));
    s.objects.push_back(sphereAt(glm::vec3(0, 1.1f, 0), 1.1f, material({0.9f, 0.9f, 0.9f}, {0.8f, 0.8f, 0.8f}, 50)));
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 20, 575, lab::fill(lab::tr("{} coloured point lights: their terms add up (formula 5.1's sum)"), {std::to_string(count_)}), kWhite);
  }

private:
  int count_ = 3;
};

LAB_SCENE(ColouredLights, "coloured_lights", "5.4", "Several coloured lights adding up on a white sphere and floor", 800, 600);

}  // namespace lighting
