// labgrade batch --assignment: a class graded against an assignment's tasks (issue 14).
//
// Each (student, task) is one row: the student's variant of the task (assignment.hpp), its
// reference rendered on the fly by the chapter program (cached by chapter, scene, size,
// parameters and the program's build), never taken from a public file. A submission is matched to
// its task by its metadata (lab:chapter, lab:scene, and lab:parameters must be the variant's);
// a missing task scores 0, a task submitted twice counts once (the better), extra files score
// nothing. Copy detection adds flags, not verdicts.
#include <algorithm>
#include <cstdlib>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>

#include "common/image/compare.hpp"
#include "common/math/hash.hpp"
#include "common/i18n/i18n.hpp"
#include "tools/class_grading.hpp"
#include "tools/report.hpp"
#include "tools/run_program.hpp"

namespace lab {

namespace fs = std::filesystem;
using namespace grade;
using namespace report;
using namespace cls;

namespace {

uint64_t pixelHash(const Image& img) {
  return fnv1aWide(img.pixels.data(), img.pixels.size(), fnv1a(std::to_string(img.width) + "x" + std::to_string(img.height)));
}

int rank(const std::string& verdict) { return verdict == "pass" ? 3 : verdict == "fail" ? 2 : verdict == "error" ? 1 : 0; }

// A colour's name, the nearest of a few a student knows.
std::string colourName(double r, double g, double b) {
  static const struct { const char* name; double r, g, b; } names[] = {
      {LAB_TEXT("black"), 0, 0, 0}, {LAB_TEXT("white"), 255, 255, 255}, {LAB_TEXT("grey"), 128, 128, 128},
      {LAB_TEXT("red"), 255, 0, 0}, {LAB_TEXT("green"), 0, 200, 0}, {LAB_TEXT("blue"), 0, 0, 255}, {LAB_TEXT("yellow"), 255, 255, 0},
      {LAB_TEXT("cyan"), 0, 255, 255}, {LAB_TEXT("magenta"), 255, 0, 255}, {LAB_TEXT("orange"), 255, 140, 0},
      {LAB_TEXT("purple"), 128, 0, 128}, {LAB_TEXT("brown"), 140, 80, 20}, {LAB_TEXT("pink"), 255, 170, 190},
      {LAB_TEXT("dark blue"), 0, 0, 128}, {LAB_TEXT("dark green"), 0, 100, 0}, {LAB_TEXT("dark red"), 128, 0, 0},
      {LAB_TEXT("light grey"), 200, 200, 200}};
  const char* best = "grey";
  double bestD = 1e18;
  for (const auto& n : names) {
    const double d = (r - n.r) * (r - n.r) + (g - n.g) * (g - n.g) + (b - n.b) * (b - n.b);
    if (d < bestD) { bestD = d; best = n.name; }
  }
  return tr(best);  // in the language chosen
}

// The comparator's figures in a student's words (issue 46: the words first, and what a student
// sees: a missing drawing, an extra one, a wrong colour). Each differing pixel is one of three:
// the submission shows the reference's background there (the drawing is missing), the
// reference shows its background (the submission draws more), or both draw other colours.
// "the red drawing of the reference is missing (847 pixels, around (310, 220) from the top left)".
std::string plainWords(const Image& ref, const Image& test, const CompareResult& cr) {
  if (cr.mask.size() != size_t(ref.width) * size_t(ref.height) || test.width != ref.width || test.height != ref.height) return "";
  // The reference's background: its most frequent colour.
  std::map<uint32_t, long long> count;
  for (int y = 0; y < ref.height; y += 2)
    for (int x = 0; x < ref.width; x += 2) {
      const uint8_t* a = ref.at(x, y);
      ++count[uint32_t(a[0]) << 16 | uint32_t(a[1]) << 8 | a[2]];
    }
  uint32_t bg = 0;
  long long most = -1;
  for (const auto& [c, n] : count)
    if (n > most) { most = n; bg = c; }
  auto isBackground = [&](const uint8_t* p) {
    const int d[3] = {int(p[0]) - int(bg >> 16), int(p[1]) - int((bg >> 8) & 255), int(p[2]) - int(bg & 255)};
    return std::abs(d[0]) + std::abs(d[1]) + std::abs(d[2]) < 48;
  };
  double sr[3] = {0, 0, 0}, st[3] = {0, 0, 0};
  long long n = 0, sx = 0, sy = 0, missing = 0, extra = 0;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      if (cr.mask[size_t(y) * size_t(ref.width) + size_t(x)] < 2) continue;
      const uint8_t *a = ref.at(x, y), *b = test.at(x, y);
      for (int c = 0; c < 3; ++c) { sr[c] += a[c]; st[c] += b[c]; }
      ++n; sx += x; sy += y;
      const bool refBg = isBackground(a), testBg = isBackground(b);
      missing += !refBg && testBg;
      extra += refBg && !testBg;
    }
  if (n == 0) return "";
  for (int c = 0; c < 3; ++c) { sr[c] /= double(n); st[c] /= double(n); }
  const std::string want = colourName(sr[0], sr[1], sr[2]), got = colourName(st[0], st[1], st[2]);
  const std::string where = fill(tr("{} pixels, around ({}, {}) from the top left"),
                                 {std::to_string(n), std::to_string(sx / n), std::to_string(sy / n)});
  if (10 * missing >= 6 * n) return fill(tr("the {} drawing of the reference is missing ({})"), {want, where});
  if (10 * extra >= 6 * n) return fill(tr("the submission draws {} where the reference has only its background ({})"), {got, where});
  if (want != got) return fill(tr("the submission is {} where the reference is {} ({})"), {got, want, where});
  std::string how;
  static const char* more[3] = {LAB_TEXT("redder"), LAB_TEXT("greener"), LAB_TEXT("bluer")};
  static const char* less[3] = {LAB_TEXT("less red"), LAB_TEXT("less green"), LAB_TEXT("less blue")};
  for (int c = 0; c < 3; ++c) {
    const double d = st[c] - sr[c];
    if (d > 40) how += (how.empty() ? std::string() : " " + std::string(tr("and")) + " ") + tr(more[c]);
    if (d < -40) how += (how.empty() ? std::string() : " " + std::string(tr("and")) + " ") + tr(less[c]);
  }
  return how.empty() ? fill(tr("the submission is {} as the reference is, but not the same {} ({})"), {got, want, where})
                     : fill(tr("the submission is {} as the reference is, but {} ({})"), {got, how, where});
}

// The public references, for copy detection only (never graded against): the repository's
// reference_images/ (what students can copy), and --references where it names another folder.
std::vector<fs::path> publicFolders(const BatchOptions& opt) {
  std::error_code ec;
  if (!opt.references.empty() && !fs::is_directory(opt.references, ec))
    throw std::invalid_argument("--references '" + opt.references + "' is not a folder");
  std::vector<fs::path> dirs;
  for (const fs::path& d : {fs::path(LAB_SOURCE_DIR) / "reference_images", fs::path(opt.references)})
    if (!d.empty() && fs::is_directory(d, ec) &&
        std::none_of(dirs.begin(), dirs.end(), [&](const fs::path& o) { return fs::equivalent(o, d, ec); }))
      dirs.push_back(d);
  return dirs;
}

// The students and their files. With a roster, every roster student is a student (graded
// 0 without a folder), and each folder is matched to one of them: its id, or its id or name as
// students write it (flagged folder-name); a folder of nobody on the roster is not graded.
Class collectClass(const std::string& submissions, std::vector<RosterEntry> roster, const std::string& rosterPath) {
  Class c;
  c.roster = std::move(roster);
  c.rosterPath = rosterPath;
  std::vector<fs::directory_entry> top{fs::directory_iterator(submissions), fs::directory_iterator()};
  std::sort(top.begin(), top.end());
  struct Candidate { fs::directory_entry entry; std::string folder; bool exact; };
  std::map<std::string, std::vector<Candidate>> candidates;  // id -> its folders
  std::map<std::string, std::vector<std::string>> contested;  // id -> folders that match her and others
  for (const RosterEntry& e : c.roster) c.students.push_back(e.id);
  for (const auto& s : top) {
    const std::string name = s.path().filename().string();
    std::error_code ec;  // the non-throwing forms: one odd entry must not stop the class
    if (!s.is_symlink(ec) && !s.is_directory(ec)) { c.extras.push_back({"", name + ": not inside a student's folder"}); continue; }
    if (c.roster.empty()) {
      c.students.push_back(name);
      candidates[name].push_back({s, name, true});
      continue;
    }
    const FolderMatch m = matchFolder(c.roster, name);
    ++c.folders;
    if (m.entry < 0 && m.several.empty()) ++c.strangers;
    if (m.entry < 0) {
      std::string why;
      if (!m.several.empty()) {
        for (int i : m.several) why += (why.empty() ? "" : ", ") + c.roster[size_t(i)].id;
        why = "matches several students of the roster (" + why + "): not graded; rename it to one of their ids";
        // Each of them may be its owner: none is graded from another folder, or given 0 as if she
        // had handed in nothing, until the instructor renames it (a tie is never decided silently).
        for (int i : m.several) contested[c.roster[size_t(i)].id].push_back(name);
      } else {
        why = "not on the roster: not graded" +
              (m.closest >= 0 ? " (the closest roster id: " + c.roster[size_t(m.closest)].id + ")" : std::string());
      }
      c.extras.push_back({name, "(the folder): " + why});
      c.rosterNotes.push_back("folder '" + oneLine(name, 80) + "' " + why);
      continue;
    }
    candidates[c.roster[size_t(m.entry)].id].push_back({s, name, m.exact});
  }
  // A student whose only folders match her by name alone, and more than one folder (hers and a
  // look-alike's "ANA POPESCU") or a folder that matches a classmate too: an error row that names
  // every candidate, nothing graded for her (issue 44: the first in byte order used to win).
  for (const auto& [id, folders] : contested)
    if (!candidates.count(id)) candidates[id];
  for (auto& [id, list] : candidates) {
    // The exact folder when there is one; else the one folder that matches her alone.
    const auto chosen = std::find_if(list.begin(), list.end(), [](const Candidate& x) { return x.exact; });
    std::vector<std::string> tie;
    if (chosen == list.end() && (list.size() > 1 || contested.count(id))) {
      for (const Candidate& o : list) tie.push_back(o.folder);
      for (const std::string& f : contested[id]) tie.push_back(f);
    }
    if (!tie.empty()) {
      std::string names;
      for (const std::string& f : tie) names += (names.empty() ? "'" : ", '") + oneLine(f, 80) + "'";
      const std::string why = "several folders could be " + id + "'s (" + names +
                              "): none is graded until the instructor renames the right one to the id";
      c.refusedFolder[id] = why;
      c.withFolder.insert(id);
      c.rosterNotes.push_back(oneLine(id, 80) + ": " + why);
      for (const Candidate& o : list) c.extras.push_back({o.folder, "(the folder): " + why});
      continue;
    }
    const Candidate k = chosen != list.end() ? *chosen : list.front();
    for (const Candidate& o : list)
      if (o.folder != k.folder) {
        c.extras.push_back({o.folder, "(the folder): another folder of " + id + ", not graded ('" + k.folder + "' is)"});
        c.rosterNotes.push_back("folder '" + oneLine(o.folder, 80) + "' is another folder of " + oneLine(id, 80) + ": not graded ('" +
                                oneLine(k.folder, 80) + "' is)");
      }
    if (!k.exact) c.studentFlags[id].push_back("folder-name: the folder '" + k.folder + "' is graded as " + id);
    c.withFolder.insert(id);
    std::error_code ec;
    if (k.entry.is_symlink(ec)) { c.refusedFolder[id] = "the student folder is a symbolic link (not graded: submit a real folder)"; continue; }
    std::vector<fs::path> files;
    std::vector<std::pair<fs::path, std::string>> problems;
    listFiles(k.entry.path(), files, problems);
    for (const auto& [p, why] : problems) c.extras.push_back({id, p.lexically_relative(k.entry.path()).generic_string() + ": " + why});
    for (const auto& f : files) c.subs.push_back({id, f.lexically_relative(k.entry.path()).generic_string(), f, {}});
  }
  return c;
}

// A failed row's pictures in --out, for the report: the difference, and the submission's own
// picture when `picture` is given.
void keepPictures(Result& r, const fs::path& out, const Image& ref, const Image& got, const CompareResult& cr, bool picture) {
  const std::string stem = "diffs/" + studentName(r.student) + "/" + safeName(r.task + "-" + r.file);
  std::error_code ec;
  fs::create_directories(out / "diffs" / studentName(r.student), ec);
  r.diffPath = stem + ".png";
  if (!writePng((out / r.diffPath).string(), diffImage(ref, got, cr), PngSpeed::Fast).empty()) r.diffPath.clear();
  if (!picture) return;
  r.picturePath = stem + "-picture.png";
  if (!writePng((out / r.picturePath).string(), got, PngSpeed::Fast).empty()) r.picturePath.clear();
}

Result resultFor(const Submission& sub, const Task& t, const Variant& v) {
  Result r;
  r.student = sub.student;
  r.task = t.name;
  r.chapter = t.chapter;
  r.scene = t.scene;
  r.file = sub.file;
  r.max = t.points;
  r.variant = &v;
  return r;
}

// A program task's source: built and run (labgrade run) at the variant's size, its picture graded.
Result gradeProgram(const Submission& sub, const Task& t, const Variant& v, const BatchOptions& opt, SceneExports& exports) {
  Result r = resultFor(sub, t, v);
  if (t.source != sub.file) r.flags.push_back(fill(tr("file-name: expected {}; found {}"), {t.source, sub.file}));
  if (!v.error.empty()) {
    r.verdict = "error";
    r.reason = v.error;
    return r;
  }
  RunOptions ro;
  ro.program = sub.path.string();
  ro.width = v.image.width;
  ro.height = v.image.height;
  ro.frames = t.frames;
  ro.keys = t.keys;
  ro.binDir = opt.binDir;
  ro.wallSeconds = opt.timeLimit;
  ro.compileSeconds = opt.compileLimit;
  ro.exportOf = exports.of(v.chapter, v.scene, v.size, v.params);  // the student's variant's export
  Image picture;
  std::string why;  // a `glEnd;` that can explain a failing picture
  if (!runForRow(ro, picture, r.reason, &r.flags, &why, &r.code)) {
    r.verdict = "error";
    return r;
  }
  bool referenceBad = false;
  const CompareResult cr = compareProgramPicture(v.image, picture, {}, &referenceBad);
  r.verdict = referenceBad ? "error" : cr.verdict == CompareResult::Verdict::Fail ? "fail" : "pass";
  r.reason = programReason(cr);
  r.pixels = pixelHash(picture);
  r.score = r.verdict == "pass" ? t.points : 0;
  if (r.verdict != "fail") return r;
  // The words first, then the numbers (issue 46).
  if (const std::string w = plainWords(v.image, picture, cr); !w.empty()) r.reason = w + "; " + r.reason;
  if (!why.empty()) r.reason += "; " + why;
  keepPictures(r, opt.out, v.image, picture, cr, true);
  return r;
}

// A screenshot's pixels when its metadata names another variant: still compared, to tell where
// they came from (copy detection) and what the other variant changes.
void otherVariant(Result& r, const Submission& sub, const Variant& v, const std::string& difference, const fs::path& out) {
  r.verdict = "fail";
  r.reason = fill(tr("another variant: rendered with {}"), {difference});
  Image pixels;
  if (sub.image.width != v.image.width || sub.image.height != v.image.height || !readImage(sub.path.string(), pixels).ok) return;
  r.pixels = pixelHash(pixels);
  const CompareResult cr = compareImages(v.image, pixels);
  if (cr.verdict != CompareResult::Verdict::Pass) keepPictures(r, out, v.image, pixels, cr, false);
}

// A fail whose pixels pass as another variant's of the same scene: its metadata was edited.
void editedMetadata(Result& r, const Image& got, const Variant& v, const References& refs) {
  for (const auto& [k, other] : refs.variants)
    if (&other != &v && other.chapter == v.chapter && other.scene == v.scene && other.error.empty() &&
        other.image.width == got.width && other.image.height == got.height &&
        compareImages(other.image, got).verdict != CompareResult::Verdict::Fail) {
      r.flags.push_back(fill(tr("metadata edited: its parameters say {} but its pixels are those of {}"),
                             {v.parameters, other.params.empty() ? std::string(tr("the scene's defaults")) : other.parameters}));
      return;
    }
}

// A screenshot graded against the student's variant of `t`; sub.image holds its header.
Result gradeScreenshot(Submission& sub, const Task& t, const References& refs, const fs::path& out) {
  // Against the reference in the screenshot's own language when it has one the suite speaks.
  const auto lang = sub.image.metadata.find("lab:lang");
  const auto local = refs.localOf.find({sub.student, t.name});
  const bool inItsLanguage = lang != sub.image.metadata.end() && local != refs.localOf.end() &&
                             refs.variants.at(local->second).lang == lang->second;
  const Variant& v = inItsLanguage ? refs.variants.at(local->second) : refs.of(sub.student, t.name);
  Result r = resultFor(sub, t, v);
  r.submitted = sub.path;
  if (const std::string want = t.name + ".png"; sub.file != want && lowerAscii(sub.file) == lowerAscii(want))
    r.flags.push_back(fill(tr("file-name: expected {}; found {}"), {want, sub.file}));
  ReadResult rr;
  if (!v.error.empty()) {
    r.verdict = "error";
    r.reason = v.error;
  } else if (const std::string d = parameterDifference(sub.image.metadata["lab:parameters"], v.parameters); !d.empty()) {
    otherVariant(r, sub, v, d, out);
  } else if (sub.image.width != v.image.width || sub.image.height != v.image.height) {
    r.verdict = "fail";
    r.reason = compareImages(v.image, sub.image).reason;
  } else if (!(rr = readImage(sub.path.string(), sub.image)).ok) {
    r.verdict = "error";
    r.reason = rr.error;
  } else {
    const CompareResult cr = compareImages(v.image, sub.image);
    r.verdict = cr.verdict == CompareResult::Verdict::Fail ? "fail" : "pass";
    r.reason = (cr.verdict == CompareResult::Verdict::Warn ? std::string(tr("warn")) + ": " : std::string()) + cr.reason;
    r.pixels = pixelHash(sub.image);
    if (r.verdict == "fail") {
      editedMetadata(r, sub.image, v, refs);
      if (const std::string w = plainWords(v.image, sub.image, cr); !w.empty()) r.reason = w + "; " + r.reason;
      if (const std::string l = inItsLanguage ? "" : languageNote(sub.image); !l.empty()) r.reason += "; " + l;
      keepPictures(r, out, v.image, sub.image, cr, true);
    }
  }
  r.score = r.verdict == "pass" ? t.points : 0;
  sub.image = Image();  // its pixels are not kept: a class of 9,000 pictures would need 25 GB
  return r;
}

// The task a screenshot answers, by its metadata: a screenshot task only (a program task is
// its source file's alone); nullptr and `why` when none.
const Task* taskOf(const Submission& sub, const Assignment& a, const References& refs, std::string& why) {
  const auto& md = sub.image.metadata;
  const std::string ch = md.count("lab:chapter") ? md.at("lab:chapter") : "", sc = md.count("lab:scene") ? md.at("lab:scene") : "";
  const std::string params = md.count("lab:parameters") ? md.at("lab:parameters") : "";
  const Task* task = nullptr;
  const Task* asProgram = nullptr;
  for (const Task& t : a.tasks) {
    if (t.chapter != ch || t.scene != sc) continue;
    if (!t.source.empty()) { asProgram = &t; continue; }
    if (!task || parameterDifference(params, refs.of(sub.student, t.name).parameters).empty()) task = &t;
  }
  if (!task)
    why = ch.empty()   ? fill(tr("{}: matches no task (no lab:chapter / lab:scene metadata)"), {sub.file})
          : asProgram ? fill(tr("{}: matches no task ({}/{} is asked as a program: submit {})"), {sub.file, ch, sc, asProgram->source})
                      : fill(tr("{}: matches no task ({}/{})"), {sub.file, ch, sc});
  return task;
}

// Match each submission to a task (a program by its file name, a screenshot by its metadata) and
// grade it against the student's variant: every result of each (student, task).
std::map<std::pair<std::string, std::string>, std::vector<Result>> gradeSubmissions(Class& c, const Assignment& a,
                                                                                    const References& refs, const BatchOptions& opt) {
  std::map<std::pair<std::string, std::string>, std::vector<Result>> byTask;  // (student, task)
  std::mutex m;
  // One program per task per student is built (issue 44: 8 case variants of lab1.c were all
  // built): the exact name, else the first in order; another is an extra.
  std::map<std::pair<std::string, std::string>, size_t> chosen;  // (student, task) -> index in c.subs
  for (size_t i = 0; i < c.subs.size(); ++i)
    for (const Task& t : a.tasks) {
      const Submission& sub = c.subs[i];
      if (t.source.empty() || lowerAscii(t.source) != lowerAscii(sub.file)) continue;
      auto [it, added] = chosen.emplace(std::make_pair(sub.student, t.name), i);
      if (!added && sub.file == t.source && c.subs[it->second].file != t.source) it->second = i;
    }
  std::set<size_t> skipped;
  for (size_t i = 0; i < c.subs.size(); ++i)
    for (const Task& t : a.tasks) {
      const Submission& sub = c.subs[i];
      if (t.source.empty() || lowerAscii(t.source) != lowerAscii(sub.file)) continue;
      const size_t k = chosen.at({sub.student, t.name});
      if (k == i) continue;
      skipped.insert(i);
      c.extras.push_back({sub.student, sub.file + ": " + fill(tr("another program for task {} ('{}' is graded): not built"), {t.name, c.subs[k].file})});
    }
  SceneExports exports(opt.binDir);  // each variant's export made once, for the `exported` flag
  auto gradeOne = [&](Submission& sub) {
    for (const Task& t : a.tasks)
      if (!t.source.empty() && (t.source == sub.file || lowerAscii(t.source) == lowerAscii(sub.file))) {
        Result r = gradeProgram(sub, t, refs.of(sub.student, t.name), opt, exports);
        std::lock_guard<std::mutex> l(m);
        byTask[{r.student, r.task}].push_back(r);
        return;
      }
    std::string why;
    const ReadResult rr = probeImage(sub.path.string(), sub.image);
    const Task* task = rr.ok ? taskOf(sub, a, refs, why) : nullptr;
    if (!task) {
      std::lock_guard<std::mutex> l(m);
      c.extras.push_back({sub.student, rr.ok ? why : sub.file + ": " + rr.error});
      return;
    }
    Result r = gradeScreenshot(sub, *task, refs, opt.out);
    std::lock_guard<std::mutex> l(m);
    byTask[{r.student, r.task}].push_back(r);
  };
  parallelFor(c.subs.size(), opt.jobs, [&](size_t j) {
    if (skipped.count(j)) return;
    // One submission can cost only its own row, whatever goes wrong in grading it.
    try {
      gradeOne(c.subs[j]);
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> l(m);
      c.extras.push_back({c.subs[j].student, c.subs[j].file + ": cannot be graded: " + oneLine(e.what())});
    }
  });
  return byTask;
}

// One row per (student, task): the best submission, duplicates noted, missing tasks at 0.
std::vector<Result> bestRows(const Class& c, const Assignment& a, std::map<std::pair<std::string, std::string>, std::vector<Result>>& byTask) {
  std::vector<Result> rows;
  for (const std::string& s : c.students)
    for (const Task& t : a.tasks) {
      Result best;
      best.student = s;
      best.task = t.name;
      best.chapter = t.chapter;
      best.scene = t.scene;
      best.max = t.points;
      const auto flags = c.studentFlags.count(s) ? c.studentFlags.at(s) : std::vector<std::string>{};
      auto it = byTask.find({s, t.name});
      if (c.refusedFolder.count(s)) {
        best.verdict = "error";
        best.reason = c.refusedFolder.at(s);
      } else if (it == byTask.end()) {
        best.reason = t.source.empty() ? fill(tr("missing: expected {}.png (the task sheet's line writes it)"), {t.name})
                                       : fill(tr("missing: expected {}"), {t.source});
        if (!c.roster.empty() && !c.withFolder.count(s)) best.reason = tr("no submission folder");
      } else {
        auto& list = it->second;
        std::sort(list.begin(), list.end(), [](const Result& x, const Result& y) {
          return rank(x.verdict) != rank(y.verdict) ? rank(x.verdict) > rank(y.verdict) : x.file < y.file;
        });
        best = list.front();
        if (list.size() > 1) {
          std::string others;
          for (size_t i = 1; i < list.size(); ++i) others += (i > 1 ? ", " : "") + list[i].file + " (" + report::verdictWord(list[i].verdict) + ")";
          best.reason += "; " + fill(tr("submitted {}, counted once (the best); also: {}"), {plural("{} time", "{} times", (long long)list.size()), others});
        }
      }
      best.flags.insert(best.flags.begin(), flags.begin(), flags.end());
      rows.push_back(best);
    }
  return rows;
}

// Copy detection: flags, never verdicts.
void detectCopies(std::vector<Result>& rows, const Assignment& a, const References& refs, const std::vector<fs::path>& publicDirs) {
  // The same program handed in by several students (issue 44), as for pictures.
  std::vector<SourceOf> sources;
  for (const Result& r : rows) sources.push_back({r.task, r.student, r.code});
  const std::vector<std::string> sameSource = sameSourceFlags(sources);
  for (size_t i = 0; i < rows.size(); ++i)
    if (!sameSource[i].empty()) rows[i].flags.push_back(sameSource[i]);
  // Identical pixels across students, and the public reference of a varied task.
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
    const Variant& pub = refs.variants.at(refs.publicOf.at(t.name));
    if (pub.error.empty()) publicHash[t.name].push_back(pixelHash(pub.image));
    for (const fs::path& dir : publicDirs) {
      Image file;
      if (readImage((dir / t.chapter / (t.scene + ".png")).string(), file).ok) publicHash[t.name].push_back(pixelHash(file));
    }
  }
  for (Result& r : rows) {
    const Variant& pub = refs.variants.at(refs.publicOf.at(r.task));
    const auto& ph = publicHash[r.task];
    if (r.pixels && r.variant && r.variant->parameters != pub.parameters && std::count(ph.begin(), ph.end(), r.pixels))
      r.flags.push_back("identical to the public reference of the scene (the task asked for a variant)");
  }

}

}  // namespace

int gradeAssignment(const BatchOptions& opt) {
  std::error_code ec;
  if (!fs::is_directory(opt.submissions, ec)) throw std::invalid_argument("--submissions '" + opt.submissions + "' is not a folder");
  if (isInside(opt.out, opt.submissions))
    throw std::invalid_argument("--out '" + opt.out + "' is inside --submissions (it would be graded next time)");
  const std::vector<fs::path> publicDirs = publicFolders(opt);
  const Assignment a = loadAssignment(opt.assignment, opt.binDir, opt.jobs);
  // The roster (--roster, else the assignment's own), read before --out is made: a bad one leaves nothing behind.
  const std::string rosterPath = !opt.roster.empty() ? opt.roster : a.roster;
  std::vector<std::string> rosterNotes;
  std::vector<RosterEntry> roster = rosterPath.empty() ? std::vector<RosterEntry>{} : loadRoster(rosterPath, &rosterNotes);
  const fs::path out(opt.out), cache(opt.cache.empty() ? defaultCache() : opt.cache);
  // Made here: this user's alone, whatever the umask (checkCache refuses a folder others can write to).
  if (fs::create_directories(cache, ec)) fs::permissions(cache, fs::perms::owner_all, ec);
  if (ec) throw std::invalid_argument("cannot create the reference cache '" + cache.string() + "': " + ec.message());
  if (const std::string why = checkCache(cache); !why.empty())
    throw std::invalid_argument("the reference cache '" + cache.string() + "' cannot be trusted: " + why +
                                " (--cache DIR: a folder of your own)");
  fs::create_directories(out / "diffs", ec);
  if (ec) throw std::invalid_argument("cannot create --out '" + opt.out + "': " + ec.message());

  Class c = collectClass(opt.submissions, std::move(roster), rosterPath);
  c.rosterNotes.insert(c.rosterNotes.begin(), rosterNotes.begin(), rosterNotes.end());
  setStudentNames(c.students);
  const References refs = renderReferences(a, c, opt, cache);
  auto byTask = gradeSubmissions(c, a, refs, opt);
  std::vector<Result> rows = bestRows(c, a, byTask);
  detectCopies(rows, a, refs, publicDirs);
  writeReports(a, c, rows, opt);
  const bool allPass = std::all_of(rows.begin(), rows.end(), [](const Result& r) { return r.verdict == "pass"; });
  return allPass ? 0 : 1;
}

}  // namespace lab
