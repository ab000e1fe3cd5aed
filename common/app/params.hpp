// Typed scene parameters. A scene binds its own plain fields (float, int, bool, a choice among
// named GL enums, a colour) to keys; --set KEY=VALUE, --list-params and the window panel all
// read and write the same fields through this list. GL-free, so the legacy twin shares it.
#pragma once
#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace lab {

using Color = std::array<float, 4>;  // RGBA in [0, 1], as glColor4f takes it
using Vec3 = std::array<float, 3>;

struct Param {
  enum class Type { Bool, Int, Float, Choice, Color, Vec3, Text };
  std::string key;
  std::string help;
  Type type = Type::Float;
  void* ptr = nullptr;
  double lo = 0, hi = 0;                             // Int / Float / Vec3 range
  std::vector<std::pair<std::string, int>> choices;  // Choice: name -> value (e.g. GL enums)
  bool hex = false;                                  // Int shown as 0x.... (bit patterns)
  std::vector<double> alsoAllowed;                   // Float: values allowed outside [lo, hi] (e.g. 180)
  // The window's panel: the widget only while `shown` says the parameter does something (curve's
  // x4 with 4 control points does not); --set and --list-params take every parameter always.
  std::function<bool()> shown;
  // The value the picture uses when it is not the field's (an animated t): "" when it is.
  std::function<std::string(double time)> inEffect;
  bool changed() const { return valueText() != defaultText; }
  std::string defaultText;                           // captured when added

  std::string valueText() const;
  std::string rangeText() const;
  // Parses and stores `text`; on failure leaves the field unchanged and returns the reason.
  std::string assign(const std::string& text);
};

class ParamList {
public:
  Param& add(const std::string& key, bool& v, const std::string& help);
  Param& add(const std::string& key, int& v, int lo, int hi, const std::string& help);
  Param& add(const std::string& key, float& v, float lo, float hi, const std::string& help);
  Param& hex(const std::string& key, int& v, int lo, int hi, const std::string& help);
  Param& choice(const std::string& key, int& v, std::vector<std::pair<std::string, int>> choices,
                const std::string& help);
  Param& color(const std::string& key, Color& v, const std::string& help);
  Param& vec3(const std::string& key, Vec3& v, float lo, float hi, const std::string& help);
  Param& text(const std::string& key, std::string& v, const std::string& help);

  Param* find(const std::string& key);
  // Moves a Float or Int parameter by `delta` (a mouse drag): clamped to its range, or wrapped
  // when the range is a full turn (360 wide, an angle). False for an unknown key or another type.
  bool nudge(const std::string& key, double delta);
  std::vector<Param>& all() { return params_; }
  const std::vector<Param>& all() const { return params_; }
  // "key=value" pairs, for screenshot metadata and test names.
  std::string summary() const;

private:
  Param& push(Param p);
  std::vector<Param> params_;
};

}  // namespace lab
