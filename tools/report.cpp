#include "tools/report.hpp"

#include <cctype>
#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>

#include "common/i18n/i18n.hpp"
#include "common/image/files.hpp"
#include "common/image/json.hpp"
#include "common/math/hash.hpp"

namespace fs = std::filesystem;

namespace lab::report {

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8 | (unsigned char)in[i + 2];
    out += t[v >> 18]; out += t[(v >> 12) & 63]; out += t[(v >> 6) & 63]; out += t[v & 63];
  }
  if (i + 1 == in.size()) {
    unsigned v = (unsigned char)in[i] << 16;
    out += t[v >> 18]; out += t[(v >> 12) & 63]; out += "==";
  } else if (i + 2 == in.size()) {
    unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8;
    out += t[v >> 18]; out += t[(v >> 12) & 63]; out += t[(v >> 6) & 63]; out += '=';
  }
  return out;
}

std::string htmlEscape(const std::string& raw) {
  // Valid UTF-8 (a folder name in another encoding becomes U+FFFD), and no control characters:
  // XML 1.0 allows none but tab, newline and carriage return, even escaped.
  // U+FFFE and U+FFFF are not XML characters either: one in a folder name made junit.xml
  // unparsable for the whole class (issue 44).
  const std::string s = validUtf8(raw);
  std::string o;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
      o += "\xEF\xBF\xBD";
      continue;
    }
    if (c == '\xEF' && i + 2 < s.size() && s[i + 1] == '\xBF' && (s[i + 2] == '\xBE' || s[i + 2] == '\xBF')) {
      o += "\xEF\xBF\xBD";
      i += 2;
      continue;
    }
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&#39;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string oneLine(const std::string& raw, size_t limit) {
  const std::string s = validUtf8(raw.size() > 4 * limit + 16 ? raw.substr(0, 4 * limit + 16) : raw);
  std::string o;
  size_t chars = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if ((c & 0xC0) == 0x80) { o += char(c); continue; }  // the rest of a character
    if (chars++ == limit) { o += "..."; break; }
    if (c == 0xC2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) < 0xA0) {
      // a C1 control (U+0080..U+009F: CSI among them, which terminals obey as ESC [)
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", static_cast<unsigned char>(s[++i]));
      o += b;
      continue;
    }
    if (c < 0x20 || c == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", c);
      o += b;
    } else {
      o += char(c);
    }
  }
  // a cut character (validUtf8 cut inside one) is mended by the next call's validUtf8: once more
  return validUtf8(o);
}

std::string csvField(const std::string& raw) {
  // A cell a spreadsheet would read as a formula (=, +, -, @, tab, CR first) is neutralised
  // with a leading apostrophe, as OWASP's CSV injection advice says. Control characters (a
  // folder name's ESC or BEL, which a terminal would obey) are written as \xNN.
  // C1 controls (U+0080..U+009F) as \uNNNN. A spreadsheet that splits on ';' (Romanian Excel)
  // or a tab sees a new cell after each: a cell holding one is quoted too, and a formula start
  // right after any separator is neutralised as the first one is (issue 44).
  const std::string u = validUtf8(raw);
  std::string s;
  for (size_t i = 0; i < u.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(u[i]);
    char b[8];
    if ((c < 0x20 && c != '\n') || c == 0x7f) {
      std::snprintf(b, sizeof b, "\\x%02x", c);
      s += b;
    } else if (c == 0xC2 && i + 1 < u.size() && static_cast<unsigned char>(u[i + 1]) < 0xA0) {
      std::snprintf(b, sizeof b, "\\u%04x", static_cast<unsigned char>(u[++i]));
      s += b;
    } else {
      if (std::string("=+-@").find(char(c)) != std::string::npos && !s.empty() && std::string(",;\n").find(s.back()) != std::string::npos)
        s += '\'';
      s += char(c);
    }
  }
  if (!s.empty() && std::string("=+-@\t\r").find(s[0]) != std::string::npos) s = "'" + s;
  if (s.find_first_of(",;\"\n\r") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

// A file name made of [A-Za-z0-9._-] for a student or a file. Names that had to change get the
// FNV-1a hash of the real name appended, so that "a b" and "a_b" (or two names in another
// script) never share an output file; the real name stays inside the file.
std::string safeName(const std::string& real) {
  // At most 100 bytes before the tag, so that "<name>-<tag>.json.tmp" (or a diff image's name)
  // stays far below a file system's 255.
  constexpr size_t kMax = 100;
  std::string s = real.substr(0, kMax);
  for (auto& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  if (s == real && !s.empty() && s != "." && s != ".." && s[0] != '.') return s;
  char tag[16];
  std::snprintf(tag, sizeof tag, "-%08x", unsigned(fnv1a(real) & 0xffffffffu));
  return s + tag;
}

namespace {
std::map<std::string, std::string>& studentNames() {
  static std::map<std::string, std::string> names;
  return names;
}
}  // namespace

void setStudentNames(std::vector<std::string> ids) {
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  auto& names = studentNames();
  names.clear();
  std::set<std::string> taken;
  for (const std::string& id : ids)  // unchanged names: distinct, as the ids are
    if (safeName(id) == id) names[id] = id, taken.insert(id);
  for (const std::string& id : ids) {
    if (names.count(id)) continue;
    const std::string base = safeName(id);
    std::string name = base;
    for (int n = 2; taken.count(name); ++n) name = base + "." + std::to_string(n);
    names[id] = name;
    taken.insert(name);
  }
}

std::string studentName(const std::string& id) {
  const auto& names = studentNames();
  const auto it = names.find(id);
  return it != names.end() ? it->second : safeName(id);
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

std::string joined(const std::vector<std::string>& items, const std::string& sep) {
  std::string s;
  for (const auto& x : items) s += (s.empty() ? "" : sep) + x;
  return s;
}

void writeText(const fs::path& p, const std::string& text) {
  if (const std::string e = writeFileAtomic(u8string(p), text); !e.empty()) throw std::runtime_error(e);
}

Csv::Csv(const std::vector<std::string>& header, bool excel) : sep_(excel ? ';' : ',') {
  if (excel) text_ = "\xEF\xBB\xBF";
  for (size_t i = 0; i < header.size(); ++i) text_ += (i ? std::string(1, sep_) : "") + header[i];
  text_ += "\n";
}

void Csv::row(const std::vector<std::string>& cells) {
  for (size_t i = 0; i < cells.size(); ++i) text_ += (i ? std::string(1, sep_) : "") + csvField(cells[i]);
  text_ += "\n";
}

void writeGradescope(const fs::path& out, const std::string& title, const std::vector<Student>& students) {
  Json all = Json::array();
  std::error_code ec;
  fs::create_directories(out / "gradescope", ec);
  for (const Student& s : students) {
    Json g{{"student", s.id}, {"score", 0}, {"max_score", 0}, {"tests", Json::array()}};
    double score = 0, max = 0;
    for (const Test& t : s.tests) {
      std::string output = t.verdict + ": " + t.reason;
      for (const auto& f : t.flags) output += " [flag: " + f + "]";
      g["tests"].push_back(Json{{"name", t.name}, {"score", t.score}, {"max_score", t.max},
                                {"status", t.verdict == "pass" ? "passed" : "failed"}, {"output", output}});
      score += t.score;
      max += t.max;
    }
    g["score"] = score;
    g["max_score"] = max;
    writeText(out / "gradescope" / (studentName(s.id) + ".json"), dumpJson(g, 2) + "\n");
    all.push_back(g);
  }
  Json results = Json::object();
  if (!title.empty()) results["assignment"] = title;
  results["students"] = all;
  writeText(out / "results.json", dumpJson(results, 2) + "\n");
}

std::string verdictWord(const std::string& verdict) {
  static const char* words[][2] = {{"pass", LAB_TEXT("pass")}, {"fail", LAB_TEXT("fail")}, {"error", LAB_TEXT("error")},
                                   {"missing", LAB_TEXT("missing")}, {"warn", LAB_TEXT("warn")}};
  for (const auto& w : words)
    if (verdict == w[0]) return tr(w[1]);
  return verdict;
}

std::string verdictPhrase(const std::string& verdict, int count) {
  if (verdict == "pass") return plural("{} pass", "{} pass", count);
  if (verdict == "fail") return plural("{} fail", "{} fail", count);
  if (verdict == "error") return plural("{} error", "{} error", count);
  if (verdict == "missing") return plural("{} missing", "{} missing", count);
  if (verdict == "warn") return plural("{} warn", "{} warn", count);
  return std::to_string(count) + " " + verdict;
}

std::string verdictCount(const std::string& verdict, int count) {
  return "<span class=\"" + verdict + "\">" + verdictPhrase(verdict, count) + "</span>";
}

std::string headings(std::initializer_list<std::string> cells) {
  std::string h;
  for (const std::string& c : cells) h += "<th>" + htmlEscape(c) + "</th>";
  return h;
}

std::string htmlHead(const std::string& title, const std::string& css) {
  return "<!DOCTYPE html>\n<html lang=\"" + language() + "\"><head><meta charset=\"utf-8\"><title>" + htmlEscape(title) +
         "</title>\n<style>body{font-family:sans-serif;margin:24px;color:#222}table{border-collapse:collapse;margin:8px 0 24px}"
         "td,th{border:1px solid #ccc;padding:4px 8px;text-align:left;font-size:14px;overflow-wrap:anywhere;max-width:40em;"
         "min-width:4.5em}th{background:#f0f0f0}.pass{color:#176c2c}.fail{color:#b3261e}.error,.missing{color:#8a5a00}" +
         css + "</style></head><body>\n<h1>" + htmlEscape(title) + "</h1>\n";
}

}  // namespace lab::report
