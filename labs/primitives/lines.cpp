// lines — course section 2.3.3, "Segmente de dreaptă": GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP.
//
// Concept: the same vertices P1..Pn read three ways. GL_LINES joins them in pairs
// [P(2k+1) P(2k+2)] (an odd n leaves the last vertex alone); GL_LINE_STRIP joins consecutive
// ones; GL_LINE_LOOP closes the strip. Each vertex has its own colour: GL_SMOOTH interpolates
// along the segment, GL_FLAT paints it with its provoking vertex (the second one).
// Controls: N more/fewer vertices (Shift+N), S smooth/flat, W width.
#include "common/ff/print.hpp"
#include "labs/primitives/primitives.hpp"

namespace primitives {

class LinesScene : public lab::kit::KitScene {
public:
  LinesScene() : KitScene(Flat) {}
  void declare(lab::ParamList& l) override {
    l.add("vertices", p_.vertices, 2, 8, "how many of P1..P8 are given (odd: GL_LINES leaves the last alone)");
    l.choice("shade", p_.shade, shadeChoices(), LAB_TEXT("glShadeModel"));
    l.add("width", p_.width, 1, 10, "glLineWidth (wide lines are drawn as the GL spec defines them)");
  }
  std::vector<lab::SceneKey> keys() const override {
    return {{'N', "vertices", LAB_TEXT("one more vertex")}, {'S', "shade", LAB_TEXT("smooth / flat")}, {'W', "width", LAB_TEXT("line width +1")}};
  }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    b.frame().governs = lab::ff::governs::ShadeModel | lab::ff::governs::LineWidth;  // its parameters' calls, written even at GL's defaults
    ortho2D(b, 900, 400);
    b.state.lineWidth = p_.width;
    b.state.shadeModel = unsigned(p_.shade);
    const unsigned modes[3] = {gl::Lines, gl::LineStrip, gl::LineLoop};
    for (int panel = 0; panel < 3; ++panel) {
      const int ox = 10 + 300 * panel, oy = 60;
      static const char* const how[3] = {LAB_TEXT("vertices taken in pairs, each pair a segment"),
                                         LAB_TEXT("each vertex joined to the next"),
                                         LAB_TEXT("each vertex joined to the next, the last to the first")};
      b.comment(lab::ff::enumName("mode", modes[panel]) + ": " + lab::tr(how[panel]));
      b.begin(modes[panel]);
      for (int i = 0; i < p_.vertices; ++i) {
        b.color(kLineColors[i][0], kLineColors[i][1], kLineColors[i][2]);
        b.vertex2i(ox + kLineVertices[i].x, oy + kLineVertices[i].y);
      }
      b.end();
      // The vertices themselves, as 5-pixel grey points, so the lone one shows too.
      b.state.pointSize = 5;
      b.color(0.45f, 0.45f, 0.45f);
      b.comment(lab::tr("the same vertices as grey points, so that one left over shows too"));
      b.begin(gl::Points);
      for (int i = 0; i < p_.vertices; ++i) b.vertex2i(ox + kLineVertices[i].x, oy + kLineVertices[i].y);
      b.end();
    }
    labels(f);
  }

private:
  // The scene's text, in design units.
  void labels(lab::Frame& f) const {
    label(f, 20, 6, lab::tr(kGlEndNote), {0.6f, 0.1f, 0.1f, 1});
    const char* names[3] = {"GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP"};
    for (int panel = 0; panel < 3; ++panel) {
      const float ox = 10.0f + 300.0f * float(panel), oy = 60;
      label(f, ox + 10, 370, names[panel]);
      for (int i = 0; i < p_.vertices; ++i)
        label(f, ox + float(kLineVertices[i].x) + 6, oy + float(kLineVertices[i].y) - 4, "P" + std::to_string(i + 1),
            {0.3f, 0.3f, 0.3f, 1});
    }
    const int n = p_.vertices;
    char width[32];
    std::snprintf(width, sizeof width, "%g", double(p_.width));
    const auto k = [](int v) { return std::to_string(v); };
    const char* pattern = n / 2 == 1 ? (n % 2 ? LAB_TEXT("{} vertices: GL_LINES draws {} segment (the last vertex stays alone), GL_LINE_STRIP {}, GL_LINE_LOOP {}.  {}, width {}")
                                              : LAB_TEXT("{} vertices: GL_LINES draws {} segment, GL_LINE_STRIP {}, GL_LINE_LOOP {}.  {}, width {}"))
                                     : (n % 2 ? LAB_TEXT("{} vertices: GL_LINES draws {} segments (the last vertex stays alone), GL_LINE_STRIP {}, GL_LINE_LOOP {}.  {}, width {}")
                                              : LAB_TEXT("{} vertices: GL_LINES draws {} segments, GL_LINE_STRIP {}, GL_LINE_LOOP {}.  {}, width {}"));
    label(f, 20, 25, lab::fill(lab::tr(pattern), {k(n), k(n / 2), k(n - 1), k(n), p_.shade == kFlat ? "GL_FLAT" : "GL_SMOOTH", width}));
  }

  LinesParams p_;
};

LAB_SCENE(LinesScene, "lines", "2.3.3", "GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP over the same vertices; colour, shade model, width", 900, 400);

}  // namespace primitives
