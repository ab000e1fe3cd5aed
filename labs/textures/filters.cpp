// filters — course 7.3.2: GL_TEXTURE_MAG_FILTER and GL_TEXTURE_MIN_FILTER.
//
// Concept: magnified (top), an 8 x 8 texture on a large quad: GL_NEAREST takes the texel nearest
// the pixel centre (blocks), GL_LINEAR averages the 2 x 2 nearest texels (a blend). Minified
// (bottom), a 128 x 128 checkerboard of 2-texel squares squeezed onto small quads: GL_NEAREST
// and GL_LINEAR alias into patterns; with mipmaps (levels halved by 2 x 2 averages, uploaded
// as glTexImage2D levels 1..7) GL_LINEAR_MIPMAP_LINEAR shows the average grey, as it should.
// Controls: none of its own.
#include "labs/textures/textures.hpp"
#include "common/ff/procedures.hpp"

namespace textures {

class Filters : public TexScene {
public:
  Setup setup(const lab::Frame&) const override {
    Setup s;
    Texture magN, magL;
    lab::ff::setNumberedGrid(magN, 8, 8);
    lab::ff::setNumberedGrid(magL, 8, 8);
    magN.magFilter = magN.minFilter = lab::tex::Nearest;
    magL.magFilter = magL.minFilter = lab::tex::Linear;
    s.textures = {magN, magL};
    s.quads.push_back(rect(60, 300, 300, 540, 0, 0, 1, 1, 0));
    s.quads.push_back(rect(340, 300, 580, 540, 0, 0, 1, 1, 1));
    const int mins[4] = {lab::tex::Nearest, lab::tex::Linear, lab::tex::NearestMipmapNearest, lab::tex::LinearMipmapLinear};
    for (int i = 0; i < 4; ++i) {
      Texture t;
      lab::ff::setChecker(t, 128, 128, 64, {250, 250, 250, 255}, {20, 20, 20, 255});
      t.magFilter = lab::tex::Linear;
      t.minFilter = mins[i];
      t.mipmaps = i >= 2;
      s.textures.push_back(t);
      const float x = 60.0f + 180.0f * float(i);
      s.quads.push_back(rect(x, 60, x + 100, 160, 0, 0, 3, 3, 2 + i));  // 384 texels over 100 pixels
    }
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 60, 575, lab::tr("magnification: 8 x 8 texels on 240 x 240 pixels"), kWhite);
    label(f, 60, 280, "GL_NEAREST", kWhite);
    label(f, 340, 280, "GL_LINEAR", kWhite);
    label(f, 60, 225, lab::tr("minification: 3 x 128 texels (2-texel squares) on 100 pixels"), kWhite);
    const char* names[4] = {"GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_", "GL_LINEAR_MIPMAP_"};
    const char* names2[4] = {"", "", "NEAREST", "LINEAR"};
    for (int i = 0; i < 4; ++i) {
      label(f, 60.0f + 180.0f * float(i), 190, names[i], kWhite);
      label(f, 60.0f + 180.0f * float(i), 174, names2[i], kWhite);
    }
  }
};

LAB_SCENE(Filters, "filters", "7.3.2", "Magnification and minification filters, and mipmaps", 800, 600);

}  // namespace textures
