// faces — course section 2.3.4: glPolygonMode per face, glFrontFace, glCullFace.
//
// Concept: a polygon's front is the side from which its vertices appear counter-clockwise
// (glFrontFace(GL_CCW), the default; GL_CW swaps it). glPolygonMode draws the front and the back
// as points, lines or filled; glCullFace discards one face. The core profile accepts only
// GL_FRONT_AND_BACK for glPolygonMode, so the renderer classifies each polygon itself and draws
// each face in its own mode.
// Controls: F front face CW/CCW, C culling on/off, M front mode, B back mode.
#include "labs/primitives/prim_scene.hpp"

namespace primitives {

class Faces : public PrimScene<FacesParams, legacyFaces> {
public:
  void declare(lab::ParamList& l) override {
    l.choice("front_mode", p_.frontMode, polygonModeChoices(), "glPolygonMode(GL_FRONT, mode)");
    l.choice("back_mode", p_.backMode, polygonModeChoices(), "glPolygonMode(GL_BACK, mode)");
    l.choice("front_face", p_.frontFace, {{"GL_CCW", kCCW}, {"GL_CW", kCW}}, "glFrontFace");
    l.add("cull", p_.cull, "glEnable(GL_CULL_FACE)");
    l.choice("cull_face", p_.cullFace, faceChoices(), "glCullFace");
  }
  std::vector<lab::SceneKey> keys() const override {
    return {{'F', "front_face", "GL_CCW / GL_CW"}, {'C', "cull", "culling on / off"},
            {'M', "front_mode", "front face mode"}, {'B', "back_mode", "back face mode"}};
  }

  void draw(lab::Frame& f) override {
    auto& st = begin2D(f, 800, 400);
    st.frontMode = GLenum(p_.frontMode);
    st.backMode = GLenum(p_.backMode);
    st.frontFaceCCW = p_.frontFace == kCCW;
    st.cull = p_.cull;
    st.cullFace = GLenum(p_.cullFace);
    st.lineWidth = 2;
    st.pointSize = 6;
    const glm::vec4 a(0.2f, 0.45f, 0.85f, 1), b(0.85f, 0.35f, 0.2f, 1);
    // Left: listed counter-clockwise (as we see them).
    prim_->draw(Polygon, {V(60, 100, a), V(300, 100, a), V(300, 330, a), V(60, 330, a)});
    prim_->draw(Triangles, {V(120, 150, b), V(250, 150, b), V(185, 280, b)});
    // Right: the same shapes listed clockwise.
    prim_->draw(Polygon, {V(460, 100, a), V(460, 330, a), V(700, 330, a), V(700, 100, a)});
    prim_->draw(Triangles, {V(520, 150, b), V(585, 280, b), V(650, 150, b)});
    facesLabels(p_, f);
  }
};

LAB_SCENE(Faces, "faces", "2.3.4", "glPolygonMode per face, glFrontFace CW/CCW and face culling", 800, 400);

}  // namespace primitives
