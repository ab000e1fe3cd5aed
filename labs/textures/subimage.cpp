// subimage — course 7.3.1: glTexSubImage2D replaces part of the active texture.
//
// Concept: glTexSubImage2D(GL_TEXTURE_2D, 0, xoffset, yoffset, w, h, ...) writes a w x h block
// into the texture at (xoffset, yoffset), with (0, 0) at the bottom-left texel (the course's
// convention; image files list their top row first, texture rows start at the bottom). The
// yellow block of 8 x 4 texels lands at the offset; the texture is 32 x 32 texels.
// Controls: the panel's x / y offset.
#include "labs/textures/textures.hpp"
#include "common/ff/procedures.hpp"

namespace textures {

class SubImageScene : public TexScene {
public:
  void declare(lab::ParamList& l) override {
    l.add("xoffset", x_, 0, 24, "xoffset of the 8 x 4 block (texels)");
    l.add("yoffset", y_, 0, 28, "yoffset of the 8 x 4 block (texels, from the bottom)");
  }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    Texture t;
    lab::ff::setChecker(t, 32, 32, 8, {90, 90, 110, 255}, {160, 160, 180, 255});
    t.magFilter = t.minFilter = lab::tex::Nearest;
    SubImage sub;
    sub.x = x_;
    sub.y = y_;
    sub.texels = Texels::filled(8, 4, {250, 210, 40, 255});
    for (int i = 0; i < 8; ++i) { uint8_t* p = sub.texels.at(i, 0); p[0] = 230; p[1] = 60; p[2] = 40; }  // its first row: red
    t.subImages.push_back(sub);
    s.textures.push_back(t);
    s.quads.push_back(rect(200, 60, 600, 460, 0, 0, 1, 1, 0));
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 40, 560, lab::fill(lab::tr("glTexSubImage2D(GL_TEXTURE_2D, 0, {}, {}, 8, 4, ...) on a 32 x 32 texture"),
                                {std::to_string(x_), std::to_string(y_)}),
          kWhite);
    label(f, 40, 540, lab::tr("(0, 0) is the bottom-left texel; the block's first row (red) is its bottom row"), kWhite);
    label(f, 170, 50, "(0,0)", {0.8f, 0.8f, 0.8f, 1});
  }

private:
  int x_ = 4, y_ = 20;
};

LAB_SCENE(SubImageScene, "subimage", "7.3.1", "glTexSubImage2D: a block replaced at an offset, (0, 0) bottom-left", 800, 600);

}  // namespace textures
