// defaults — course 5.1-5.3: one sphere, GL_LIGHT0 and the material with every default.
//
// Concept: glEnable(GL_LIGHTING) and glEnable(GL_LIGHT0) and nothing else. Light 0 is a
// directional light towards +z (position (0, 0, 1, 0), transformed by the view), white diffuse
// and specular; the material is grey (diffuse 0.8, ambient 0.2), without specular; the global
// ambient is 0.2. The result, formula 5.1: 0.2 * 0.2 + max(n . L, 0) * 0.8 per channel.
// Controls: the shared keys; Tab shows the parameters.
#include "labs/lighting/lighting.hpp"

namespace lighting {

class Defaults : public LitScene {
public:
  void declare(lab::ParamList& l) override {
    l.add("slices", slices_, 3, 128, "gluSphere slices");
    l.add("stacks", stacks_, 2, 128, "gluSphere stacks");
    declareCommon(l);
  }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    s.lights[0].enabled = true;  // everything else as GL starts
    Object o;
    o.radius = 1.5f;
    o.slices = slices_;
    o.stacks = stacks_;
    s.objects.push_back(o);
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 20, 575, lab::tr("GL_LIGHT0 and the material with their defaults (5.1, 5.3)"), kWhite);
    label(f, 20, 557, lab::tr("light: position (0,0,1,0), diffuse = specular = (1,1,1,1)"), kWhite);
    label(f, 20, 539, lab::tr("material: ambient 0.2, diffuse 0.8, no specular; model ambient 0.2"), kWhite);
    label(f, 20, 20, perFragment_ ? "per fragment (Phong)" : lab::tr("per vertex (Gouraud), as fixed-function GL"), kWhite);
  }

private:
  int slices_ = 48, stacks_ = 32;
};

LAB_SCENE(Defaults, "defaults", "5.1", "One sphere, GL_LIGHT0 and the material with all their defaults", 800, 600);

}  // namespace lighting
