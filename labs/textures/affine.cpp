// affine — course 7.3.3 and exercise 7.4.2: three points fix the map from modelling to texture
// coordinates.
//
// Concept: three non-collinear model points a, b, c with texture coordinates A, B, C determine
// one affine map (s, t) = M (x, y, 1), so every other point of the primitive gets its texture
// coordinates from it. Exercise 7.4.2: (8, 7) -> (0.2, 0.4), (6, 11) -> (0.6, 0.8),
// (13, 13) -> (0.2, 0.2); the point (10, 11) lands at (0.3, 0.4). The triangle is drawn with a
// grid texture whose lines are at s, t = 0.1, 0.2, ...; the marked point sits on s = 0.3, t = 0.4.
// Controls: the panel's point.
#include "common/math/texture.hpp"
#include "labs/textures/textures.hpp"

namespace textures {

// The same texels in C, for the exported program.
const char* const kGridLines =
    "/* The texture of exercise 7.4.2: 100 x 100 texels, a line every 10 texels (s or t a multiple of\n"
    " * 0.1), and s = 0.3, t = 0.4 in red. */\n"
    "void grid_lines (GLubyte* t)\n"
    "{\n"
    "    for (int y = 0; y < 100; y++)\n"
    "        for (int x = 0; x < 100; x++) {\n"
    "            GLubyte* p = t + (y * 100 + x) * 4;\n"
    "            p[0] = 235, p[1] = 235, p[2] = 235, p[3] = 255;\n"
    "            if (x == 30 || y == 40) p[0] = 220, p[1] = 40, p[2] = 40;\n"
    "            else if (x % 10 == 0 || y % 10 == 0) p[0] = 90, p[1] = 110, p[2] = 160;\n"
    "        }\n"
    "}\n";

class Affine : public TexScene {
public:
  void declare(lab::ParamList& l) override { l.vec3("point", point_, 0, 20, "the model point (x, y; z unused)"); }
  Setup setup(const lab::Frame&) const override {
    Setup s;
    Texture grid;
    // 100 x 100 texels, a line every 10 texels (s, t multiples of 0.1), 0.3 and 0.4 in red.
    grid.image = Texels::filled(100, 100, {235, 235, 235, 255});
    for (int y = 0; y < 100; ++y)
      for (int x = 0; x < 100; ++x) {
        uint8_t* p = grid.image.at(x, y);
        if (x == 30 || y == 40) { p[0] = 220; p[1] = 40; p[2] = 40; }
        else if (x % 10 == 0 || y % 10 == 0) { p[0] = 90; p[1] = 110; p[2] = 160; }
      }
    grid.procedure = std::make_shared<const lab::ff::Procedure>(lab::ff::Procedure{"grid_lines", kGridLines, "grid_lines (TEXELS)", grid.image.rgba});
    grid.magFilter = grid.minFilter = lab::tex::Nearest;
    s.textures.push_back(grid);
    // The triangle as a degenerate quad (c repeated): GL_QUADS (a, b, c, c) draws it.
    const glm::vec2 a = toScreen({8, 7}), b = toScreen({6, 11}), c = toScreen({13, 13});
    Quad q;
    q.corners[0] = a; q.corners[1] = c; q.corners[2] = b; q.corners[3] = b;
    q.texcoords[0] = {0.2f, 0.4f}; q.texcoords[1] = {0.2f, 0.2f}; q.texcoords[2] = {0.6f, 0.8f}; q.texcoords[3] = {0.6f, 0.8f};
    q.texture = 0;
    s.quads.push_back(q);
    return s;
  }
  void labels(const Setup&, lab::Frame& f) const override {
    const glm::dvec2 model[3] = {{8, 7}, {6, 11}, {13, 13}}, tex[3] = {{0.2, 0.4}, {0.6, 0.8}, {0.2, 0.2}};
    lab::tex::Affine2 m;
    lab::tex::affineFromPoints(model, tex, m);
    const glm::dvec2 st = m({point_[0], point_[1]});
    char b[160];
    std::snprintf(b, sizeof b, "(%g, %g) -> (s, t) = (%.4g, %.4g)", double(point_[0]), double(point_[1]), st.x, st.y);
    label(f, 20, 575, lab::tr("exercise 7.4.2: (8,7) -> (0.2,0.4), (6,11) -> (0.6,0.8), (13,13) -> (0.2,0.2)"), kWhite);
    label(f, 20, 557, b, kWhite);
    const glm::vec2 p = toScreen({point_[0], point_[1]});
    // The marker and the point it marks, one label (the "+" centred on the point).
    std::snprintf(b, sizeof b, "+ (%g, %g)", double(point_[0]), double(point_[1]));
    label(f, p.x - 3, p.y - 4, b, {0, 0, 0, 1});
    // The three given points, each with its texture coordinates, just outside its corner.
    const char* names[3] = {"a", "b", "c"};
    const glm::vec2 offset[3] = {{-20, -26}, {-178, -4}, {-40, 16}};
    for (int i = 0; i < 3; ++i) {
      const glm::vec2 q = toScreen(glm::vec2(model[i]));
      std::snprintf(b, sizeof b, "%s (%g, %g) -> (%g, %g)", names[i], model[i].x, model[i].y, tex[i].x, tex[i].y);
      label(f, q.x + offset[i].x, q.y + offset[i].y, b, kWhite);
    }
    // The red lines' names where they leave the triangle through its edge bc: s and t are affine
    // along it, s = s_b + lambda (s_c - s_b).
    for (int k = 0; k < 2; ++k) {
      const double want = k == 0 ? 0.3 : 0.4, from = k == 0 ? tex[1].x : tex[1].y, to = k == 0 ? tex[2].x : tex[2].y;
      const double lambda = (want - from) / (to - from);
      const glm::vec2 q = toScreen(glm::vec2(model[1] + lambda * (model[2] - model[1])));
      label(f, q.x + (k == 0 ? -6 : -44), q.y + (k == 0 ? 20 : 12), k == 0 ? "s = 0.3" : "t = 0.4", {1, 0.45f, 0.45f, 1});
    }
    const bool theExercises = point_[0] == 10 && point_[1] == 11;
    label(f, 20, 40, theExercises ? lab::tr("red lines: s = 0.3 and t = 0.4 in the texture; the point sits where they cross")
                                  : lab::tr("red lines: s = 0.3 and t = 0.4 in the texture, where the exercise's (10, 11) lands"), kWhite);
  }

private:
  // Model units to the view: x in [4, 15], y in [5, 15], 50 pixels per unit.
  static glm::vec2 toScreen(glm::vec2 m) { return {150 + (m.x - 4) * 50, 40 + (m.y - 5) * 48}; }
  lab::Vec3 point_{10, 11, 0};
};

LAB_SCENE(Affine, "affine", "7.3.3", "Three points fix the affine map to texture coordinates (exercise 7.4.2)", 800, 600);

}  // namespace textures
