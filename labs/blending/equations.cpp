// equations — course 6.1: the blend equations, the logic operations, glBlendColor and
// glBlendFuncSeparate.
//
// Concept: the equation decides how the weighted colours combine: GL_FUNC_ADD Fs S + Fd D,
// GL_FUNC_SUBTRACT Fs S - Fd D, GL_FUNC_REVERSE_SUBTRACT Fd D - Fs S, GL_MIN and GL_MAX (which
// ignore the factors, as the row shows: their factors are GL_ZERO and still the colours come
// through). The notes list GL_LOGIC_OP among the modes; in GL it is glLogicOp with
// GL_COLOR_LOGIC_OP enabled, working on the stored bits of S and D (not on factors), and it
// replaces blending: all 16 operations below, for S and D chosen to show every bit pattern.
// The big cell uses the equation chosen in the panel (GL_FUNC_REVERSE_SUBTRACT by default);
// glBlendFuncSeparate weighs alpha apart, glBlendColor gives the CONSTANT factors their colour.
// Controls: the panel's equation for the big cell (E), colours.
#include <cstdio>

#include "common/app/text.hpp"
#include "labs/blending/blending.hpp"

namespace blending {

namespace gl = lab::ff::gl;

// The big cell's title; the other cells' are GL names, shown as they are.
const char* const kChosen = LAB_TEXT("the chosen one");
const char* const kSeparate = LAB_TEXT("separate");

class Equations : public KitScene {
public:
  Equations() : KitScene(Still) {}
  void declare(lab::ParamList& l) override {
    l.color("source", src_, "S: the source colour");
    l.color("destination", dst_, "D: the destination colour");
    l.choice("equation", equation_, equationChoices(), LAB_TEXT("the big cell's glBlendEquation (factors GL_ONE, GL_ONE)"));
    l.color("constant", constant_, "glBlendColor (the separate example uses GL_CONSTANT_COLOR)");
  }
  std::vector<lab::SceneKey> keys() const override { return {{'E', "equation", LAB_TEXT("next equation")}}; }

  // The cells: where each is, and the state it blends with.
  struct Cell {
    float x, y;
    ff::State state;
    std::string title;
  };
  // A cell's title as shown: the big cells' words in the run's language, the GL names as they are.
  static std::string title(const Cell& c) {
    return c.title == kChosen || c.title == kSeparate ? std::string(lab::tr(c.title)) : c.title;
  }
  std::vector<Cell> cells() const {
    std::vector<Cell> c;
    for (size_t k = 0; k < equations().size(); ++k) {
      ff::State s;
      s.blend = true;
      const bool ignores = equations()[k] == gl::Min || equations()[k] == gl::Max;
      s.blendSrcRGB = s.blendSrcAlpha = ignores ? gl::Zero : gl::One;
      s.blendDstRGB = s.blendDstAlpha = ignores ? gl::Zero : gl::One;
      s.blendEquation = equations()[k];
      std::string n = name("equation", equations()[k]);
      if (n.rfind("FUNC_", 0) == 0) n = n.substr(5);
      c.push_back({20 + 120.0f * float(k), 470, s, n});
    }
    for (unsigned op = 0x1500; op <= 0x150F; ++op) {
      ff::State s;
      s.logicOp = true;
      s.logicOpMode = op;
      const int i = int(op - 0x1500);
      c.push_back({20 + 120.0f * float(i % 8), 300 - 110.0f * float(i / 8), s, name("logic", op)});
    }
    ff::State big;
    big.blend = true;
    big.blendEquation = unsigned(equation_);
    big.blendDstRGB = big.blendDstAlpha = gl::One;
    c.push_back({660, 470, big, kChosen});
    ff::State sep;
    sep.blend = true;
    sep.blendSrcRGB = gl::ConstantColor;
    sep.blendDstRGB = gl::OneMinusConstantColor;
    sep.blendSrcAlpha = gl::One;
    sep.blendDstAlpha = gl::Zero;
    sep.blendColor = color(constant_);
    c.push_back({800, 470, sep, kSeparate});
    return c;
  }
  static lab::blend::Pixel predict(const ff::State& s, const glm::vec4& S, const lab::blend::Pixel& D) {
    if (s.logicOp) return lab::blend::logicOp(s.logicOpMode, lab::blend::toPixel(S), D);
    lab::blend::Func f{s.blendSrcRGB, s.blendDstRGB, s.blendSrcAlpha, s.blendDstAlpha, s.blendEquation, s.blendColor};
    return lab::blend::blendPixel(f, S, D);
  }
  std::vector<Probe> probes(const lab::Frame&) const override {
    std::vector<Probe> out;
    const lab::blend::Pixel D = lab::blend::toPixel(color(dst_));
    for (const Cell& c : cells()) {
      const glm::vec4 p = lab::blend::toColor(predict(c.state, color(src_), D));
      out.push_back({0, {c.x + 50, c.y + 35, 0, 1}, {p.r, p.g, p.b, 1}, c.title});
    }
    return out;
  }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    b.frame().governs = lab::ff::governs::BlendEquation;  // its parameters' calls, written even at GL's defaults
    flat(b, designWidth(), designHeight());
    for (const Cell& c : cells()) {
      b.state = ff::State();
      b.comment(lab::fill(lab::tr("{}: the destination D, drawn first"), {title(c)}));
      rect(b, c.x, c.y, 100, 70, color(dst_));
      b.state = c.state;
      b.comment(lab::fill(lab::tr("{}: the source S over D, combined by it"), {title(c)}));
      rect(b, c.x + 15, c.y + 12, 70, 46, color(src_));
      b.state = ff::State();
      // A title wider than its cell is cut after an underscore onto a second line (REVERSE_ /
      // SUBTRACT): it would run into the next cell's.
      const size_t cut = c.title.rfind('_', 9);
      if (lab::labelWidth(c.title) > 104 && cut != std::string::npos) {
        label(f, c.x, c.y - 14, c.title.substr(0, cut + 1));
        label(f, c.x, c.y - 28, c.title.substr(cut + 1));
      } else {
        label(f, c.x, c.y - 14, title(c));
      }
      if (c.state.logicOp) label(f, c.x, c.y - 28, lab::blend::logicFormula(c.state.logicOpMode));
    }
    using lab::proj::num;
    auto c4 = [](const lab::Color& c) {
      return "(" + num(c[0], 2) + ", " + num(c[1], 2) + ", " + num(c[2], 2) + ", " + num(c[3], 2) + ")";
    };
    label(f, 12, 620, lab::tr("6.1: the equations (factors GL_ONE, GL_ONE; MIN and MAX with GL_ZERO, GL_ZERO, which they ignore)"));
    label(f, 12, 602, "S = " + c4(src_) + "   D = " + c4(dst_));
    label(f, 12, 386, lab::tr("glEnable (GL_COLOR_LOGIC_OP); glLogicOp (op): bits of S and D, blending off (the notes' GL_LOGIC_OP)"));
    label(f, 660, 556, "glBlendEquation (" + lab::ff::enumName("equation", unsigned(equation_)) + ")");
    label(f, 660, 440, "glBlendFuncSeparate (GL_CONSTANT_COLOR,");
    label(f, 660, 426, "  GL_ONE_MINUS_CONSTANT_COLOR, GL_ONE, GL_ZERO)");
    label(f, 660, 412, "glBlendColor " + c4(constant_));
  }

private:
  lab::Color src_{0.75f, 0.4f, 0.2f, 0.8f}, dst_{0.3f, 0.6f, 0.9f, 1}, constant_{0.25f, 0.25f, 0.75f, 0.5f};
  int equation_ = int(gl::FuncReverseSubtract);
};

LAB_SCENE(Equations, "equations", "6.1", "The five blend equations, the 16 logic operations, glBlendColor and glBlendFuncSeparate", 1000, 640);

}  // namespace blending
