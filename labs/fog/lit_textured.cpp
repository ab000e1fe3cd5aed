// lit_textured — course 6.3: fog after lighting and texturing, and the defaults (exercise 6.4.2).
//
// Concept: fog is the last step of a fragment's colour: after the texture is applied and after
// the lit colour (formula 5.1 at the vertices) is interpolated, formula 6.2 blends the result
// towards the fog colour. Left: a textured ground (a checkerboard, GL_MODULATE) and a row of lit
// spheres receding into the fog, `mode` chosen in the panel (GL_EXP2 by default). Right: the
// defaults, glEnable (GL_FOG) and nothing else: GL_EXP, density 1, start 0, end 1, colour
// (0, 0, 0, 0); the nearest cube's front face is at z = 3, where f = e^-3 = 0.0498 (exercise
// 6.4.2): it is almost black, and everything farther is.
// Controls: `mode`, `density`.
#include <cstdio>

#include "common/math/texture.hpp"
#include "labs/fog/fog.hpp"
#include "common/ff/procedures.hpp"

namespace fogscenes {

namespace gl = lab::ff::gl;

class LitTextured : public KitScene {
public:
  LitTextured() : KitScene(Still) {}
  void declare(lab::ParamList& l) override {
    l.choice("mode", mode_, modeChoices(), LAB_TEXT("GL_FOG_MODE on the left"));
    l.add("density", density_, 0, 2, "GL_FOG_DENSITY on the left").shown = [this] { return mode_ != int(gl::Linear); };
  }
  std::vector<Probe> probes(const lab::Frame&) const override {
    // The defaults' nearest front face, at eye distance 3: the face colour times e^-3.
    const glm::vec4 c = fogged(ff::Fog{}, 3, faceColour());
    return {{1, {0.5, 0.5, 3, 1}, {c.r, c.g, c.b, 1}, "the defaults at z = 3 (6.4.2)"}};
  }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    b.frame().governs = lab::ff::governs::Fog;  // its parameters' calls, written even at GL's defaults
    const glm::vec4 grey(0.7f, 0.72f, 0.78f, 1);
    b.frame().clearColor = grey;
    ff::Texture t;
    lab::ff::setChecker(t, 64, 64, 8, {230, 230, 230, 255}, {60, 110, 60, 255});
    t.name = "checker";
    b.frame().textures.push_back(t);
    ff::Fog fog;
    fog.mode = unsigned(mode_);
    fog.density = density_;
    fog.start = 2;
    fog.end = 25;
    fog.color = grey;

    // ---- Left: texture, then lighting, then fog.
    newView(b, f, 0, 0, 600, 600);
    b.view().projection = {ff::perspective(40, 1, 0.5, 60)};
    b.view().view = {ff::lookAt({0, 2.5, 8}, {0, 0.5, -6}, {0, 1, 0})};
    b.state.depthTest = true;
    b.state.fog = true;
    b.state.fogParams = fog;
    b.comment(lab::tr("the ground: a checkerboard texture, GL_MODULATE, then fog"));
    b.state.texture = 0;
    b.color(1, 1, 1);
    b.begin(gl::Quads);
    b.texCoord2(0, 0); b.vertex3f(-6, -0.01f, 5);
    b.texCoord2(6, 0); b.vertex3f(6, -0.01f, 5);
    b.texCoord2(6, 24); b.vertex3f(6, -0.01f, -40);
    b.texCoord2(0, 24); b.vertex3f(-6, -0.01f, -40);
    b.end();
    b.state.texture = -1;
    b.comment(lab::tr("lit spheres (light 0, its defaults), then fog"));
    b.state.lighting = true;
    b.view().lights[0].enabled = true;
    b.state.front.diffuse = {0.9f, 0.5f, 0.2f, 1};
    b.state.front.specular = {0.6f, 0.6f, 0.6f, 1};
    b.state.front.shininess = 30;
    for (int k = 0; k < 6; ++k) {
      b.transform = {ff::translate(k % 2 ? 1.5 : -1.5, 0.8, 2 - 4.0 * k)};
      ff::Quadric q;
      q.radius = 0.8f;
      q.slices = 24;
      q.stacks = 16;
      b.quadric(q);
    }
    b.transform.clear();
    b.state = ff::State();

    // ---- Right: the defaults.
    newView(b, f, 600, 0, 400, 600);
    b.view().clear = true;
    b.view().clearColor = {1, 1, 1, 1};
    // Straight down -z from (0, 1, 6): the cube's front face (z = 3) is 3 units away.
    b.view().projection = {ff::perspective(40, 0.6667, 0.5, 60)};
    b.view().view = {ff::lookAt({0, 1, 6}, {0, 1, 0}, {0, 1, 0})};
    b.comment(lab::tr("glEnable (GL_FOG) and nothing else: GL_EXP, density 1, colour (0, 0, 0, 0)"));
    b.state.depthTest = true;
    b.state.fog = true;
    for (double x : {0.0, -1.6}) {
      b.transform = {ff::translate(x, 0, x == 0 ? 2 : 0)};
      cube(b, false);
    }
    b.transform.clear();
    b.state = ff::State();

    using lab::proj::num;
    label(f, 12, 580, lab::fill(lab::tr("{}, density {}, start 2, end 25: after the texture and the lighting"),
                                {modeName(unsigned(mode_)), num(density_, 3)}));
    label(f, 612, 580, lab::tr("the defaults: GL_EXP, density 1,"));
    label(f, 612, 562, lab::tr("start 0, end 1, colour (0, 0, 0, 0)"));
    const std::string f3 = num(lab::fog::factor(gl::Exp, 3, 1, 0, 1), 4);  // e^-3, computed once for both labels
    label(f, 612, 536, lab::fill(lab::tr("6.4.2: f(3) = e^-3 = {} at the nearest face"), {f3}));
    label(f, 612, 518, lab::tr("(f = 1 means no fog; f -> 0 is all fog)"));
    // On the face those numbers are about: the nearest cube's front face, 3 units from the eye.
    label(f, 812, 282, lab::tr("this face: z = 3,"), {1, 1, 1, 1});
    label(f, 812, 264, lab::fill(lab::tr("its colour x {}"), {f3}), {1, 1, 1, 1});
  }

private:
  int mode_ = int(gl::Exp2);
  float density_ = 0.07f;
};

LAB_SCENE(LitTextured, "lit_textured", "6.3", "Fog after texturing and lighting; the defaults, where f(3) = e^-3 (exercise 6.4.2)", 1000, 600);

}  // namespace fogscenes
