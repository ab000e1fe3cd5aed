// intro — course section 1.1, "Exemplu de program OpenGL": the course's first program.
//
// Concept: a 1200x700 window whose coordinate system gluOrtho2D(0, 1200, 0, 700) maps one
// unit to one pixel, origin at the bottom-left corner; seven blue points, a red line strip
// (GL_LINE_STRIP: P1P2, P2P3, P3P4) and green separate segments (GL_LINES: P1P2, P3P4).
// The course's main() calls glClearColor(GL_COLOR_BUFFER_BIT) where it means glClear: we
// clear, as the program intends, to the white set in init().
// Controls: none of its own (see --help for the shared keys).
#include "labs/primitives/primitives.hpp"

namespace primitives {

class Intro : public lab::kit::KitScene {
public:
  Intro() : KitScene(Flat) {}
  void declare(lab::ParamList& p) override { p.add("point_size", p_.pointSize, 1, 10, "glPointSize of the blue points"); }

protected:
  void build(Builder& b, lab::Frame&) const override {
    b.frame().governs = lab::ff::governs::PointSize;  // its parameters' calls, written even at GL's defaults
    b.frame().clearColor = {1.0f, 1.0f, 1.0f, 0.0f};  // init(): glClearColor (1.0, 1.0, 1.0, 0.0)
    ortho2D(b, 1200, 700);                             // gluOrtho2D (0.0, 1200.0, 0.0, 700.0)
    b.state.pointSize = p_.pointSize;
    // The seven points, at the course's own coordinates (one unit = one pixel), blue.
    b.color(0, 0, 1);
    b.comment(lab::tr("seven points, blue (the notes: culoarea punctelor: albastru)"));
    b.begin(gl::Points);
    for (auto [x, y] : {std::pair{20, 20}, {21, 21}, {22, 22}, {23, 23}, {24, 24}, {27, 27}, {100, 100}}) b.vertex2i(x, y);
    b.end();
    // The broken line: consecutive vertices joined, red.
    b.color(1, 0, 0);
    b.comment(lab::tr("a broken line: each vertex joined to the next, red"));
    b.begin(gl::LineStrip);
    for (auto [x, y] : {std::pair{0, 0}, {200, 100}, {300, 120}, {255, 290}}) b.vertex2i(x, y);
    b.end();
    // Separate segments: vertices taken in pairs, green.
    b.color(0, 1, 0);
    b.comment(lab::tr("separate segments: the vertices taken in pairs, green"));
    b.begin(gl::Lines);
    for (auto [x, y] : {std::pair{400, 400}, {600, 500}, {700, 520}, {655, 690}}) b.vertex2i(x, y);
    b.end();
  }

private:
  IntroParams p_;
};

LAB_SCENE(Intro, "intro", "1.1", "The course's first program: 7 blue points, a red line strip, green lines", 1200, 700);

}  // namespace primitives
