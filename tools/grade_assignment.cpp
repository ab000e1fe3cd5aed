// labgrade batch --assignment: a class graded against an assignment's tasks (issue 14).
//
// Each (student, task) is one row: the student's variant of the task (assignment.hpp), its
// reference rendered on the fly by the chapter program (cached by chapter, scene, size,
// parameters and the program's build), never taken from a public file. A submission is matched to
// its task by its metadata (lab:chapter, lab:scene, and lab:parameters must be the variant's);
// a missing task scores 0, a task submitted twice counts once (the better), extra files score
// nothing. Copy detection adds flags, not verdicts.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/image/compare.hpp"
#include "common/image/image.hpp"
#include "common/image/json.hpp"
#include "tools/run_program.hpp"
#include "tools/assignment.hpp"
#include "tools/grade.hpp"
#include "tools/roster.hpp"

namespace lab {

namespace fs = std::filesystem;
using namespace grade;

// "width=2 factor=3" -> {width: 2, factor: 3}
std::map<std::string, std::string> grade::parseParameters(const std::string& s) {
  std::map<std::string, std::string> m;
  size_t i = 0;
  while (i < s.size()) {
    size_t j = s.find(' ', i);
    if (j == std::string::npos) j = s.size();
    const std::string kv = s.substr(i, j - i);
    const size_t eq = kv.find('=');
    if (eq != std::string::npos) m[kv.substr(0, eq)] = kv.substr(eq + 1);
    i = j + 1;
  }
  return m;
}
// How `got` differs from `want`: "width=2 where the task asks width=3"; "" when they agree.
std::string grade::parameterDifference(const std::string& got, const std::string& want) {
  const auto g = parseParameters(got), w = parseParameters(want);
  std::string d;
  for (const auto& [k, v] : w) {
    auto it = g.find(k);
    const std::string have = it == g.end() ? "(none)" : it->second;
    if (have != v) d += std::string(d.empty() ? "" : ", ") + k + "=" + have + " where the task asks " + k + "=" + v;
  }
  return d;
}


namespace {

std::string hex(uint64_t h) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", (unsigned long long)h);
  return b;
}
uint64_t pixelHash(const Image& img) {
  // FNV-1a over 64-bit words (the pixels are RGBA8: 8 bytes are two pixels), then the tail.
  uint64_t h = fnv1a(std::to_string(img.width) + "x" + std::to_string(img.height));
  const size_t n = img.pixels.size(), words = n / 8;
  for (size_t i = 0; i < words; ++i) {
    uint64_t w;
    std::memcpy(&w, img.pixels.data() + 8 * i, 8);
    h = (h ^ w) * 1099511628211ull;
  }
  for (size_t i = 8 * words; i < n; ++i) h = (h ^ img.pixels[i]) * 1099511628211ull;
  return h;
}

// One rendered reference: a task's variant.
struct Variant {
  std::string chapter, scene, size;
  KeyValues params;
  std::string key;   // the cache key
  std::string path;  // the rendered PNG
  Image image;
  std::string parameters;  // its lab:parameters (the program's own spelling of the values)
  std::string error;
};

// The chapter program's arguments that render `v` into `out`.
std::vector<std::string> renderArgs(const Variant& v, const std::string& out) {
  std::vector<std::string> args{"--headless", "--scene", v.scene};
  if (!v.size.empty()) args.insert(args.end(), {"--size", v.size});
  for (const auto& [k, val] : v.params) args.insert(args.end(), {"--set", k + "=" + val});
  args.insert(args.end(), {"--screenshot", out});
  return args;
}

std::string renderFailed(const Variant& v, const std::string& err) {
  return "the reference could not be rendered (" + v.chapter + " --scene " + v.scene + " failed" +
         (err.empty() ? "" : ": " + err) + ")";
}

// Renders the variants of one chapter that are not in the cache yet, all with one process of the
// chapter program (--render-list: Mesa's driver is loaded and a context made once, most of a
// small render's time), then reads every variant's picture.
void renderChapter(const std::vector<Variant*>& vs, const std::string& binDir, const fs::path& cache) {
  std::error_code ec;
  std::vector<Variant*> missing;
  for (Variant* v : vs) {
    v->path = (cache / (v->key + ".png")).string();
    if (!fs::exists(v->path, ec)) missing.push_back(v);
  }
  static std::atomic<int> lists{0};  // a name of its own for each list of this process
  const std::string tag = std::to_string(getpid()) + "-" + std::to_string(lists++);
  auto tmpOf = [&](const Variant& v) { return (cache / ("." + v.key + "." + tag + ".png")).string(); };
  // A list line is split at blanks: a cache folder with blanks in its name renders one by one.
  const std::string where = cache.string();
  const bool listable = where.find_first_of(" \t#") == std::string::npos;
  if (!missing.empty()) {
    const std::string exe = (fs::path(binDir) / missing.front()->chapter).string();
    std::map<size_t, std::string> lineError;  // list line (1-based) -> its message
    if (listable) {
      const fs::path list = cache / (".render-" + tag + ".list");
      std::string text;
      for (const Variant* v : missing) {
        for (const std::string& a : renderArgs(*v, tmpOf(*v))) text += a + " ";
        text += "\n";
      }
      { std::ofstream(list, std::ios::binary) << text; }
      std::string all;
      const auto [rc, first] = runProgram(exe, {"--render-list", list.string()}, &all);
      fs::remove(list, ec);
      // "chapter: --render-list line N failed": its message is the error line before it.
      std::istringstream lines(all);
      std::string line, lastError = first;
      for (std::string l; std::getline(lines, l);) {
        if (const size_t e = l.find("error: "); e != std::string::npos) lastError = l.substr(e + 7);
        if (const size_t k = l.find("--render-list line "); k != std::string::npos)
          lineError[size_t(std::atol(l.c_str() + k + 19))] = lastError;
      }
      for (size_t i = 0; i < missing.size(); ++i) {
        Variant& v = *missing[i];
        if (!fs::exists(tmpOf(v), ec)) {
          v.error = renderFailed(v, lineError.count(i + 1) ? lineError[i + 1] : (rc ? first : "no picture written"));
          continue;
        }
        fs::rename(tmpOf(v), v.path, ec);
        if (ec) v.error = "cannot keep the reference in " + where + ": " + ec.message();
      }
    } else {
      for (Variant* v : missing) {
        const auto [rc, err] = runProgram(exe, renderArgs(*v, tmpOf(*v)));
        if (rc != 0) {
          std::remove(tmpOf(*v).c_str());
          v->error = renderFailed(*v, err);
          continue;
        }
        fs::rename(tmpOf(*v), v->path, ec);
        if (ec) v->error = "cannot keep the reference in " + where + ": " + ec.message();
      }
    }
  }
  for (Variant* v : vs) {
    if (!v->error.empty()) continue;
    const ReadResult r = readImage(v->path, v->image);
    if (!r.ok) { v->error = "the rendered reference is unreadable: " + r.error; continue; }
    v->parameters = v->image.metadata["lab:parameters"];
  }
}

struct Submission {
  std::string student, file;
  fs::path path;
  Image image;     // header + metadata; pixels once compared
  std::string error;
};

struct Result {
  std::string student, task, chapter, scene, file, verdict = "missing", reason = "missing";
  double score = 0, max = 0;
  std::vector<std::string> flags;
  std::string diffPath;
  std::string picturePath;  // the submission's picture in --out (fail rows), for the report
  fs::path submitted;        // a screenshot's own file, shown in the report when it failed before its pixels were read
  uint64_t pixels = 0;  // the submission's pixel hash (copy detection)
  const Variant* variant = nullptr;
};

int rank(const std::string& verdict) { return verdict == "pass" ? 3 : verdict == "fail" ? 2 : verdict == "error" ? 1 : 0; }

// A colour's name, the nearest of a few a student knows.
std::string colourName(double r, double g, double b) {
  static const struct { const char* name; double r, g, b; } names[] = {
      {"black", 0, 0, 0}, {"white", 255, 255, 255}, {"grey", 128, 128, 128}, {"red", 255, 0, 0}, {"green", 0, 200, 0},
      {"blue", 0, 0, 255}, {"yellow", 255, 255, 0}, {"cyan", 0, 255, 255}, {"magenta", 255, 0, 255},
      {"orange", 255, 140, 0}, {"purple", 128, 0, 128}, {"brown", 140, 80, 20}, {"pink", 255, 170, 190},
      {"dark blue", 0, 0, 128}, {"dark green", 0, 100, 0}, {"dark red", 128, 0, 0}, {"light grey", 200, 200, 200}};
  const char* best = "grey";
  double bestD = 1e18;
  for (const auto& n : names) {
    const double d = (r - n.r) * (r - n.r) + (g - n.g) * (g - n.g) + (b - n.b) * (b - n.b);
    if (d < bestD) { bestD = d; best = n.name; }
  }
  return best;
}

// The comparator's figures in a student's words: the colours where the pictures differ.
// "where they differ (1204 pixels, around (310, 220) from the top left), the submission is magenta where the
// reference is red: bluer".
std::string plainWords(const Image& ref, const Image& test, const CompareResult& cr) {
  if (cr.mask.size() != size_t(ref.width) * size_t(ref.height) || test.width != ref.width || test.height != ref.height) return "";
  double sr[3] = {0, 0, 0}, st[3] = {0, 0, 0};
  long long n = 0, sx = 0, sy = 0;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      if (cr.mask[size_t(y) * size_t(ref.width) + size_t(x)] < 2) continue;
      const uint8_t *a = ref.at(x, y), *b = test.at(x, y);
      for (int c = 0; c < 3; ++c) { sr[c] += a[c]; st[c] += b[c]; }
      ++n; sx += x; sy += y;
    }
  if (n == 0) return "";
  for (int c = 0; c < 3; ++c) { sr[c] /= double(n); st[c] /= double(n); }
  const std::string want = colourName(sr[0], sr[1], sr[2]), got = colourName(st[0], st[1], st[2]);
  std::string how;
  static const char* more[3] = {"redder", "greener", "bluer"};
  static const char* less[3] = {"less red", "less green", "less blue"};
  for (int c = 0; c < 3; ++c) {
    const double d = st[c] - sr[c];
    if (d > 40) how += std::string(how.empty() ? "" : " and ") + more[c];
    if (d < -40) how += std::string(how.empty() ? "" : " and ") + less[c];
  }
  std::string w = "where they differ (" + std::to_string(n) + " pixels, around (" + std::to_string(sx / n) + ", " +
                  std::to_string(sy / n) + ") from the top left), the submission is " + got +
                  (want == got ? " as the reference is, but not the same " + want : " where the reference is " + want);
  if (!how.empty()) w += ": " + how;
  return w;
}

std::string defaultCache() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return (fs::path(x) / "labgrade").string();
  if (const char* h = std::getenv("HOME"); h && *h) return (fs::path(h) / ".cache" / "labgrade").string();
  return (fs::temp_directory_path() / "labgrade-cache").string();
}

}  // namespace

int gradeAssignment(const BatchOptions& opt) {
  std::error_code ec;
  if (!fs::is_directory(opt.submissions, ec)) throw std::invalid_argument("--submissions '" + opt.submissions + "' is not a folder");
  if (isInside(opt.out, opt.submissions))
    throw std::invalid_argument("--out '" + opt.out + "' is inside --submissions (it would be graded next time)");
  // The public references, for copy detection only (never graded against): the repository's
  // reference_images/ (what students can copy), and --references where it names another folder.
  if (!opt.references.empty() && !fs::is_directory(opt.references, ec))
    throw std::invalid_argument("--references '" + opt.references + "' is not a folder");
  std::vector<fs::path> publicDirs;
  for (const fs::path& d : {fs::path(LAB_SOURCE_DIR) / "reference_images", fs::path(opt.references)})
    if (!d.empty() && fs::is_directory(d, ec) &&
        std::none_of(publicDirs.begin(), publicDirs.end(), [&](const fs::path& o) { return fs::equivalent(o, d, ec); }))
      publicDirs.push_back(d);
  const Assignment a = loadAssignment(opt.assignment, opt.binDir);
  // The roster (--roster, else the assignment's own), read before --out is made: a bad one leaves nothing behind.
  const std::string rosterPath = !opt.roster.empty() ? opt.roster : a.roster;
  const std::vector<RosterEntry> roster = rosterPath.empty() ? std::vector<RosterEntry>{} : loadRoster(rosterPath);
  const fs::path out(opt.out), cache(opt.cache.empty() ? defaultCache() : opt.cache);
  fs::create_directories(out / "diffs", ec);
  if (ec) throw std::invalid_argument("cannot create --out '" + opt.out + "': " + ec.message());
  fs::create_directories(cache, ec);
  if (ec) throw std::invalid_argument("cannot create the reference cache '" + cache.string() + "': " + ec.message());


  // The students and their files. With a roster, every roster student is a student (graded
  // 0 without a folder), and each folder is matched to one of them: its id, or its id or name as
  // students write it (flagged folder-name); a folder of nobody on the roster is not graded.
  std::vector<std::string> students;
  std::vector<Submission> subs;
  std::vector<std::pair<std::string, std::string>> extras;  // (student, file: why it scores nothing)
  std::vector<std::string> rosterNotes;                     // what stdout says about the folders
  std::map<std::string, std::vector<std::string>> studentFlags;  // id -> flags on each of its rows
  std::set<std::string> withFolder;
  std::vector<fs::directory_entry> top(fs::directory_iterator(opt.submissions), fs::directory_iterator());
  std::sort(top.begin(), top.end());
  std::map<std::string, std::vector<std::string>> refusedFolders;
  struct Candidate { fs::directory_entry entry; std::string folder; bool exact; };
  std::map<std::string, std::vector<Candidate>> candidates;  // id -> its folders
  for (const RosterEntry& e : roster) students.push_back(e.id);
  for (const auto& s : top) {
    const std::string name = s.path().filename().string();
    if (!s.is_symlink() && !s.is_directory()) { extras.push_back({"", name + ": not inside a student's folder"}); continue; }
    if (roster.empty()) {
      students.push_back(name);
      candidates[name].push_back({s, name, true});
      continue;
    }
    const FolderMatch m = matchFolder(roster, name);
    if (m.entry < 0) {
      std::string why;
      if (!m.several.empty()) {
        for (int i : m.several) why += (why.empty() ? "" : ", ") + roster[size_t(i)].id;
        why = "matches several students of the roster (" + why + "): not graded; rename it to one of their ids";
      } else {
        why = "not on the roster: not graded" +
              (m.closest >= 0 ? " (the closest roster id: " + roster[size_t(m.closest)].id + ")" : std::string());
      }
      extras.push_back({name, "(the folder): " + why});
      rosterNotes.push_back("folder '" + oneLine(name, 80) + "' " + why);
      continue;
    }
    candidates[roster[size_t(m.entry)].id].push_back({s, name, m.exact});
  }
  for (auto& [id, list] : candidates) {
    // The exact folder when there is one, else the first; any other is an extra.
    const auto chosen = std::find_if(list.begin(), list.end(), [](const Candidate& c) { return c.exact; });
    const Candidate c = chosen != list.end() ? *chosen : list.front();
    for (const Candidate& o : list)
      if (o.folder != c.folder) {
        extras.push_back({o.folder, "(the folder): another folder of " + id + ", not graded ('" + c.folder + "' is)"});
        rosterNotes.push_back("folder '" + oneLine(o.folder, 80) + "' is another folder of " + oneLine(id, 80) + ": not graded ('" +
                              oneLine(c.folder, 80) + "' is)");
      }
    if (!c.exact) studentFlags[id].push_back("folder-name: the folder '" + c.folder + "' is graded as " + id);
    withFolder.insert(id);
    if (c.entry.is_symlink()) { refusedFolders[id].push_back("the student folder is a symbolic link (not graded: submit a real folder)"); continue; }
    std::vector<fs::path> files;
    std::vector<std::pair<fs::path, std::string>> problems;
    listFiles(c.entry.path(), files, problems);
    for (const auto& [p, why] : problems) extras.push_back({id, fs::relative(p, c.entry.path()).generic_string() + ": " + why});
    for (const auto& f : files) subs.push_back({id, fs::relative(f, c.entry.path()).generic_string(), f, {}, {}});
  }

  // Every distinct variant, rendered once (in parallel), and each student's variant of each task.
  std::map<std::string, Variant> variants;
  std::map<std::pair<std::string, std::string>, std::string> variantOf;  // (student, task) -> key
  auto keyOf = [&](const Task& t, const KeyValues& p) {
    std::string k = t.chapter + '\0' + t.scene + '\0' + t.size;
    for (const auto& [pk, pv] : p) k += '\0' + pk + '=' + pv;
    struct stat st {};
    const std::string exe = (fs::path(opt.binDir) / t.chapter).string();
    if (stat(exe.c_str(), &st) == 0) k += '\0' + std::to_string(st.st_size) + '.' + std::to_string(st.st_mtime);
    return t.chapter + "-" + t.scene + "-" + hex(fnv1a(k + '\0' + LAB_VERSION));
  };
  for (const std::string& s : students)
    for (const Task& t : a.tasks) {
      const KeyValues p = parametersFor(a, t, s);
      const std::string k = keyOf(t, p);
      variantOf[{s, t.name}] = k;
      if (!variants.count(k)) variants[k] = Variant{t.chapter, t.scene, t.size, p, k, "", {}, "", ""};
    }
  // The public reference's variant (the scene at its defaults), for copy detection.
  std::map<std::string, std::string> publicOf;  // task -> key of the default render
  for (const Task& t : a.tasks) {
    const std::string k = keyOf(t, {});
    publicOf[t.name] = k;
    if (!variants.count(k)) variants[k] = Variant{t.chapter, t.scene, t.size, {}, k, "", {}, "", ""};
  }
  {
    // Each chapter's variants in as many lists as there are workers, one process per list.
    const unsigned jobs = opt.jobs > 0 ? unsigned(opt.jobs) : std::max(1u, std::thread::hardware_concurrency());
    std::map<std::string, std::vector<std::vector<Variant*>>> byChapter;
    for (auto& [k, v] : variants) {
      auto& lists = byChapter[v.chapter];
      if (lists.empty()) lists.resize(jobs);
      size_t n = 0;
      for (auto& l : lists) n += l.size();
      lists[n % jobs].push_back(&v);
    }
    std::vector<std::vector<Variant*>> todo;
    for (auto& [ch, lists] : byChapter)
      for (auto& l : lists)
        if (!l.empty()) todo.push_back(l);
    std::atomic<size_t> next{0};
    std::vector<std::thread> pool;
    for (unsigned i = 0; i < jobs; ++i)
      pool.emplace_back([&] {
        for (size_t j = next++; j < todo.size(); j = next++) {
          try {
            renderChapter(todo[j], opt.binDir, cache);
          } catch (const std::exception& e) {
            for (Variant* v : todo[j])
              if (v->error.empty() && v->image.width == 0) v->error = oneLine(std::string("the reference could not be rendered: ") + e.what());
          }
        }
      });
    for (auto& t : pool) t.join();
  }
  if (!opt.quiet) std::cerr << "labgrade: " << variants.size() << " references (one per variant) in " << cache.string() << "\n";

  // Match each submission to a task by its metadata; grade it against the student's variant.
  std::map<std::pair<std::string, std::string>, std::vector<Result>> byTask;  // (student, task)
  std::mutex m;
  std::atomic<size_t> next{0};
  auto gradeOne = [&](Submission& sub) {
    // A program: the task whose source it is, built and run (labgrade run) at the variant's size.
    for (const Task& t : a.tasks) {
      if (t.source.empty()) continue;
      const bool caseOnly = t.source != sub.file && lowerAscii(t.source) == lowerAscii(sub.file);
      if (t.source != sub.file && !caseOnly) continue;
      const Variant& v = variants.at(variantOf.at({sub.student, t.name}));
      Result r;
      r.student = sub.student;
      r.task = t.name;
      r.chapter = t.chapter;
      r.scene = t.scene;
      r.file = sub.file;
      r.max = t.points;
      r.variant = &v;
      if (caseOnly) r.flags.push_back("file-name: expected " + t.source + "; found " + sub.file);
      if (!v.error.empty()) {
        r.verdict = "error";
        r.reason = v.error;
      } else {
        grade::RunOptions ro;
        ro.program = sub.path.string();
        ro.width = v.image.width;
        ro.height = v.image.height;
        ro.frames = t.frames;
        ro.keys = t.keys;
        ro.binDir = opt.binDir;
        ro.wallSeconds = opt.timeLimit;
        Image picture;
        if (!grade::runForRow(ro, picture, r.reason, &r.flags)) {
          r.verdict = "error";
        } else {
          bool referenceBad = false;
          const CompareResult cr = grade::compareProgramPicture(v.image, picture, {}, &referenceBad);
          r.verdict = referenceBad ? "error" : cr.verdict == CompareResult::Verdict::Fail ? "fail" : "pass";
          r.reason = grade::programReason(cr);
          r.pixels = pixelHash(picture);
          if (r.verdict == "fail") {
            if (const std::string w = plainWords(v.image, picture, cr); !w.empty()) r.reason += "; in words: " + w;
            r.diffPath = "diffs/" + safeName(r.student) + "/" + safeName(r.task + "-" + r.file) + ".png";
            r.picturePath = "diffs/" + safeName(r.student) + "/" + safeName(r.task + "-" + r.file) + "-picture.png";
            fs::create_directories(out / "diffs" / safeName(r.student));
            if (!writePng((out / r.diffPath).string(), diffImage(v.image, picture, cr), PngSpeed::Fast).empty())
              r.diffPath.clear();
            if (!writePng((out / r.picturePath).string(), picture, PngSpeed::Fast).empty()) r.picturePath.clear();
          }
        }
      }
      r.score = r.verdict == "pass" ? t.points : 0;
      std::lock_guard<std::mutex> l(m);
      byTask[{r.student, r.task}].push_back(r);
      return;
    }
    ReadResult rr = probeImage(sub.path.string(), sub.image);
    if (!rr.ok) { std::lock_guard<std::mutex> l(m); extras.push_back({sub.student, sub.file + ": " + rr.error}); return; }
    const std::string ch = sub.image.metadata["lab:chapter"], sc = sub.image.metadata["lab:scene"];
    // A screenshot answers a screenshot task only: a program task is its source file's alone.
    const Task* task = nullptr;
    const Task* asProgram = nullptr;
    for (const Task& t : a.tasks) {
      if (t.chapter != ch || t.scene != sc) continue;
      if (!t.source.empty()) { asProgram = &t; continue; }
      if (!task || parameterDifference(sub.image.metadata["lab:parameters"],
                                       variants.at(variantOf.at({sub.student, t.name})).parameters).empty())
        task = &t;
    }
    if (!task) {
      std::lock_guard<std::mutex> l(m);
      extras.push_back({sub.student, sub.file + ": matches no task" +
                                         (ch.empty() ? " (no lab:chapter / lab:scene metadata)"
                                          : asProgram ? " (" + ch + "/" + sc + " is asked as a program: submit " + asProgram->source + ")"
                                                      : " (" + ch + "/" + sc + ")")});
      return;
    }
    const Variant& v = variants.at(variantOf.at({sub.student, task->name}));
    Result r;
    r.student = sub.student;
    r.task = task->name;
    r.chapter = task->chapter;
    r.scene = task->scene;
    r.file = sub.file;
    r.max = task->points;
    r.variant = &v;
    r.submitted = sub.path;
    if (const std::string want = task->name + ".png"; sub.file != want && lowerAscii(sub.file) == lowerAscii(want))
      r.flags.push_back("file-name: expected " + want + "; found " + sub.file);
    if (!v.error.empty()) { r.verdict = "error"; r.reason = v.error; }
    else if (const std::string d = parameterDifference(sub.image.metadata["lab:parameters"], v.parameters); !d.empty()) {
      r.verdict = "fail";
      r.reason = "another variant: rendered with " + d;
      // Its pixels still tell where they came from (copy detection), when they can be read.
      Image pixels;
      if (sub.image.width == v.image.width && sub.image.height == v.image.height && readImage(sub.path.string(), pixels).ok) {
        r.pixels = pixelHash(pixels);
        // what the other variant changes, for the report
        const CompareResult cr = compareImages(v.image, pixels);
        if (cr.verdict != CompareResult::Verdict::Pass) {
          r.diffPath = "diffs/" + safeName(r.student) + "/" + safeName(r.task + "-" + r.file) + ".png";
          fs::create_directories(out / "diffs" / safeName(r.student));
          if (!writePng((out / r.diffPath).string(), diffImage(v.image, pixels, cr), PngSpeed::Fast).empty()) r.diffPath.clear();
        }
      }
    } else if (sub.image.width != v.image.width || sub.image.height != v.image.height) {
      r.verdict = "fail";
      r.reason = compareImages(v.image, sub.image).reason;
    } else if (!(rr = readImage(sub.path.string(), sub.image)).ok) {
      r.verdict = "error";
      r.reason = rr.error;
    } else {
      const CompareResult cr = compareImages(v.image, sub.image);
      r.verdict = cr.verdict == CompareResult::Verdict::Fail ? "fail" : "pass";
      r.reason = (cr.verdict == CompareResult::Verdict::Warn ? "warn: " : "") + cr.reason;
      r.pixels = pixelHash(sub.image);
      if (r.verdict == "fail") {
        // Edited metadata: the pixels are another variant's (or the default scene's).
        for (const auto& [k, other] : variants)
          if (&other != &v && other.chapter == v.chapter && other.scene == v.scene && other.error.empty() &&
              other.image.width == sub.image.width && other.image.height == sub.image.height &&
              compareImages(other.image, sub.image).verdict != CompareResult::Verdict::Fail) {
            r.flags.push_back("metadata edited: its parameters say " + v.parameters + " but its pixels are those of " +
                              (other.params.empty() ? std::string("the scene's defaults") : other.parameters));
            break;
          }
        if (const std::string w = plainWords(v.image, sub.image, cr); !w.empty()) r.reason += "; in words: " + w;
        r.diffPath = "diffs/" + safeName(r.student) + "/" + safeName(r.task + "-" + r.file) + ".png";
        r.picturePath = "diffs/" + safeName(r.student) + "/" + safeName(r.task + "-" + r.file) + "-picture.png";
        fs::create_directories(out / "diffs" / safeName(r.student));
        if (!writePng((out / r.diffPath).string(), diffImage(v.image, sub.image, cr), PngSpeed::Fast).empty()) r.diffPath.clear();
        if (!writePng((out / r.picturePath).string(), sub.image, PngSpeed::Fast).empty()) r.picturePath.clear();
      }
    }
    r.score = r.verdict == "pass" ? task->points : 0;
    sub.image = Image();  // its pixels are not kept: a class of 9,000 pictures would need 25 GB
    std::lock_guard<std::mutex> l(m);
    byTask[{r.student, r.task}].push_back(r);
  };
  {
    const unsigned jobs = opt.jobs > 0 ? unsigned(opt.jobs) : std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (unsigned i = 0; i < jobs; ++i)
      pool.emplace_back([&] {
        for (size_t j = next++; j < subs.size(); j = next++) {
          // One submission can cost only its own row, whatever goes wrong in grading it.
          try {
            gradeOne(subs[j]);
          } catch (const std::exception& e) {
            std::lock_guard<std::mutex> l(m);
            extras.push_back({subs[j].student, subs[j].file + ": cannot be graded: " + oneLine(e.what())});
          }
        }
      });
    for (auto& t : pool) t.join();
  }

  // One row per (student, task): the best submission, duplicates noted, missing tasks at 0.
  std::vector<Result> rows;
  for (const std::string& s : students)
    for (const Task& t : a.tasks) {
      auto it = byTask.find({s, t.name});
      Result best;
      best.student = s;
      best.task = t.name;
      best.chapter = t.chapter;
      best.scene = t.scene;
      best.max = t.points;
      const auto& flags = studentFlags[s];
      if (refusedFolders.count(s)) { best.verdict = "error"; best.reason = refusedFolders[s].front(); best.flags = flags; rows.push_back(best); continue; }
      if (it == byTask.end()) {
        best.reason = "missing: expected " + (t.source.empty() ? t.name + ".png (the task sheet's line writes it)" : t.source);
        if (!roster.empty() && !withFolder.count(s)) best.reason = "no submission folder";
        best.flags = flags;
        rows.push_back(best);
        continue;
      }
      auto& list = it->second;
      std::sort(list.begin(), list.end(), [](const Result& x, const Result& y) {
        return rank(x.verdict) != rank(y.verdict) ? rank(x.verdict) > rank(y.verdict) : x.file < y.file;
      });
      best = list.front();
      if (list.size() > 1) {
        std::string others;
        for (size_t i = 1; i < list.size(); ++i) others += (i > 1 ? ", " : "") + list[i].file + " (" + list[i].verdict + ")";
        best.reason += "; submitted " + std::to_string(list.size()) + " times, counted once (the best); also: " + others;
      }
      best.flags.insert(best.flags.begin(), flags.begin(), flags.end());
      rows.push_back(best);
    }
  // Copy detection: identical pixels across students, and the public reference of a varied task.
  std::map<std::pair<std::string, uint64_t>, std::vector<Result*>> same;  // (task, pixels)
  for (Result& r : rows)
    if (r.pixels) same[{r.task, r.pixels}].push_back(&r);
  // (The renderer is deterministic: students given the same variant make identical pictures, so
  // only identity between students of different variants says anything, and it is flagged on
  // the submission that is not its own variant's picture.)
  for (auto& [k, list] : same)
    for (Result* r : list) {
      if (r->verdict == "pass") continue;  // its pixels are its own variant's: the other one copied
      std::string others;
      for (Result* o : list)
        if (o != r && o->variant != r->variant) others += (others.empty() ? "" : ", ") + o->student;
      if (!others.empty()) r->flags.push_back("pixel-identical to the submission of " + others + " (another variant)");
    }
  // The public pictures of each task's scene: the default render, and the file of the public
  // references (the repository's reference_images/, and the folder --references names), which
  // another renderer may have made, so that it differs from our default render.
  std::map<std::string, std::vector<uint64_t>> publicHash;  // task -> pixels (hashed once)
  for (const Task& t : a.tasks) {
    const Variant& pub = variants.at(publicOf.at(t.name));
    if (pub.error.empty()) publicHash[t.name].push_back(pixelHash(pub.image));
    for (const fs::path& dir : publicDirs) {
      Image file;
      if (readImage((dir / t.chapter / (t.scene + ".png")).string(), file).ok) publicHash[t.name].push_back(pixelHash(file));
    }
  }
  for (Result& r : rows) {
    const Variant& pub = variants.at(publicOf.at(r.task));
    const auto& ph = publicHash[r.task];
    if (r.pixels && r.variant && r.variant->parameters != pub.parameters && std::count(ph.begin(), ph.end(), r.pixels))
      r.flags.push_back("identical to the public reference of the scene (the task asked for a variant)");
  }

  // ---- Outputs ----
  std::string csv = "student,task,chapter,scene,file,verdict,score,max_score,reason,flags\n";
  auto num = [](double v) { char b[32]; std::snprintf(b, sizeof b, "%g", v); return std::string(b); };
  std::map<std::string, std::pair<double, double>> totals;
  for (const std::string& s : students) totals[s] = {0, 0};
  for (const Result& r : rows) {
    std::string flags;
    for (const auto& f : r.flags) flags += (flags.empty() ? "" : "; ") + f;
    csv += csvField(r.student) + "," + csvField(r.task) + "," + csvField(r.chapter) + "," + csvField(r.scene) + "," + csvField(r.file) +
           "," + r.verdict + "," + num(r.score) + "," + num(r.max) + "," + csvField(r.reason) + "," + csvField(flags) + "\n";
    totals[r.student].first += r.score;
    totals[r.student].second += r.max;
  }
  writeText(out / "grades.csv", csv);
  std::string tot = "student,score,max_score\n";
  for (const auto& [s, sc] : totals) tot += csvField(s) + "," + num(sc.first) + "," + num(sc.second) + "\n";
  writeText(out / "totals.csv", tot);
  std::string ex = "student,file,reason\n";
  for (const auto& [s, what] : extras) {
    const size_t c = what.find(": ");
    ex += csvField(s) + "," + csvField(what.substr(0, c)) + "," + csvField(c == std::string::npos ? "" : what.substr(c + 2)) + "\n";
  }
  writeText(out / "extras.csv", ex);
  // Gradescope's results.json: one test per task (per student: gradescope/<name>.json too).
  std::map<std::string, std::vector<Result>> rowsOf;
  for (const Result& r : rows) rowsOf[r.student].push_back(r);
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  fs::create_directories(out / "gradescope", ec);
  for (const std::string& s : students) {
    nlohmann::ordered_json g;
    g["student"] = validUtf8(s);
    g["score"] = totals[s].first;
    g["max_score"] = totals[s].second;
    g["tests"] = nlohmann::ordered_json::array();
    for (const Result& r : rowsOf[s]) {
      std::string output = r.verdict + ": " + r.reason;
      for (const auto& f : r.flags) output += " [flag: " + f + "]";
      g["tests"].push_back({{"name", validUtf8(r.task)}, {"score", r.score}, {"max_score", r.max}, {"output", validUtf8(output)}});
    }
    writeText(out / "gradescope" / (safeName(s) + ".json"), g.dump(2) + "\n");
    all.push_back(g);
  }
  nlohmann::ordered_json results;
  results["assignment"] = validUtf8(a.name);
  results["students"] = all;
  writeText(out / "results.json", results.dump(2) + "\n");
  // report.html: the class (students, tasks, flags, files that score nothing), then a section per
  // student (report.html#student-<id> shows that section alone): each task's row, and for every
  // fail and error its reference, the submission and the difference as thumbnails.
  std::map<const Variant*, std::string> refCopy;  // variant -> its reference in --out (references/)
  fs::create_directories(out / "references", ec);
  auto referenceOf = [&](const Result& r) -> std::string {
    if (!r.variant || !r.variant->error.empty()) return "";
    auto it = refCopy.find(r.variant);
    if (it != refCopy.end()) return it->second;
    const std::string rel = "references/" + r.variant->key + ".png";
    std::error_code e;
    fs::copy_file(r.variant->path, out / rel, fs::copy_options::overwrite_existing, e);
    return refCopy[r.variant] = e ? "" : rel;
  };
  auto flagsText = [](const Result& r) {
    std::string f;
    for (const auto& x : r.flags) f += (f.empty() ? "" : "; ") + x;
    return f;
  };
  auto anchor = [](const std::string& student) { return "student-" + safeName(student); };
  auto thumb = [](const std::string& href, const std::string& alt) {
    const bool wide = alt.find('|') != std::string::npos;  // the diff: three pictures side by side
    return "<a href=\"" + htmlEscape(href) + "\"><img class=\"" + std::string(wide ? "thumb wide" : "thumb") + "\" loading=\"lazy\" alt=\"" + htmlEscape(alt) + "\" src=\"" +
           htmlEscape(href) + "\"></a>";
  };
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + htmlEscape(a.name) +
                  "</title>\n<style>body{font-family:sans-serif;margin:24px;color:#222}table{border-collapse:collapse;margin:8px 0 24px}"
                  "td,th{border:1px solid #ccc;padding:4px 8px;text-align:left;font-size:14px;overflow-wrap:anywhere;max-width:40em;min-width:4.5em}th{background:#f0f0f0}"
                  ".pass{color:#176c2c}.fail{color:#b3261e}.error,.missing{color:#8a5a00}"
                  ".student{border-top:2px solid #ddd;margin-top:24px}.shots{display:flex;gap:12px;align-items:flex-start;margin:4px 0 18px}"
                  ".shots figure{margin:0}.shots figcaption{font-size:12px;color:#555}.thumb{max-width:220px;max-height:160px;border:1px solid #999}.thumb.wide{max-width:480px}"
                  ".nopic{width:220px;height:120px;border:1px dashed #999;display:flex;align-items:center;justify-content:center;color:#777;font-size:13px}"
                  ".row-reason{font-size:14px;margin:2px 0 4px}"
                  "body:has(.student:target) .class,body:has(.student:target) .student:not(:target){display:none}"
                  "</style></head><body>\n<h1>" + htmlEscape(a.name) + "</h1>\n";
  int passN = 0, failN = 0, errorN = 0, missingN = 0;
  for (const Result& r : rows) {
    passN += r.verdict == "pass"; failN += r.verdict == "fail"; errorN += r.verdict == "error"; missingN += r.verdict == "missing";
  }
  h += "<div class=\"class\">\n<p>" + std::to_string(students.size()) + " students x " + std::to_string(a.tasks.size()) + " tasks: " +
       "<span class=\"pass\">" + std::to_string(passN) + " pass</span>, <span class=\"fail\">" + std::to_string(failN) +
       " fail</span>, <span class=\"error\">" + std::to_string(errorN) + " error</span>, <span class=\"missing\">" +
       std::to_string(missingN) + " missing</span>; " + std::to_string(extras.size()) + " files score nothing. " +
       (roster.empty() ? std::string("No roster: the students are the folders handed in.")
                       : "Roster: " + htmlEscape(fs::path(rosterPath).filename().string()) + ", " + std::to_string(roster.size()) +
                             " students.") +
       " Each student's name links to their own section, which can be shown alone.</p>\n";
  h += "<h2>Students</h2>\n<table><tr><th>student</th><th>score</th><th>of</th><th>fail</th><th>error</th><th>missing</th></tr>\n";
  for (const std::string& st : students) {
    int f = 0, e = 0, mi = 0;
    for (const Result& r : rowsOf[st]) { f += r.verdict == "fail"; e += r.verdict == "error"; mi += r.verdict == "missing"; }
    h += "<tr><td><a href=\"#" + htmlEscape(anchor(st)) + "\">" + htmlEscape(st) + "</a></td><td>" + num(totals[st].first) + "</td><td>" +
         num(totals[st].second) + "</td><td>" + std::to_string(f) + "</td><td>" + std::to_string(e) + "</td><td>" + std::to_string(mi) +
         "</td></tr>\n";
  }
  h += "</table>\n<h2>Tasks</h2>\n<table><tr><th>task</th><th>points</th><th>pass</th><th>fail</th><th>missing</th><th>error</th></tr>\n";
  for (const Task& t : a.tasks) {
    int c[4] = {0, 0, 0, 0};
    for (const Result& r : rows)
      if (r.task == t.name) ++c[r.verdict == "pass" ? 0 : r.verdict == "fail" ? 1 : r.verdict == "missing" ? 2 : 3];
    h += "<tr><td>" + htmlEscape(t.name) + "</td><td>" + num(t.points) + "</td><td>" + std::to_string(c[0]) + "</td><td>" +
         std::to_string(c[1]) + "</td><td>" + std::to_string(c[2]) + "</td><td>" + std::to_string(c[3]) + "</td></tr>\n";
  }
  h += "</table>\n<h2>Flags</h2>\n<p>Evidence for the instructor, not verdicts: a folder or file named otherwise than asked "
       "(folder-name, file-name), copies, edited metadata, a program that is an export or carries its picture as data.</p>\n"
       "<table><tr><th>student</th><th>task</th><th>file</th><th>flag</th></tr>\n";
  int flagged = 0;
  for (const Result& r : rows)
    for (const std::string& f : r.flags) {
      ++flagged;
      h += "<tr><td><a href=\"#" + htmlEscape(anchor(r.student)) + "\">" + htmlEscape(r.student) + "</a></td><td>" + htmlEscape(r.task) +
           "</td><td>" + htmlEscape(r.file) + "</td><td>" + htmlEscape(f) + "</td></tr>\n";
    }
  if (!flagged) h += "<tr><td colspan=\"4\">none</td></tr>\n";
  h += "</table>\n<h2>Files that score nothing</h2>\n<table><tr><th>student or folder</th><th>file and why</th></tr>\n";
  for (const auto& [st, what] : extras) h += "<tr><td>" + htmlEscape(st) + "</td><td>" + htmlEscape(what) + "</td></tr>\n";
  if (extras.empty()) h += "<tr><td colspan=\"2\">none</td></tr>\n";
  h += "</table>\n</div>\n<h2 class=\"class\">Each student</h2>\n";
  for (const std::string& st : students) {
    h += "<section class=\"student\" id=\"" + htmlEscape(anchor(st)) + "\"><h3>" + htmlEscape(st) + ": " + num(totals[st].first) +
         " of " + num(totals[st].second) + "</h3>\n<table><tr><th>task</th><th>file</th><th>verdict</th><th>score</th><th>reason</th>"
         "<th>flags</th></tr>\n";
    std::string shots;
    for (const Result& r : rowsOf[st]) {
      h += "<tr><td>" + htmlEscape(r.task) + "</td><td>" + htmlEscape(r.file) + "</td><td class=\"" + r.verdict + "\">" + r.verdict +
           "</td><td>" + num(r.score) + "/" + num(r.max) + "</td><td>" + htmlEscape(r.reason) + "</td><td>" + htmlEscape(flagsText(r)) +
           "</td></tr>\n";
      if (r.verdict != "fail" && r.verdict != "error") continue;
      const std::string ref = referenceOf(r);
      std::string picture = r.picturePath;
      if (picture.empty() && !r.submitted.empty()) {  // e.g. another variant: the file as handed in
        picture = "diffs/" + safeName(r.student) + "/" + safeName(r.task + "-" + r.file) + "-submitted.png";
        fs::create_directories(out / "diffs" / safeName(r.student), ec);
        std::error_code e;
        fs::copy_file(r.submitted, out / picture, fs::copy_options::overwrite_existing, e);
        if (e) picture.clear();
      }
      auto figure = [&](const std::string& href, const std::string& caption, const std::string& missing) {
        return "<figure>" + (href.empty() ? "<div class=\"nopic\">" + missing + "</div>" : thumb(href, caption)) + "<figcaption>" +
               caption + "</figcaption></figure>";
      };
      shots += "<p class=\"row-reason\"><b>" + htmlEscape(r.task) + "</b> (" + r.verdict + "): " + htmlEscape(r.reason) + "</p>\n"
               "<div class=\"shots\">" + figure(ref, "reference (the task's goal)", "no reference") +
               figure(picture, "submission", "no picture") +
               figure(r.diffPath, "reference | submission | difference", "no difference to show") + "</div>\n";
    }
    h += "</table>\n" + shots + "</section>\n";
  }
  h += "</body></html>\n";
  writeText(out / "report.html", h);
  int pass = 0, fail = 0, error = 0, missing = 0;
  for (const Result& r : rows) { pass += r.verdict == "pass"; fail += r.verdict == "fail"; error += r.verdict == "error"; missing += r.verdict == "missing"; }
  std::cout << "labgrade: " << a.name << ": " << students.size() << " students x " << a.tasks.size() << " tasks, " << pass
            << " pass, " << fail << " fail, " << error << " error, " << missing << " missing, " << extras.size()
            << " extra files; wrote " << (out / "grades.csv").string()
            << ", totals.csv, extras.csv, results.json, report.html\n";
  for (const std::string& n : rosterNotes) std::cout << "labgrade: " << n << "\n";
  if (roster.empty())
    std::cout << "labgrade: no roster: the students are the folders in " << oneLine(opt.submissions, 200)
              << " (a student with no folder is not listed; --roster FILE lists everyone)\n";
  else
    std::cout << "labgrade: roster " << oneLine(rosterPath, 200) << ": " << roster.size() << " students, " << withFolder.size()
              << " with a folder\n";
  return pass == int(rows.size()) ? 0 : 1;
}

}  // namespace lab
