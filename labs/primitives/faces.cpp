// faces — course section 2.3.4: glPolygonMode per face, glFrontFace, glCullFace.
//
// Concept: a polygon's front is the side from which its vertices appear counter-clockwise
// (glFrontFace(GL_CCW), the default; GL_CW swaps it). glPolygonMode draws the front and the back
// as points, lines or filled; glCullFace discards one face. The core profile accepts only
// GL_FRONT_AND_BACK for glPolygonMode, so the renderer classifies each polygon itself and draws
// each face in its own mode.
// Controls: F front face CW/CCW, C culling on/off, M front mode, B back mode.
#include "labs/primitives/primitives.hpp"

namespace primitives {

class Faces : public lab::kit::KitScene {
public:
  Faces() : KitScene(Flat) {}
  void declare(lab::ParamList& l) override {
    l.choice("front_mode", p_.frontMode, polygonModeChoices(), LAB_TEXT("glPolygonMode(GL_FRONT, mode)"));
    l.choice("back_mode", p_.backMode, polygonModeChoices(), LAB_TEXT("glPolygonMode(GL_BACK, mode)"));
    l.choice("front_face", p_.frontFace, {{"GL_CCW", kCCW}, {"GL_CW", kCW}}, LAB_TEXT("glFrontFace"));
    l.add("cull", p_.cull, "glEnable(GL_CULL_FACE)");
    l.choice("cull_face", p_.cullFace, faceChoices(), LAB_TEXT("glCullFace"));
  }
  std::vector<lab::SceneKey> keys() const override {
    return {{'F', "front_face", LAB_TEXT("GL_CCW / GL_CW")}, {'C', "cull", LAB_TEXT("culling on / off")},
            {'M', "front_mode", LAB_TEXT("front face mode")}, {'B', "back_mode", LAB_TEXT("back face mode")}};
  }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    b.frame().governs = lab::ff::governs::PolygonMode | lab::ff::governs::FrontFace | lab::ff::governs::CullFace;  // its parameters' calls, written even at GL's defaults
    ortho2D(b, 800, 400);
    b.state.polygonFront = unsigned(p_.frontMode);
    b.state.polygonBack = unsigned(p_.backMode);
    b.state.frontFace = unsigned(p_.frontFace);
    b.state.cull = p_.cull;
    b.state.cullFace = unsigned(p_.cullFace);
    b.state.lineWidth = 2;
    b.state.pointSize = 6;
    b.color(0.2f, 0.45f, 0.85f);
    b.comment(lab::tr("the left square, its vertices counter-clockwise: a front face (GL_CCW)"));
    b.begin(gl::Polygon);  // counter-clockwise
    b.vertex2i(60, 100); b.vertex2i(300, 100); b.vertex2i(300, 330); b.vertex2i(60, 330);
    b.end();
    b.color(0.85f, 0.35f, 0.2f);
    b.comment(lab::tr("a triangle on it, counter-clockwise too"));
    b.begin(gl::Triangles);
    b.vertex2i(120, 150); b.vertex2i(250, 150); b.vertex2i(185, 280);
    b.end();
    b.color(0.2f, 0.45f, 0.85f);
    b.comment(lab::tr("the right square, its vertices clockwise: a back face (GL_CCW)"));
    b.begin(gl::Polygon);  // clockwise
    b.vertex2i(460, 100); b.vertex2i(460, 330); b.vertex2i(700, 330); b.vertex2i(700, 100);
    b.end();
    b.color(0.85f, 0.35f, 0.2f);
    b.comment(lab::tr("a triangle on it, clockwise too"));
    b.begin(gl::Triangles);
    b.vertex2i(520, 150); b.vertex2i(585, 280); b.vertex2i(650, 150);
    b.end();
    labels(f);
  }

private:
  // The scene's text, in design units.
  void labels(lab::Frame& f) const {
    label(f, 20, 6, lab::tr(kGlEndNote), {0.6f, 0.1f, 0.1f, 1});
    auto modeName = [](int m) { return m == kModeFill ? "GL_FILL" : m == kModeLine ? "GL_LINE" : "GL_POINT"; };
    label(f, 40, 375, lab::tr("vertices listed counter-clockwise"));
    label(f, 440, 375, lab::tr("vertices listed clockwise"));
    std::string s = std::string("glFrontFace(") + (p_.frontFace == kCCW ? "GL_CCW" : "GL_CW") + ")  glPolygonMode(GL_FRONT, " +
                    modeName(p_.frontMode) + ")  glPolygonMode(GL_BACK, " + modeName(p_.backMode) + ")";
    label(f, 20, 40, s);
    label(f, 20, 20, p_.cull ? std::string("glEnable(GL_CULL_FACE); glCullFace(") +
                                         (p_.cullFace == kFront ? "GL_FRONT" : p_.cullFace == kBack ? "GL_BACK" : "GL_FRONT_AND_BACK") + ")"
                                    : std::string(lab::tr("GL_CULL_FACE disabled")));
  }

  FacesParams p_;
};

LAB_SCENE(Faces, "faces", "2.3.4", "glPolygonMode per face, glFrontFace CW/CCW and face culling", 800, 400);

}  // namespace primitives
