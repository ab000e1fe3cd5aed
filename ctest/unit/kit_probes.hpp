// The probes of the kit chapters (transforms, viewing): a scene at its defaults, its frame at the
// design size and its committed reference; every probe's predicted pixel must show the probe's
// colour. Header-only, for the chapters' probe tests (LAB_REFERENCE_DIR set by CMake).
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <utility>

#include "common/kit/kit.hpp"
#include "common/image/image.hpp"
#include "ctest/unit/scene_registry.hpp"

namespace lab::test {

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
  EXPECT_TRUE(readImage(std::string(LAB_REFERENCE_DIR) + "/" + chapter + "/" + name + ".png", c->reference).ok) << name;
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
