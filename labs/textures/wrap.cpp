// wrap — course 7.3.2: what lies outside [0, 1]: GL_TEXTURE_WRAP_S and _T.
//
// Concept: each quad maps s, t from -0.5 to 1.5 over a 4 x 4 texel texture. GL_REPEAT uses the
// fractional part; GL_MIRRORED_REPEAT mirrors every other copy; GL_CLAMP_TO_EDGE stretches the
// edge texels; GL_CLAMP_TO_BORDER shows the border colour (magenta) beyond the texture; the
// course's GL_CLAMP clamps (s, t) to [0, 1], so beyond it linear filtering blends the edge texel
// half with the border. The core profile has no GL_CLAMP: shaders/common/ff.frag clamps the
// coordinate itself and samples with GL_CLAMP_TO_BORDER (linear) or _TO_EDGE (nearest).
// Controls: F nearest / linear.
#include "labs/textures/textures.hpp"
#include "common/ff/procedures.hpp"

namespace textures {

class Wrap : public TexScene {
public:
  void declare(lab::ParamList& l) override {
    l.choice("filter", filter_, {{"GL_NEAREST", lab::tex::Nearest}, {"GL_LINEAR", lab::tex::Linear}}, LAB_TEXT("mag and min filter"));
  }
  std::vector<lab::SceneKey> keys() const override { return {{'F', "filter", LAB_TEXT("nearest / linear")}}; }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    const int modes[5] = {lab::tex::Repeat, lab::tex::MirroredRepeat, lab::tex::ClampToEdge, lab::tex::ClampToBorder, lab::tex::Clamp};
    for (int i = 0; i < 5; ++i) {
      Texture t;
      lab::ff::setNumberedGrid(t, 4, 4);
      t.wrapS = t.wrapT = modes[i];
      t.magFilter = t.minFilter = filter_;
      t.border = {1, 0, 1, 1};
      s.textures.push_back(t);
      const float x = 20.0f + 156.0f * float(i);
      s.quads.push_back(rect(x, 200, x + 140, 340, -0.5f, -0.5f, 1.5f, 1.5f, i));
    }
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 20, 560, lab::tr("s, t from -0.5 to 1.5 over 4 x 4 texels; border colour magenta"), kWhite);
    const char* names[5] = {"GL_REPEAT", "GL_MIRRORED_", "GL_CLAMP_TO_", "GL_CLAMP_TO_", "GL_CLAMP"};
    const char* names2[5] = {"", "REPEAT", "EDGE", "BORDER", lab::tr("(core: see below)")};
    for (int i = 0; i < 5; ++i) {
      label(f, 20.0f + 156.0f * float(i), 370, names[i], kWhite);
      label(f, 20.0f + 156.0f * float(i), 354, names2[i], kWhite);
    }
    label(f, 20, 150, lab::tr("GL_CLAMP left the core profile: the shader clamps (s, t) to [0, 1] and samples"), kWhite);
    label(f, 20, 132, lab::tr("with GL_CLAMP_TO_BORDER (linear: half border at the edge) or _TO_EDGE (nearest)."), kWhite);
  }

private:
  int filter_ = lab::tex::Linear;
};

LAB_SCENE(Wrap, "wrap", "7.3.2", "Wrap rules: repeat, mirrored repeat, clamp to edge, clamp to border, and GL_CLAMP", 800, 600);

}  // namespace textures
