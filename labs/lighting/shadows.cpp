// shadows — course 5.5 ("Umbre", a heading only in the notes): planar projected shadows.
//
// Concept: a point X and a light l project to the floor plane p along the line through them:
// X' = ((p . l) I - l p^T) X, a 4x4 matrix (homogeneous coordinates, chapter 3). Drawing each
// object once more through that matrix, unlit and dark, lays its shadow on the floor. It is
// exact for a plane; shadow maps generalise it (not drawn here).
// Controls: the panel's light position.
#include "labs/lighting/lighting.hpp"

namespace lighting {

class Shadows : public LitScene {
public:
  void declare(lab::ParamList& l) override {
    l.vec3("light", light_, -6, 6, "the point light's (x, y, z)");
    declareCommon(l, {"light0.position"});
  }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    s.camera.eye = {0, 4.5f, 8.5f};
    s.camera.center = {0, 0.5f, 0};
    s.shadows = true;
    s.shadowPlane = {0, 1, 0, 0};
    s.lights[0].enabled = true;
    s.lights[0].position = {light_[0], light_[1], light_[2], 1};
    s.objects.push_back(groundGrid(4, 30, material({0.75f, 0.75f, 0.7f})));
    s.objects.push_back(sphereAt(glm::vec3(-0.6f, 1.5f, 0.3f), 0.8f, material({0.85f, 0.3f, 0.25f}, {0.5f, 0.5f, 0.5f}, 30)));
    Object post;
    post.kind = Object::Cylinder;
    post.radius = post.topRadius = 0.25f;
    post.height = 1.6f;
    post.slices = 24;
    post.stacks = 4;
    post.model = glm::rotate(glm::translate(glm::mat4(1), glm::vec3(1.4f, 0, -0.5f)), glm::radians(-90.0f), glm::vec3(1, 0, 0));
    post.front = post.back = material({0.3f, 0.6f, 0.35f});
    s.objects.push_back(post);
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 20, 575, lab::tr("planar shadows: each object again through M = (p . l) I - l p^T, unlit (5.5)"), kWhite);
  }

private:
  lab::Vec3 light_{-2.5f, 5, 2};
};

LAB_SCENE(Shadows, "shadows", "5.5", "Planar projected shadows of a sphere and a post on the floor", 800, 600);

}  // namespace lighting
