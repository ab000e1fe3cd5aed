// objects — course 7.3.1: texture objects.
//
// Concept: glGenTextures(n, names) reserves n names; the first glBindTexture of a name creates
// its object, which then holds its own texels and rules; glBindTexture later only makes it the
// active one. Three objects are made (red, green, a texel grid); the green one is deleted with
// glDeleteTextures, and glGenTextures hands out a name again for a new, blue texture. Both
// renderers really do this (Setup::deleteIndex / replacementIndex); the green one is gone.
// Controls: none of its own.
#include "labs/textures/textures.hpp"
#include "common/ff/procedures.hpp"

namespace textures {

class Objects : public TexScene {
public:
  Setup setup(const lab::Frame&) const override {
    Setup s;
    Texture a, b, c, d;
    lab::ff::setChecker(a, 32, 32, 4, {230, 80, 60, 255}, {250, 220, 200, 255});
    lab::ff::setChecker(b, 32, 32, 2, {60, 160, 80, 255}, {210, 240, 210, 255});
    lab::ff::setNumberedGrid(c, 8, 8);
    c.magFilter = c.minFilter = lab::tex::Nearest;
    lab::ff::setChecker(d, 32, 32, 8, {60, 90, 200, 255}, {210, 220, 250, 255});
    s.textures = {a, b, c, d};
    // names[0..2] hold a, b, c; names[1] (b, green) is deleted, and a new object (d, blue) gets a
    // name from glGenTextures: no quad can show b any more.
    s.deleteIndex = 1;
    s.replacementIndex = 3;
    s.quads.push_back(rect(40, 250, 210, 420, 0, 0, 1, 1, 0));
    s.quads.push_back(rect(230, 250, 400, 420, 0, 0, 1, 1, 3));
    s.quads.push_back(rect(420, 250, 590, 420, 0, 0, 1, 1, 2));
    s.quads.push_back(rect(610, 250, 780, 420, 0, 0, 2, 2, 0));  // names[0] bound again: nothing re-uploaded
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 40, 560, "GLuint names[3]; glGenTextures(3, names);  glBindTexture(GL_TEXTURE_2D, names[i]); glTexImage2D(...)", kWhite);
    label(f, 40, 540, lab::tr("glDeleteTextures(1, &names[1]);  glGenTextures(1, &names[1]): the freed name may come back"), kWhite);
    label(f, 40, 225, lab::tr("names[0]: red"), kWhite);
    label(f, 230, 225, lab::tr("deleted green; new: blue"), kWhite);
    label(f, 420, 225, lab::tr("names[2]: 8x8 texels"), kWhite);
    label(f, 610, 225, lab::tr("names[0] again,"), kWhite);
    label(f, 610, 209, lab::tr("s, t to 2: repeated"), kWhite);
    label(f, 40, 150, lab::tr("Each object keeps its own texels, wrap and filter rules; binding switches between them"), kWhite);
    label(f, 40, 132, lab::tr("without uploading anything again (7.3.1)."), kWhite);
  }
};

LAB_SCENE(Objects, "objects", "7.3.1", "Texture objects: generated, bound, filled, one deleted and its name reused", 800, 600);

}  // namespace textures
