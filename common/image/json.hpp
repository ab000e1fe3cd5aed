// A tiny JSON value and writer: enough for --json answers, labgrade's reports and metadata.
// (No JSON library is among the packaged dependencies; writing JSON is all we need.)
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace lab {

class Json {
public:
  enum class Kind { Null, Bool, Number, String, Array, Object };

  Json() = default;
  Json(std::nullptr_t) {}
  Json(bool b) : kind_(Kind::Bool), b_(b) {}
  Json(int v) : kind_(Kind::Number), n_(v) {}
  Json(long v) : kind_(Kind::Number), n_(double(v)) {}
  Json(long long v) : kind_(Kind::Number), n_(double(v)) {}
  Json(unsigned v) : kind_(Kind::Number), n_(v) {}
  Json(unsigned long v) : kind_(Kind::Number), n_(double(v)) {}
  Json(double v) : kind_(Kind::Number), n_(v) {}
  Json(float v) : kind_(Kind::Number), n_(v) {}
  Json(const char* s) : kind_(Kind::String), s_(s) {}
  Json(std::string s) : kind_(Kind::String), s_(std::move(s)) {}

  static Json array() { Json j; j.kind_ = Kind::Array; return j; }
  static Json object() { Json j; j.kind_ = Kind::Object; return j; }
  template <class T> static Json array(const std::vector<T>& v) {
    Json j = array();
    for (const auto& x : v) j.push(Json(x));
    return j;
  }

  Json& push(Json v) { kind_ = Kind::Array; a_.push_back(std::move(v)); return *this; }
  // Objects keep insertion order, so output reads in the order it was built.
  Json& set(const std::string& key, Json v);
  Json& operator[](const std::string& key);

  Kind kind() const { return kind_; }

  // indent < 0: one line.
  std::string dump(int indent = -1) const;

private:
  void write(std::string& out, int indent, int depth) const;
  Kind kind_ = Kind::Null;
  bool b_ = false;
  double n_ = 0;
  std::string s_;
  std::vector<Json> a_;
  std::vector<std::pair<std::string, Json>> o_;
};

std::string jsonEscape(const std::string& s);
// `s` with every byte that is not part of well-formed UTF-8 replaced by U+FFFD.
std::string validUtf8(const std::string& s);

}  // namespace lab
