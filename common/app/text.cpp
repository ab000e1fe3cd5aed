#include "common/app/text.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace lab {

namespace {
struct Font {
  ImFontAtlas atlas;
  ImFont* font = nullptr;
  unsigned char* alpha = nullptr;
  int w = 0, h = 0;
  Font() {
    ImFontConfig cfg;
    cfg.OversampleH = cfg.OversampleV = 1;
    cfg.PixelSnapH = true;
    font = atlas.AddFontDefault(&cfg);
    atlas.GetTexDataAsAlpha8(&alpha, &w, &h);
  }
};
Font& font() {
  static Font f;
  return f;
}
}  // namespace

float labelWidth(const std::string& text) {
  Font& f = font();
  float w = 0;
  for (unsigned char c : text) {
    const ImFontGlyph* g = f.font->FindGlyph(c);
    if (g) w += g->AdvanceX;
  }
  return w;
}

std::vector<Box> drawLabels(Image& img, const std::vector<Label>& labels) {
  Font& f = font();
  std::vector<Box> boxes;
  for (const auto& l : labels) {
    Box box;
    box.x0 = img.width; box.y0 = img.height;
    float penX = std::round(l.x);
    // Label y is measured upwards from the bottom edge; image rows go down from the top.
    const float baselineRow = float(img.height) - std::round(l.y);
    const float top = baselineRow - f.font->Ascent;
    for (unsigned char c : l.text) {
      const ImFontGlyph* g = f.font->FindGlyph(c);
      if (!g) continue;
      const int gx0 = int(std::lround(penX + g->X0)), gy0 = int(std::lround(top + g->Y0));
      const int gw = int(std::lround(g->X1 - g->X0)), gh = int(std::lround(g->Y1 - g->Y0));
      const int u0 = int(std::lround(g->U0 * float(f.w))), v0 = int(std::lround(g->V0 * float(f.h)));
      for (int j = 0; j < gh; ++j) {
        for (int i = 0; i < gw; ++i) {
          int x = gx0 + i, y = gy0 + j;
          if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
          int cov = f.alpha[(v0 + j) * f.w + (u0 + i)];
          if (!cov) continue;
          box.x0 = std::min(box.x0, x); box.x1 = std::max(box.x1, x);
          box.y0 = std::min(box.y0, y); box.y1 = std::max(box.y1, y);
          const int a = int(std::lround(float(cov) * l.color[3]));
          uint8_t* p = img.at(x, y);
          for (int k = 0; k < 3; ++k) {
            int src = int(std::lround(l.color[size_t(k)] * 255.0f));
            p[k] = uint8_t((src * a + p[k] * (255 - a) + 127) / 255);
          }
        }
      }
      penX += g->AdvanceX;
    }
    if (box.x1 >= box.x0) boxes.push_back(box);
  }
  return boxes;
}

}  // namespace lab
