// labgrade batch: every file of every student's folder graded against the reference of its
// scene (its metadata, else its path <chapter>/<scene>.png or .c), one row each; the files it
// writes are batch_report.cpp's.
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <map>
#include <mutex>
#include <stdexcept>

#include "common/image/compare.hpp"
#include "common/i18n/i18n.hpp"
#include "tools/batch.hpp"
#include "tools/report.hpp"
#include "tools/run_program.hpp"

namespace fs = std::filesystem;

namespace lab {
using namespace grade;
using namespace report;
using batch::Row;

namespace {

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
using References = std::map<std::string, Reference>;  // "chapter/scene"

// The reference's pixels: "" or the row's reason.
std::string decodePixels(Reference& ref) {
  std::call_once(ref.decoded, [&ref] {
    const ReadResult rr = readImage(ref.path, ref.image);
    if (!rr.ok) ref.error = fill(tr("the reference '{}' is unreadable: {}"), {ref.path, rr.error});
  });
  return ref.error;
}

// SIGINT / SIGTERM during a batch: the workers finish the file in hand (its diff image is
// written whole, by rename) and take no other; nothing half-written stays behind.
volatile std::sig_atomic_t gStop = 0;
extern "C" void onStopSignal(int sig) { gStop = sig; }
struct StopOnSignals {
  struct sigaction oldInt {}, oldTerm {};
  StopOnSignals() {
    gStop = 0;
    struct sigaction sa {};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &oldInt);
    sigaction(SIGTERM, &sa, &oldTerm);
  }
  ~StopOnSignals() {
    sigaction(SIGINT, &oldInt, nullptr);
    sigaction(SIGTERM, &oldTerm, nullptr);
  }
};

void checkOptions(const BatchOptions& opt) {
  std::error_code ec;
  if (!fs::is_directory(opt.submissions, ec))
    throw std::invalid_argument(fill(tr("--submissions '{}' is not a folder"), {opt.submissions}));
  if (!fs::is_directory(opt.references, ec))
    throw std::invalid_argument(fill(tr("--references '{}' is not a folder"), {opt.references}));
  if (isInside(opt.out, opt.submissions))
    throw std::invalid_argument("--out '" + opt.out + "' is inside --submissions (it would be graded next time)");
  if (opt.jobs < 0 || opt.jobs > 256) throw std::invalid_argument(fill(tr("--jobs {} (allowed: 1..256)"), {std::to_string(opt.jobs)}));
  fs::create_directories(fs::path(opt.out) / "diffs", ec);
  if (ec) throw std::invalid_argument(fill(tr("cannot create --out '{}': {}"), {opt.out, ec.message()}));
}

// References: <chapter>/<scene>.png, shared by every worker; their headers now, their pixels
// when first needed.
void loadReferences(const std::string& dir, References& refs) {
  for (const auto& ch : fs::directory_iterator(dir)) {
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
  if (refs.empty()) throw std::invalid_argument("--references '" + dir + "' holds no <chapter>/<scene>.png");
}

// Every file in every student's folder is one row; so is every problem found on the way (a
// student folder that is a link, a file outside any student's folder, an unreadable folder).
std::vector<Row> listRows(const fs::path& submissions, std::vector<std::string>& students) {
  std::vector<Row> rows;
  auto problem = [&](const std::string& student, const std::string& file, const std::string& why) {
    Row r;
    r.student = student;
    r.file = file;
    r.reason = why;
    rows.push_back(r);
  };
  std::vector<fs::directory_entry> top{fs::directory_iterator(submissions), fs::directory_iterator()};
  std::sort(top.begin(), top.end());
  for (const auto& s : top) {
    const std::string name = s.path().filename().string();
    std::error_code ec;  // the non-throwing forms: one odd entry must not stop the class
    if (s.is_symlink(ec)) {  // a link to someone else's folder (or to the references) is not graded
      students.push_back(name);
      problem(name, "", tr("the student folder is a symbolic link (not graded: submit a real folder)"));
      continue;
    }
    if (!s.is_directory(ec)) {
      problem("", name, tr("not inside a student's folder"));
      continue;
    }
    students.push_back(name);
    std::vector<fs::path> files;
    std::vector<std::pair<fs::path, std::string>> problems;
    listFiles(s.path(), files, problems);
    for (const auto& [p, why] : problems) problem(name, p.lexically_relative(s.path()).generic_string(), why);
    for (const auto& f : files) {
      Row r;
      r.student = name;
      r.file = f.lexically_relative(s.path()).generic_string();
      r.fullPath = f;
      rows.push_back(r);
    }
  }
  return rows;
}

// A picture of the row's kept in --out: KIND/<student>/<chapter>-<scene>-<file>.png (diffs, pictures).
// The path relative to --out, "" where it could not be written.
std::string keepPicture(const Row& r, const fs::path& out, const std::string& kind, const Image& img) {
  const std::string rel = kind + "/" + studentName(r.student) + "/" + safeName(r.chapter + "-" + r.scene + "-" + r.file) + ".png";
  std::error_code ec;
  fs::create_directories(out / kind / studentName(r.student), ec);
  return writePng((out / rel).string(), img, PngSpeed::Fast).empty() ? rel : "";
}

// The comparison's outcome on the row, and the diff image where the pictures differ.
void record(Row& r, const CompareResult& cr, const std::string& reason, const Image& ref, const Image& img, const fs::path& out) {
  r.metrics = toJson(cr);
  r.verdict = cr.verdict == CompareResult::Verdict::Fail ? "fail" : "pass";
  r.reason = reason;
  if (cr.verdict == CompareResult::Verdict::Pass) return;
  r.diffPath = keepPicture(r, out, "diffs", diffImage(ref, img, cr));
}

// A program: <chapter>/<scene>.c, run at the scene's size (labgrade run), its picture graded.
void gradeProgram(Row& r, References& refs, const BatchOptions& opt, SceneExports& exports) {
  fs::path rel(r.file);
  const std::string key = rel.parent_path().filename().string() + "/" + rel.stem().string();
  if (!refs.count(key)) {
    r.reason = fill(tr("no reference matches (a program is graded as <chapter>/<scene>.c, and {} is no scene)"), {key});
    return;
  }
  r.chapter = key.substr(0, key.find('/'));
  r.scene = key.substr(key.find('/') + 1);
  r.matchedBy = "path";
  Reference& ref = refs.at(key);
  RunOptions ro;
  ro.program = r.fullPath.string();
  ro.width = ref.width;
  ro.height = ref.height;
  ro.binDir = opt.binDir;
  ro.wallSeconds = opt.timeLimit;
  ro.compileSeconds = opt.compileLimit;
  ro.exportOf = exports.of(r.chapter, r.scene, "", {});
  Image img;
  std::string why;  // a `glEnd;` that can explain a failing picture
  if (!runForRow(ro, img, r.reason, &r.flags, &why, &r.code)) return;
  if (opt.pictures) r.picturePath = keepPicture(r, opt.out, "pictures", img);  // what it drew, pass or fail
  if (std::string e = decodePixels(ref); !e.empty()) { r.reason = e; return; }
  bool referenceBad = false;
  CompareResult cr = compareProgramPicture(ref.image, img, ref.options, &referenceBad);
  if (referenceBad) {  // the reference's fault: an error row that names it
    r.reason = fill(tr("the reference '{}' cannot be used: {}"), {ref.path, cr.reason});
    return;
  }
  record(r, cr, programReason(cr), ref.image, img, opt.out);
  if (r.verdict == "fail" && !why.empty()) r.reason += "; " + why;
}

// A screenshot: its header first (format, channels, size, metadata), the pixels only when its
// size is the reference's, then the comparator.
void gradeScreenshot(Row& r, References& refs, const BatchOptions& opt) {
  Image img;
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
    r.reason = tr("no reference matches (no lab:chapter/lab:scene metadata and the path is not <chapter>/<scene>.png)");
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
  const CompareResult cr = compareImages(ref.image, img, ref.options);
  std::string reason = (cr.verdict == CompareResult::Verdict::Warn ? std::string(tr("warn")) + ": " : std::string()) + cr.reason;
  if (!rr.note.empty()) reason += " [" + rr.note + "]";
  if (cr.verdict == CompareResult::Verdict::Fail)
    if (const std::string l = languageNote(img); !l.empty()) reason += "; " + l;
  record(r, cr, reason, ref.image, img, opt.out);
}

// "labgrade: 40/120 files graded" at most once a second, and at the end.
class Progress {
public:
  Progress(size_t total, bool quiet) : total_(total), quiet_(quiet) {}
  size_t done() const { return done_; }
  void tick() {
    const size_t d = ++done_;
    if (quiet_) return;
    std::lock_guard<std::mutex> lock(m_);
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ > std::chrono::seconds(1) || d == total_) {
      last_ = now;
      std::cerr << "labgrade: " << fill(tr("{}/{} files graded"), {std::to_string(d), std::to_string(total_)}) << "\n";
    }
  }

private:
  size_t total_;
  bool quiet_;
  std::atomic<size_t> done_{0};
  std::mutex m_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

int gradeBatch(const BatchOptions& opt) {
  checkOptions(opt);
  const StopOnSignals stopOnSignals;  // from here on, SIGINT / SIGTERM stop the batch between files
  References refs;
  loadReferences(opt.references, refs);
  std::vector<std::string> students;
  std::vector<Row> rows = listRows(opt.submissions, students);
  setStudentNames(students);
  // One program per student and scene is built (issue 44: 40 copies of a program in subfolders
  // were all built): the first in order; another is an error row that names it.
  std::map<std::pair<std::string, std::string>, std::string> firstProgram;  // (student, chapter/scene) -> file
  for (Row& r : rows) {
    if (r.fullPath.empty() || !isProgramSource(r.fullPath.extension().string())) continue;
    const fs::path rel(r.file);
    const std::string key = rel.parent_path().filename().string() + "/" + rel.stem().string();
    auto [it, added] = firstProgram.emplace(std::make_pair(r.student, key), r.file);
    if (added) continue;
    r.reason = fill(tr("another program for {} ('{}' is graded): not built"), {key, it->second});
    r.fullPath.clear();
  }

  const auto t0 = std::chrono::steady_clock::now();
  SceneExports exports(opt.binDir);  // each scene's export made once, for the `exported` flag
  Progress progress(rows.size(), opt.quiet);
  parallelFor(
      rows.size(), opt.jobs,
      [&](size_t i) {
        Row& r = rows[i];
        // One submission can cost only its own row, whatever goes wrong in grading it.
        try {
          if (!r.fullPath.empty()) {
            if (isProgramSource(r.fullPath.extension().string())) gradeProgram(r, refs, opt, exports);
            else gradeScreenshot(r, refs, opt);
          }
        } catch (const std::exception& e) {
          r.verdict = "error";
          r.reason = oneLine(fill(tr("cannot grade this file: {}"), {e.what()}));
        }
        progress.tick();
      },
      [] { return gStop != 0; });
  if (gStop) {
    std::cerr << "labgrade: interrupted (" << (gStop == SIGINT ? "SIGINT" : "SIGTERM") << ") after " << progress.done() << " of "
              << rows.size() << " files: no grades written\n";
    return 128 + int(gStop);
  }
  // The same program from several students (issue 44), as the assignment grader flags it.
  std::vector<SourceOf> sources;
  for (const Row& r : rows) sources.push_back({r.chapter + "/" + r.scene, r.student, r.code});
  const std::vector<std::string> sameSource = sameSourceFlags(sources);
  for (size_t i = 0; i < rows.size(); ++i)
    if (!sameSource[i].empty()) rows[i].flags.push_back(sameSource[i]);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  batch::writeReports(opt, rows, students.size(), seconds);
  const bool allPass = std::all_of(rows.begin(), rows.end(), [](const Row& r) { return r.verdict == "pass"; });
  return allPass ? 0 : 1;
}

}  // namespace lab
