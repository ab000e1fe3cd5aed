// local_viewer — course 5.2: GL_LIGHT_MODEL_LOCAL_VIEWER.
//
// Concept: the specular term uses H = (L + V) / |L + V|. An infinite viewer (GL's default) takes
// V = (0, 0, 1) for every vertex, so the three spheres get their highlights in the same spot. A
// local viewer takes V towards the eye from each vertex: the highlights turn towards the camera.
// (Formula 5.1 in the notes assumes a local viewer.)
// Controls: V local viewer on / off.
#include "labs/lighting/lighting.hpp"

namespace lighting {

class LocalViewer : public LitScene {
public:
  void declare(lab::ParamList& l) override {
    l.add("local_viewer", local_, "GL_LIGHT_MODEL_LOCAL_VIEWER");
    declareCommon(l, {"model.local_viewer"});
  }
  std::vector<lab::SceneKey> keys() const override { return {{'V', "local_viewer", LAB_TEXT("local viewer on / off")}}; }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    s.camera.eye = {0, 0, 4.2f};
    s.camera.fovy = 75;
    s.model.localViewer = local_;
    s.lights[0].enabled = true;
    s.lights[0].position = {0, 0.3f, 1, 0};
    for (int i = 0; i < 3; ++i) {
      s.objects.push_back(sphereAt(glm::vec3(-2.3f + 2.3f * float(i), 0, 0), 0.8f, material({0.2f, 0.5f, 0.3f}, {1, 1, 1}, 80)));
    }
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 20, 575, local_ ? lab::tr("GL_LIGHT_MODEL_LOCAL_VIEWER = GL_TRUE: V points from each vertex to the eye")
                             : lab::tr("GL_LIGHT_MODEL_LOCAL_VIEWER = GL_FALSE: V = (0, 0, 1) everywhere"), kWhite);
  }

private:
  bool local_ = true;
};

LAB_SCENE(LocalViewer, "local_viewer", "5.2", "Local viewer on / off: where the specular highlights sit", 800, 600);

}  // namespace lighting
