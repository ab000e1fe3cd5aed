// factors — course 6.1, formula 6.1: phi(D, Fd, S, Fs) = Fd * D + Fs * S, then clamped.
//
// Concept: blending combines the incoming fragment S (the source) with the colour D already in
// the framebuffer (the destination), each weighted by a factor from the notes' table. The table
// draws, for every source factor (rows) and every destination factor (columns), the destination
// colour as a cell and the source colour blended over its inside: each cell's centre is what GL
// stores. GL_SRC_ALPHA_SATURATE is a source factor only (OpenGL 2.1, table 4.2): that column is
// crossed out. The source, destination and constant colours (glBlendColor) and the equation are
// parameters; the CPU model predicts every cell.
// Controls: the panel's colours and equation (E cycles it).
#include <cstdio>
#include <memory>

#include "common/ff/print.hpp"
#include "labs/blending/blending.hpp"

namespace blending {

namespace gl = lab::ff::gl;

// The table as an exported program draws it: build()'s two loops over the factors, in C.
static const char* const kFactorTable = R"(/* 6.1: a w x h rectangle with its lower left corner at (x, y) */
void cell (float x, float y, float w, float h)
{
    glBegin (GL_QUADS);
    glVertex2f (x, y);
    glVertex2f (x + w, y);
    glVertex2f (x + w, y + h);
    glVertex2f (x, y + h);
    glEnd ( );
}

/* Formula 6.1 for every pair of factors: row i blends with the source factor factor[i], column j with
 * the destination factor factor[j]. Each cell is D (already in the framebuffer) around, and S drawn
 * over its inside with glBlendFunc (factor[i], factor[j]). GL_SRC_ALPHA_SATURATE is a source factor
 * only (OpenGL 2.1, table 4.2): its column is grey. */
void factorTable (GLenum equation)
{
    static const GLenum factor[15] = {
        GL_ZERO, GL_ONE, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA,
        GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_CONSTANT_COLOR,
        GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE};
    for (int i = 0; i < 15; i++)
        for (int j = 0; j < 15; j++) {
            float x = 190 + 53 * j, y = 590 - 36 * (i + 1);  /* the cell's lower left corner */
            glDisable (GL_BLEND);
            if (j == 14) {  /* not a destination factor */
                glColor4f (0.85, 0.85, 0.85, 1.0);
                cell (x, y, 52, 35);
                continue;
            }
            glColor4fv (D);
            cell (x, y, 52, 35);
            glColor4fv (S);
            glBlendFunc (factor[i], factor[j]);
            glBlendEquation (equation);
            glBlendColor (constant[0], constant[1], constant[2], constant[3]);
            glEnable (GL_BLEND);
            cell (x + 6, y + 6, 40, 23);
        }
}
)";

class Factors : public KitScene {
public:
  Factors() : KitScene(Still) {}
  void declare(lab::ParamList& l) override {
    l.color("source", src_, "S: the colour drawn (glColor4f)");
    l.color("destination", dst_, "D: the colour already in the framebuffer");
    l.color("constant", constant_, "glBlendColor: the CONSTANT factors' colour");
    l.choice("equation", equation_, equationChoices(), LAB_TEXT("glBlendEquation"));
  }
  std::vector<lab::SceneKey> keys() const override { return {{'E', "equation", LAB_TEXT("next equation")}}; }

  static constexpr float kX = 190, kTop = 590, kW = 53, kH = 36;
  lab::blend::Func func(unsigned s, unsigned d) const {
    lab::blend::Func f;
    f.srcRGB = f.srcAlpha = s;
    f.dstRGB = f.dstAlpha = d;
    f.equation = unsigned(equation_);
    f.constant = color(constant_);
    return f;
  }
  std::vector<Probe> probes(const lab::Frame&) const override {
    std::vector<Probe> out;
    const lab::blend::Pixel D = lab::blend::toPixel(color(dst_));
    for (size_t i = 0; i < factors().size(); ++i)
      for (size_t j = 0; j + 1 < factors().size(); ++j) {
        const glm::vec4 c = lab::blend::toColor(lab::blend::blendPixel(func(factors()[i], factors()[j]), color(src_), D));
        out.push_back({0, {kX + kW * (float(j) + 0.5f), kTop - kH * (float(i) + 0.5f), 0, 1}, {c.r, c.g, c.b, 1}, "a table cell"});
      }
    return out;
  }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    b.frame().governs = lab::ff::governs::BlendEquation;  // its parameters' calls, written even at GL's defaults
    flat(b, designWidth(), designHeight());
    const auto& fs = factors();
    const size_t table = b.mark();
    b.comment(lab::tr("the table: D in each cell, then S blended over it, with the source factor of its row and the destination "
                      "factor of its column"));
    for (size_t i = 0; i < fs.size(); ++i) {
      const float y = kTop - kH * float(i + 1);
      label(f, 12, y + 13, name("blend", fs[i]));
      for (size_t j = 0; j < fs.size(); ++j) {
        const float x = kX + kW * float(j);
        if (j + 1 == fs.size()) {  // GL_SRC_ALPHA_SATURATE as a destination factor: not allowed
          b.state.blend = false;
          rect(b, x, y, kW - 1, kH - 1, {0.85f, 0.85f, 0.85f, 1});
          continue;
        }
        b.state.blend = false;
        rect(b, x, y, kW - 1, kH - 1, color(dst_));
        b.state.blend = true;
        b.state.blendSrcRGB = b.state.blendSrcAlpha = fs[i];
        b.state.blendDstRGB = b.state.blendDstAlpha = fs[j];
        b.state.blendEquation = unsigned(equation_);
        b.state.blendColor = color(constant_);
        rect(b, x + 6, y + 6, kW - 13, kH - 13, color(src_));
      }
    }
    auto c4 = [](const lab::Color& c) {
      return "{" + ff::cNumber(c[0]) + ", " + ff::cNumber(c[1]) + ", " + ff::cNumber(c[2]) + ", " + ff::cNumber(c[3]) + "}";
    };
    b.drawnBy(table, std::make_shared<const ff::Procedure>(ff::Procedure{
        "factorTable",
        "/* The colours of formula 6.1: S is drawn over D; constant is glBlendColor's (the CONSTANT factors) */\n"
        "GLfloat S[] = " + c4(src_) + ", D[] = " + c4(dst_) + ", constant[] = " + c4(constant_) + ";\n\n" + kFactorTable,
        "factorTable (" + ff::enumName("equation", unsigned(equation_)) + ")", {}}));
    b.state.blend = false;
    // Column numbers, the colours, the formula.
    for (size_t j = 0; j < fs.size(); ++j) label(f, kX + kW * float(j) + 18, kTop + 6, std::to_string(j + 1));
    label(f, kX + kW * 14 + 4, kTop - kH * 8, lab::tr("source"));
    label(f, kX + kW * 14 + 8, kTop - kH * 8 - 14, lab::tr("only"));
    label(f, 12, kTop + 6, lab::tr("Fs (rows) \\ Fd (columns):"));
    using lab::proj::num;
    auto c4t = [](const lab::Color& c) {
      return "(" + num(c[0], 2) + ", " + num(c[1], 2) + ", " + num(c[2], 2) + ", " + num(c[3], 2) + ")";
    };
    label(f, 12, 680, lab::fill(lab::tr("6.1: {}, Fs S {} Fd D, clamped to [0, 1]"),
                                {name("equation", unsigned(equation_)), equation_ == int(gl::FuncSubtract)          ? "-"
                                                                         : equation_ == int(gl::FuncReverseSubtract) ? lab::tr("(reversed) -")
                                                                                                                     : "+"}));
    label(f, 12, 662, lab::fill(lab::tr("S = {}   D = {}   constant = {}"), {c4t(src_), c4t(dst_), c4t(constant_)}));
    if (equation_ == int(gl::Min) || equation_ == int(gl::Max))
      label(f, 12, 644, lab::tr("MIN and MAX ignore the factors: every cell is the same"), {0.8f, 0, 0, 1});
    b.comment(lab::tr("the source colour S, unblended"));
    rect(b, 700, 635, 40, 22, color(src_));
    b.comment(lab::tr("the destination colour D, unblended"));
    rect(b, 750, 635, 40, 22, color(dst_));
    label(f, 700, 622, "S");
    label(f, 750, 622, "D");
    label(f, 12, 30, lab::tr("columns 1-15 in the rows' order; each cell: D around, the blended S inside"));
  }

private:
  lab::Color src_{0.9f, 0.3f, 0.1f, 0.6f}, dst_{0.2f, 0.5f, 0.9f, 0.7f}, constant_{0.3f, 0.8f, 0.4f, 0.5f};
  int equation_ = int(gl::FuncAdd);
};

LAB_SCENE(Factors, "factors", "6.1", "Formula 6.1: all 15 source factors against all destination factors, for one S and one D", 1000, 700);

}  // namespace blending
