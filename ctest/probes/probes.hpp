// The CPU probes' one shape: each chapter's ctest/probes/<chapter>.cpp is the <chapter>_probes
// program (test suite <Chapter>Probes), which reads the chapter's committed references and finds
// in them pixels predicted on the CPU from the course's formulas, never from GL. Shared here: a
// reference, a pixel in window coordinates, a scene at its defaults with its frame at the design
// size (load), and every KitScene::probes() point found in its reference (probeEveryScene).
// Header-only (LAB_REFERENCE_DIR set by CMake).
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>
#include <utility>

#include "common/i18n/i18n.hpp"
#include "common/kit/kit.hpp"
#include "common/image/image.hpp"
#include "ctest/unit/scene_registry.hpp"

#include <glm/glm.hpp>

namespace lab::test {

// The committed reference of a chapter's scene (a failed expectation where it cannot be read).
inline Image reference(const std::string& chapter, const std::string& scene) {
  Image img;
  const auto r = readImage(std::string(LAB_REFERENCE_DIR) + "/" + chapter + "/" + scene + ".png", img);
  EXPECT_TRUE(r.ok) << chapter << "/" << scene << ": " << r.error;
  return img;
}

// The RGB of pixel (x, y) in GL window coordinates (origin bottom-left).
inline glm::ivec3 pixel(const Image& img, int x, int y) {
  const uint8_t* p = img.at(x, img.height - 1 - y);
  return {p[0], p[1], p[2]};
}

struct Case {
  std::unique_ptr<Scene> scene;
  ParamList params;
  Frame frame;
  ff::FrameDesc desc;
  Image reference;
};

inline std::unique_ptr<Case> load(const std::string& chapter, const std::string& name) {
  auto c = std::make_unique<Case>();
  c->scene = makeScene(name, c->params);
  if (!c->scene) return nullptr;
  for (const auto& s : sceneRegistry())
    if (s.name == name) { c->frame.width = s.width; c->frame.height = s.height; }
  c->desc = dynamic_cast<kit::KitScene*>(c->scene.get())->describe(c->frame);
  c->reference = reference(chapter, name);
  return c;
}

// Is a pixel of colour `c` (within `levels` of 255 per channel) within 2 pixels of the point p?
inline bool found(const Image& img, glm::dvec2 p, const Color& c, int levels = 10) {
  const int cx = int(std::floor(p.x)), cy = img.height - 1 - int(std::floor(p.y));
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const int x = cx + dx, y = cy + dy;
      if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
      const uint8_t* px = img.at(x, y);
      bool same = true;
      for (int k = 0; k < 3; ++k) same = same && std::abs(int(px[k]) - int(std::lround(c[size_t(k)] * 255))) <= levels;
      if (same) return true;
    }
  return false;
}

// Every scene of the registry: each probe found in its reference. Returns (scenes, probes).
inline std::pair<int, int> probeEveryScene(const std::string& chapter, int levels = 10) {
  int scenes = 0, probes = 0;
  for (const auto& info : sceneRegistry()) {
    auto c = load(chapter, info.name);
    EXPECT_TRUE(c) << info.name;
    if (!c || c->reference.empty()) continue;
    ++scenes;
    for (const kit::Probe& p : dynamic_cast<kit::KitScene*>(c->scene.get())->probes(c->frame)) {
      EXPECT_LT(p.view, c->desc.views.size()) << info.name;
      if (p.view >= c->desc.views.size()) continue;
      const glm::dvec2 w = kit::windowOf(c->desc.views[p.view], p);
      EXPECT_TRUE(found(c->reference, w, p.color, levels))
          << info.name << ": " << p.what << " predicted at (" << w.x << ", " << w.y << ") is not in the reference";
      ++probes;
    }
  }
  return {scenes, probes};
}

// Issue 32: the labels of every scene at its defaults, in the language given ("en" or "ro").
inline std::vector<std::pair<std::string, std::string>> everyLabel(const std::string& lang) {
  setLanguage(lang);
  std::vector<std::pair<std::string, std::string>> out;  // (scene, text)
  for (const auto& info : sceneRegistry()) {
    ParamList params;
    auto scene = makeScene(info.name, params);
    if (!scene) continue;
    Frame f;
    f.width = info.width;
    f.height = info.height;
    (void)dynamic_cast<kit::KitScene*>(scene.get())->describe(f);
    for (const Label& l : f.labels) out.push_back({info.name, l.text});
  }
  setLanguage("en");
  return out;
}

// The English words of a label (lower-case words only, so GL_LINE or glPointSize are not words):
// the little words every English sentence has, and the scenes' own nouns and verbs.
inline std::vector<std::string> englishWords(const std::string& text) {
  static const std::set<std::string> kEnglish = {
      "the", "and", "of", "with", "to", "from", "by", "at", "on", "is", "not", "its", "then", "here", "where", "each", "every",
      "after", "before", "left", "right", "now", "same", "first", "last", "point", "points", "line", "lines", "colour", "light",
      "texture", "drag", "select", "rotate", "scale", "drawn", "gives", "type", "centre", "none", "again", "there", "which",
      "that", "this", "one", "two", "three", "computed", "classified", "reversed", "closed", "animated", "overlap", "stored",
      "opaque", "front", "back", "blue", "red", "green", "grey", "dots", "rank", "canonical", "next", "move", "terms", "add",
      "as", "for", "in", "or", "but", "into", "over", "under", "behind", "only", "both", "all", "no", "than", "has", "have",
      "when", "while", "about", "between", "inside", "outside", "draws", "shows", "shown", "means", "degrees", "face", "faces",
      "edge", "high", "wide", "near", "far", "step", "units", "length", "angle", "turn", "orange", "yellow", "black", "white",
      "pale", "dark", "purple", "default", "defaults", "off", "example", "shift", "notes", "print", "curve", "surface",
      "net", "window", "depth", "blend", "fog", "lit", "lighting", "direction", "directional", "positional",
      "cube", "square", "triangle", "polygon", "image", "file", "texels", "bar", "rows", "columns", "matrix", "frame"};
  std::vector<std::string> found;
  std::string w;
  for (size_t i = 0; i <= text.size(); ++i) {
    const char c = i < text.size() ? text[i] : ' ';
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || (unsigned char)c >= 0x80) {
      w += c;
      continue;
    }
    if (kEnglish.count(w)) found.push_back(w);
    w.clear();
  }
  return found;
}

// In Romanian no label of any scene keeps an English word; the same check finds English words in
// the English labels (so it can fail). SUITE: the chapter's probes suite (FogProbes, ...).
#define LAB_LABELS_IN_ROMANIAN_TEST(SUITE)                                                                \
  TEST(SUITE, RomanianLabelsHaveNoEnglishWord) {                                                          \
    int english = 0;                                                                                      \
    for (const auto& [scene, text] : lab::test::everyLabel("en")) english += !lab::test::englishWords(text).empty(); \
    EXPECT_GT(english, 0) << "the English labels have English words: the check sees them";               \
    for (const auto& [scene, text] : lab::test::everyLabel("ro")) {                                       \
      const auto w = lab::test::englishWords(text);                                                       \
      EXPECT_TRUE(w.empty()) << scene << ": '" << text << "' keeps the English '" << w[0] << "'";          \
    }                                                                                                     \
  }

}  // namespace lab::test
