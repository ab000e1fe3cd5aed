// texture1d — course 7.2 and exercise 7.4.1: a 1D texture, with coordinates inside and outside [0, 1].
//
// Concept: glTexImage1D stores a row of texels (here 8, red to magenta); glTexCoord1f(s) before
// each glVertex ties s to the vertex. The top bar takes s from 0 to 1: the row once. The others
// take s from -1 to 2, and the wrap rule decides what lies outside [0, 1]: GL_REPEAT repeats the
// row three times (the fractional part of s), GL_CLAMP_TO_EDGE stretches the end texels, GL_CLAMP
// clamps s to [0, 1] and, with linear filtering, blends the edge with the border colour (black).
// Controls: F nearest / linear.
#include "labs/textures/textures.hpp"

namespace textures {

class Texture1D : public TexScene {
public:
  void declare(lab::ParamList& l) override {
    l.choice("filter", filter_, {{"GL_NEAREST", lab::tex::Nearest}, {"GL_LINEAR", lab::tex::Linear}}, LAB_TEXT("mag and min filter"));
    l.add("texels", texels_, 2, 64, "the 1D texture's width (GL 2.1 wants a power of two: 2..64)");
  }
  std::vector<lab::SceneKey> keys() const override { return {{'F', "filter", LAB_TEXT("nearest / linear")}}; }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    const int wraps[4] = {lab::tex::Repeat, lab::tex::Repeat, lab::tex::ClampToEdge, lab::tex::Clamp};
    for (int i = 0; i < 4; ++i) {
      Texture t;
      t.dim = 1;
      t.image = lab::tex::rainbow1D(texels_);
      t.wrapS = wraps[i];
      t.magFilter = t.minFilter = filter_;
      s.textures.push_back(t);
      const float y = 470.0f - 120.0f * float(i);
      s.quads.push_back(i == 0 ? rect(60, y, 740, y + 60, 0, 0, 1, 0, i) : rect(60, y, 740, y + 60, -1, 0, 2, 0, i));
    }
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 60, 575, lab::fill(lab::tr("glTexImage1D: {} texels; glTexCoord1f(s) at each end of the bar"), {std::to_string(texels_)}), kWhite);
    const char* names[4] = {LAB_TEXT("s from 0 to 1"), LAB_TEXT("s from -1 to 2, GL_REPEAT"), LAB_TEXT("s from -1 to 2, GL_CLAMP_TO_EDGE"),
                            LAB_TEXT("s from -1 to 2, GL_CLAMP (border: black)")};
    for (int i = 0; i < 4; ++i) label(f, 60, 540.0f - 120.0f * float(i), lab::tr(names[i]), kWhite);
    for (int i = 1; i < 4; ++i)
      for (float sv : {-1.0f, 0.0f, 1.0f, 2.0f}) {
        char b[16];
        std::snprintf(b, sizeof b, "s=%g", double(sv));
        label(f, 60 + 680 * (sv + 1) / 3 - 10, 455.0f - 120.0f * float(i), b, {0.8f, 0.8f, 0.8f, 1});
      }
  }

private:
  int filter_ = lab::tex::Nearest, texels_ = 8;
};

LAB_SCENE(Texture1D, "texture1d", "7.2", "A 1D texture with coordinates inside and outside [0, 1] (exercise 7.4.1)", 800, 600);

}  // namespace textures
