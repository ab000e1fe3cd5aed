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
#include <utility>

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

}  // namespace lab::test
