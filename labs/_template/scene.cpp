// template — course section 2.3.4: the shape every scene keeps (labs/_template/scene.cpp).
//
// Concept: one triangle, GL_TRIANGLES, its vertices red, green and blue: with
// glShadeModel (GL_SMOOTH) each pixel inside takes the mix of the three colours in proportion to
// its barycentric coordinates (the centroid: one third of each); with GL_FLAT the whole triangle
// takes the colour of its provoking vertex, the third.
// Controls: the panel's size and shade; S switches smooth / flat, +/- (keys = and -) change size.
//
// A new scene starts as a copy of this file: scripts/new-scene.sh CHAPTER NAME SECTION makes
// labs/CHAPTER/NAME.cpp from it and lists it everywhere a scene is listed (CONVENTIONS.md,
// "Adding a scene"). Keep the shape: this header (section, concept, controls), the parameters as
// fields of the scene bound in declare(), b.comment() before each draw, lab::tr() around every
// label, LAB_SCENE at the end. CI builds this file as the program scene_template and checks it as
// every scene is checked: its twin, its export, its words in both languages.
#include "common/kit/kit.hpp"

namespace scene_template {

using namespace lab::kit;
namespace gl = lab::ff::gl;

class TemplateScene : public KitScene {
public:
  TemplateScene() : KitScene(Flat) {}  // a 2D frame (gluOrtho2D): no depth buffer, no camera

  // The parameters: plain fields (below), each bound once, with the help the panel and
  // --list-params show; a GL enum is a choice holding the model's value (ff::gl).
  void declare(lab::ParamList& l) override {
    l.add("size", size_, 40, 320, "the triangle's height, in pixels of the design size");
    l.choice("shade", shade_, {{"GL_SMOOTH", int(gl::Smooth)}, {"GL_FLAT", int(gl::Flat)}}, "glShadeModel");
  }
  // Keys of the scene's own: each changes one parameter (and is listed in the panel and in --help).
  std::vector<lab::SceneKey> keys() const override {
    return {{'S', "shade", LAB_TEXT("smooth / flat")},
            {'=', "size", LAB_TEXT("size +10"), 10},
            {'-', "size", LAB_TEXT("size -10"), -10}};
  }
  // What the tests predict: the centroid's colour (CPU probes, ctest/probes/probes.hpp): a third
  // of each vertex colour when smooth, the third vertex's (blue) when flat.
  std::vector<Probe> probes(const lab::Frame&) const override {
    const lab::Color c = shade_ == int(gl::Smooth) ? lab::Color{1 / 3.0f, 1 / 3.0f, 1 / 3.0f, 1} : lab::Color{0, 0, 1, 1};
    return {{0, glm::dvec4(320, 180 - size_ / 6, 0, 1), c, "the centroid"}};
  }

protected:
  // The frame in the course's calls: what the twin runs, the code view prints and the export writes.
  void build(Builder& b, lab::Frame& f) const override {
    b.frame().governs = lab::ff::governs::ShadeModel;  // glShadeModel written even at GL's default
    ortho2D(b, 640, 360);                               // gluOrtho2D (0, 640, 0, 360): a unit, a pixel
    b.state.shadeModel = unsigned(shade_);
    const float h = size_, top = 180 + h / 2, bottom = 180 - h / 2;
    b.comment(lab::tr("one triangle, its vertices red, green and blue: the colours mixed inside, or the third's"));
    b.begin(gl::Triangles);
    b.color(1, 0, 0);
    b.vertex2f(320 - h / 2, bottom);  // bottom left, red
    b.color(0, 1, 0);
    b.vertex2f(320 + h / 2, bottom);  // bottom right, green
    b.color(0, 0, 1);
    b.vertex2f(320, top);             // the apex, blue: the provoking vertex of GL_FLAT
    b.end();
    label(f, 20, 335, shade_ == int(gl::Smooth) ? lab::tr("glShadeModel (GL_SMOOTH): the three colours mixed across the triangle")
                                                : lab::tr("glShadeModel (GL_FLAT): the whole triangle in its third vertex's colour"));
  }

private:
  float size_ = 240;
  int shade_ = int(gl::Smooth);
};

LAB_SCENE(TemplateScene, "template", "2.3.4", "The shape of a scene: one triangle, smooth or flat", 640, 360);

}  // namespace scene_template
