// Fuzz target: the assignment file parser (tools/assignment.cpp, parseAssignment: TOML through
// toml++, then the file's own checks; no program is started). Any text is either an assignment
// or one std::invalid_argument naming the problem; nothing else may escape.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "tools/assignment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const lab::Assignment a = lab::parseAssignment(text, "fuzz.toml");
    if (a.tasks.empty() || a.name.empty()) std::abort();  // the parser promises both
    for (const auto& t : a.tasks) {
      if (!(t.points > 0) || t.name.empty() || t.chapter.empty() || t.scene.empty()) std::abort();
      (void)lab::parametersFor(a, t, "student");
      (void)lab::commandFor(t, lab::parametersFor(a, t, "student"));
    }
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).rfind("fuzz.toml: ", 0) != 0) std::abort();  // one line naming the file
  }
  return 0;
}
