// two_sided — course 5.2: GL_LIGHT_MODEL_TWO_SIDE.
//
// Concept: an open cylinder (gluCylinder has no caps) tilted so we look inside. With one-sided
// lighting, the inside (back faces) is lit with the front material and the outward normal, as
// if it faced away: dark. Two-sided lighting lights back faces with the GL_BACK material and
// the reversed normal: the inside shows in blue.
// Controls: T two-sided on / off.
#include "labs/lighting/lighting.hpp"

namespace lighting {

class TwoSided : public LitScene {
public:
  void declare(lab::ParamList& l) override {
    l.add("two_side", twoSide_, "GL_LIGHT_MODEL_TWO_SIDE");
    declareCommon(l, {"model.two_side"});
  }
  std::vector<lab::SceneKey> keys() const override { return {{'T', "two_side", LAB_TEXT("two-sided on / off")}}; }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    s.camera.eye = {0, 3.2f, 6.5f};
    s.camera.center = {0, 0.3f, 0};
    s.model.twoSide = twoSide_;
    s.lights[0].enabled = true;
    s.lights[0].position = {1.5f, 4, 4, 1};
    Object o;
    o.kind = Object::Cylinder;
    o.radius = 1.2f;
    o.topRadius = 1.2f;
    o.height = 2.2f;
    o.slices = 48;
    o.stacks = 12;
    // gluCylinder runs along +z: stand it up and lean it towards the camera.
    o.model = glm::rotate(glm::translate(glm::mat4(1), glm::vec3(0, -0.8f, 0)), glm::radians(-70.0f), glm::vec3(1, 0, 0));
    o.front = material({0.95f, 0.55f, 0.15f}, {0.4f, 0.4f, 0.4f}, 20);
    o.back = material({0.2f, 0.4f, 0.95f});
    s.objects.push_back(o);
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 20, 575, twoSide_ ? lab::tr("GL_LIGHT_MODEL_TWO_SIDE = GL_TRUE: back faces use GL_BACK and -n")
                               : lab::tr("GL_LIGHT_MODEL_TWO_SIDE = GL_FALSE: back faces lit like front faces"), kWhite);
    label(f, 20, 557, lab::tr("front material orange, back material blue"), kWhite);
  }

private:
  bool twoSide_ = true;
};

LAB_SCENE(TwoSided, "two_sided", "5.2", "Two-sided lighting on the inside of an open cylinder", 800, 600);

}  // namespace lighting
