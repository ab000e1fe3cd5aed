// exercise — course 6.4.1: a green square, then a red one, both alpha 0.5, over the notes'
// background (0, 0, 0, 1), with glBlendFunc (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA).
//
// Concept: formula 6.1 twice. Green over black: 0.5 (0, 1, 0) + 0.5 (0, 0, 0) = (0, 0.5, 0); red
// over that: 0.5 (1, 0, 0) + 0.5 (0, 0.5, 0) = (0.5, 0.25, 0) where the squares overlap. The
// framebuffer keeps 8 bits: 0.5 is stored as 128 / 255, so the overlap reads (128, 64, 0).
// Controls: `swap` exchanges the two factors (GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA: a mistake
// that alpha 0.5 hides, so the alphas are a parameter too).
#include "labs/blending/blending.hpp"

namespace blending {

namespace gl = lab::ff::gl;

class Exercise : public KitScene {
public:
  Exercise() : KitScene(Still) {}
  void declare(lab::ParamList& l) override {
    l.add("swap", swap_, "glBlendFunc (GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA): the factors swapped");
    l.add("alpha", alpha_, 0, 1, "both squares' alpha (the exercise: 0.5)");
  }
  lab::blend::Func func() const {
    const unsigned s = swap_ ? gl::OneMinusSrcAlpha : gl::SrcAlpha, d = swap_ ? gl::SrcAlpha : gl::OneMinusSrcAlpha;
    return {s, d, s, d, gl::FuncAdd, {}};
  }
  lab::blend::Pixel overlap() const {
    const lab::blend::Pixel black(0, 0, 0, 255);
    return lab::blend::blendPixel(func(), {1, 0, 0, alpha_}, lab::blend::blendPixel(func(), {0, 1, 0, alpha_}, black));
  }
  std::vector<Probe> probes(const lab::Frame&) const override {
    const glm::vec4 c = lab::blend::toColor(overlap());
    const glm::vec4 g = lab::blend::toColor(lab::blend::blendPixel(func(), {0, 1, 0, alpha_}, {0, 0, 0, 255}));
    return {{0, {320, 240, 0, 1}, {c.r, c.g, c.b, 1}, "the overlap"}, {0, {180, 120, 0, 1}, {g.r, g.g, g.b, 1}, "green alone"}};
  }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    b.frame().clearColor = {0, 0, 0, 1};  // the notes' background
    flat(b, designWidth(), designHeight());
    b.state.blend = true;
    const lab::blend::Func fn = func();
    b.state.blendSrcRGB = b.state.blendSrcAlpha = fn.srcRGB;
    b.state.blendDstRGB = b.state.blendDstAlpha = fn.dstRGB;
    b.comment(lab::tr("the green square first, then the red one"));
    rect(b, 100, 60, 300, 260, {0, 1, 0, alpha_});
    rect(b, 240, 160, 300, 260, {1, 0, 0, alpha_});
    b.state = ff::State();
    const lab::blend::Pixel p = overlap();
    using lab::proj::num;
    label(f, 12, 460, std::string("6.4.1: glBlendFunc (") + (swap_ ? "GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA" : "GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA") + ")",
          {1, 1, 1, 1});
    label(f, 12, 442, lab::tr("green: 0.5 (0, 1, 0) + 0.5 (0, 0, 0) = (0, 0.5, 0)"), {1, 1, 1, 1});
    label(f, 12, 424, lab::tr("red:   0.5 (1, 0, 0) + 0.5 (0, 0.5, 0) = (0.5, 0.25, 0)"), {1, 1, 1, 1});
    label(f, 12, 20, lab::fill(lab::tr("the overlap, as stored: ({}, {}, {}) / 255"), {std::to_string(p.r), std::to_string(p.g), std::to_string(p.b)}),
          {1, 1, 1, 1});
  }

private:
  bool swap_ = false;
  float alpha_ = 0.5f;
};

LAB_SCENE(Exercise, "exercise", "6.4.1", "Exercise 6.4.1: green then red at alpha 0.5 over black; the overlap is (0.5, 0.25, 0)", 640, 480);

}  // namespace blending
