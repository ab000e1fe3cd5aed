// sphere — course 7.3: a texture on a lit GLU sphere.
//
// Concept: gluQuadricTexture(q, GL_TRUE) makes gluSphere give every vertex (s, t): s goes once
// around (1 - slice / slices), t from the south pole (0) to the north (1). GL_MODULATE
// multiplies the texel by the lit colour (formula 5.1, GL_LIGHT0 at its defaults): the
// texture is shaded like the surface.
// Controls: the panel's angle.
#include "labs/textures/textures.hpp"
#include "common/ff/procedures.hpp"

namespace textures {

// The same texels in C, for the exported program.
const char* const kGlobe =
    "/* The globe's texture (7.3): 128 x 64 texels in 8 x 8 squares, a red band along t = 0.5 (the\n"
    " * equator, rows 30..33) and a blue one along s = 0 (the seam, columns 0..2). */\n"
    "void globe (GLubyte* t)\n"
    "{\n"
    "    for (int y = 0; y < 64; y++)\n"
    "        for (int x = 0; x < 128; x++) {\n"
    "            GLubyte* p = t + (y * 128 + x) * 4;\n"
    "            int odd = (x * 8 / 128 + y * 8 / 64) % 2;\n"
    "            p[0] = odd ? 30 : 240, p[1] = odd ? 110 : 200, p[2] = 60, p[3] = 255;\n"
    "            if (y >= 30 && y < 34) p[0] = 220, p[1] = 40, p[2] = 40;\n"
    "            if (x < 3) p[0] = 40, p[1] = 60, p[2] = 220;\n"
    "        }\n"
    "}\n";

class Sphere : public TexScene {
public:
  void declare(lab::ParamList& l) override { l.add("angle", angle_, -180, 180, "rotation about the vertical axis (degrees)"); }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    Texture t;
    lab::ff::setChecker(t, 128, 64, 8, {240, 200, 60, 255}, {30, 110, 60, 255});
    // A red band along t = 0.5 (the equator) and a blue one at s = 0 (the seam).
    for (int x = 0; x < 128; ++x)
      for (int y = 30; y < 34; ++y) { uint8_t* p = t.image.at(x, y); p[0] = 220; p[1] = 40; p[2] = 40; }
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 3; ++x) { uint8_t* p = t.image.at(x, y); p[0] = 40; p[1] = 60; p[2] = 220; }
    t.procedure = std::make_shared<const lab::ff::Procedure>(lab::ff::Procedure{"globe", kGlobe, "globe (TEXELS)", t.image.rgba});
    s.textures.push_back(t);
    s.sphere = true;
    s.sphereAngle = angle_;
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 20, 575, lab::tr("gluSphere with gluQuadricTexture(GL_TRUE), lit, GL_MODULATE"), kWhite);
    label(f, 20, 557, lab::tr("red band: t = 0.5 (the equator); blue line: s = 0 (the seam)"), kWhite);
  }

private:
  float angle_ = 30;
};

LAB_SCENE(Sphere, "sphere", "7.3", "A texture on a lit GLU sphere: GLU's texture coordinates, GL_MODULATE", 800, 600);

}  // namespace textures
