#include "common/app/params.hpp"

#include "common/i18n/i18n.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace lab {

static std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}


// One grammar per type, the same for every parameter (README, "Scene parameters"), so that a
// value means the same thing wherever it is typed: no spaces, no locale.
//   integer   -?[0-9]+                        (hex parameters also 0x[0-9A-Fa-f]+)
//   number    -?[0-9]+(.[0-9]*)?([eE][-+]?[0-9]+)?  or  -?.[0-9]+(...)   (no hex, inf, nan)
static bool isDigit(char c) { return c >= '0' && c <= '9'; }

static bool parseDouble(const std::string& s, double& out) {
  size_t i = 0, n = s.size();
  if (i < n && s[i] == '-') ++i;
  size_t digits = 0;
  while (i < n && isDigit(s[i])) ++i, ++digits;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && isDigit(s[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    size_t e = 0;
    while (i < n && isDigit(s[i])) ++i, ++e;
    if (e == 0) return false;
  }
  if (i != n) return false;
  errno = 0;
  out = std::strtod(s.c_str(), nullptr);
  return errno == 0 && std::isfinite(out);
}

static bool parseLong(const std::string& s, long& out, bool hex) {
  size_t i = 0, n = s.size();
  int base = 10;
  if (hex && n > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    base = 16;
    i = 2;
    for (size_t j = i; j < n; ++j)
      if (!std::isxdigit(static_cast<unsigned char>(s[j]))) return false;
  } else {
    if (i < n && s[i] == '-') ++i;
    if (i == n) return false;
    for (size_t j = i; j < n; ++j)
      if (!isDigit(s[j])) return false;
  }
  if (i == n || n - i > 12) return false;
  errno = 0;
  out = std::strtol(s.c_str(), nullptr, base);
  return errno == 0;
}

std::string Param::valueText() const {
  switch (type) {
    case Type::Bool: return *static_cast<bool*>(ptr) ? "true" : "false";
    case Type::Int: {
      int v = *static_cast<int*>(ptr);
      if (hex) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "0x%04X", unsigned(v));
        return buf;
      }
      return std::to_string(v);
    }
    case Type::Float: return fmt(*static_cast<float*>(ptr));
    case Type::Choice: {
      int v = *static_cast<int*>(ptr);
      for (const auto& c : choices)
        if (c.second == v) return c.first;
      return std::to_string(v);
    }
    case Type::Color: {
      const auto& c = *static_cast<Color*>(ptr);
      return fmt(c[0]) + "," + fmt(c[1]) + "," + fmt(c[2]) + "," + fmt(c[3]);
    }
    case Type::Vec3: {
      const auto& c = *static_cast<Vec3*>(ptr);
      return fmt(c[0]) + "," + fmt(c[1]) + "," + fmt(c[2]);
    }
    case Type::Text: return *static_cast<std::string*>(ptr);
  }
  return "";
}

std::string Param::rangeText() const {
  switch (type) {
    case Type::Bool: return "true|false";
    case Type::Int:
      if (hex) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "0x%04X..0x%04X", unsigned(lo), unsigned(hi));
        return buf;
      }
      return fmt(lo) + ".." + fmt(hi);
    case Type::Float: {
      std::string r = fmt(lo) + ".." + fmt(hi);
      for (double a : alsoAllowed) r += " or " + fmt(a);
      return r;
    }
    case Type::Choice: {
      std::string s;
      for (const auto& c : choices) s += (s.empty() ? "" : "|") + c.first;
      return s;
    }
    case Type::Color: return "R,G,B[,A] each 0..1";
    case Type::Vec3: return "X,Y,Z each " + fmt(lo) + ".." + fmt(hi);
    case Type::Text: return "text";
  }
  return "";
}

static std::vector<std::string> splitComma(const std::string& s) {
  std::vector<std::string> parts;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) parts.push_back(item);
  if (!s.empty() && s.back() == ',') parts.push_back("");
  return parts;
}

std::string Param::assign(const std::string& text) {
  if (text.empty()) return fill(tr("empty value for {} (allowed: {})"), {key, rangeText()});
  if (type == Type::Text) {
    *static_cast<std::string*>(ptr) = text;
    return "";
  }
  const std::string bad = fill(tr("invalid value '{}' for {} (allowed: {})"), {text, key, rangeText()});
  switch (type) {
    case Type::Bool: {
      // Exactly the two words listed: a typed "yes" or "TRUE" would look like it worked.
      if (text == "true") *static_cast<bool*>(ptr) = true;
      else if (text == "false") *static_cast<bool*>(ptr) = false;
      else return bad;
      return "";
    }
    case Type::Int: {
      long v;
      if (!parseLong(text, v, hex) || v < lo || v > hi) return bad;
      *static_cast<int*>(ptr) = int(v);
      return "";
    }
    case Type::Float: {
      double v;
      const bool extra = parseDouble(text, v) && std::find(alsoAllowed.begin(), alsoAllowed.end(), v) != alsoAllowed.end();
      if (!extra && (!parseDouble(text, v) || v < lo || v > hi)) return bad;
      *static_cast<float*>(ptr) = float(v);
      return "";
    }
    case Type::Choice: {
      // Exactly as listed, as the course writes them (GL_LINES, not lines or gl_lines).
      for (const auto& c : choices)
        if (text == c.first) {
          *static_cast<int*>(ptr) = c.second;
          return "";
        }
      return bad;
    }
    case Type::Color:
    case Type::Vec3: {
      auto parts = splitComma(text);
      size_t need = type == Type::Color ? 3 : 3;
      size_t most = type == Type::Color ? 4 : 3;
      if (parts.size() < need || parts.size() > most) return bad;
      double v[4] = {0, 0, 0, 1};
      double lo_ = type == Type::Color ? 0.0 : lo, hi_ = type == Type::Color ? 1.0 : hi;
      for (size_t i = 0; i < parts.size(); ++i)
        if (!parseDouble(parts[i], v[i]) || v[i] < lo_ || v[i] > hi_) return bad;
      if (type == Type::Color) {
        auto& c = *static_cast<Color*>(ptr);
        for (int i = 0; i < 4; ++i) c[size_t(i)] = float(v[i]);
      } else {
        auto& c = *static_cast<Vec3*>(ptr);
        for (int i = 0; i < 3; ++i) c[size_t(i)] = float(v[i]);
      }
      return "";
    }
    case Type::Text: return "";
  }
  return bad;
}

Param& ParamList::push(Param p) {
  p.defaultText = p.valueText();
  params_.push_back(std::move(p));
  return params_.back();
}

// A parameter of `type` bound to the field at `ptr` (range lo..hi for numbers).
static Param bound(const std::string& key, const std::string& help, Param::Type type, void* ptr, double lo = 0,
                   double hi = 0) {
  Param p;
  p.key = key;
  p.help = help;
  p.type = type;
  p.ptr = ptr;
  p.lo = lo;
  p.hi = hi;
  return p;
}

Param& ParamList::add(const std::string& key, bool& v, const std::string& help) {
  return push(bound(key, help, Param::Type::Bool, &v));
}
Param& ParamList::add(const std::string& key, int& v, int lo, int hi, const std::string& help) {
  return push(bound(key, help, Param::Type::Int, &v, lo, hi));
}
Param& ParamList::hex(const std::string& key, int& v, int lo, int hi, const std::string& help) {
  Param p = bound(key, help, Param::Type::Int, &v, lo, hi);
  p.hex = true;
  return push(std::move(p));
}
Param& ParamList::add(const std::string& key, float& v, float lo, float hi, const std::string& help) {
  return push(bound(key, help, Param::Type::Float, &v, lo, hi));
}
Param& ParamList::choice(const std::string& key, int& v, std::vector<std::pair<std::string, int>> choices,
                         const std::string& help) {
  Param p = bound(key, help, Param::Type::Choice, &v);
  p.choices = std::move(choices);
  return push(std::move(p));
}
Param& ParamList::color(const std::string& key, Color& v, const std::string& help) {
  return push(bound(key, help, Param::Type::Color, &v));
}
Param& ParamList::vec3(const std::string& key, Vec3& v, float lo, float hi, const std::string& help) {
  return push(bound(key, help, Param::Type::Vec3, &v, lo, hi));
}

Param& ParamList::text(const std::string& key, std::string& v, const std::string& help) {
  return push(bound(key, help, Param::Type::Text, &v));
}

Param* ParamList::find(const std::string& key) {
  for (auto& p : params_)
    if (p.key == key) return &p;
  return nullptr;
}

std::string ParamList::summary() const {
  std::string s;
  for (const auto& p : params_) s += (s.empty() ? "" : " ") + p.key + "=" + p.valueText();
  return s;
}

bool ParamList::nudge(const std::string& key, double delta) {
  Param* p = find(key);
  if (!p || (p->type != Param::Type::Float && p->type != Param::Type::Int)) return false;
  const double now = p->type == Param::Type::Float ? double(*static_cast<float*>(p->ptr)) : double(*static_cast<int*>(p->ptr));
  double v = now + delta;
  if (p->hi - p->lo == 360) v = p->lo + std::fmod(std::fmod(v - p->lo, 360.0) + 360.0, 360.0);
  v = std::clamp(v, p->lo, p->hi);
  if (p->type == Param::Type::Float) *static_cast<float*>(p->ptr) = float(v);
  else *static_cast<int*>(p->ptr) = int(std::lround(v));
  return true;
}

}  // namespace lab
