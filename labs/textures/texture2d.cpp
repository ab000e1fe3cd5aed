// texture2d — course 7.3: 2D textures on quads, from code and from an image file.
//
// Concept: a 2D texture is a rectangle of texels addressed by (s, t) in [0, 1] x [0, 1]; the
// four glTexCoord2f / glVertex pairs of a quad pin its corners. Left: a checkerboard made in
// code. Right: an image file (`image`: PNG or JPEG; by default the project's own bricks, made in
// code, so the program needs no file beside it); t = 0 is the image's bottom row, as in glTexImage2D.
// Controls: the panel's image path.
#include "common/image/texture_file.hpp"
#include "labs/textures/textures.hpp"
#include "common/ff/procedures.hpp"

namespace textures {

class Texture2D : public TexScene {
public:
  void declare(lab::ParamList& l) override {
    l.text("image", image_, "an image file for the right quad (PNG, JPEG); default: the built-in bricks (64 x 64)");
  }
  void prepare() override {
    // Read once, before any GL context: a missing or unusable file is one line, exit 2.
    if (image_.empty()) {
      file_ = lab::tex::bricks();
      return;
    }
    std::string err = lab::tex::load(image_, file_, 4096);
    if (!err.empty()) throw lab::InputError(err);
  }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    Texture checker;
    lab::ff::setChecker(checker, 64, 64, 8, {235, 235, 235, 255}, {40, 90, 170, 255});
    s.textures.push_back(checker);
    Texture file;
    file.image = file_;
    s.textures.push_back(file);
    s.quads.push_back(rect(40, 120, 380, 460, 0, 0, 1, 1, 0));
    s.quads.push_back(rect(420, 120, 760, 460, 0, 0, 1, 1, 1));
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 40, 560, lab::tr("glTexImage2D: (s, t) in [0, 1] x [0, 1]; glTexCoord2f before each glVertex"), kWhite);
    label(f, 40, 95, lab::tr("a checkerboard made in code (64 x 64)"), kWhite);
    label(f, 420, 95,
          lab::fill(lab::tr("an image file ({} x {}): {}"),
                    {std::to_string(file_.width), std::to_string(file_.height), image_.empty() ? "bricks.png" : image_}),
          kWhite);
    label(f, 28, 112, "(0,0)", {0.8f, 0.8f, 0.8f, 1});
    label(f, 366, 466, "(1,1)", {0.8f, 0.8f, 0.8f, 1});
  }

private:
  std::string image_;
  Texels file_;
};

LAB_SCENE(Texture2D, "texture2d", "7.3", "2D textures on quads: a checkerboard from code, an image file (PNG or JPEG)", 800, 600);

}  // namespace textures
