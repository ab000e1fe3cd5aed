// The one key table every chapter shares. Key codes equal GLFW's (printable keys are their
// upper-case ASCII code), so labs name keys without including GLFW.
#pragma once
#include <string>
#include <vector>

#include "common/i18n/i18n.hpp"

namespace lab {

namespace key {
constexpr int Space = 32, Escape = 256, Enter = 257, Tab = 258, Right = 262, Left = 263,
              Down = 264, Up = 265, PageUp = 266, PageDown = 267, F1 = 290, F5 = 294, F12 = 301, F25 = 314;
}

enum class Action { NextScene, PrevScene, Screenshot, ReloadShaders, TogglePanel, ToggleLegacy, Quit };

struct KeyBinding {
  int key;
  const char* name;
  Action action;
  const char* help;  // English (the catalogue's msgid): shown through tr()
};

inline const std::vector<KeyBinding>& keyTable() {
  static const std::vector<KeyBinding> table = {
      {key::Right, "Right", Action::NextScene, LAB_TEXT("next scene")},
      {key::PageDown, "PageDown", Action::NextScene, LAB_TEXT("next scene")},
      {key::Left, "Left", Action::PrevScene, LAB_TEXT("previous scene")},
      {key::PageUp, "PageUp", Action::PrevScene, LAB_TEXT("previous scene")},
      {key::F12, "F12", Action::Screenshot, LAB_TEXT("save a screenshot (into ./screenshots/)")},
      {'P', "P", Action::Screenshot, LAB_TEXT("save a screenshot (into ./screenshots/)")},
      {'R', "R", Action::ReloadShaders, LAB_TEXT("reload shaders (keeps the last good program on error)")},
      {key::Tab, "Tab", Action::TogglePanel, LAB_TEXT("show / hide the panel")},
      {'L', "L", Action::ToggleLegacy, LAB_TEXT("switch between the modern scene and its legacy twin")},
      {key::Escape, "Esc", Action::Quit, LAB_TEXT("quit")},
      {'Q', "Q", Action::Quit, LAB_TEXT("quit")},
  };
  return table;
}

// A key's name as the panel, --help and --list-params write it: the table's, else the
// printable character, else F1..F25.
inline std::string keyName(int k) {
  for (const auto& b : keyTable()) if (b.key == k) return b.name;
  if (k >= 32 && k < 127) return std::string(1, char(k));
  if (k >= key::F1 && k <= key::F25) return "F" + std::to_string(k - key::F1 + 1);
  return "key " + std::to_string(k);
}

}  // namespace lab
