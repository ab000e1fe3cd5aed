// stipple — course section 2.3.3: glLineStipple(factor, pattern).
//
// Concept: a 16-bit pattern decides which fragments of a line are drawn: fragment s (counted
// along the line from 0) is drawn when bit floor(s / factor) mod 16 is 1 — bit 0, the lowest,
// first. The counter runs on along a GL_LINE_STRIP but restarts with each GL_LINES segment.
// The core profile dropped stipple; shaders/common/ff.frag does it from a per-vertex counter.
// Controls: F factor (Shift+F back), W width; the last row uses 'pattern' and 'factor'.
#include "labs/primitives/primitives.hpp"

namespace primitives {

class Stipple : public PrimScene<StippleParams> {
public:
  void declare(lab::ParamList& l) override {
    l.hex("pattern", p_.pattern, 0, 0xFFFF, "glLineStipple pattern of the last row");
    l.add("factor", p_.factor, 1, 256, "glLineStipple repeat factor of the last row");
    l.add("width", p_.width, 1, 8, "glLineWidth");
  }
  std::vector<lab::SceneKey> keys() const override { return {{'F', "factor", "repeat factor +1"}, {'W', "width", "width +1"}}; }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    ortho2D(b, 800, 420);
    b.state.lineWidth = p_.width;
    b.state.lineStipple = true;
    b.color(0.1f, 0.1f, 0.5f);
    for (int r = 0; r < 6; ++r) {
      // The counter runs on along a strip and restarts with each GL_LINES segment.
      b.state.stippleFactor = r == 5 ? p_.factor : kStippleRows[r].factor;
      b.state.stipplePattern = uint16_t(r == 5 ? p_.pattern : kStippleRows[r].pattern);
      const float y = 350.0f - 62.0f * float(r);
      b.begin(gl::LineStrip);
      b.vertex2f(330, y);
      b.vertex2f(410, y);
      b.vertex2f(460, y - 25);
      b.vertex2f(540, y - 25);
      b.end();
      b.begin(gl::Lines);
      b.vertex2f(570, y);
      b.vertex2f(650, y);
      b.vertex2f(650, y);
      b.vertex2f(700, y - 25);
      b.vertex2f(700, y - 25);
      b.vertex2f(780, y - 25);
      b.end();
    }
    stippleLabels(p_, f);
  }
};

LAB_SCENE(Stipple, "stipple", "2.3.3", "glLineStipple: patterns, repeat factors, bit order, restart per GL_LINES segment", 800, 420);

}  // namespace primitives
