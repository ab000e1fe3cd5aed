// lines — course section 2.3.3, "Segmente de dreaptă": GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP.
//
// Concept: the same vertices P1..Pn read three ways. GL_LINES joins them in pairs
// [P(2k+1) P(2k+2)] (an odd n leaves the last vertex alone); GL_LINE_STRIP joins consecutive
// ones; GL_LINE_LOOP closes the strip. Each vertex has its own colour: GL_SMOOTH interpolates
// along the segment, GL_FLAT paints it with its provoking vertex (the second one).
// Controls: N more/fewer vertices (Shift+N), S smooth/flat, W width.
#include "labs/primitives/prim_scene.hpp"

namespace primitives {

class LinesScene : public PrimScene<LinesParams, legacyLines> {
public:
  void declare(lab::ParamList& l) override {
    l.add("vertices", p_.vertices, 2, 8, "how many of P1..P8 are given (odd: GL_LINES leaves the last alone)");
    l.choice("shade", p_.shade, shadeChoices(), "glShadeModel");
    l.add("width", p_.width, 1, 10, "glLineWidth (wide lines are drawn as the GL spec defines them)");
  }
  std::vector<lab::SceneKey> keys() const override {
    return {{'N', "vertices", "one more vertex"}, {'S', "shade", "smooth / flat"}, {'W', "width", "line width +1"}};
  }

  void draw(lab::Frame& f) override {
    auto& st = begin2D(f, 900, 400);
    st.lineWidth = p_.width;
    st.smooth = p_.shade == kSmooth;
    const int modes[3] = {Lines, LineStrip, LineLoop};
    for (int panel = 0; panel < 3; ++panel) {
      const float ox = 10.0f + 300.0f * float(panel), oy = 60;
      std::vector<Vertex> v;
      for (int i = 0; i < p_.vertices; ++i)
        v.push_back(V(ox + float(kLineVertices[i].x), oy + float(kLineVertices[i].y), rgb(kLineColors[i])));
      prim_->draw(GLenum(modes[panel]), v);
      // The vertices themselves, as 5-pixel grey points, so the lone one shows too.
      st.pointSize = 5;
      for (auto& x : v) x.color = {0.45f, 0.45f, 0.45f, 1};
      prim_->draw(Points, v);
    }
    linesLabels(p_, f);
  }
};

LAB_SCENE(LinesScene, "lines", "2.3.3", "GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP over the same vertices; colour, shade model, width", 900, 400);

}  // namespace primitives
