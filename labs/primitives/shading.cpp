// shading — course sections 2.3.3 and 2.3.4: glShadeModel(GL_SMOOTH / GL_FLAT).
//
// Concept: with GL_SMOOTH, colours given at the vertices are interpolated affinely across the
// primitive; with GL_FLAT, the whole primitive takes the colour of one vertex, the provoking
// vertex, which OpenGL fixes per primitive type: the second of a line segment, the third of a
// triangle, the fourth of a quad, and — for GL_POLYGON — the first.
// Controls: S smooth / flat.
#include "labs/primitives/primitives.hpp"

namespace primitives {

class Shading : public lab::kit::KitScene {
public:
  Shading() : KitScene(Flat) {}
  void declare(lab::ParamList& l) override { l.choice("shade", p_.shade, shadeChoices(), LAB_TEXT("glShadeModel")); }
  std::vector<lab::SceneKey> keys() const override { return {{'S', "shade", LAB_TEXT("smooth / flat")}}; }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    b.frame().governs = lab::ff::governs::ShadeModel;  // its parameters' calls, written even at GL's defaults
    ortho2D(b, 900, 360);
    b.state.shadeModel = unsigned(p_.shade);
    b.state.lineWidth = 3;
    auto R = [&] { b.color(1, 0, 0); };
    auto G = [&] { b.color(0, 0.75f, 0); };
    auto B = [&] { b.color(0, 0, 1); };
    auto Y = [&] { b.color(0.95f, 0.8f, 0); };
    auto M = [&] { b.color(0.8f, 0, 0.8f); };
    auto C = [&] { b.color(0, 0.7f, 0.8f); };
    // Flat: a segment takes its 2nd vertex's colour, a triangle its 3rd, a quad its 4th, a polygon its 1st.
    b.comment(lab::tr("a line strip: in GL_FLAT each segment takes its second vertex's colour"));
    b.begin(gl::LineStrip);
    R(); b.vertex2i(20, 80); G(); b.vertex2i(80, 280); B(); b.vertex2i(140, 80); Y(); b.vertex2i(200, 280);
    b.end();
    b.comment(lab::tr("a triangle strip: in GL_FLAT each triangle takes its third vertex's colour"));
    b.begin(gl::TriangleStrip);
    R(); b.vertex2i(240, 80); G(); b.vertex2i(240, 280); B(); b.vertex2i(320, 80);
    Y(); b.vertex2i(320, 280); M(); b.vertex2i(400, 80); C(); b.vertex2i(400, 280);
    b.end();
    b.comment(lab::tr("two quads: in GL_FLAT each takes its fourth vertex's colour"));
    b.begin(gl::Quads);
    R(); b.vertex2i(460, 80); G(); b.vertex2i(560, 80); B(); b.vertex2i(560, 180); Y(); b.vertex2i(460, 180);
    M(); b.vertex2i(470, 200); C(); b.vertex2i(570, 200); R(); b.vertex2i(570, 290); G(); b.vertex2i(470, 290);
    b.end();
    b.comment(lab::tr("a polygon: in GL_FLAT it takes its first vertex's colour"));
    b.begin(gl::Polygon);
    R(); b.vertex2i(720, 70); G(); b.vertex2i(840, 130); B(); b.vertex2i(850, 240); Y(); b.vertex2i(740, 300);
    M(); b.vertex2i(660, 190);
    b.end();
    labels(f);
  }

private:
  // The scene's text, in design units.
  void labels(lab::Frame& f) const {
    label(f, 20, 6, lab::tr(kGlEndNote), {0.6f, 0.1f, 0.1f, 1});
    label(f, 20, 335, p_.shade == kFlat
        ? lab::tr("glShadeModel(GL_FLAT): each primitive takes the colour of its provoking vertex")
        : lab::tr("glShadeModel(GL_SMOOTH): colours are interpolated across each primitive (affine interpolation)"));
    const char* names[4] = {"GL_LINE_STRIP: P(i+1)", "GL_TRIANGLE_STRIP: P(i+2)", "GL_QUADS: P(4i)", "GL_POLYGON: P1"};
    for (int i = 0; i < 4; ++i) label(f, 20.0f + 220.0f * float(i), 30, names[i]);
  }

  ShadingParams p_;
};

LAB_SCENE(Shading, "shading", "2.3.4", "glShadeModel: smooth interpolation vs flat, with each primitive's provoking vertex", 900, 360);

}  // namespace primitives
