// separate_specular — course 5.2: GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR against
// GL_SEPARATE_SPECULAR_COLOR on a textured, lit sphere.
//
// Concept: with a texture (7.3, GL_MODULATE) the texel multiplies the lit colour. GL's default,
// GL_SINGLE_COLOR, multiplies all of formula 5.1 by it, the specular term too: on the sphere's
// dark squares the white highlight is darkened to the texel's own colour and nearly vanishes.
// GL_SEPARATE_SPECULAR_COLOR keeps the specular term apart (the secondary colour) and adds it
// after texturing: (emission + ambient + diffuse) x texel + specular, a white highlight on every
// square. The same sphere, light and texture in both halves; only the light model differs.
// Controls: S the right half's colour control, the panel's angle.
#include "common/ff/emitter.hpp"
#include "common/ff/procedures.hpp"
#include "labs/lighting/lighting.hpp"

namespace lighting {

namespace gl = lab::ff::gl;

class SeparateSpecular : public LitScene {
public:
  void declare(lab::ParamList& l) override {
    l.choice("right", right_, {{"GL_SEPARATE_SPECULAR_COLOR", int(gl::SeparateSpecularColor)}, {"GL_SINGLE_COLOR", int(gl::SingleColor)}},
             LAB_TEXT("GL_LIGHT_MODEL_COLOR_CONTROL of the right half (the left half keeps GL's default, GL_SINGLE_COLOR)"));
    l.add("angle", angle_, -180, 180, "the sphere turned about the vertical axis (degrees)");
    declareCommon(l, {"model.separate_specular"});
  }
  std::vector<lab::SceneKey> keys() const override { return {{'S', "right", LAB_TEXT("the right half's colour control")}}; }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    s.camera.eye = {0, 0, 6.5f};
    s.camera.fovy = 40;
    s.background = {0.16f, 0.16f, 0.18f};
    s.lights[0].enabled = true;
    s.lights[0].position = {-0.5f, 0.6f, 1, 0};
    // A checkerboard, 8 squares around and 8 from pole to pole, dark blue and light sand, each
    // texel drawn as it is (GL_NEAREST) so that the squares keep sharp edges.
    lab::ff::Texture t;
    lab::ff::setChecker(t, 128, 64, 8, {30, 40, 110, 255}, {220, 200, 150, 255});
    t.magFilter = t.minFilter = lab::tex::Nearest;
    t.name = "squares";
    s.textures.push_back(t);
    Object o = sphereAt({0, 0, 0}, 1.5f, material({1, 1, 1}, {1, 1, 1}, 40));
    o.front.ambient = o.back.ambient = {0.3f, 0.3f, 0.3f, 1};
    o.texture = 0;
    // gluSphere's poles along z: turned to stand upright, then by `angle` about y.
    o.model = glm::rotate(glm::rotate(glm::mat4(1), glm::radians(angle_), glm::vec3(0, 1, 0)), glm::radians(-90.0f), glm::vec3(1, 0, 0));
    o.comment = LAB_TEXT("the sphere of radius 1.5 with the checkerboard, white diffuse and specular, shininess 40");
    s.objects.push_back(o);
    LightModel single = s.model, right = s.model;
    single.separateSpecular = false;
    right.separateSpecular = right_ == int(gl::SeparateSpecularColor);
    s.sideBySide = {single, right};
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    const bool sep = right_ == int(gl::SeparateSpecularColor);
    label(f, 20, 570, lab::tr("GL_SINGLE_COLOR (GL's default)"), kWhite);
    label(f, 20, 552, lab::tr("(emission + ambient + diffuse + specular) x texel"), kWhite);
    label(f, 20, 534, lab::tr("the highlight takes the square's colour"), kWhite);
    label(f, 520, 570, sep ? "GL_SEPARATE_SPECULAR_COLOR" : lab::tr("GL_SINGLE_COLOR (the right half too)"), kWhite);
    label(f, 520, 552, sep ? lab::tr("(emission + ambient + diffuse) x texel + specular") : lab::tr("(emission + ambient + diffuse + specular) x texel"), kWhite);
    label(f, 520, 534, sep ? lab::tr("the highlight stays white on every square") : lab::tr("the same picture as the left"), kWhite);
    label(f, 20, 14, lab::tr("glLightModeli (GL_LIGHT_MODEL_COLOR_CONTROL, ...): 5.2; the texture modulates the lit colour (GL_MODULATE, 7.3)"), kWhite);
  }

private:
  int right_ = int(gl::SeparateSpecularColor);
  // 65: the highlight falls on a dark square, where the two modes part most (at 20 it fell on a
  // light one, and the scene's point barely showed; issue 50).
  float angle_ = 65;
};

LAB_SCENE(SeparateSpecular, "separate_specular", "5.2", "GL_SEPARATE_SPECULAR_COLOR against GL_SINGLE_COLOR on a textured, lit sphere", 1000, 600);

}  // namespace lighting
