#include "common/image/json.hpp"

#include <cmath>
#include <cstdio>

namespace lab {

Json& Json::set(const std::string& key, Json v) {
  (*this)[key] = std::move(v);
  return *this;
}

Json& Json::operator[](const std::string& key) {
  kind_ = Kind::Object;
  for (auto& m : o_)
    if (m.first == key) return m.second;
  o_.emplace_back(key, Json());
  return o_.back().second;
}

std::string validUtf8(const std::string& s) {
  // Well-formed UTF-8 (RFC 3629: no overlongs, no surrogates, at most U+10FFFF) is kept; every
  // other byte becomes U+FFFD, so a folder name in another encoding cannot make the file invalid.
  std::string out;
  out.reserve(s.size());
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const size_t n = s.size();
  for (size_t i = 0; i < n;) {
    const unsigned c = p[i];
    size_t len = c < 0x80 ? 1 : (c >= 0xC2 && c <= 0xDF) ? 2 : (c >= 0xE0 && c <= 0xEF) ? 3 : (c >= 0xF0 && c <= 0xF4) ? 4 : 0;
    bool ok = len > 0 && i + len <= n;
    for (size_t k = 1; ok && k < len; ++k) ok = (p[i + k] & 0xC0) == 0x80;
    if (ok && len == 3) ok = !(c == 0xE0 && p[i + 1] < 0xA0) && !(c == 0xED && p[i + 1] >= 0xA0);
    if (ok && len == 4) ok = !(c == 0xF0 && p[i + 1] < 0x90) && !(c == 0xF4 && p[i + 1] >= 0x90);
    if (ok) {
      out.append(s, i, len);
      i += len;
    } else {
      out += "\xEF\xBF\xBD";
      ++i;
    }
  }
  return out;
}

std::string jsonEscape(const std::string& raw) {
  const std::string s = validUtf8(raw);
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += char(c);
        }
    }
  }
  return out + "\"";
}

static void newline(std::string& out, int indent, int depth) {
  if (indent < 0) return;
  out += '\n';
  out.append(size_t(indent * depth), ' ');
}

void Json::write(std::string& out, int indent, int depth) const {
  switch (kind_) {
    case Kind::Null: out += "null"; break;
    case Kind::Bool: out += b_ ? "true" : "false"; break;
    case Kind::Number: {
      if (!std::isfinite(n_)) { out += "null"; break; }
      if (n_ == 0) { out += "0"; break; }  // never "-0"
      char buf[32];
      if (n_ == std::floor(n_) && std::fabs(n_) < 1e15)
        std::snprintf(buf, sizeof buf, "%.0f", n_);
      else
        std::snprintf(buf, sizeof buf, "%.10g", n_);
      out += buf;
      break;
    }
    case Kind::String: out += jsonEscape(s_); break;
    case Kind::Array:
      out += '[';
      for (size_t i = 0; i < a_.size(); ++i) {
        if (i) out += indent < 0 ? ", " : ",";
        newline(out, indent, depth + 1);
        a_[i].write(out, indent, depth + 1);
      }
      if (!a_.empty()) newline(out, indent, depth);
      out += ']';
      break;
    case Kind::Object:
      out += '{';
      for (size_t i = 0; i < o_.size(); ++i) {
        if (i) out += indent < 0 ? ", " : ",";
        newline(out, indent, depth + 1);
        out += jsonEscape(o_[i].first);
        out += ": ";
        o_[i].second.write(out, indent, depth + 1);
      }
      if (!o_.empty()) newline(out, indent, depth);
      out += '}';
      break;
  }
}

std::string Json::dump(int indent) const {
  std::string out;
  write(out, indent, 0);
  return out;
}

}  // namespace lab
