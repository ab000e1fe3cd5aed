// modes — course 6.3, formula 6.2: C = f Ci + (1 - f) Cf with GL_LINEAR, GL_EXP and GL_EXP2.
//
// Concept: fog blends each fragment's colour Ci towards the fog colour Cf by a factor f of its
// eye distance z: GL_LINEAR f = (end - z) / (end - start), GL_EXP f = e^(-density z), GL_EXP2
// f = e^(-(density z)^2), clamped to [0, 1] (f = 1: no fog). The same row of equal cubes
// receding from the eye (their front faces 7 to 20 units away), three times, with the same density, start, end and colour; under each
// row the curve f(z) with the current numbers and the cubes' distances marked (blue dots), so the
// number and the picture are side by side.
// Controls: the panel's density, start, end and colour.
#include <cstdio>

#include "labs/fog/fog.hpp"

namespace fogscenes {

namespace gl = lab::ff::gl;

class Modes : public KitScene {
public:
  Modes() : KitScene(Still) {}
  void declare(lab::ParamList& l) override {
    l.add("density", density_, 0, 2, "GL_FOG_DENSITY (GL_EXP, GL_EXP2)");
    l.add("start", start_, -10, 40, "GL_FOG_START (GL_LINEAR)");
    l.add("end", end_, -10, 40, "GL_FOG_END (GL_LINEAR)");
    l.color("color", color_, "GL_FOG_COLOR");
  }
  ff::Fog fog(unsigned mode) const {
    ff::Fog f;
    f.mode = mode;
    f.density = density_;
    f.start = start_;
    f.end = end_;
    f.color = {color_[0], color_[1], color_[2], color_[3]};
    return f;
  }
  static constexpr unsigned kModes[3] = {gl::Linear, gl::Exp, gl::Exp2};
  std::vector<Probe> probes(const lab::Frame&) const override {
    std::vector<Probe> out;
    for (size_t k = 0; k < 3; ++k)
      for (const glm::dvec2& cube : cubes()) {
        const glm::vec4 c = fogged(fog(kModes[k]), eyeDistance(faceCentre(cube)), faceColour());
        out.push_back({2 * k, glm::dvec4(faceCentre(cube), 1), {c.r, c.g, c.b, 1}, "a fogged front face"});
      }
    return out;
  }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    b.frame().governs = lab::ff::governs::Fog;  // its parameters' calls, written even at GL's defaults
    b.frame().clearColor = {color_[0], color_[1], color_[2], 1};  // the background is the fog colour
    for (size_t k = 0; k < 3; ++k) {
      const float x = 1000.0f / 3 * float(k);
      newView(b, f, x, 200, 1000.0f / 3, 360);
      camera(b.view(), (1000.0 / 3) / 360.0);
      b.comment(lab::fill(lab::tr("the row of cubes, fogged with {}"), {modeName(kModes[k])}));
      row(b, fog(kModes[k]));
      newView(b, f, x + 20, 40, 1000.0f / 3 - 40, 130);
      b.view().clear = true;
      b.view().clearColor = {1, 1, 1, 1};
      plot(b, fog(kModes[k]), 20);
      label(f, x + 12, 580, modeName(kModes[k]) + ": " + lab::fog::formula(kModes[k]));
      label(f, x + 12, 20, lab::tr("f(z), z = 0 .. 20 (blue: the cubes)"));
      // The f axis's ends, left of the plot's frame (f = 1 at the top, 0 at the bottom).
      label(f, x + 23, 153, "1", {0.3f, 0.3f, 0.3f, 1});
      label(f, x + 23, 45, "0", {0.3f, 0.3f, 0.3f, 1});
    }
    using lab::proj::num;
    label(f, 12, 186, lab::fill(lab::tr("6.3, formula 6.2: C = f Ci + (1 - f) Cf; density {}, start {}, end {}, colour ({}, {}, {})"),
                                {num(density_, 3), num(start_), num(end_), num(color_[0], 2), num(color_[1], 2), num(color_[2], 2)}));
  }

private:
  float density_ = 0.12f, start_ = 2, end_ = 20;
  lab::Color color_{0.75f, 0.75f, 0.8f, 1};
};

LAB_SCENE(Modes, "modes", "6.3", "Formula 6.2: GL_LINEAR, GL_EXP and GL_EXP2 side by side on receding cubes, with f(z) plotted", 1000, 600);

}  // namespace fogscenes
