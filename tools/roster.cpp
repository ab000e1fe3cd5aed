#include "tools/roster.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "common/i18n/i18n.hpp"
#include "tools/grade.hpp"
#include "tools/report.hpp"

namespace lab::grade {
using namespace report;

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& what) { throw std::invalid_argument(file + ": " + what); }

// One CSV record's fields (RFC 4180: quotes, doubled quotes, commas inside quotes).
std::vector<std::string> csvRecord(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') { out.back() += '"'; ++i; }
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// Levenshtein distance, for "did you mean".
size_t distance(const std::string& a, const std::string& b) {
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

}  // namespace

std::vector<RosterEntry> loadRoster(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, tr("the roster is not a readable file"));
  if (std::filesystem::file_size(path, ec) > (4u << 20)) fail(path, tr("the roster is larger than 4 MB"));
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  if (!lines.empty() && lines[0].compare(0, 3, "\xEF\xBB\xBF") == 0) lines[0] = lines[0].substr(3);  // a spreadsheet's BOM
  std::vector<RosterEntry> roster;
  std::vector<std::string> head = lines.empty() ? std::vector<std::string>{} : csvRecord(lines[0]);
  for (auto& h : head) h = lowerAscii(trim(h));
  const auto col = [&](const char* name) {
    const auto it = std::find(head.begin(), head.end(), name);
    return it == head.end() ? -1 : int(it - head.begin());
  };
  const int sc = col("student"), nc = col("name"), ec2 = col("email");
  if (sc >= 0) {  // CSV
    for (size_t i = 1; i < lines.size(); ++i) {
      if (trim(lines[i]).empty()) continue;
      const auto f = csvRecord(lines[i]);
      RosterEntry e;
      e.id = sc < int(f.size()) ? trim(f[size_t(sc)]) : "";
      if (nc >= 0 && nc < int(f.size())) e.name = trim(f[size_t(nc)]);
      if (ec2 >= 0 && ec2 < int(f.size())) e.email = trim(f[size_t(ec2)]);
      if (e.id.empty()) fail(path, fill(tr("line {} has no student id"), {std::to_string(i + 1)}));
      roster.push_back(e);
    }
  } else {  // one id per line
    if (lines.size() == 1 && lines[0].find(',') != std::string::npos)
      fail(path, tr("a CSV roster needs a header row with a 'student' column"));
    for (size_t i = 0; i < lines.size(); ++i) {
      const std::string id = trim(lines[i]);
      if (id.empty() || id[0] == '#') continue;
      if (id.find(',') != std::string::npos)
        fail(path, fill(tr("line {} holds a comma: a CSV roster needs a header row with a 'student' column"), {std::to_string(i + 1)}));
      roster.push_back({id, "", ""});
    }
  }
  if (roster.empty()) fail(path, tr("the roster lists no student"));
  std::map<std::string, size_t> seen;
  for (size_t i = 0; i < roster.size(); ++i)
    if (!seen.emplace(roster[i].id, i).second) fail(path, fill(tr("student '{}' is listed twice"), {oneLine(roster[i].id, 80)}));
  return roster;
}

std::string foldName(const std::string& s) {
  // The Latin letters with diacritics of Romanian and its neighbours, by code point.
  static const std::map<unsigned, char> base = {
      {0xE0, 'a'}, {0xE1, 'a'}, {0xE2, 'a'}, {0xE3, 'a'}, {0xE4, 'a'}, {0xE5, 'a'}, {0x101, 'a'}, {0x103, 'a'}, {0x105, 'a'},
      {0xE7, 'c'}, {0x107, 'c'}, {0x10D, 'c'}, {0x10F, 'd'}, {0x111, 'd'},
      {0xE8, 'e'}, {0xE9, 'e'}, {0xEA, 'e'}, {0xEB, 'e'}, {0x113, 'e'}, {0x119, 'e'}, {0x11B, 'e'}, {0x11F, 'g'},
      {0xEC, 'i'}, {0xED, 'i'}, {0xEE, 'i'}, {0xEF, 'i'}, {0x12B, 'i'}, {0x12F, 'i'}, {0x131, 'i'}, {0x142, 'l'},
      {0xF1, 'n'}, {0x144, 'n'}, {0x148, 'n'}, {0xF2, 'o'}, {0xF3, 'o'}, {0xF4, 'o'}, {0xF5, 'o'}, {0xF6, 'o'},
      {0xF8, 'o'}, {0x14D, 'o'}, {0x151, 'o'}, {0x159, 'r'}, {0x15B, 's'}, {0x15F, 's'}, {0x161, 's'}, {0x219, 's'},
      {0xDF, 's'}, {0x163, 't'}, {0x165, 't'}, {0x21B, 't'}, {0xF9, 'u'}, {0xFA, 'u'}, {0xFB, 'u'}, {0xFC, 'u'},
      {0x16B, 'u'}, {0x16F, 'u'}, {0x171, 'u'}, {0xFD, 'y'}, {0xFF, 'y'}, {0x17A, 'z'}, {0x17C, 'z'}, {0x17E, 'z'}};
  std::string out;
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    unsigned cp = c;
    size_t n = 1;
    if (c >= 0xC0 && c < 0xE0 && i + 1 < s.size()) { cp = (c & 0x1Fu) << 6 | (static_cast<unsigned char>(s[i + 1]) & 0x3Fu); n = 2; }
    else if (c >= 0xE0 && c < 0xF0 && i + 2 < s.size()) {
      cp = (c & 0x0Fu) << 12 | (static_cast<unsigned char>(s[i + 1]) & 0x3Fu) << 6 | (static_cast<unsigned char>(s[i + 2]) & 0x3Fu);
      n = 3;
    } else if (c >= 0xF0) n = std::min<size_t>(4, s.size() - i);
    i += n;
    if (cp < 0x80) {
      if (cp == ' ' || cp == '.' || cp == '_' || cp == '-' || cp == '\t') continue;
      out += char(std::tolower(int(cp)));
      continue;
    }
    // an upper-case letter of Latin-1 (0xC0..0xDE) or of Latin Extended-A / Romanian's S, T comma
    unsigned low = cp;
    if (cp >= 0xC0 && cp <= 0xDE && cp != 0xD7) low = cp + 0x20;
    else if ((cp >= 0x139 && cp <= 0x148) || (cp >= 0x179 && cp <= 0x17E)) low = cp % 2 ? cp + 1 : cp;  // odd: upper
    else if ((cp >= 0x100 && cp <= 0x17F && cp % 2 == 0 && cp != 0x130) || cp == 0x218 || cp == 0x21A) low = cp + 1;
    else if (cp == 0x130) low = 0x131;
    const auto it = base.find(low);
    if (it != base.end()) out += it->second;
    else out += s.substr(i - n, n);  // another script: kept as it is
  }
  return out;
}

std::string lowerAscii(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

FolderMatch matchFolder(const std::vector<RosterEntry>& roster, const std::string& folder) {
  FolderMatch m;
  for (size_t i = 0; i < roster.size(); ++i)
    if (roster[i].id == folder) {
      m.entry = int(i);
      m.exact = true;
      return m;
    }
  const std::string f = foldName(folder);
  for (size_t i = 0; i < roster.size(); ++i)
    if (!f.empty() && (foldName(roster[i].id) == f || (!roster[i].name.empty() && foldName(roster[i].name) == f)))
      m.several.push_back(int(i));
  if (m.several.size() == 1) {
    m.entry = m.several.front();
    m.several.clear();
    return m;
  }
  if (!m.several.empty()) return m;
  // Not on the roster: the closest id or name, when it is close (a typo, a letter or two).
  size_t best = std::string::npos;
  for (size_t i = 0; i < roster.size(); ++i)
    for (const std::string& s : {roster[i].id, roster[i].name}) {
      if (s.empty()) continue;
      const std::string g = foldName(s);
      const size_t d = distance(f, g), allowed = std::max<size_t>(1, std::min(f.size(), g.size()) / 4);
      if (d <= allowed && d < best) {
        best = d;
        m.closest = int(i);
      }
    }
  return m;
}

}  // namespace lab::grade
