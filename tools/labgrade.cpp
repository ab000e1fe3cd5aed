// labgrade — compares screenshots with reference images, and grades a class folder.
//
//   labgrade compare REF TEST [--diff OUT.png] [--json] [--tolerance FILE] [--ignore-labels]
//   labgrade identical A B          (pixel-for-pixel equality, e.g. osmesa vs egl)
//   labgrade batch --submissions DIR --references DIR --out DIR [--jobs N]
//   labgrade run PROGRAM.c [--size WxH] [--frames N] [--keys KEYS] --screenshot OUT.png
//
// Exit status: 0 pass, 1 fail, 2 usage error, 3 unreadable input.
#include <CLI/CLI.hpp>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "common/image/compare.hpp"
#include "tools/assignment.hpp"
#include "tools/grade.hpp"
#include "tools/report.hpp"
#include "tools/run_program.hpp"
#include "common/i18n/i18n.hpp"

namespace fs = std::filesystem;
using namespace lab;
using namespace lab::grade;
using namespace lab::report;

namespace {

int readOrFail(const std::string& path, Image& img, std::string& note) {
  ReadResult r = readImage(path, img);
  if (!r.ok) {
    std::cerr << "labgrade: " << tr("error:") << " " << fill(tr("cannot read '{}': {}"), {path, r.error}) << "\n";
    return 3;
  }
  note = r.note;
  return 0;
}

int cmdCompare(const std::string& ref, const std::string& test, const std::string& diff, bool json,
               std::string tolerance, bool ignoreLabels) {
  CompareOptions opt;
  if (tolerance.empty()) tolerance = CompareOptions::fileFor(ref);
  if (!tolerance.empty()) {
    std::string e = opt.load(tolerance);
    if (!e.empty()) { std::cerr << "labgrade: " << tr("error:") << " " << e << "\n"; return 2; }
  }
  if (!diff.empty() && fs::path(diff).extension() != ".png") {
    std::cerr << "labgrade: " << tr("error:") << " " << fill(tr("--diff '{}' must end in .png"), {diff}) << "\n";
    return 2;
  }
  if (!diff.empty()) {  // the diff must never overwrite what it compares
    std::error_code ec;
    for (const std::string& in : {ref, test})
      if (fs::weakly_canonical(diff, ec) == fs::weakly_canonical(in, ec)) {
        std::cerr << "labgrade: " << tr("error:") << " "
                  << fill(tr("--diff '{}' is the file '{}' being compared (choose another path)"), {diff, in}) << "\n";
        return 2;
      }
  }
  Image a, b;
  std::string na, nb;
  // The headers first: images of different sizes are not decoded (a huge PNG costs nothing).
  for (const auto& [path, img] : {std::pair<const std::string&, Image&>{ref, a}, {test, b}}) {
    const ReadResult pr = probeImage(path, img);
    if (!pr.ok) {
      std::cerr << "labgrade: " << tr("error:") << " " << fill(tr("cannot read '{}': {}"), {path, pr.error}) << "\n";
      return 3;
    }
  }
  const bool sameSize = a.width == b.width && a.height == b.height;
  if (sameSize) {
    if (int rc = readOrFail(ref, a, na)) return rc;
    if (int rc = readOrFail(test, b, nb)) return rc;
  }
  if (ignoreLabels) {  // the boxes must be readable: a one-line error, not a verdict
    std::vector<Box> boxes;
    const auto labels = a.metadata.find("lab:labels");
    if (labels != a.metadata.end())
      if (const std::string e = parseBoxes(labels->second, boxes); !e.empty()) {
        std::cerr << "labgrade: " << tr("error:") << " " << fill(tr("cannot read the lab:labels of '{}': {}"), {ref, e}) << "\n";
        return 3;
      }
  }
  CompareResult r = ignoreLabels ? compareProgramPicture(a, b, opt) : compareImages(a, b, opt);
  if (!diff.empty() && r.verdict != CompareResult::Verdict::Pass && !r.sizeMismatch) {
    std::string e = writePng(diff, diffImage(a, b, r), PngSpeed::Fast);
    if (!e.empty()) { std::cerr << "labgrade: " << tr("error:") << " " << e << "\n"; return 2; }
  }
  if (json) {
    Json j = toJson(r);
    j["reference"] = ref;
    j["test"] = test;
    if (!na.empty()) j["reference_note"] = na;
    if (!nb.empty()) j["test_note"] = nb;
    j["options"] = opt.toJson();
    if (!tolerance.empty()) j["tolerance_file"] = tolerance;
    if (!diff.empty() && r.verdict != CompareResult::Verdict::Pass && !r.sizeMismatch) j["diff"] = diff;
    std::cout << dumpJson(j, 2) << "\n";
  } else {
    std::cout << summaryLine(r) << (nb.empty() ? "" : " [test " + nb + "]") << "\n";
    if (!diff.empty() && r.verdict != CompareResult::Verdict::Pass && !r.sizeMismatch) std::cout << "diff image: " << diff << "\n";
  }
  return r.verdict == CompareResult::Verdict::Fail ? 1 : 0;
}

int cmdIdentical(const std::string& pa, const std::string& pb) {
  Image a, b;
  std::string n;
  if (int rc = readOrFail(pa, a, n)) return rc;
  if (int rc = readOrFail(pb, b, n)) return rc;
  if (a.width != b.width || a.height != b.height) {
    std::cout << "DIFFERENT: size " << a.width << "x" << a.height << " vs " << b.width << "x" << b.height << "\n";
    return 1;
  }
  long long differ = 0;
  int fx = -1, fy = -1;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (std::memcmp(a.at(x, y), b.at(x, y), 4) != 0) {
        if (!differ++) { fx = x; fy = y; }
      }
  if (differ) {
    const uint8_t *p = a.at(fx, fy), *q = b.at(fx, fy);
    std::cout << "DIFFERENT: " << differ << " pixels differ; first at (" << fx << "," << fy << "): " << int(p[0])
              << "," << int(p[1]) << "," << int(p[2]) << " vs " << int(q[0]) << "," << int(q[1]) << "," << int(q[2])
              << "\n";
    return 1;
  }
  std::cout << "IDENTICAL: " << a.width << "x" << a.height << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The language first (--lang, else the environment as gettext reads it): the help is in it.
  if (const std::string e = chooseLanguage(argc, argv); !e.empty()) {
    std::cerr << "labgrade: " << tr("error:") << " " << e << "\n";
    return 2;
  }
  CLI::App app{tr("labgrade: compare screenshots with reference images, and grade a class folder"), "labgrade"};
  app.get_formatter()->label("Usage", tr("Usage"));
  app.get_formatter()->label("OPTIONS", tr("OPTIONS"));
  app.get_formatter()->label("SUBCOMMAND", tr("SUBCOMMAND"));
  app.get_formatter()->label("SUBCOMMANDS", tr("SUBCOMMANDS"));  // CLI11 writes it when several may be given
  app.get_formatter()->label("Positionals", tr("Positionals"));
  app.get_formatter()->label("REQUIRED", tr("REQUIRED"));
  app.option_defaults()->group(tr("Options"));
  app.set_help_flag("-h,--help", tr("Print this help and exit"));
  app.fallthrough();  // --lang after the subcommand's name is labgrade's
  std::string langOption;
  app.add_option("--lang", langOption, tr("en|ro: the language of the task sheet, the reasons and the report (default: the environment's, as gettext reads it)"));
  app.require_subcommand(1);
  std::string ref, test, diff, tolerance, a, b;
  bool json = false, ignoreLabels = false;
  auto* compare = app.add_subcommand("compare", tr("Compare TEST with REF; exit 0 pass, 1 fail, 2 usage, 3 unreadable"));
  compare->add_option("REF", ref, tr("reference image"))->required();
  compare->add_option("TEST", test, tr("image to check"))->required();
  compare->add_option("--diff", diff, tr("write reference | test | difference here (PNG) unless it passes"));
  compare->add_flag("--json", json, tr("print every metric as JSON"));
  compare->add_option("--tolerance", tolerance, tr("threshold overrides (default: <REF without .png>.tolerance if present)"));
  compare->add_flag("--ignore-labels", ignoreLabels, tr("TEST is a program's picture, which has no labels: leave REF's label boxes (its lab:labels) out"));
  auto* identical = app.add_subcommand("identical", tr("Exit 0 when A and B have identical pixels"));
  identical->add_option("A", a)->required();
  identical->add_option("B", b)->required();
  BatchOptions bo;
  auto* batch = app.add_subcommand("batch", tr("Grade a folder with one folder of screenshots per student"));
  batch->add_option("--submissions", bo.submissions, tr("folder of student folders"))->required();
  batch->add_option("--references", bo.references, tr("reference_images/ (holding <chapter>/<scene>.png); with --assignment, public references that copies are looked for in, beside the source tree's"));
  batch->add_option("--assignment", bo.assignment, tr("grade against an assignment file's tasks (references rendered on the fly)"));
  batch->add_option("--roster", bo.roster, tr("with --assignment: the class (a CSV with a 'student' column, optional 'name' and 'email', or one id per line): every student listed, folders matched to them"));
  batch->add_option("--cache", bo.cache, tr("where --assignment keeps its rendered references (default ~/.cache/labgrade)"));
  batch->add_option("--out", bo.out, tr("where grades.csv, grades.json, junit.xml, results.json, report.html go"))->required();
  batch->add_option("--jobs", bo.jobs, tr("worker threads (default: one per core)"));
  batch->add_option("--time-limit", bo.timeLimit, tr("seconds of wall time each submitted program (<chapter>/<scene>.c) may run, 1..20 (default 20)"));
  batch->add_option("--compile-limit", bo.compileLimit, tr("seconds each submitted program's compiler may take, 1..120 (default 30)"));
  batch->add_flag("--quiet", bo.quiet, tr("no progress lines"));
  batch->add_flag("--pictures", bo.pictures, tr("keep every program's picture, passing or not, in pictures/<student>/ (grades.json names each)"));
  batch->add_flag("--csv-excel", bo.csvExcel, tr("with --assignment: grades.csv and totals.csv as Excel in a Romanian locale opens them (';' between columns, a UTF-8 BOM, decimal commas)"));
  std::string assignmentFile, student, sheetRoster, allStudents;
  bool assignmentJson = false;
  auto* assignment = app.add_subcommand("assignment", tr("Print what one student must render for an assignment file (TOML)"));
  assignment->add_option("FILE", assignmentFile, tr("the assignment file ([assignment] and [[task]] tables; README)"))->required();
  auto* studentOpt = assignment->add_option("--student", student, tr("the student's id (their folder's name); with a roster, an id on it or a name it lists"));
  auto* allOpt = assignment->add_option("--all-students", allStudents, tr("write every roster student's sheet into this folder (DIR/<id>.txt), instead of one"));
  studentOpt->excludes(allOpt);
  assignment->add_option("--roster", sheetRoster, tr("the class (as for batch): --student must be on it (default: the assignment's roster =)"));
  assignment->add_flag("--json", assignmentJson, tr("print the tasks as JSON"));
  RunOptions ro;
  std::string runSize, runShot;
  bool runQuiet = false;
  auto* run = app.add_subcommand("run", tr("Compile a student's freeglut program (C or C++) and run it headless in a sandbox; its picture to --screenshot"));
  run->add_option("PROGRAM", ro.program, tr("the program's source: .c, or .cpp / .cc / .cxx"))->required();
  run->add_option("--size", runSize, tr("the window's size WxH, 1..4096 (default: the program's glutInitWindowSize)"));
  run->add_option("--frames", ro.frames, tr("frames after the first display, 0..3600, on a 60 Hz virtual clock (idle, timers, glutPostRedisplay)"));
  run->add_option("--keys", ro.keys, tr("key presses sent before the first display: characters, or (in any case) <up> <down> <left> <right> <pgup> <pgdn> <home> <end> <f1>..<f12> <esc> <space> <enter> <tab> <lt>"));
  run->add_option("--menu", ro.menu, tr("a menu entry chosen after the keys, before the first display, as a click would: its label or place in the menu on the right button (else the left, the middle), '/' into a submenu (\"Colour/Red\", \"2/1\"); again for another"));
  run->add_option("--screenshot", runShot, tr("where the picture goes (PNG, with the source's sha256, compiler, renderer, size, frames)"))->required();
  run->add_option("--time-limit", ro.wallSeconds, tr("seconds of wall time the program may run, 1..20 (default 20)"));
  run->add_option("--compile-limit", ro.compileSeconds, tr("seconds the compiler may take, 1..120 (default 30)"));
  run->add_flag("--quiet", runQuiet, tr("no line on success"));
  run->footer("Exit: 0 a picture, 2 bad options or the program does not compile (one line: file, line, the compiler's message), "
              "3 it gave no picture (a crash, a limit, exit () before the picture, a picture that did not come from GL). "
              "Sandbox: bubblewrap, no network, nothing of the host but /usr read-only, a private 256 MB /tmp and 64 MB /dev/shm, "
              "a seccomp filter; limits: 30 s to compile (--compile-limit), 20 s wall (--time-limit), 30 s CPU, 4 GB memory and 64 processes for the whole sandbox "
              "(as root), 64 MB files, 1 MB of output. Flags (evidence, not verdicts): exported, embedded-data.");
  std::string bundleFile, bundleOut;
  auto* bundle = app.add_subcommand("gradescope-bundle", tr("Make a Gradescope autograder (setup.sh, run_autograder, the suite) for an assignment"));
  bundle->add_option("FILE", bundleFile, tr("the assignment file"))->required();
  bundle->add_option("--out", bundleOut, tr("a new folder for the bundle"))->required();
  // CLI11's group names, in the language: every subcommand's, every option's of the default group.
  for (CLI::App* sub : app.get_subcommands({})) {
    sub->group(tr("Subcommands"));
    for (CLI::Option* o : sub->get_options())
      if (o->get_group() == "Options") o->group(tr("Options"));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help (of a subcommand too)
    std::string msg = e.what();
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    std::cerr << "labgrade: " << tr("error:") << " " << fill(tr("{} (see --help)"), {msg}) << "\n";
    return 2;
  }
  try {
    if (*compare) return cmdCompare(ref, test, diff, json, tolerance, ignoreLabels);
    if (*identical) return cmdIdentical(a, b);
    if (*run) {
      if (!runSize.empty()) {
        char extra;
        if (std::sscanf(runSize.c_str(), "%dx%d%c", &ro.width, &ro.height, &extra) != 2 || ro.width < 1 || ro.height < 1 ||
            ro.width > kRunMaxSide || ro.height > kRunMaxSide)
          throw std::invalid_argument("invalid --size '" + runSize + "' (allowed: WxH, each 1..4096)");
      }
      if (ro.frames < 0 || ro.frames > kRunMaxFrames)
        throw std::invalid_argument("invalid --frames '" + std::to_string(ro.frames) + "' (allowed: 0..3600)");
      if (ro.wallSeconds < 1 || ro.wallSeconds > kRunWallSeconds)
        throw std::invalid_argument("invalid --time-limit '" + std::to_string(ro.wallSeconds) + "' (allowed: 1..20)");
      if (ro.compileSeconds < 1 || ro.compileSeconds > kCompileMaxSeconds)
        throw std::invalid_argument("invalid --compile-limit '" + std::to_string(ro.compileSeconds) + "' (allowed: 1..120)");
      std::error_code ec;
      const fs::path self = fs::read_symlink("/proc/self/exe", ec);
      ro.binDir = ec ? "." : self.parent_path().string();
      return cmdRun(ro, runShot, runQuiet);
    }
    if (*batch) {
      if (bo.timeLimit < 1 || bo.timeLimit > kRunWallSeconds)
        throw std::invalid_argument("invalid --time-limit '" + std::to_string(bo.timeLimit) + "' (allowed: 1..20)");
      if (bo.compileLimit < 1 || bo.compileLimit > kCompileMaxSeconds)
        throw std::invalid_argument("invalid --compile-limit '" + std::to_string(bo.compileLimit) + "' (allowed: 1..120)");
      if (!bo.roster.empty() && bo.assignment.empty())
        throw std::invalid_argument("--roster goes with --assignment FILE (a roster lists who must hand in an assignment's tasks)");
      if (bo.pictures && !bo.assignment.empty())
        throw std::invalid_argument("--pictures goes without --assignment (its report keeps a failing program's picture beside the diff)");
      if (bo.csvExcel && bo.assignment.empty())
        throw std::invalid_argument("--csv-excel goes with --assignment FILE (its grades.csv and totals.csv are the catalogue's)");
      if (bo.assignment.empty() && bo.references.empty())
        throw std::invalid_argument("batch needs --references DIR (or --assignment FILE)");
      std::error_code ec;
      const fs::path self = fs::read_symlink("/proc/self/exe", ec);
      bo.binDir = ec ? "." : self.parent_path().string();
      if (!bo.assignment.empty()) return gradeAssignment(bo);
      return gradeBatch(bo);
    }
    if (*bundle) {
      std::error_code ec;
      const fs::path self = fs::read_symlink("/proc/self/exe", ec);
      return cmdGradescopeBundle(bundleFile, bundleOut, ec ? "." : self.parent_path().string(), LAB_SOURCE_DIR);
    }
    if (*assignment) {
      // The chapter programs sit beside labgrade (build/bin/), whatever the working folder.
      std::error_code ec;
      const fs::path self = fs::read_symlink("/proc/self/exe", ec);
      if (student.empty() && allStudents.empty())
        throw std::invalid_argument(tr("labgrade assignment needs --student ID or --all-students DIR"));
      return cmdAssignment(assignmentFile, student, assignmentJson, ec ? "." : self.parent_path().string(), sheetRoster, allStudents);
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "labgrade: " << tr("error:") << " " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "labgrade: " << tr("error:") << " " << e.what() << "\n";
    return 3;
  }
  return 2;
}
