// The tests' way to a chapter's scene: by name from the registry the chapter's scene library
// fills, with its parameters declared at their defaults (no GL, no program run).
#pragma once
#include <memory>
#include <string>

#include "common/app/scene.hpp"

namespace lab::test {

inline std::unique_ptr<Scene> makeScene(const std::string& name, ParamList& params) {
  for (const auto& s : sceneRegistry())
    if (s.name == name) {
      auto sc = s.make();
      sc->declare(params);
      return sc;
    }
  return nullptr;
}

}  // namespace lab::test
