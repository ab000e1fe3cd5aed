#include "tools/roster.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>

#include "common/i18n/i18n.hpp"
#include "common/image/files.hpp"
#include "tools/grade.hpp"
#include "tools/report.hpp"

namespace lab::grade {
using namespace report;

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& what) { throw std::invalid_argument(file + ": " + what); }

// One CSV record's fields (RFC 4180: quotes, doubled quotes, separators inside quotes). The
// separator is the header's: ',' or, as Excel writes CSV in a Romanian locale, ';' (or a tab).
std::vector<std::string> csvRecord(const std::string& line, char sep = ',') {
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
    } else if (c == sep) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// The separator a header row uses: the most frequent of ',', ';' and tab outside quotes (',' when
// none: a one-column file).
char separatorOf(const std::string& header) {
  int n[3] = {0, 0, 0};
  bool quoted = false;
  for (char c : header) {
    if (c == '"') quoted = !quoted;
    else if (!quoted) n[0] += c == ',', n[1] += c == ';', n[2] += c == '\t';
  }
  if (n[1] > n[0] && n[1] >= n[2]) return ';';
  if (n[2] > n[0] && n[2] > n[1]) return '\t';
  return ',';
}

// Windows-1250, what Excel in a Romanian Windows saves as "CSV" (ş ţ ă â î as single bytes):
// the code points of bytes 0x80..0xFF (U+FFFD where the code page has none).
const char16_t kCp1250[128] = {0x20AC,0xFFFD,0x201A,0xFFFD,0x201E,0x2026,0x2020,0x2021,0xFFFD,0x2030,0x0160,0x2039,0x015A,0x0164,0x017D,0x0179,0xFFFD,0x2018,0x2019,0x201C,0x201D,0x2022,0x2013,0x2014,0xFFFD,0x2122,0x0161,0x203A,0x015B,0x0165,0x017E,0x017A,0x00A0,0x02C7,0x02D8,0x0141,0x00A4,0x0104,0x00A6,0x00A7,0x00A8,0x00A9,0x015E,0x00AB,0x00AC,0x00AD,0x00AE,0x017B,0x00B0,0x00B1,0x02DB,0x0142,0x00B4,0x00B5,0x00B6,0x00B7,0x00B8,0x0105,0x015F,0x00BB,0x013D,0x02DD,0x013E,0x017C,0x0154,0x00C1,0x00C2,0x0102,0x00C4,0x0139,0x0106,0x00C7,0x010C,0x00C9,0x0118,0x00CB,0x011A,0x00CD,0x00CE,0x010E,0x0110,0x0143,0x0147,0x00D3,0x00D4,0x0150,0x00D6,0x00D7,0x0158,0x016E,0x00DA,0x0170,0x00DC,0x00DD,0x0162,0x00DF,0x0155,0x00E1,0x00E2,0x0103,0x00E4,0x013A,0x0107,0x00E7,0x010D,0x00E9,0x0119,0x00EB,0x011B,0x00ED,0x00EE,0x010F,0x0111,0x0144,0x0148,0x00F3,0x00F4,0x0151,0x00F6,0x00F7,0x0159,0x016F,0x00FA,0x0171,0x00FC,0x00FD,0x0163,0x02D9};

std::string fromCp1250(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    const unsigned cp = c < 0x80 ? c : kCp1250[c - 0x80];
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | cp >> 6);
      out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xE0 | cp >> 12);
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    }
  }
  return out;
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}


}  // namespace

std::vector<RosterEntry> loadRoster(const std::string& path, std::vector<std::string>* notes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, tr("the roster is not a readable file"));
  if (std::filesystem::file_size(path, ec) > (4u << 20)) fail(path, tr("the roster is larger than 4 MB"));
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The encoding as Excel saves it: UTF-8 with a BOM, UTF-8, or (not UTF-8) Windows-1250.
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    text = text.substr(3);
  } else if (validUtf8(text) != text) {
    text = fromCp1250(text);
    if (notes) notes->push_back(fill(tr("roster {}: not UTF-8, read as Windows-1250 (Excel's 'CSV' in a Romanian Windows); check the names with diacritics"), {oneLine(path, 200)}));
  }
  std::vector<std::string> lines;
  {
    std::istringstream is(text);
    for (std::string l; std::getline(is, l);) lines.push_back(l);
  }
  std::vector<RosterEntry> roster;
  const char sep = lines.empty() ? ',' : separatorOf(lines[0]);
  std::vector<std::string> head = lines.empty() ? std::vector<std::string>{} : csvRecord(lines[0], sep);
  for (auto& h : head) h = lowerAscii(trim(h));
  const auto col = [&](const char* name) {
    const auto it = std::find(head.begin(), head.end(), name);
    return it == head.end() ? -1 : int(it - head.begin());
  };
  const int sc = col("student"), nc = col("name"), ec2 = col("email");
  if (sc < 0 && head.size() > 1)  // a header of several columns, none of them 'student'
    fail(path, fill(tr("its header row '{}' has no 'student' column (the column of the students' ids; name and email are optional)"),
                    {oneLine(lines[0], 120)}));
  if (sc >= 0) {  // CSV
    if (notes && sep != ',') notes->push_back(fill(tr("roster {}: columns separated by '{}'"), {oneLine(path, 200), sep == ';' ? ";" : "tab"}));
    for (size_t i = 1; i < lines.size(); ++i) {
      if (trim(lines[i]).empty()) continue;
      const auto f = csvRecord(lines[i], sep);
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

std::string nameWords(const std::string& s) {
  std::vector<std::string> words(1);
  for (char c : s) {
    if (c == ' ' || c == '_' || c == '-' || c == '.' || c == '\t' || c == ',') {
      if (!words.back().empty()) words.emplace_back();
    } else {
      words.back() += c;
    }
  }
  if (words.back().empty()) words.pop_back();
  for (auto& w : words) w = foldName(w);
  std::sort(words.begin(), words.end());
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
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
  // Their email, as Gradescope names a submitter (issue 46: the same student's variant by email and
  // by id must be one): an email is one student's.
  if (folder.find('@') != std::string::npos)
    for (size_t i = 0; i < roster.size(); ++i)
      if (!roster[i].email.empty() && lowerAscii(roster[i].email) == lowerAscii(folder)) {
        m.entry = int(i);
        return m;
      }
  const std::string f = foldName(folder), words = nameWords(folder);
  for (size_t i = 0; i < roster.size(); ++i)
    if (!f.empty() && (foldName(roster[i].id) == f || (!roster[i].name.empty() && foldName(roster[i].name) == f) ||
                       // surname first, as the catalogue lists names ("Bîrsan Ana-Maria", "Popa_Andrei")
                       (!roster[i].name.empty() && words.find(' ') != std::string::npos && nameWords(roster[i].name) == words)))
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
      const size_t d = editDistance(f, g), allowed = std::max<size_t>(1, std::min(f.size(), g.size()) / 4);
      if (d <= allowed && d < best) {
        best = d;
        m.closest = int(i);
      }
    }
  return m;
}

}  // namespace lab::grade
