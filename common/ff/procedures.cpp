#include "common/ff/procedures.hpp"

#include <string>

namespace lab::ff {

namespace {
const char* const kChecker =
    "/* A checkerboard made in code (7.3): w x h RGBA texels, bottom row first, in cells x cells\n"
    " * squares; texel (x, y) takes the second colour where x cells / w + y cells / h is odd. */\n"
    "void checkerboard (GLubyte* t, int w, int h, int cells, int r1, int g1, int b1, int r2, int g2, int b2)\n"
    "{\n"
    "    for (int y = 0; y < h; y++)\n"
    "        for (int x = 0; x < w; x++) {\n"
    "            GLubyte* p = t + (y * w + x) * 4;\n"
    "            int odd = (x * cells / w + y * cells / h) % 2;\n"
    "            p[0] = (GLubyte) (odd ? r2 : r1);\n"
    "            p[1] = (GLubyte) (odd ? g2 : g1);\n"
    "            p[2] = (GLubyte) (odd ? b2 : b1);\n"
    "            p[3] = 255;\n"
    "        }\n"
    "}\n";

const char* const kNumberedGrid =
    "/* Every texel its own colour, to see which texel lands on which pixel (7.3.2): red grows with\n"
    " * x, green with y, and blue alternates from one texel to the next. */\n"
    "void numbered_grid (GLubyte* t, int w, int h)\n"
    "{\n"
    "    for (int y = 0; y < h; y++)\n"
    "        for (int x = 0; x < w; x++) {\n"
    "            GLubyte* p = t + (y * w + x) * 4;\n"
    "            p[0] = (GLubyte) (40 + 215 * x / (w > 1 ? w - 1 : 1));\n"
    "            p[1] = (GLubyte) (40 + 215 * y / (h > 1 ? h - 1 : 1));\n"
    "            p[2] = (GLubyte) ((x + y) % 2 ? 200 : 60);\n"
    "            p[3] = 255;\n"
    "        }\n"
    "}\n";

// A mipmap level from the one above it (7.3, mipmaps): each texel the rounded mean of the 2 x 2
// block above it (the last row or column repeated where the level above has odd size); as
// common/math/texture.cpp halve() computes it, so the levels are the scene's own.
const char* const kHalve =
    "/* The next mipmap level: each texel the mean (rounded) of the 2 x 2 texels above it. */\n"
    "void halve (GLubyte* out, const GLubyte* in, int w, int h)\n"
    "{\n"
    "    int hw = w > 1 ? w / 2 : 1, hh = h > 1 ? h / 2 : 1;\n"
    "    for (int y = 0; y < hh; y++)\n"
    "        for (int x = 0; x < hw; x++)\n"
    "            for (int c = 0; c < 4; c++) {\n"
    "                int sum = 0;\n"
    "                for (int dy = 0; dy < 2; dy++)\n"
    "                    for (int dx = 0; dx < 2; dx++) {\n"
    "                        int sx = 2 * x + dx < w ? 2 * x + dx : w - 1, sy = 2 * y + dy < h ? 2 * y + dy : h - 1;\n"
    "                        sum += in[(sy * w + sx) * 4 + c];\n"
    "                    }\n"
    "                out[(y * hw + x) * 4 + c] = (GLubyte) ((sum + 2) / 4);\n"
    "            }\n"
    "}\n";

std::string ints(std::initializer_list<int> v) {
  std::string s;
  for (int x : v) s += ", " + std::to_string(x);
  return s;
}
}  // namespace

std::shared_ptr<const Procedure> checkerProcedure(int w, int h, int cells, glm::u8vec4 a, glm::u8vec4 b) {
  if (a.a != 255 || b.a != 255) return nullptr;
  return std::make_shared<const Procedure>(Procedure{"checkerboard", kChecker,
                                                     "checkerboard (TEXELS" + ints({w, h, cells, a.r, a.g, a.b, b.r, b.g, b.b}) + ")",
                                                     tex::checker(w, h, cells, a, b).rgba});
}

std::shared_ptr<const Procedure> numberedGridProcedure(int w, int h) {
  return std::make_shared<const Procedure>(
      Procedure{"numbered_grid", kNumberedGrid, "numbered_grid (TEXELS" + ints({w, h}) + ")", tex::numberedGrid(w, h).rgba});
}

const Procedure& halveProcedure() {
  static const Procedure p{"halve", kHalve, "", {}};
  return p;
}

void setChecker(Texture& t, int w, int h, int cells, glm::u8vec4 a, glm::u8vec4 b) {
  t.image = tex::checker(w, h, cells, a, b);
  t.procedure = checkerProcedure(w, h, cells, a, b);
}

void setNumberedGrid(Texture& t, int w, int h) {
  t.image = tex::numberedGrid(w, h);
  t.procedure = numberedGridProcedure(w, h);
}

}  // namespace lab::ff
