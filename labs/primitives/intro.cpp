// intro — course section 1.1, "Exemplu de program OpenGL": the course's first program.
//
// Concept: a 1200x700 window whose coordinate system gluOrtho2D(0, 1200, 0, 700) maps one
// unit to one pixel, origin at the bottom-left corner; seven blue points, a red line strip
// (GL_LINE_STRIP: P1P2, P2P3, P3P4) and green separate segments (GL_LINES: P1P2, P3P4).
// The course's main() calls glClearColor(GL_COLOR_BUFFER_BIT) where it means glClear: we
// clear, as the program intends, to the white set in init().
// Controls: none of its own (see --help for the shared keys).
#include "common/draw2d.hpp"
#include "labs/primitives/scenes.hpp"

namespace primitives {
using namespace lab::legacy_mode;

class Intro : public lab::Scene {
public:
  void declare(lab::ParamList& p) override { p.add("point_size", params_.pointSize, 1, 10, "glPointSize of the blue points"); }
  bool hasLegacy() const override { return true; }
  void drawLegacy(lab::Frame& f) override { legacyIntro(params_, f); }

  // ---- Init ---------------------------------------------------------------------------------
  void init() override { prim_ = std::make_unique<lab::PrimitiveRenderer>(); }

  // ---- Draw ---------------------------------------------------------------------------------
  void draw(lab::Frame& f) override {
    glClearColor(1.0f, 1.0f, 1.0f, 0.0f);  // init(): the background colour, white
    glClear(GL_COLOR_BUFFER_BIT);          // what main() meant by glClearColor(GL_COLOR_BUFFER_BIT)
    prim_->viewport(f.width, f.height);
    prim_->state.mvp = lab::ortho2D(0, 1200, 0, 700);  // gluOrtho2D(0.0, 1200.0, 0.0, 700.0)
    prim_->state.pointSize = params_.pointSize;

    const glm::vec4 blue(0, 0, 1, 1), red(1, 0, 0, 1), green(0, 1, 0, 1);
    // The seven points, at the course's own coordinates (one unit = one pixel).
    prim_->draw(Points, {{{20, 20, 0}, blue}, {{21, 21, 0}, blue}, {{22, 22, 0}, blue}, {{23, 23, 0}, blue},
                         {{24, 24, 0}, blue}, {{27, 27, 0}, blue}, {{100, 100, 0}, blue}});
    // The broken line: consecutive vertices joined.
    prim_->draw(LineStrip, {{{0, 0, 0}, red}, {{200, 100, 0}, red}, {{300, 120, 0}, red}, {{255, 290, 0}, red}});
    // Separate segments: vertices taken in pairs.
    prim_->draw(Lines, {{{400, 400, 0}, green}, {{600, 500, 0}, green}, {{700, 520, 0}, green}, {{655, 690, 0}, green}});
  }

private:
  IntroParams params_;
  std::unique_ptr<lab::PrimitiveRenderer> prim_;
};

LAB_SCENE(Intro, "intro", "1.1", "The course's first program: 7 blue points, a red line strip, green lines", 1200, 700);

}  // namespace primitives
