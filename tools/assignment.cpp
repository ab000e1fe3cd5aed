#include "tools/assignment.hpp"

#include "common/i18n/i18n.hpp"

#include "common/image/json.hpp"
#include "common/math/hash.hpp"
#include "tools/grade.hpp"
#include "tools/report.hpp"
#include "tools/roster.hpp"
#include "tools/run_program.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <cstring>
#include <map>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <set>
#include <stdexcept>
#include <toml++/toml.h>

namespace lab {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& what) { throw std::invalid_argument(file + ": " + what); }

std::string where(const toml::node& n) {
  const auto& s = n.source();
  return s.begin.line ? fill(tr(" (line {})"), {std::to_string(s.begin.line)}) : "";
}

// A TOML value as the text --set takes: strings as they are, numbers and booleans written out.
std::string valueText(const std::string& file, const std::string& ctx, const toml::node& n) {
  if (const auto* s = n.as_string()) return s->get();
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* f = n.as_floating_point()) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", f->get());
    return buf;
  }
  fail(file, fill(tr("{}: a value must be a string, a number or a boolean{}"), {ctx, where(n)}));
}

}  // namespace

std::pair<int, std::string> grade::runProgram(const std::string& exe, const std::vector<std::string>& args,
                                              std::string* allErr, bool withStdout) {
  int pipeFd[2];
  // Close-on-exec: a program started by another thread meanwhile must not hold our pipe open.
  if (pipe2(pipeFd, O_CLOEXEC) != 0) return {-1, "cannot create a pipe"};
  // posix_spawn, not fork: several grading threads start programs at once, and a forked child of
  // a threaded process may only make async-signal-safe calls before exec (a malloc there can wait
  // for ever on a lock another thread held at the fork; seen under AddressSanitizer).
  std::vector<char*> argv{const_cast<char*>(exe.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipeFd[1], 2);  // stderr into the pipe
  if (withStdout) posix_spawn_file_actions_adddup2(&actions, pipeFd[1], 1);
  else posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    close(pipeFd[0]);
    close(pipeFd[1]);
    return {127, "cannot start " + exe + ": " + std::strerror(spawned)};
  }
  close(pipeFd[1]);
  std::string err;
  char buf[512];
  for (ssize_t n; (n = read(pipeFd[0], buf, sizeof buf)) > 0;) err.append(buf, size_t(n));
  close(pipeFd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (allErr) *allErr = err;
  const size_t nl = err.find('\n');
  if (nl != std::string::npos) err.resize(nl);
  // "primitives: error: invalid value '999' for factor (allowed: 1..256)" -> the part after "error: "
  const size_t e = err.find("error: ");
  if (e != std::string::npos) err = err.substr(e + 7);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), err};
}

namespace {

}  // namespace

// The nine chapter programs: the only programs a task may name (a test binary beside them is not
// a chapter).
const char* const kChapters[] = {"primitives", "transforms", "viewing", "lighting", "blending",
                                 "fog", "textures", "quadrics", "bezier"};
constexpr size_t kMaxAssignmentBytes = 1 << 20;   // parsing takes ~43x the file's size in memory
constexpr double kMaxPoints = 1e6, kMaxTotal = 1e9;

Assignment parseAssignment(const std::string& text, const std::string& path) {
  Assignment a;
  a.path = path;
  if (text.size() > kMaxAssignmentBytes)
    fail(path, fill(tr("the file is {} bytes (allowed: at most 1 MB)"), {std::to_string(text.size())}));
  toml::table doc;
  try {
    doc = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    fail(path, fill(tr("line {}: {}"), {std::to_string(e.source().begin.line), std::string(e.description())}));
  }
  for (const auto& [k, v] : doc)
    if (k != "assignment" && k != "task") fail(path, fill(tr("unknown key '{}'{} (allowed: [assignment], [[task]])"), {std::string(k.str()), where(v)}));
  const toml::table* head = doc["assignment"].as_table();
  if (!head) fail(path, tr("no [assignment] table (it needs name and seed)"));
  for (const auto& [k, v] : *head)
    if (k != "name" && k != "seed" && k != "roster")
      fail(path, fill(tr("[assignment]: unknown key '{}'{} (allowed: name, seed, roster)"), {std::string(k.str()), where(v)}));
  if (const toml::node* r = head->get("roster")) {
    const auto v = r->value<std::string>();
    if (!v || v->empty()) fail(path, tr("[assignment]: roster must be a file name such as \"students.csv\" (relative to this file)"));
    const fs::path rp(*v);
    a.roster = rp.is_absolute() ? rp.string() : (fs::path(path).parent_path() / rp).string();
  }
  const auto name = (*head)["name"].value<std::string>();
  const auto seed = (*head)["seed"].value<std::string>();
  if (!name || name->empty()) fail(path, tr("[assignment]: name must be a non-empty string"));
  if (!seed) fail(path, tr("[assignment]: seed must be a string (variants are drawn from it)"));
  a.name = *name;
  a.seed = *seed;
  const toml::array* tasks = doc["task"].as_array();
  if (!tasks || tasks->empty()) fail(path, tr("no [[task]] entries"));
  std::set<std::string> names;
  std::map<std::string, std::string> sources;  // source file -> the task that asks for it
  double total = 0;
  for (const toml::node& node : *tasks) {
    const toml::table* t = node.as_table();
    if (!t) fail(path, fill(tr("a [[task]] must be a table{}"), {where(node)}));
    Task task;
    const auto tname = (*t)["name"].value<std::string>();
    if (!tname || tname->empty()) fail(path, fill(tr("a task{} has no name"), {where(node)}));
    task.name = *tname;
    const std::string ctx = fill(tr("task '{}'"), {task.name});
    if (!names.insert(task.name).second) fail(path, fill(tr("{}: the name is used twice (task names are unique)"), {ctx}));
    for (const auto& [k, v] : *t) {
      const std::string key(k.str());
      if (key != "name" && key != "points" && key != "chapter" && key != "scene" && key != "size" && key != "set" &&
          key != "vary" && key != "source" && key != "frames" && key != "keys")
        fail(path, fill(tr("{}: unknown key '{}'{} (allowed: name, points, chapter, scene, size, set, vary, source, frames, keys)"),
                        {ctx, key, where(v)}));
    }
    if (const auto p = (*t)["points"].value<double>(); p && std::isfinite(*p) && *p > 0 && *p <= kMaxPoints) task.points = *p;
    else fail(path, fill(tr("{}: points must be a number above 0 and at most 1000000"), {ctx}));
    total += task.points;
    if (total > kMaxTotal) fail(path, fill(tr("{}: the tasks' points add up to more than 1000000000"), {ctx}));
    const auto ch = (*t)["chapter"].value<std::string>(), sc = (*t)["scene"].value<std::string>();
    if (!ch || ch->empty()) fail(path, fill(tr("{}: chapter must be a string (a chapter executable: primitives, lighting, ...)"), {ctx}));
    if (!sc || sc->empty()) fail(path, fill(tr("{}: scene must be a string"), {ctx}));
    task.chapter = *ch;
    task.scene = *sc;
    // One scene: a task's screenshot is one file ("all" or a list would ask for many).
    if (task.scene == "all" || task.scene.find_first_of(", \t") != std::string::npos)
      fail(path, fill(tr("{}: scene '{}' must name one scene (not \"all\" or a list: one task per scene)"), {ctx, report::oneLine(task.scene, 60)}));
    if (std::none_of(std::begin(kChapters), std::end(kChapters), [&](const char* c) { return task.chapter == c; })) {
      std::string list;
      for (const char* c : kChapters) list += std::string(list.empty() ? "" : ", ") + c;
      fail(path, fill(tr("{}: unknown chapter '{}' (allowed: {})"), {ctx, report::oneLine(task.chapter, 60), list}));
    }
    if (const toml::node* s = t->get("size")) {
      const auto v = s->value<std::string>();
      if (!v) fail(path, fill(tr("{}: size must be a string such as \"800x600\""), {ctx}));
      task.size = *v;
    }
    if (const toml::node* s = t->get("source")) {
      const auto v = s->value<std::string>();
      if (!v || v->empty() || v->find_first_of("/\\") != std::string::npos || (*v)[0] == '.' ||
          std::any_of(v->begin(), v->end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; }) ||
          !grade::isProgramSource(fs::path(*v).extension().string()))
        fail(path, fill(tr("{}: source '{}' must be a plain file name ending in .c, .cpp, .cc or .cxx, such as \"lab1.c\" (no folder, "
                           "no leading dot)"),
                        {ctx, report::oneLine(v ? *v : "", 60)}));
      if (const auto [it, fresh] = sources.emplace(*v, task.name); !fresh)
        fail(path, fill(tr("{}: source '{}' is also task '{}''s (each task has a file of its own)"), {ctx, *v, it->second}));
      task.source = *v;
    }
    if (const toml::node* s = t->get("frames")) {
      const auto v = s->value<int64_t>();
      if (!v || *v < 0 || *v > 3600) fail(path, fill(tr("{}: frames must be a whole number 0..3600"), {ctx}));
      if (task.source.empty()) fail(path, fill(tr("{}: frames is for a program task (source = \"...\")"), {ctx}));
      task.frames = int(*v);
    }
    if (const toml::node* s = t->get("keys")) {
      const auto v = s->value<std::string>();
      if (!v) fail(path, fill(tr("{}: keys must be a string of key presses"), {ctx}));
      if (task.source.empty()) fail(path, fill(tr("{}: keys is for a program task (source = \"...\")"), {ctx}));
      if (const std::string bad = grade::checkKeys(*v); !bad.empty()) fail(path, ctx + ": " + bad);
      task.keys = *v;
    }
    if (const toml::node* s = t->get("set")) {
      const toml::table* st = s->as_table();
      if (!st) fail(path, fill(tr("{}: set must be a table { key = \"value\", ... }"), {ctx}));
      for (const auto& [k, v] : *st) task.set.push_back({std::string(k.str()), valueText(path, ctx + ": set." + std::string(k.str()), v)});
    }
    if (const toml::node* s = t->get("vary")) {
      const toml::table* vt = s->as_table();
      if (!vt) fail(path, fill(tr("{}: vary must be a table { key = [\"a\", \"b\"], ... }"), {ctx}));
      for (const auto& [k, v] : *vt) {
        const std::string key(k.str());
        const toml::array* list = v.as_array();
        if (!list || list->empty()) fail(path, fill(tr("{}: vary.{} must be a non-empty list of values"), {ctx, key}));
        std::vector<std::string> values;
        for (const toml::node& x : *list) values.push_back(valueText(path, ctx + ": vary." + key, x));
        for (const auto& [sk, sv] : task.set)
          if (sk == key) fail(path, fill(tr("{}: '{}' is both in set and in vary"), {ctx, key}));
        task.vary.push_back({key, values});
      }
    }
    a.tasks.push_back(task);
  }
  return a;
}

namespace {
// Two spellings of one parameter value: "0x00FF" and "0x00ff", "1" and "1.0".
bool sameValue(const std::string& a, const std::string& b) {
  if (grade::lowerAscii(a) == grade::lowerAscii(b)) return true;
  char *ea = nullptr, *eb = nullptr;
  const double x = a.compare(0, 2, "0x") == 0 ? double(std::strtoll(a.c_str(), &ea, 16)) : std::strtod(a.c_str(), &ea);
  const double y = b.compare(0, 2, "0x") == 0 ? double(std::strtoll(b.c_str(), &eb, 16)) : std::strtod(b.c_str(), &eb);
  return !a.empty() && !b.empty() && *ea == 0 && *eb == 0 && x == y;
}

// A vary list holding the scene's default, where every fixed parameter is at its default too:
// the students drawn it have the public reference's picture as their goal, so handing in the
// public file is not flagged (issue 46). `listing`: the chapter's --list-params ("  name  default
// range  help" lines). "" or the warning.
std::string defaultInVary(const Task& t, const std::string& listing) {
  std::map<std::string, std::string> defaults;
  std::istringstream lines(listing);
  for (std::string l; std::getline(lines, l);) {
    if (l.compare(0, 2, "  ") != 0 || l.size() < 3 || l[2] == ' ') continue;
    std::istringstream w(l);
    std::string name, value;
    if (w >> name >> value) defaults[name] = value;
  }
  for (const auto& [k, v] : t.set)
    if (!defaults.count(k) || !sameValue(defaults.at(k), v)) return "";
  for (const auto& [k, values] : t.vary)
    for (const std::string& v : values)
      if (defaults.count(k) && sameValue(defaults.at(k), v))
        return fill(tr("task '{}': vary {} holds {}, the scene's default: the students who draw it have the public reference "
                       "(reference_images/{}/{}.png) as their goal, and handing that file in is not flagged; leave the "
                       "default out of the list"),
                    {t.name, k, v, t.chapter, t.scene});
  return "";
}
}  // namespace

Assignment loadAssignment(const std::string& path, const std::string& binDir, int jobs) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail(path, tr("not a readable file"));
  if (const auto size = fs::file_size(path, ec); !ec && size > kMaxAssignmentBytes)
    fail(path, fill(tr("the file is {} bytes (allowed: at most 1 MB)"), {std::to_string(size)}));
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) fail(path, tr("not a readable file"));
  Assignment a = parseAssignment(text.str(), path);
  for (const Task& task : a.tasks) {
    const std::string exe = (fs::path(binDir) / task.chapter).string();
    if (access(exe.c_str(), X_OK) != 0)
      fail(path, fill(tr("task '{}': unknown chapter '{}' (no program {})"), {task.name, task.chapter, exe}));
  }
  // The chapter itself says whether it knows the scene and takes each value: one run per task
  // (every --set is checked as it is read, so each value of a vary list is given in turn; the
  // last one wins, and each was checked on the way), the tasks in parallel, the first error in
  // the file's order reported.
  std::vector<std::string> errors(a.tasks.size()), warnings(a.tasks.size());
  grade::parallelFor(a.tasks.size(), jobs, [&](size_t i) {
    const Task& task = a.tasks[i];
    std::vector<std::string> args{"--scene", task.scene};
    if (!task.size.empty()) args.insert(args.end(), {"--size", task.size});
    for (const auto& [k, v] : task.set) args.insert(args.end(), {"--set", k + "=" + v});
    for (const auto& [k, values] : task.vary)
      for (const std::string& v : values) args.insert(args.end(), {"--set", k + "=" + v});
    args.push_back("--list-params");
    std::string listing;
    const auto [rc, err] = grade::runProgram((fs::path(binDir) / task.chapter).string(), args, &listing, true);
    if (rc != 0) errors[i] = "task '" + task.name + "': " + (err.empty() ? task.chapter + " refused it (exit " + std::to_string(rc) + ")" : err);
    else warnings[i] = defaultInVary(task, listing);
  });
  for (const std::string& e : errors)
    if (!e.empty()) fail(path, e);
  for (const std::string& w : warnings)
    if (!w.empty()) a.warnings.push_back(w);
  return a;
}

KeyValues parametersFor(const Assignment& a, const Task& t, const std::string& student) {
  KeyValues p = t.set;
  for (const auto& [key, values] : t.vary) {
    // Reproducible: the same (seed, student, task, parameter) always draws the same value.
    const uint64_t h = fnv1a(a.seed + '\0' + student + '\0' + t.name + '\0' + key);
    p.push_back({key, values[size_t(h % values.size())]});
  }
  return p;
}

std::vector<std::string> goalCommandFor(const Task& t, const KeyValues& params) {
  std::vector<std::string> c = commandFor(t, params);
  c.back() = "goal-" + t.name + ".png";
  c.insert(c.end() - 2, "--no-labels");
  return c;
}

std::vector<std::string> commandFor(const Task& t, const KeyValues& params) {
  // --lang en: the picture's labels as the references have them (English), whatever the
  // student's system language; the graded pixels are the same in every language.
  std::vector<std::string> c{t.chapter, "--headless", "--lang", "en", "--scene", t.scene};
  if (!t.size.empty()) c.insert(c.end(), {"--size", t.size});
  for (const auto& [k, v] : params) c.insert(c.end(), {"--set", k + "=" + v});
  c.insert(c.end(), {"--screenshot", t.name + ".png"});
  return c;
}

namespace {
// A word as a shell reads it: quoted only when it needs to be.
std::string shellWord(const std::string& w) {
  if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.,=/:+") == std::string::npos) return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

namespace {

// One student's sheet (or its JSON) on `os`; `who` names them on its first line.
void writeSheet(std::ostream& os, const Assignment& a, const std::string& student, const std::string& who, bool json) {
  double total = 0;
  for (const Task& t : a.tasks) total += t.points;
  if (json) {
    Json j;
    j["assignment"] = a.name;
    j["student"] = student;
    j["max_score"] = total;
    j["tasks"] = Json::array();
    for (const Task& t : a.tasks) {
      const KeyValues p = parametersFor(a, t, student);
      Json task;
      task["name"] = t.name;
      task["points"] = t.points;
      task["chapter"] = t.chapter;
      task["scene"] = t.scene;
      if (!t.size.empty()) task["size"] = t.size;
      task["parameters"] = Json::object();
      for (const auto& [k, v] : p) task["parameters"][k] = v;
      if (!t.source.empty()) {  // a program to submit; the command renders the goal (no labels: a program draws none)
        task["source"] = t.source;
        if (t.frames) task["frames"] = t.frames;
        if (!t.keys.empty()) task["keys"] = t.keys;
        task["goal_screenshot"] = "goal-" + t.name + ".png";
        task["command"] = goalCommandFor(t, p);
      } else {
        task["screenshot"] = t.name + ".png";
        task["command"] = commandFor(t, p);
      }
      j["tasks"].push_back(task);
    }
    os << dumpJson(j, 2) << "\n";
    return;
  }
  // The sheet: every uncommented line, run in an empty folder, makes exactly the files to submit.
  char pts[32];
  std::snprintf(pts, sizeof pts, "%g", total);
  // In the language chosen (labgrade --lang ro): an instructor hands it out as it is.
  const long long whole = total == std::floor(total) ? (long long)total : 2;  // a fraction takes the plural ("2.5 points")
  os << "# "
            << fill("{} - {} ({}, {})", {a.name, who, plural("{} task", "{} tasks", (long long)a.tasks.size()),
                                              plural("{} point", "{} points", whole, pts)})
            << "\n";
  // Where the student's programs are, not the instructor's build folder (issue 46).
  os << "# " << tr("Run each line in an empty folder, with the course's programs on your PATH (the folder of the") << "\n"
            << "# " << tr("Windows zip's .exe files, or a build's bin/ folder), then hand in the files it writes.") << "\n";
  for (const Task& t : a.tasks) {
    std::snprintf(pts, sizeof pts, "%g", t.points);
    const KeyValues params = parametersFor(a, t, student);
    std::string line;
    if (!t.source.empty()) {
      os << "# " << fill(t.points == 1 ? tr("{} ({} point): submit {}, a freeglut program that draws what the goal below shows")
                                             : tr("{} ({} points): submit {}, a freeglut program that draws what the goal below shows"),
                                {t.name, pts, t.source})
                << (t.frames ? " " + fill(tr("after {} frames"), {std::to_string(t.frames)}) : std::string())
                << (t.keys.empty() ? "" : " " + fill(tr("(keys pressed first: {})"), {t.keys})) << "\n"
                << "# " << tr("the goal, without labels (a program draws none); not to hand in:") << "\n";
      for (const std::string& w : goalCommandFor(t, params)) line += (line.empty() ? "" : " ") + shellWord(w);
      os << "# " << line << "\n";
      continue;
    }
    os << "# " << fill(t.points == 1 ? tr("{} ({} point): submit {}.png as this line writes it, labels and all (no --no-labels)")
                                           : tr("{} ({} points): submit {}.png as this line writes it, labels and all (no --no-labels)"),
                              {t.name, pts, t.name}) << "\n";
    for (const std::string& w : commandFor(t, params)) line += (line.empty() ? "" : " ") + shellWord(w);
    os << line << "\n";
  }
}

}  // namespace

int cmdAssignment(const std::string& file, const std::string& student, bool json, const std::string& binDir,
                  const std::string& rosterFile, const std::string& allDir) {
  using grade::RosterEntry;
  using grade::FolderMatch;
  if (student.empty() && allDir.empty())
    throw std::invalid_argument("--student: empty value (a student's id, as their folder is named)");
  const Assignment a = loadAssignment(file, binDir);
  // The roster (--roster, else the assignment's own): --student must be on it (issue 46: a sheet
  // was printed for any string, and a name drew another variant than the id).
  const std::string rosterPath = !rosterFile.empty() ? rosterFile : a.roster;
  const std::vector<RosterEntry> roster = rosterPath.empty() ? std::vector<RosterEntry>{} : grade::loadRoster(rosterPath);
  auto label = [](const RosterEntry& e) { return e.name.empty() ? e.id : e.id + " (" + e.name + ")"; };
  if (!allDir.empty()) {
    if (roster.empty())
      throw std::invalid_argument(fill(tr("--all-students '{}' needs a roster (--roster FILE, or roster = in the assignment)"), {allDir}));
    for (const std::string& w : a.warnings) std::cerr << "labgrade: " << tr("warning:") << " " << w << "\n";
    std::error_code ec;
    fs::create_directories(allDir, ec);
    if (ec) throw std::invalid_argument(fill(tr("cannot create --all-students '{}': {}"), {allDir, ec.message()}));
    for (const RosterEntry& e : roster) {
      // Written whole, then renamed: no half-written sheet.
      const fs::path out = fs::path(allDir) / (report::safeName(e.id) + (json ? ".json" : ".txt"));
      const fs::path tmp = out.string() + ".tmp";
      {
        std::ofstream f(tmp, std::ios::binary);
        writeSheet(f, a, e.id, label(e), json);
        if (!f) throw std::runtime_error(fill(tr("cannot write '{}'"), {tmp.string()}));
      }
      fs::rename(tmp, out, ec);
      if (ec) throw std::runtime_error(fill(tr("cannot write '{}'"), {out.string()}));
    }
    std::cerr << "labgrade: " << fill(tr("{} in {}"), {plural("{} sheet", "{} sheets", (long long)roster.size()), allDir}) << "\n";
    return 0;
  }
  if (roster.empty()) {
    writeSheet(std::cout, a, student, student, json);
    return 0;
  }
  const FolderMatch m = grade::matchFolder(roster, student);
  if (m.entry < 0) {
    if (!m.several.empty()) {
      std::string names;
      for (int i : m.several) names += (names.empty() ? "" : ", ") + label(roster[size_t(i)]);
      throw std::invalid_argument(fill(tr("--student '{}' matches several students of the roster: {} (give the id)"), {student, names}));
    }
    throw std::invalid_argument(fill(tr("--student '{}' is not on the roster '{}'{}"),
                                     {student, rosterPath, m.closest >= 0 ? fill(tr(" (did you mean {}?)"), {label(roster[size_t(m.closest)])})
                                                                          : std::string(tr(" (an id or a name it lists)"))}));
  }
  const RosterEntry& e = roster[size_t(m.entry)];
  if (e.id != student)
    std::cerr << "labgrade: " << fill(tr("--student '{}' is {} on the roster: the sheet is theirs"), {student, label(e)}) << "\n";
  writeSheet(std::cout, a, e.id, label(e), json);
  return 0;
}

int cmdGradescopeBundle(const std::string& file, const std::string& out, const std::string& binDir, const std::string& sourceDir) {
  const Assignment a = loadAssignment(file, binDir);  // a bad file is refused before anything is written
  for (const std::string& w : a.warnings) std::cerr << "labgrade: " << tr("warning:") << " " << w << "\n";
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_empty(out, ec))
    throw std::invalid_argument(fill(tr("--out '{}' is not empty (the bundle is made in a new folder)"), {out}));
  const fs::path o(out), src(sourceDir);
  if (!fs::is_regular_file(src / "tools" / "gradescope" / "setup.sh", ec))
    throw std::runtime_error(fill(tr("the suite's source is not at '{}' (tools/gradescope/setup.sh is missing)"), {sourceDir}));
  fs::create_directories(o / "suite", ec);
  if (ec) throw std::invalid_argument(fill(tr("cannot create --out '{}': {}"), {out, ec.message()}));
  // The suite: what git tracks (no build output, no .git), or the source folders as they are.
  // git and tar are started with an argument vector: no shell reads the paths.
  auto tool = [](const char* name) {
    for (const char* dir : {"/usr/bin/", "/bin/"})
      if (access((std::string(dir) + name).c_str(), X_OK) == 0) return std::string(dir) + name;
    return std::string();
  };
  const fs::path tarFile = o / "suite.tar";
  const std::string git = tool("git"), tar = tool("tar");
  const bool archived = !git.empty() && !tar.empty() &&
                        grade::runProgram(git, {"-C", sourceDir, "archive", "--format=tar", "-o", tarFile.string(), "HEAD"}).first == 0 &&
                        grade::runProgram(tar, {"-x", "-f", tarFile.string(), "-C", (o / "suite").string()}).first == 0;
  fs::remove(tarFile, ec);
  if (!archived || !fs::exists(o / "suite" / "CMakeLists.txt")) {
    for (const char* d : {"CMakeLists.txt", "cmake", "common", "labs", "shaders", "tools", "scripts", "reference_images"})
      fs::copy(src / d, o / "suite" / d, fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
  }
  fs::copy_file(src / "tools" / "gradescope" / "setup.sh", o / "setup.sh", ec);
  fs::copy_file(src / "tools" / "gradescope" / "run_autograder", o / "run_autograder", ec);
  {
    // A Gradescope run grades one student: a roster would make everyone else "missing" and put
    // their files beside the student's, so the bundle's copy has its roster line commented out.
    std::ifstream in(file, std::ios::binary);
    std::string text, line;
    while (std::getline(in, line)) {
      const size_t k = line.find_first_not_of(" \t");
      if (k != std::string::npos && line.compare(k, 6, "roster") == 0 && line.find('=', k) != std::string::npos &&
          line.find_first_not_of(" \t", k + 6) == line.find('=', k))
        line = "# " + line + "  (Gradescope grades one student at a time: no roster)";
      text += line + "\n";
    }
    if (!parseAssignment(text, file).roster.empty())
      throw std::invalid_argument(fill(tr("{}: the roster must be one line, roster = \"FILE\", for a Gradescope bundle"), {file}));
    std::ofstream(o / "assignment.toml", std::ios::binary) << text;
    // The roster itself goes with the bundle (read first: a bad one makes no bundle): run_autograder
    // maps the submitter's email to the roster's id, so that Gradescope draws the variants of the
    // id, as the task sheets and `batch` do (issue 46).
    if (!a.roster.empty()) {
      grade::loadRoster(a.roster);
      fs::copy_file(a.roster, o / "roster.csv", ec);
      if (ec) throw std::runtime_error(fill(tr("cannot copy the roster '{}' into the bundle: {}"), {a.roster, ec.message()}));
    }
  }
  if (ec) throw std::runtime_error(fill(tr("cannot write the bundle into '{}': {}"), {out, ec.message()}));
  std::set<std::string> chapters;
  for (const Task& t : a.tasks) chapters.insert(t.chapter);
  std::string list;
  for (const std::string& c : chapters) list += c + "\n";
  FILE* f = std::fopen((o / "chapters.txt").c_str(), "w");
  if (!f || std::fputs(list.c_str(), f) < 0 || std::fclose(f) != 0) throw std::runtime_error("cannot write chapters.txt");
  for (const char* x : {"setup.sh", "run_autograder"})
    fs::permissions(o / x, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  std::cout << "labgrade: Gradescope bundle for '" << a.name << "' in " << out << ": setup.sh, run_autograder, assignment.toml, "
            << (a.roster.empty() ? "" : "roster.csv, ") << "chapters.txt, suite/\n"
            << "labgrade: zip its contents (cd " << out << " && zip -r ../autograder.zip .) and upload it as the autograder\n";
  return 0;
}

}  // namespace lab
