// stipple — course section 2.3.3: glLineStipple(factor, pattern).
//
// Concept: a 16-bit pattern decides which fragments of a line are drawn: fragment s (counted
// along the line from 0) is drawn when bit floor(s / factor) mod 16 is 1 — bit 0, the lowest,
// first. The counter runs on along a GL_LINE_STRIP but restarts with each GL_LINES segment.
// The core profile dropped stipple; shaders/common/ff.frag does it from a per-vertex counter.
// Controls: F factor (Shift+F back), W width; the last row uses 'pattern' and 'factor'.
#include <cstdio>
#include "labs/primitives/primitives.hpp"

namespace primitives {

static std::string hex4(int v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%04X", unsigned(v) & 0xFFFF);
  return b;
}

class Stipple : public lab::kit::KitScene {
public:
  Stipple() : KitScene(Flat) {}
  void declare(lab::ParamList& l) override {
    l.hex("pattern", p_.pattern, 0, 0xFFFF, "glLineStipple pattern of the last row");
    l.add("factor", p_.factor, 1, 256, "glLineStipple repeat factor of the last row");
    l.add("width", p_.width, 1, 8, "glLineWidth");
  }
  std::vector<lab::SceneKey> keys() const override { return {{'F', "factor", LAB_TEXT("repeat factor +1")}, {'W', "width", LAB_TEXT("width +1")}}; }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    b.frame().governs = lab::ff::governs::LineWidth;  // its parameters' calls, written even at GL's defaults
    ortho2D(b, 800, 420);
    b.state.lineWidth = p_.width;
    b.state.lineStipple = true;
    b.color(0.1f, 0.1f, 0.5f);
    for (int r = 0; r < 6; ++r) {
      // The counter runs on along a strip and restarts with each GL_LINES segment.
      b.state.stippleFactor = r == 5 ? p_.factor : kStippleRows[r].factor;
      b.state.stipplePattern = uint16_t(r == 5 ? p_.pattern : kStippleRows[r].pattern);
      const float y = 350.0f - 62.0f * float(r);
      char pattern[96];
      std::snprintf(pattern, sizeof pattern, "glLineStipple (%d, 0x%04X)", b.state.stippleFactor, unsigned(b.state.stipplePattern));
      b.comment(lab::fill(lab::tr("{}, one GL_LINE_STRIP: the pattern runs on from segment to segment"), {pattern}));
      b.begin(gl::LineStrip);
      b.vertex2f(330, y);
      b.vertex2f(410, y);
      b.vertex2f(460, y - 25);
      b.vertex2f(540, y - 25);
      b.end();
      b.comment(lab::fill(lab::tr("{}, three GL_LINES: the pattern starts again with each segment"), {pattern}));
      b.begin(gl::Lines);
      b.vertex2f(570, y);
      b.vertex2f(650, y);
      b.vertex2f(650, y);
      b.vertex2f(700, y - 25);
      b.vertex2f(700, y - 25);
      b.vertex2f(780, y - 25);
      b.end();
    }
    labels(f);
  }

private:
  // The scene's text, in design units.
  void labels(lab::Frame& f) const {
    label(f, 20, 400, lab::tr("glLineStipple(factor, pattern): bit 0 first"));
    label(f, 330, 400, lab::tr("GL_LINE_STRIP (counter runs on)"));
    label(f, 570, 400, lab::tr("GL_LINES (restarts each segment)"));
    for (int r = 0; r < 6; ++r) {
      const int factor = r == 5 ? p_.factor : kStippleRows[r].factor;
      const int pattern = r == 5 ? p_.pattern : kStippleRows[r].pattern;
      const float y = 350.0f - 62.0f * float(r);
      label(f, 20, y + 4, "(" + std::to_string(factor) + ", " + hex4(pattern) + ")");
      label(f, 20, y - 12, lab::tr(kStippleRows[r].note), {0.35f, 0.35f, 0.35f, 1});
    }
  }

  StippleParams p_;
};

LAB_SCENE(Stipple, "stipple", "2.3.3", "glLineStipple: patterns, repeat factors, bit order, restart per GL_LINES segment", 800, 420);

}  // namespace primitives
