#include "common/app/text.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "common/i18n/i18n.hpp"

namespace lab {

// DejaVu Sans and DejaVu Sans Mono, built in (generated from fonts-dejavu-core by cmake/EmbedBytes.cmake).
extern const unsigned char kUnicodeFont[];
extern const unsigned long kUnicodeFontSize;
extern const unsigned char kUnicodeMonoFont[];
extern const unsigned long kUnicodeMonoFontSize;

const unsigned short* unicodeGlyphRanges() {
  static const unsigned short ranges[] = {
      0x0020, 0x00FF,  // Basic Latin and Latin-1 (â î, é of Bézier)
      0x0100, 0x017F,  // Latin Extended-A (ă Ă)
      0x0218, 0x021B,  // Ș ș Ț ț with comma below (the cedilla forms are not Romanian)
      0x0391, 0x03C9,  // Greek (alpha, delta, lambda, pi)
      0x2013, 0x2014,  // dashes
      0x2018, 0x201E,  // quotes, Romanian's „ ”
      0x2026, 0x2026,  // ellipsis
      0,
  };
  return ranges;
}

ImFont* addUnicodeFont(ImFontAtlas& atlas, float pixels, bool monospace) {
  ImFontConfig cfg;
  cfg.FontDataOwnedByAtlas = false;  // the bytes are the program's own, never freed
  cfg.OversampleH = cfg.OversampleV = 1;
  cfg.PixelSnapH = true;
  unsigned char* bytes = const_cast<unsigned char*>(monospace ? kUnicodeMonoFont : kUnicodeFont);
  return atlas.AddFontFromMemoryTTF(bytes, int(monospace ? kUnicodeMonoFontSize : kUnicodeFontSize), pixels, &cfg,
                                    unicodeGlyphRanges());
}

unsigned nextCodePoint(const std::string& s, size_t& i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned c = byte(i++);
  if (c < 0x80) return c;
  const int more = c >= 0xC2 && c <= 0xDF ? 1 : c >= 0xE0 && c <= 0xEF ? 2 : c >= 0xF0 && c <= 0xF4 ? 3 : 0;
  if (!more) return 0xFFFD;
  unsigned cp = c & (0x3Fu >> more);
  for (int k = 0; k < more; ++k) {
    if (i >= s.size() || (byte(i) & 0xC0) != 0x80) return 0xFFFD;
    cp = (cp << 6) | (byte(i++) & 0x3Fu);
  }
  return cp;
}

namespace {
// One label font: its atlas rasterised once, its alpha bitmap read on the CPU.
struct Font {
  ImFontAtlas atlas;
  ImFont* font = nullptr;
  unsigned char* alpha = nullptr;
  int w = 0, h = 0;
  enum Kind { Pixel, Unicode, UnicodeMono };
  explicit Font(Kind kind) {
    ImFontConfig cfg;
    cfg.OversampleH = cfg.OversampleV = 1;
    cfg.PixelSnapH = true;
    font = kind == Pixel ? atlas.AddFontDefault(&cfg) : addUnicodeFont(atlas, kLabelHeight, kind == UnicodeMono);
    atlas.GetTexDataAsAlpha8(&alpha, &w, &h);
  }
  // The glyph of code point cp, or none (FindGlyphNoFallback: a missing letter is not drawn as '?').
  const ImFontGlyph* glyph(unsigned cp) const { return cp > 0xFFFF ? nullptr : font->FindGlyphNoFallback(ImWchar(cp)); }
};
// English: ProggyClean (of fixed width), as every reference was drawn; Romanian: DejaVu Sans, or
// DejaVu Sans Mono for a monospace label.
Font& font(bool monospace) {
  if (language() == "ro") {
    if (monospace) {
      static Font mono(Font::UnicodeMono);
      return mono;
    }
    static Font unicode(Font::Unicode);
    return unicode;
  }
  static Font pixel(Font::Pixel);
  return pixel;
}
}  // namespace

std::vector<unsigned> missingGlyphs(const std::string& text, bool monospace) {
  Font& f = font(monospace);
  std::vector<unsigned> out;
  for (size_t i = 0; i < text.size();) {
    const unsigned cp = nextCodePoint(text, i);
    if (cp >= 0x20 && !f.glyph(cp)) out.push_back(cp);
  }
  return out;
}

float labelWidth(const std::string& text, bool monospace) {
  Font& f = font(monospace);
  float w = 0;
  for (size_t i = 0; i < text.size();)
    if (const ImFontGlyph* g = f.glyph(nextCodePoint(text, i))) w += g->AdvanceX;
  return w;
}

std::vector<Box> drawLabels(Image& img, const std::vector<Label>& labels, std::vector<std::string>* outside) {
  std::vector<Box> boxes;
  for (const auto& l : labels) {
    Font& f = font(l.monospace);
    Box box;
    box.x0 = img.width; box.y0 = img.height;
    float penX = std::round(l.x);
    // Label y is measured upwards from the bottom edge; image rows go down from the top.
    const float baselineRow = float(img.height) - std::round(l.y);
    const float top = baselineRow - f.font->Ascent;
    bool cut = false;
    for (size_t ci = 0; ci < l.text.size();) {
      const ImFontGlyph* g = f.glyph(nextCodePoint(l.text, ci));
      if (!g) continue;
      const int gx0 = int(std::lround(penX + g->X0)), gy0 = int(std::lround(top + g->Y0));
      const int gw = int(std::lround(g->X1 - g->X0)), gh = int(std::lround(g->Y1 - g->Y0));
      const int u0 = int(std::lround(g->U0 * float(f.w))), v0 = int(std::lround(g->V0 * float(f.h)));
      for (int j = 0; j < gh; ++j) {
        for (int i = 0; i < gw; ++i) {
          int x = gx0 + i, y = gy0 + j;
          int cov = f.alpha[(v0 + j) * f.w + (u0 + i)];
          if (!cov) continue;
          if (x < 0 || y < 0 || x >= img.width || y >= img.height) {
            cut = true;
            continue;
          }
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
    if (cut && outside) outside->push_back(l.text);
  }
  return boxes;
}

}  // namespace lab
