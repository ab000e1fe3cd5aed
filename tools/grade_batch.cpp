#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/image/compare.hpp"
#include "tools/grade.hpp"
#include "tools/run_program.hpp"

namespace fs = std::filesystem;

namespace lab {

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
  const std::string s = validUtf8(raw);
  std::string o;
  for (char c : s) {
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
      o += "\xEF\xBF\xBD";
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

namespace {

struct Row {
  std::string student, chapter, scene, file;  // file: path inside the student's folder
  std::string verdict = "error", reason, matchedBy;
  std::vector<std::string> flags;  // evidence about a program's source (exported, embedded-data)
  fs::path fullPath;
  Json metrics;
  std::string diffPath;  // relative to --out
};

// A reference: its header read at the start (size), its pixels decoded by the first worker that
// needs them (a class that submits one chapter decodes that chapter's references only).
struct Reference {
  int width = 0, height = 0;
  CompareOptions options;
  std::string path;
  std::once_flag decoded;
  Image image;        // pixels and metadata, once decoded
  std::string error;  // why they could not be
};

// The reference's pixels: "" or the row's reason.
std::string decodePixels(Reference& ref) {
  std::call_once(ref.decoded, [&ref] {
    const ReadResult rr = readImage(ref.path, ref.image);
    if (!rr.ok) ref.error = "the reference '" + ref.path + "' is unreadable: " + rr.error;
  });
  return ref.error;
}

}  // namespace

namespace grade {

std::string oneLine(const std::string& raw, size_t limit) {
  const std::string s = validUtf8(raw.size() > 4 * limit + 16 ? raw.substr(0, 4 * limit + 16) : raw);
  std::string o;
  size_t chars = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if ((c & 0xC0) == 0x80) { o += char(c); continue; }  // the rest of a character
    if (chars++ == limit) { o += "..."; break; }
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
  std::string s;
  for (unsigned char c : validUtf8(raw)) {
    if ((c < 0x20 && c != '\n') || c == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", c);
      s += b;
    } else {
      s += char(c);
    }
  }
  if (!s.empty() && std::string("=+-@\t\r").find(s[0]) != std::string::npos) s = "'" + s;
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}


std::string readBytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void writeText(const fs::path& p, const std::string& text) {
  fs::path tmp = p;
  tmp += ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw std::runtime_error("cannot write '" + p.string() + "'");
    f << text;
    if (!f) throw std::runtime_error("cannot write '" + p.string() + "'");
  }
  fs::rename(tmp, p);
}

bool isInside(const fs::path& child, const fs::path& parent) {
  auto c = fs::weakly_canonical(child), p = fs::weakly_canonical(parent);
  auto ci = c.begin();
  for (auto pi = p.begin(); pi != p.end(); ++pi, ++ci)
    if (ci == c.end() || *ci != *pi) return false;
  return true;
}

uint64_t fnv1a(const std::string& s, uint64_t h) {
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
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

// The files under a student's folder, walked without following links; what cannot be graded
// (an unreadable folder, a link, a FIFO, a folder named like an image) is listed too, so that
// it becomes an error row instead of stopping the batch or vanishing.
void listFiles(const fs::path& dir, std::vector<fs::path>& files, std::vector<std::pair<fs::path, std::string>>& problems) {
  std::error_code ec;
  fs::directory_iterator it(dir, ec), end;
  if (ec) {
    problems.push_back({dir, "cannot read the folder: " + ec.message()});
    return;
  }
  std::vector<fs::path> entries;
  for (; it != end; it.increment(ec)) {
    if (ec) break;
    entries.push_back(it->path());
  }
  if (ec) problems.push_back({dir, "cannot read the whole folder: " + ec.message()});
  std::sort(entries.begin(), entries.end());
  for (const fs::path& p : entries) {
    const auto st = fs::symlink_status(p, ec);
    if (fs::is_symlink(st)) files.push_back(p);  // readImage says why it is not graded
    else if (fs::is_directory(st)) {
      if (p.extension() == ".png" || p.extension() == ".jpg") problems.push_back({p, "a folder named like an image"});
      listFiles(p, files, problems);
    } else {
      files.push_back(p);  // regular files, and FIFOs and sockets (readImage names them)
    }
  }
}

}  // namespace grade

using namespace grade;

namespace {
std::string xmlEscape(const std::string& s) { return htmlEscape(s); }
}  // namespace

namespace {
// SIGINT / SIGTERM during a batch: the workers finish the file in hand (its diff image is
// written whole, by rename) and take no other; nothing half-written stays behind.
volatile std::sig_atomic_t gStop = 0;
extern "C" void onStopSignal(int sig) { gStop = sig; }
}  // namespace

int gradeBatch(const BatchOptions& opt) {
  std::error_code ec;
  if (!fs::is_directory(opt.submissions, ec))
    throw std::invalid_argument("--submissions '" + opt.submissions + "' is not a folder");
  if (!fs::is_directory(opt.references, ec))
    throw std::invalid_argument("--references '" + opt.references + "' is not a folder");
  if (isInside(opt.out, opt.submissions))
    throw std::invalid_argument("--out '" + opt.out + "' is inside --submissions (it would be graded next time)");
  if (opt.jobs < 0 || opt.jobs > 256) throw std::invalid_argument("--jobs " + std::to_string(opt.jobs) + " (allowed: 1..256)");
  fs::create_directories(fs::path(opt.out) / "diffs", ec);
  if (ec) throw std::invalid_argument("cannot create --out '" + opt.out + "': " + ec.message());
  gStop = 0;  // from here on, SIGINT / SIGTERM stop the batch between files
  struct sigaction sa {}, oldInt {}, oldTerm {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &oldInt);
  sigaction(SIGTERM, &sa, &oldTerm);
  struct RestoreSignals {
    struct sigaction i, t;
    ~RestoreSignals() { sigaction(SIGINT, &i, nullptr); sigaction(SIGTERM, &t, nullptr); }
  } restore{oldInt, oldTerm};

  // References: <chapter>/<scene>.png, shared by every worker; their headers now, their pixels
  // when first needed.
  std::map<std::string, Reference> refs;  // "chapter/scene"
  for (const auto& ch : fs::directory_iterator(opt.references)) {
    if (!ch.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(ch.path())) {
      if (f.path().extension() != ".png") continue;
      Reference& r = refs[ch.path().filename().string() + "/" + f.path().stem().string()];
      r.path = f.path().string();
      Image header;
      ReadResult rr = probeImage(r.path, header);
      if (!rr.ok) throw std::runtime_error("reference '" + r.path + "' is unreadable: " + rr.error);
      r.width = header.width;
      r.height = header.height;
      if (const std::string tol = CompareOptions::fileFor(r.path); !tol.empty()) {
        std::string e = r.options.load(tol);
        if (!e.empty()) throw std::runtime_error(e);
      }
    }
  }
  if (refs.empty()) throw std::invalid_argument("--references '" + opt.references + "' holds no <chapter>/<scene>.png");

  // Every file in every student's folder is one row.
  std::vector<Row> rows;
  std::vector<std::string> students;
  std::vector<fs::directory_entry> top(fs::directory_iterator(opt.submissions), fs::directory_iterator());
  std::sort(top.begin(), top.end());
  for (const auto& s : top) {
    if (s.is_symlink()) {  // a link to someone else's folder (or to the references) is not graded
      Row r;
      r.student = s.path().filename().string();
      r.file = "";
      r.reason = "the student folder is a symbolic link (not graded: submit a real folder)";
      students.push_back(r.student);
      rows.push_back(r);
      continue;
    }
    if (!s.is_directory()) {
      Row r;
      r.student = "";
      r.file = s.path().filename().string();
      r.reason = "not inside a student's folder";
      rows.push_back(r);
      continue;
    }
    students.push_back(s.path().filename().string());
    std::vector<fs::path> files;
    std::vector<std::pair<fs::path, std::string>> problems;
    listFiles(s.path(), files, problems);
    for (const auto& [p, why] : problems) {
      Row r;
      r.student = students.back();
      r.file = fs::relative(p, s.path()).generic_string();
      r.reason = why;
      rows.push_back(r);
    }
    for (const auto& f : files) {
      Row r;
      r.student = students.back();
      r.file = fs::relative(f, s.path()).generic_string();
      r.fullPath = f;
      rows.push_back(r);
    }
  }

  // Grade, one worker per core.
  const unsigned jobs = opt.jobs > 0 ? unsigned(opt.jobs) : std::max(1u, std::thread::hardware_concurrency());
  std::atomic<size_t> next{0}, done{0};
  std::mutex ioMutex;
  auto t0 = std::chrono::steady_clock::now();
  auto lastReport = t0;
  // One file: its header first (format, channels, size, metadata), the pixels only when its
  // size is the reference's, then the comparator.
  auto gradeOne = [&](Row& r) {
    if (r.fullPath.empty()) return;
    Image img;
    if (grade::isProgramSource(r.fullPath.extension().string())) {
      // A program: <chapter>/<scene>.c, run at the scene's size (labgrade run), its picture graded.
      fs::path rel(r.file);
      const std::string key = rel.parent_path().filename().string() + "/" + rel.stem().string();
      if (!refs.count(key)) {
        r.reason = "no reference matches (a program is graded as <chapter>/<scene>.c, and " + key + " is no scene)";
        return;
      }
      r.chapter = key.substr(0, key.find('/'));
      r.scene = key.substr(key.find('/') + 1);
      r.matchedBy = "path";
      Reference& ref = refs.at(key);
      grade::RunOptions ro;
      ro.program = r.fullPath.string();
      ro.width = ref.width;
      ro.height = ref.height;
      ro.binDir = opt.binDir;
      ro.wallSeconds = opt.timeLimit;
      if (!grade::runForRow(ro, img, r.reason, &r.flags)) return;
      if (std::string e = decodePixels(ref); !e.empty()) { r.reason = e; return; }
      bool referenceBad = false;
      CompareResult cr = grade::compareProgramPicture(ref.image, img, ref.options, &referenceBad);
      if (referenceBad) {  // the reference's fault: an error row that names it
        r.reason = "the reference '" + ref.path + "' cannot be used: " + cr.reason;
        return;
      }
      r.metrics = toJson(cr);
      r.verdict = cr.verdict == CompareResult::Verdict::Fail ? "fail" : "pass";
      r.reason = grade::programReason(cr);
      if (cr.verdict != CompareResult::Verdict::Pass) {
        r.diffPath = "diffs/" + safeName(r.student) + "/" + safeName(r.chapter + "-" + r.scene + "-" + r.file) + ".png";
        fs::create_directories(fs::path(opt.out) / "diffs" / safeName(r.student));
        if (!writePng((fs::path(opt.out) / r.diffPath).string(), diffImage(ref.image, img, cr), PngSpeed::Fast).empty())
          r.diffPath.clear();
      }
      return;
    }
    ReadResult rr = probeImage(r.fullPath.string(), img);
    if (!rr.ok) {
      r.reason = rr.error;
      return;
    }
    // Match: the PNG's own metadata first, then the path <chapter>/<scene>.png.
    std::string key;
    auto ch = img.metadata.find("lab:chapter"), sc = img.metadata.find("lab:scene");
    if (ch != img.metadata.end() && sc != img.metadata.end() && refs.count(ch->second + "/" + sc->second)) {
      key = ch->second + "/" + sc->second;
      r.matchedBy = "metadata";
    } else {
      fs::path rel(r.file);
      std::string k2 = rel.parent_path().filename().string() + "/" + rel.stem().string();
      if (refs.count(k2)) { key = k2; r.matchedBy = "path"; }
    }
    if (key.empty()) {
      r.reason = "no reference matches (no lab:chapter/lab:scene metadata and the path is not <chapter>/<scene>.png)";
      return;
    }
    r.chapter = key.substr(0, key.find('/'));
    r.scene = key.substr(key.find('/') + 1);
    Reference& ref = refs.at(key);
    if (img.width != ref.width || img.height != ref.height) {
      // Decided from the headers (the comparator looks at the sizes first): no pixels
      // decoded, no diff image of mismatched sizes.
      Image header;
      header.width = ref.width;
      header.height = ref.height;
      const CompareResult cr = compareImages(header, img, ref.options);
      r.metrics = toJson(cr);
      r.verdict = "fail";
      r.reason = cr.reason;
      return;
    }
    rr = readImage(r.fullPath.string(), img);
    if (!rr.ok) {
      r.reason = rr.error;
      return;
    }
    if (std::string e = decodePixels(ref); !e.empty()) { r.reason = e; return; }
    CompareResult cr = compareImages(ref.image, img, ref.options);
    r.metrics = toJson(cr);
    r.verdict = cr.verdict == CompareResult::Verdict::Fail ? "fail" : "pass";
    r.reason = (cr.verdict == CompareResult::Verdict::Warn ? "warn: " : "") + cr.reason;
    if (!rr.note.empty()) r.reason += " [" + rr.note + "]";
    if (cr.verdict != CompareResult::Verdict::Pass) {
      r.diffPath = "diffs/" + safeName(r.student) + "/" + safeName(r.chapter + "-" + r.scene + "-" + r.file) + ".png";
      fs::create_directories(fs::path(opt.out) / "diffs" / safeName(r.student));
      std::string e = writePng((fs::path(opt.out) / r.diffPath).string(), diffImage(ref.image, img, cr), PngSpeed::Fast);
      if (!e.empty()) r.diffPath.clear();
    }
  };
  auto work = [&]() {
    for (size_t i = next++; i < rows.size() && !gStop; i = next++) {
      // One submission can cost only its own row, whatever goes wrong in grading it.
      try {
        gradeOne(rows[i]);
      } catch (const std::exception& e) {
        rows[i].verdict = "error";
        rows[i].reason = oneLine(std::string("cannot grade this file: ") + e.what());
      }
      size_t d = ++done;
      if (!opt.quiet) {
        std::lock_guard<std::mutex> lock(ioMutex);
        auto now = std::chrono::steady_clock::now();
        if (now - lastReport > std::chrono::seconds(1) || d == rows.size()) {
          lastReport = now;
          std::cerr << "labgrade: " << d << "/" << rows.size() << " files graded\n";
        }
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned i = 0; i < jobs; ++i) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  if (gStop) {
    std::cerr << "labgrade: interrupted (" << (gStop == SIGINT ? "SIGINT" : "SIGTERM") << ") after " << done.load() << " of "
              << rows.size() << " files: no grades written\n";
    return 128 + int(gStop);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // ---- Outputs ----
  const fs::path out(opt.out);
  int pass = 0, failN = 0, errorN = 0;
  for (const auto& r : rows) (r.verdict == "pass" ? pass : r.verdict == "fail" ? failN : errorN)++;

  auto flagsOf = [](const Row& r) {
    std::string f;
    for (const auto& x : r.flags) f += (f.empty() ? "" : "; ") + x;
    return f;
  };
  std::string csv = "student,chapter,scene,file,verdict,reason,matched_by,flags\n";
  for (const auto& r : rows)
    csv += csvField(r.student) + "," + csvField(r.chapter) + "," + csvField(r.scene) + "," + csvField(r.file) + "," +
           r.verdict + "," + csvField(r.reason) + "," + r.matchedBy + "," + csvField(flagsOf(r)) + "\n";
  writeText(out / "grades.csv", csv);

  Json all = Json::object();
  all.set("submissions", opt.submissions).set("references", opt.references);
  all.set("summary", Json::object().set("files", (long long)rows.size()).set("pass", pass).set("fail", failN).set("error", errorN).set("seconds", seconds));
  Json arr = Json::array();
  for (const auto& r : rows) {
    Json j = Json::object();
    j.set("student", r.student).set("chapter", r.chapter).set("scene", r.scene).set("file", r.file);
    j.set("verdict", r.verdict).set("reason", r.reason).set("matched_by", r.matchedBy);
    if (!r.flags.empty()) j.set("flags", flagsOf(r));
    if (!r.diffPath.empty()) j.set("diff", r.diffPath);
    if (r.metrics.kind() != Json::Kind::Null) j.set("metrics", r.metrics);
    arr.push(j);
  }
  all.set("rows", arr);
  writeText(out / "grades.json", all.dump(2) + "\n");

  // JUnit XML: one suite per student, one case per file.
  std::map<std::string, std::vector<const Row*>> byStudent;
  for (const auto& r : rows) byStudent[r.student].push_back(&r);
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"labgrade\" tests=\"" +
                    std::to_string(rows.size()) + "\" failures=\"" + std::to_string(failN) + "\" errors=\"" +
                    std::to_string(errorN) + "\">\n";
  for (const auto& [student, list] : byStudent) {
    int f = 0, e = 0;
    for (auto* r : list) { f += r->verdict == "fail"; e += r->verdict == "error"; }
    xml += "  <testsuite name=\"" + xmlEscape(student.empty() ? "(no student)" : student) + "\" tests=\"" +
           std::to_string(list.size()) + "\" failures=\"" + std::to_string(f) + "\" errors=\"" + std::to_string(e) + "\">\n";
    for (auto* r : list) {
      std::string name = r->chapter.empty() ? r->file : r->chapter + "/" + r->scene + " (" + r->file + ")";
      xml += "    <testcase classname=\"" + xmlEscape(student) + "\" name=\"" + xmlEscape(name) + "\"";
      if (r->verdict == "pass") xml += "/>\n";
      else xml += ">\n      <" + std::string(r->verdict == "fail" ? "failure" : "error") + " message=\"" +
                  xmlEscape(r->reason) + "\"/>\n    </testcase>\n";
    }
    xml += "  </testsuite>\n";
  }
  xml += "</testsuites>\n";
  writeText(out / "junit.xml", xml);

  // Gradescope-style results: one point per passed screenshot.
  Json gs = Json::object();
  Json gsStudents = Json::array();
  fs::create_directories(out / "gradescope");
  for (const auto& [student, list] : byStudent) {
    if (student.empty()) continue;
    Json s = Json::object();
    Json tests = Json::array();
    int score = 0;
    for (auto* r : list) {
      score += r->verdict == "pass";
      Json t = Json::object();
      t.set("name", r->chapter.empty() ? r->file : r->chapter + "/" + r->scene);
      t.set("score", r->verdict == "pass" ? 1 : 0).set("max_score", 1);
      std::string output = r->verdict + ": " + r->reason;
      for (const auto& f : r->flags) output += " [flag: " + f + "]";
      t.set("status", r->verdict == "pass" ? "passed" : "failed").set("output", output);
      tests.push(t);
    }
    s.set("score", score).set("max_score", (long long)list.size()).set("tests", tests);
    writeText(out / "gradescope" / (safeName(student) + ".json"), s.dump(2) + "\n");
    Json entry = Json::object();
    entry.set("student", student).set("score", score).set("max_score", (long long)list.size()).set("tests", tests);
    gsStudents.push(entry);
  }
  gs.set("students", gsStudents);
  writeText(out / "results.json", gs.dump(2) + "\n");

  // report.html: self-contained (styles inline, diff images embedded as data: URIs).
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>labgrade report</title>\n<style>\n"
       "body{font-family:sans-serif;margin:24px;color:#222}table{border-collapse:collapse;margin:8px 0 24px}"
       "td,th{border:1px solid #ccc;padding:4px 8px;text-align:left;font-size:14px;overflow-wrap:anywhere;max-width:40em;min-width:4.5em}th{background:#f0f0f0}"
       ".pass{color:#176c2c;font-weight:bold}.fail{color:#b3261e;font-weight:bold}.error{color:#8a5a00;font-weight:bold}"
       "img{max-width:100%;border:1px solid #999}.failure{margin:16px 0 32px}.legend span{padding:0 6px}"
       "</style></head><body>\n<h1>labgrade report</h1>\n";
  char sum[256];
  std::snprintf(sum, sizeof sum, "<p>%zu files from %zu students: <span class=\"pass\">%d pass</span>, "
                "<span class=\"fail\">%d fail</span>, <span class=\"error\">%d error</span> (graded in %.2f s).</p>\n",
                rows.size(), students.size(), pass, failN, errorN, seconds);
  h += sum;
  h += "<p>Scores are out of the files each student submitted, not out of what was asked: grade with "
       "<code>labgrade batch --assignment FILE</code> for that.</p>\n";
  h += "<h2>Students</h2>\n<table><tr><th>student</th><th>pass</th><th>fail</th><th>error</th><th>score</th></tr>\n";
  for (const auto& [student, list] : byStudent) {
    int p = 0, f = 0, e = 0;
    for (auto* r : list) { p += r->verdict == "pass"; f += r->verdict == "fail"; e += r->verdict == "error"; }
    h += "<tr><td>" + htmlEscape(student.empty() ? "(no student)" : student) + "</td><td>" + std::to_string(p) +
         "</td><td>" + std::to_string(f) + "</td><td>" + std::to_string(e) + "</td><td>" + std::to_string(p) + "/" +
         std::to_string(list.size()) + "</td></tr>\n";
  }
  h += "</table>\n<h2>Scenes</h2>\n<table><tr><th>chapter/scene</th><th>pass</th><th>fail</th></tr>\n";
  std::map<std::string, std::pair<int, int>> byScene;
  for (const auto& r : rows)
    if (!r.chapter.empty()) (r.verdict == "pass" ? byScene[r.chapter + "/" + r.scene].first : byScene[r.chapter + "/" + r.scene].second)++;
  for (const auto& [k, v] : byScene)
    h += "<tr><td>" + htmlEscape(k) + "</td><td>" + std::to_string(v.first) + "</td><td>" + std::to_string(v.second) + "</td></tr>\n";
  h += "</table>\n<h2>Every file</h2>\n<table><tr><th>student</th><th>file</th><th>scene</th><th>verdict</th><th>reason</th><th>flags</th></tr>\n";
  for (const auto& r : rows)
    h += "<tr><td>" + htmlEscape(r.student) + "</td><td>" + htmlEscape(r.file) + "</td><td>" +
         htmlEscape(r.chapter.empty() ? "" : r.chapter + "/" + r.scene) + "</td><td class=\"" + r.verdict + "\">" +
         r.verdict + "</td><td>" + htmlEscape(r.reason) + "</td><td>" + htmlEscape(flagsOf(r)) + "</td></tr>\n";
  h += "</table>\n<h2>Failures</h2>\n<p class=\"legend\">Each image: reference | submission | difference "
       "(<span style=\"color:#e60000\">red</span>: brighter than the reference, "
       "<span style=\"color:#003cff\">blue</span>: darker, <span style=\"color:#c9a400\">yellow</span>: forgiven "
       "edge differences, <span style=\"color:#c800c8\">magenta</span> boxes: clusters).</p>\n";
  // The first kInlined diff images are embedded (the page stands alone); the rest are linked
  // from diffs/, so that a class of thousands of failures stays a page a browser opens.
  constexpr int kInlined = 60;
  int inlined = 0, linked = 0;
  for (const auto& r : rows) {
    if (r.diffPath.empty()) continue;
    const std::string title = "<h3>" + htmlEscape(r.student) + ": " + htmlEscape(r.chapter + "/" + r.scene) + " (" +
                              htmlEscape(r.file) + ")</h3><p>" + htmlEscape(r.reason) + "</p>";
    if (inlined < kInlined) {
      ++inlined;
      h += "<div class=\"failure\">" + title + "<img alt=\"reference, submission and difference\" src=\"data:image/png;base64," +
           base64(readBytes(out / r.diffPath)) + "\"></div>\n";
    } else {
      if (linked++ == 0)
        h += "<h3>More failures</h3><p>Beyond the first " + std::to_string(kInlined) +
             ", each diff image is linked (the files are in diffs/ beside this page).</p>\n<ul>\n";
      h += "<li><a href=\"" + htmlEscape(r.diffPath) + "\">" + htmlEscape(r.student) + ": " + htmlEscape(r.chapter + "/" + r.scene) +
           " (" + htmlEscape(r.file) + ")</a>: " + htmlEscape(r.reason) + "</li>\n";
    }
  }
  if (linked) h += "</ul>\n";
  h += "</body></html>\n";
  writeText(out / "report.html", h);

  std::cout << "labgrade: " << rows.size() << " files, " << pass << " pass, " << failN << " fail, " << errorN
            << " error; wrote " << (out / "grades.csv").string() << ", grades.json, junit.xml, results.json, report.html\n"
            << "labgrade: scores are out of the files submitted; to score out of what was asked, grade with --assignment FILE\n";
  return (failN || errorN) ? 1 : 0;
}

}  // namespace lab
