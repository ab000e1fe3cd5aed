// transparency — course 6.1 in practice: translucent objects over opaque ones.
//
// Concept: blending reads the colour already stored, so order matters. The recipe: draw the
// opaque objects first with the depth test, then the translucent ones back to front with
// glDepthMask (GL_FALSE), so that they are tested against the opaque depths but do not hide one
// another. Left: as the recipe says (by default); the blue square is tilted and pierces the red
// one, so no order of the two is right everywhere, and only the depth mask off keeps both
// visible. Right: front to back with the depth mask on: where the blue square is behind the red
// one it is rejected instead of showing through.
// Controls: `mask` (the left side's glDepthMask for translucent objects: on is the mistake),
// `front_to_back` (the left side's order).
#include "labs/blending/blending.hpp"

namespace blending {

namespace gl = lab::ff::gl;

class Transparency : public KitScene {
public:
  Transparency() : KitScene(Still) {}
  void declare(lab::ParamList& l) override {
    l.add("mask", mask_, "the left side's glDepthMask while drawing the translucent squares (true: the mistake)");
    l.add("front_to_back", frontToBack_, "the left side draws the near square first (the mistake)");
    l.add("alpha", alpha_, 0, 1, "the squares' alpha");
  }

  static constexpr glm::vec3 kBlue{0.2f, 0.4f, 1}, kRed{1, 0.2f, 0.2f};
  // The squares interpenetrate: the blue one is tilted, its right edge coming out in front of
  // the red one. At the probed point blue is in front. What is stored there, over white:
  glm::vec4 predicted(bool mask, bool frontToBack) const {
    lab::blend::Func f{gl::SrcAlpha, gl::OneMinusSrcAlpha, gl::SrcAlpha, gl::OneMinusSrcAlpha, gl::FuncAdd, {}};
    const lab::blend::Pixel white(255, 255, 255, 255);
    const glm::vec4 blue(kBlue, alpha_), red(kRed, alpha_);
    lab::blend::Pixel p;
    if (frontToBack) p = lab::blend::blendPixel(f, blue, lab::blend::blendPixel(f, red, white));  // blue nearer: passes
    else if (mask) p = lab::blend::blendPixel(f, blue, white);  // red is behind blue's stored depth: rejected
    else p = lab::blend::blendPixel(f, red, lab::blend::blendPixel(f, blue, white));
    return lab::blend::toColor(p);
  }
  static constexpr double kProbe[3] = {0.3, 0.5, 1};  // on the red square; blue is in front of it there
  std::vector<Probe> probes(const lab::Frame&) const override {
    const glm::vec4 l = predicted(mask_, frontToBack_), r = predicted(true, true);
    const glm::dvec4 at(kProbe[0], kProbe[1], kProbe[2], 1);
    return {{0, at, {l.r, l.g, l.b, 1}, "where blue pierces red, left"}, {1, at, {r.r, r.g, r.b, 1}, "where blue pierces red, right"}};
  }

protected:
  void side(Builder& b, const lab::Frame& f, int which, bool mask, bool frontToBack) const {
    newView(b, f, 500.0f * float(which), 0, 500, 560);
    b.view().projection = {ff::perspective(40, 500.0 / 560.0, 1, 30)};
    b.view().view = {ff::lookAt({0, 0, 8}, {0, 0, 0}, {0, 1, 0})};
    b.state = ff::State();
    b.state.depthTest = true;
    b.comment(lab::tr("opaque first: a cube behind the squares, to one side"));
    b.transform = {ff::translate(0.6, -2, -3), ff::rotate(30, 0, 1, 0), ff::scale(1.6, 1.6, 1.6)};
    cube(b, false);
    b.transform.clear();
    b.comment(frontToBack ? (mask ? lab::tr("the translucent squares, front to back, depth mask on")
                                   : lab::tr("the translucent squares, front to back, glDepthMask (GL_FALSE)"))
                          : (mask ? lab::tr("the translucent squares, back to front, depth mask on")
                                  : lab::tr("the translucent squares, back to front, glDepthMask (GL_FALSE)")));
    b.state.blend = true;
    b.state.blendSrcRGB = b.state.blendSrcAlpha = gl::SrcAlpha;
    b.state.blendDstRGB = b.state.blendDstAlpha = gl::OneMinusSrcAlpha;
    b.state.depthMask = mask;
    auto square = [&](bool near) {
      b.begin(gl::Quads);
      if (near) {  // red, in the plane z = 1
        b.color(kRed.r, kRed.g, kRed.b, alpha_);
        b.vertex3f(-0.5f, -0.5f, 1); b.vertex3f(1.5f, -0.5f, 1); b.vertex3f(1.5f, 1.5f, 1); b.vertex3f(-0.5f, 1.5f, 1);
      } else {     // blue, tilted: z = 3 x + 0.5, from z = -4 at its left edge to z = 2 at its right
        b.color(kBlue.r, kBlue.g, kBlue.b, alpha_);
        b.vertex3f(-1.5f, -1, -4); b.vertex3f(0.5f, -1, 2); b.vertex3f(0.5f, 1, 2); b.vertex3f(-1.5f, 1, -4);
      }
      b.end();
    };
    square(frontToBack);
    square(!frontToBack);
    b.state = ff::State();
  }
  void build(Builder& b, lab::Frame& f) const override {
    side(b, f, 0, mask_, frontToBack_);
    side(b, f, 1, true, true);
    label(f, 12, 540, lab::fill(lab::tr("left: opaque first, then {}{}"),
                              {frontToBack_ ? lab::tr("front to back") : lab::tr("back to front"),
                               mask_ ? lab::tr(", depth mask ON") : ", glDepthMask (GL_FALSE)"}));
    label(f, 12, 522, "glBlendFunc (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)");
    label(f, 512, 540, lab::tr("right: front to back, depth mask on: where the"));
    label(f, 512, 522, lab::tr("blue square is behind the red one it is rejected"));
    const glm::vec4 l = predicted(mask_, frontToBack_), r = predicted(true, true);
    using lab::proj::num;
    label(f, 12, 38, lab::fill(lab::tr("where blue pierces red, at (0.3, 0.5, 1): ({}, {}, {})"), {num(l.r, 3), num(l.g, 3), num(l.b, 3)}));
    label(f, 12, 20, mask_ && !frontToBack_ ? lab::tr("the depth mask on: red is rejected there") : lab::tr("both squares blend there"));
    label(f, 512, 38, lab::fill(lab::tr("there: ({}, {}, {})"), {num(r.r, 3), num(r.g, 3), num(r.b, 3)}));
  }

private:
  bool mask_ = false, frontToBack_ = false;
  float alpha_ = 0.5f;
};

LAB_SCENE(Transparency, "transparency", "6.1", "Translucent over opaque: back to front with the depth mask off, against front to back with it on", 1000, 560);

}  // namespace blending
