// positional — course 5.1: a directional light (w = 0) vs a positional one (w = 1).
//
// Concept: GL_POSITION (x, y, z, w). With w = 0 the light is infinitely far, every point sees it
// from the same direction, and both spheres are lit alike. With w = 1 it is a point between
// the spheres: each is lit from its inner side. The small yellow sphere marks the point.
// Controls: W positional on / off.
#include "labs/lighting/lighting.hpp"

namespace lighting {

class Positional : public LitScene {
public:
  void declare(lab::ParamList& l) override {
    l.add("positional", positional_, "w = 1 (a point light) instead of w = 0 (a direction)");
    l.vec3("light", light_, -5, 5, "the light's (x, y, z)");
    declareCommon(l, {"light0.position", "light0.w"});
  }
  std::vector<lab::SceneKey> keys() const override { return {{'W', "positional", LAB_TEXT("positional / directional")}}; }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    s.lights[0].enabled = true;
    s.lights[0].position = glm::vec4(light_[0], light_[1], light_[2], positional_ ? 1.0f : 0.0f);
    for (float x : {-1.7f, 1.7f}) {
      s.objects.push_back(sphereAt(glm::vec3(x, 0, 0), 1.1f, material({0.3f, 0.55f, 0.9f}, {0.5f, 0.5f, 0.5f}, 30)));
    }
    if (positional_) s.objects.push_back(lampMarker({light_[0], light_[1], light_[2]}, 0.12f, 16, 12));
    return s;
  }
  void labels(const Setup& s, lab::Frame& f) const override {
    const glm::vec4 p = s.lights[0].position;
    char b[120];
    std::snprintf(b, sizeof b, "GL_POSITION (%g, %g, %g, %g): %s", double(p.x), double(p.y), double(p.z), double(p.w),
                  p.w == 0 ? lab::tr("directional, the same direction everywhere") : lab::tr("positional, a point between the spheres"));
    label(f, 20, 575, b, kWhite);
  }

private:
  bool positional_ = true;
  lab::Vec3 light_{0, 0.6f, 1.6f};
};

LAB_SCENE(Positional, "positional", "5.1", "Directional (w = 0) vs positional (w = 1) light", 800, 600);

}  // namespace lighting
