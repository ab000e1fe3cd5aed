// Fuzz target: the --set value parser (common/app/params.cpp) for every parameter type: the
// first byte picks the parameter, the rest is the value as typed. A value is accepted within
// its range or refused with a message; a refused value leaves the parameter as it was.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/app/params.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  float width = 1;
  int count = 5, pattern = 0x00FF, mode = 1;
  bool on = false;
  lab::Color colour{0, 0, 0, 1};
  lab::Vec3 axis{0, 0, 1};
  std::string image = "default.png";
  lab::ParamList l;
  l.add("width", width, 0.5f, 10, "");
  l.add("count", count, 2, 8, "");
  l.hex("pattern", pattern, 0, 0xFFFF, "");
  l.choice("mode", mode, {{"GL_LINES", 1}, {"GL_LINE_STRIP", 3}}, "");
  l.add("on", on, "");
  l.color("colour", colour, "");
  l.vec3("axis", axis, -1, 1, "");
  l.text("image", image, "");
  lab::Param& p = l.all()[data[0] % l.all().size()];
  const std::string before = p.valueText();
  const std::string err = p.assign(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  if (!err.empty() && p.valueText() != before) std::abort();
  if (!(width >= 0.5f && width <= 10) || count < 2 || count > 8 || pattern < 0 || pattern > 0xFFFF) std::abort();
  if (mode != 1 && mode != 3) std::abort();
  for (float c : colour) if (!(c >= 0 && c <= 1)) std::abort();
  for (float c : axis) if (!(c >= -1 && c <= 1)) std::abort();
  return 0;
}
