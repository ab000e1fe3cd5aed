// shading — course sections 2.3.3 and 2.3.4: glShadeModel(GL_SMOOTH / GL_FLAT).
//
// Concept: with GL_SMOOTH, colours given at the vertices are interpolated affinely across the
// primitive; with GL_FLAT, the whole primitive takes the colour of one vertex, the provoking
// vertex, which OpenGL fixes per primitive type: the second of a line segment, the third of a
// triangle, the fourth of a quad, and — for GL_POLYGON — the first.
// Controls: S smooth / flat.
#include "labs/primitives/prim_scene.hpp"

namespace primitives {

class Shading : public PrimScene<ShadingParams, legacyShading> {
public:
  void declare(lab::ParamList& l) override { l.choice("shade", p_.shade, shadeChoices(), "glShadeModel"); }
  std::vector<lab::SceneKey> keys() const override { return {{'S', "shade", "smooth / flat"}}; }

  void draw(lab::Frame& f) override {
    auto& st = begin2D(f, 900, 360);
    st.smooth = p_.shade == kSmooth;
    st.lineWidth = 3;
    const glm::vec4 R(1, 0, 0, 1), G(0, 0.75f, 0, 1), B(0, 0, 1, 1), Y(0.95f, 0.8f, 0, 1), M(0.8f, 0, 0.8f, 1), C(0, 0.7f, 0.8f, 1);
    prim_->draw(LineStrip, {V(20, 80, R), V(80, 280, G), V(140, 80, B), V(200, 280, Y)});
    prim_->draw(TriangleStrip, {V(240, 80, R), V(240, 280, G), V(320, 80, B), V(320, 280, Y), V(400, 80, M), V(400, 280, C)});
    prim_->draw(Quads, {V(460, 80, R), V(560, 80, G), V(560, 180, B), V(460, 180, Y),
                        V(470, 200, M), V(570, 200, C), V(570, 290, R), V(470, 290, G)});
    prim_->draw(Polygon, {V(720, 70, R), V(840, 130, G), V(850, 240, B), V(740, 300, Y), V(660, 190, M)});
    shadingLabels(p_, f);
  }
};

LAB_SCENE(Shading, "shading", "2.3.4", "glShadeModel: smooth interpolation vs flat, with each primitive's provoking vertex", 900, 360);

}  // namespace primitives
