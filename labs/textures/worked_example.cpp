// worked_example — course 7.3.3: covering a 1:3 rectangle without distortion.
//
// Concept: the rectangle ABCD is three times as wide as high; textures have power-of-two sides,
// so take l_T = 64 texels wide and h_T = 32 high (ratio 1/2, the nearest power-of-two ratio to
// 1/3). The content must then fill xi = l_T / 3 = 21.33 rows: rows 0..21 (22 rows) hold it, the
// rest is black; and the texture coordinates stop at t = xi / h_T = 2/3:
// (0,0) -> A, (1,0) -> B, (1,2/3) -> C, (0,2/3) -> D. The circle drawn in the texture stays a
// circle on the rectangle. Below, the naive mapping of the whole texture (t up to 1) squashes it.
// Controls: none of its own.
#include <cmath>

#include "labs/textures/textures.hpp"

namespace textures {

// The 64 x 32 texture of the example: a circle and a grid in the first 22 rows, black above.
Texels workedExampleTexture() {
  const int w = 64, h = 32, rows = int(std::ceil(64.0 / 3.0));  // 22
  Texels t = Texels::filled(w, h, {0, 0, 0, 255});
  const double xi = 64.0 / 3.0;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = t.at(x, y);
      // A circle of radius 8 texels centred in the used 64 x 21.33 area, on a light grid.
      const double dx = x + 0.5 - 32, dy = y + 0.5 - xi / 2;
      const bool ring = std::fabs(std::sqrt(dx * dx + dy * dy) - 8) < 1.2;
      const bool grid = x % 8 == 0 || y % 8 == 0;
      p[0] = ring ? 230 : grid ? 120 : 200;
      p[1] = ring ? 50 : grid ? 160 : 215;
      p[2] = ring ? 40 : grid ? 200 : 235;
    }
  return t;
}

class WorkedExample : public TexScene {
public:
  Setup setup(const lab::Frame&) const override {
    Setup s;
    Texture t;
    t.image = workedExampleTexture();
    t.magFilter = t.minFilter = lab::tex::Nearest;
    s.textures.push_back(t);
    // ABCD: 600 x 200, ratio 1:3.
    s.quads.push_back(rect(100, 330, 700, 530, 0, 0, 1, 2.0f / 3.0f, 0));
    s.quads.push_back(rect(100, 60, 700, 260, 0, 0, 1, 1, 0));
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    label(f, 100, 575, lab::tr("ABCD is 600 x 200 (1:3); the texture 64 x 32; content in rows 0..21 (xi = 64/3 = 21.33)"), kWhite);
    label(f, 100, 557, lab::tr("(0,0) -> A, (1,0) -> B, (1,2/3) -> C, (0,2/3) -> D: the circle stays round"), kWhite);
    label(f, 80, 315, "A", {0.8f, 0.8f, 0.8f, 1});
    label(f, 708, 315, "B", {0.8f, 0.8f, 0.8f, 1});
    label(f, 708, 535, "C", {0.8f, 0.8f, 0.8f, 1});
    label(f, 80, 535, "D", {0.8f, 0.8f, 0.8f, 1});
    label(f, 100, 285, lab::tr("the whole texture, t up to 1: squashed, and the black rows show"), kWhite);
  }
};

LAB_SCENE(WorkedExample, "worked_example", "7.3.3", "The worked example: a 1:3 rectangle covered by a 64 x 32 texture without distortion", 800, 600);

}  // namespace textures
