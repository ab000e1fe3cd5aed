#include "common/i18n/i18n.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace lab {

// The compiled catalogue, built in (generated from po/ro.po by cmake/EmbedBytes.cmake).
extern const unsigned char kRomanianMo[];
extern const unsigned long kRomanianMoSize;

namespace {
std::string& current() {
  static std::string lang = "en";
  return lang;
}
// The Romanian entries, read once from the built-in .mo on first use.
const std::unordered_map<std::string, std::string>& romanian() {
  static const std::unordered_map<std::string, std::string> table = [] {
    std::unordered_map<std::string, std::string> t;
    readMo(std::string(reinterpret_cast<const char*>(kRomanianMo), kRomanianMoSize),
           [](const std::string& id, const std::string& str, void* user) {
             // A plural entry's id is "singular\0plural", its text the forms joined by \0: kept
             // under the singular (tr() of it gives the first form).
             if (!id.empty() && !str.empty())
               (*static_cast<std::unordered_map<std::string, std::string>*>(user))[id.substr(0, id.find('\0'))] = str;
           },
           &t);
    return t;
  }();
  return table;
}
// "ro_RO.UTF-8" -> "ro"; "C", "POSIX", "" -> "".
std::string languageOf(const std::string& locale) {
  if (locale.empty() || locale == "C" || locale == "POSIX" || locale.rfind("C.", 0) == 0) return "";
  return locale.substr(0, locale.find_first_of("_.@"));
}
const char* systemGetenv(const char* name) { return std::getenv(name); }
}  // namespace

bool knownLanguage(const std::string& lang) { return lang == "en" || lang == "ro"; }

std::string languageFromEnvironment(const char* (*getenv)(const char*)) {
  if (!getenv) getenv = systemGetenv;
  auto var = [&](const char* name) {
    const char* v = getenv(name);
    return std::string(v ? v : "");
  };
  std::string locale;
  for (const char* name : {"LC_ALL", "LC_MESSAGES", "LANG"})
    if (!var(name).empty()) {
      locale = var(name);
      break;
    }
  const std::string fromLocale = languageOf(locale);
  if (fromLocale.empty()) return "en";  // the C locale: gettext ignores LANGUAGE too
  const std::string list = var("LANGUAGE");
  for (size_t at = 0; at <= list.size();) {
    const size_t end = std::min(list.find(':', at), list.size());
    const std::string one = languageOf(list.substr(at, end - at));
    if (knownLanguage(one)) return one;
    at = end + 1;
  }
  return fromLocale == "ro" ? "ro" : "en";
}

void setLanguage(const std::string& lang) {
  if (!knownLanguage(lang)) throw std::invalid_argument("unknown language '" + lang + "' (allowed: en, ro)");
  current() = lang;
}
const std::string& language() { return current(); }

std::string chooseLanguage(int argc, char** argv) {
  std::string lang;
  bool found = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--lang" && i + 1 < argc) lang = argv[++i], found = true;
    else if (a.rfind("--lang=", 0) == 0) lang = a.substr(7), found = true;
  }
  if (!found) lang = languageFromEnvironment();
  if (!knownLanguage(lang)) return "invalid --lang '" + lang + "' (allowed: en, ro)";
  setLanguage(lang);
  return "";
}

const char* tr(const char* msgid) {
  if (current() != "ro" || !msgid || !*msgid) return msgid;
  const auto& t = romanian();
  const auto it = t.find(msgid);
  return it == t.end() ? msgid : it->second.c_str();
}
std::string tr(const std::string& msgid) { return tr(msgid.c_str()); }

std::string romanianOf(const std::string& msgid) {
  const auto it = romanian().find(msgid);
  return it == romanian().end() ? msgid : it->second;
}

// Romanian puts "de" between a number and its noun from 20 on ("20 de pixeli", "101 pixeli"): the
// form romanianPluralForm calls 2. Only a whole number says so (a "2.5" or a name does not).
static bool takesDe(const std::string& value) {
  const size_t digits = value.size() - (!value.empty() && value[0] == '-');
  if (digits == 0 || digits > 18 || value.find_first_not_of("0123456789", value.size() - digits) != std::string::npos) return false;
  return romanianPluralForm(std::stoll(value)) == 2;
}

std::string fill(const std::string& pattern, std::initializer_list<std::string> values) {
  std::string out, last;
  auto v = values.begin();
  for (size_t at = 0; at < pattern.size();) {
    const size_t brace = pattern.find('{', at);
    if (brace == std::string::npos) {
      out += pattern.substr(at);
      break;
    }
    out += pattern.substr(at, brace - at);
    if (pattern.compare(brace, 2, "{}") == 0 && v != values.end()) {
      last = *v++;
      out += last;
      at = brace + 2;
    } else if (pattern.compare(brace, 4, "{de}") == 0) {  // a translation's "{} {de}pixeli"
      if (takesDe(last)) out += "de ";
      at = brace + 4;
    } else {
      out += '{';  // a brace of the text itself ("int p1[] = {150, 100}"), or a hole with no value left
      at = brace + 1;
    }
  }
  return out;
}

int romanianPluralForm(long long n) {
  // plural=(n==1 ? 0 : (n==0 || (n%100 > 0 && n%100 < 20)) ? 1 : 2), the header of po/ro.po.
  if (n < 0) n = -n;
  if (n == 1) return 0;
  return (n == 0 || (n % 100 > 0 && n % 100 < 20)) ? 1 : 2;
}

std::string plural(const char* singular, const char* pluralForm, long long n) {
  return plural(singular, pluralForm, n, std::to_string(n));
}

std::string plural(const char* singular, const char* pluralForm, long long n, const std::string& shown) {
  std::string pattern = n == 1 ? singular : pluralForm;
  if (current() == "ro") {
    const auto it = romanian().find(singular);
    if (it != romanian().end()) {
      std::vector<std::string> forms(1);  // the catalogue's forms, in Plural-Forms' order
      for (char c : it->second) {
        if (c == '\0') forms.emplace_back();
        else forms.back().push_back(c);
      }
      const size_t form = size_t(romanianPluralForm(n));
      if (form < forms.size() && !forms[form].empty()) pattern = forms[form];
    }
  }
  return fill(pattern, {shown});
}

bool readMo(const std::string& b, void (*entry)(const std::string&, const std::string&, void*), void* user) {
  // GNU .mo: magic, revision, N, offset of the original strings' table, of the translations'
  // table; each table N pairs (length, offset). Either byte order.
  if (b.size() < 28) return false;
  auto word = [&](size_t at, bool swap) -> uint32_t {
    uint32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return swap ? (v >> 24) | ((v >> 8) & 0xFF00u) | ((v << 8) & 0xFF0000u) | (v << 24) : v;
  };
  bool swap = false;
  if (word(0, false) != 0x950412deu) {
    if (word(0, true) != 0x950412deu) return false;
    swap = true;
  }
  const uint32_t n = word(8, swap), ids = word(12, swap), strs = word(16, swap);
  auto text = [&](uint32_t table, uint32_t i, std::string& out) {
    const size_t at = size_t(table) + size_t(i) * 8;
    if (at + 8 > b.size()) return false;
    const uint32_t len = word(at, swap), off = word(at + 4, swap);
    if (size_t(off) + len > b.size()) return false;
    out.assign(b.data() + off, len);
    return true;
  };
  for (uint32_t i = 0; i < n; ++i) {
    std::string id, str;
    if (!text(ids, i, id) || !text(strs, i, str)) return false;
    entry(id, str, user);
  }
  return true;
}

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string closestWord(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t bestD = std::string::npos;
  for (const std::string& c : candidates) {
    const size_t shorter = std::min(word.size(), c.size());
    const size_t allowed = std::max<size_t>(shorter >= 6 ? 2 : 1, shorter / 4);
    const size_t d = editDistance(word, c);
    if (d <= allowed && d < bestD) { bestD = d; best = c; }
  }
  return best;
}

}  // namespace lab
