// gouraud_phong and phong — course 5.4: where formula 5.1 is evaluated.
//
// Concept: fixed-function GL evaluates the formula at the vertices and interpolates the colours
// (Gouraud): on a coarse sphere (10 x 8) a sharp highlight falls between vertices and smears or
// vanishes; a fine sphere (48 x 32) hides it. Evaluated per fragment (Phong), with the normal
// interpolated instead, both show the same round highlight. `gouraud_phong` is per vertex by
// default (it has a legacy twin); `phong` is the same scene per fragment (no fixed-function
// twin: CPU probes prove it).
// Controls: the panel's per_fragment.
#include "labs/lighting/lighting.hpp"

namespace lighting {

class GouraudPhong : public LitScene {
public:
  void declare(lab::ParamList& l) override {
    l.add("shininess", shininess_, 1, 128, "GL_SHININESS of both spheres");
    declareCommon(l, {"material.shininess"});
  }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    s.lights[0].enabled = true;
    s.lights[0].position = {-0.4f, 0.5f, 1, 0};
    const int slices[2] = {10, 48}, stacks[2] = {8, 32};
    for (int i = 0; i < 2; ++i) {
      Object o;
      o.radius = 1.3f;
      o.slices = slices[i];
      o.stacks = stacks[i];
      o.model = glm::translate(glm::mat4(1), glm::vec3(i ? 1.6f : -1.6f, 0, 0));
      o.front = o.back = material({0.25f, 0.35f, 0.8f}, {1, 1, 1}, shininess_);
      s.objects.push_back(o);
    }
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 20, 575, perFragment_ ? lab::tr("per fragment (Phong): the normal is interpolated, formula 5.1 at every pixel")
                                   : lab::tr("per vertex (Gouraud): formula 5.1 at the vertices, colours interpolated"), kWhite);
    label(f, 120, 120, "10 x 8", kWhite);
    label(f, 520, 120, "48 x 32", kWhite);
  }

protected:
  float shininess_ = 60;
};

class Phong : public GouraudPhong {
public:
  Phong() { perFragment_ = true; }
  bool hasLegacy() const override { return false; }  // fixed-function GL has no per-fragment lighting
};

LAB_SCENE(GouraudPhong, "gouraud_phong", "5.4", "Gouraud (per vertex) on a coarse and a fine sphere", 800, 600);
LAB_SCENE(Phong, "phong", "5.4", "Phong (per fragment) on the same spheres: no fixed-function twin", 800, 600);

}  // namespace lighting
