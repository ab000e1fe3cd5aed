// The shared command line of every chapter: its options, their checks, and the answers that
// need no GL context (--list-scenes, --list-exercises, --exercise, --example, --list-params).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <regex>
#include <sstream>

#include "common/app/app.hpp"
#include "common/i18n/i18n.hpp"
#include "common/app/glossary.hpp"
#include "common/app/keys.hpp"
#include "common/gl/gpu.hpp"

namespace lab {

// Course sections compare as version numbers: 2.3.10 comes after 2.3.4.
static bool sectionLess(const std::string& a, const std::string& b) {
  std::stringstream sa(a), sb(b);
  std::string x, y;
  while (true) {
    bool ha = bool(std::getline(sa, x, '.')), hb = bool(std::getline(sb, y, '.'));
    if (!ha || !hb) return !ha && hb;
    int ix = std::atoi(x.c_str()), iy = std::atoi(y.c_str());
    if (ix != iy) return ix < iy;
  }
}

std::vector<const SceneInfo*> orderedScenes() {
  std::vector<const SceneInfo*> v;
  for (const auto& s : sceneRegistry()) v.push_back(&s);
  std::stable_sort(v.begin(), v.end(), [](const SceneInfo* a, const SceneInfo* b) {
    return sectionLess(a->section, b->section);
  });
  return v;
}

// The chapter's exercises and examples in the notes' order (2.1, 2.4.1, 2.4.2, 2.4.3, ..., 2.4.16),
// whatever order their files registered them in.
static std::vector<const ExerciseInfo*> orderedExercises() {
  std::vector<const ExerciseInfo*> v;
  for (const auto& e : exerciseRegistry()) v.push_back(&e);
  std::stable_sort(v.begin(), v.end(), [](const ExerciseInfo* a, const ExerciseInfo* b) { return sectionLess(a->id, b->id); });
  return v;
}

namespace {

std::string sceneNames(bool legacyOnly) {
  std::string s;
  for (const auto* i : orderedScenes())
    if (!legacyOnly || i->legacy) s += (s.empty() ? "" : ", ") + i->name;
  return s;
}

void parseSize(const std::string& text, int& w, int& h) {
  static const std::regex re(R"((\d{1,6})x(\d{1,6}))");
  std::smatch m;
  if (!std::regex_match(text, m, re))
    throw UsageError(fill(tr("invalid size '{}' (expected WxH, e.g. 1200x700, each 1..{})"), {text, std::to_string(kMaxRenderSide)}));
  w = std::stoi(m[1]);
  h = std::stoi(m[2]);
  if (w < 1 || h < 1 || w > kMaxRenderSide || h > kMaxRenderSide)
    throw UsageError(fill(tr("invalid size '{}' (each side must be 1..{}: a larger picture takes gigabytes and minutes on a laptop)"),
                          {text, std::to_string(kMaxRenderSide)}));
}

Json exerciseJson(const ExerciseInfo& e, const Answer& a) {
  Json j = Json::object();
  j["id"] = e.id;
  j["question"] = tr(e.question);
  j["answer"] = a.answer;
  j["steps"] = a.steps;
  return j;
}

// An answer as a student reads it (--json keeps the JSON): "intersect: true; relation: skew",
// a list of numbers as a tuple "(3, 1)", numbers in their shortest form, strings bare.
// A word of the answers' JSON (a key, a string value) in the run's language (issue 32): the
// exercises mark them LAB_TEXT where they write them (the JSON, --json, keeps the English
// identities the tests compare); a value made from a pattern around numbers ("the point (-1, 1)",
// common/math/conic.cpp's centres) is matched back to its pattern and filled in Romanian.
std::string answerWord(const std::string& english) {
  if (language() == "en") return english;
  static const char* const kPatterns[] = {"the point {}", "the line {} + s {}", "the plane {} + s {} + t {}"};
  for (const char* p : kPatterns) {
    std::string re;  // the pattern as a regular expression: each {} one group
    for (const char* c = p; *c; ++c)
      if (c[0] == '{' && c[1] == '}') re += "(.+?)", ++c;
      else if (std::strchr("\\^$.|?*+()[]{}", *c)) re += std::string("\\") + *c;
      else re += *c;
    std::smatch m;
    if (!std::regex_match(english, m, std::regex(re))) continue;
    std::string out = tr(p);
    for (size_t g = 1; g < m.size(); ++g)
      if (const size_t at = out.find("{}"); at != std::string::npos) out.replace(at, 2, m[g].str());
    return out;
  }
  return tr(english);
}

std::string answerText(const Json& j) {
  std::string s;
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) s += (s.empty() ? "" : "; ") + answerWord(key) + ": " + answerText(value);
    return s;
  }
  if (j.is_array()) {
    if (j.empty()) return tr("none");
    const bool numbers = std::all_of(j.begin(), j.end(), [](const Json& x) { return x.is_number(); });
    for (const Json& x : j) s += (s.empty() ? "" : ", ") + answerText(x);
    return numbers ? "(" + s + ")" : "[" + s + "]";
  }
  if (j.is_string()) return answerWord(j.get<std::string>());
  if (j.is_boolean()) return j.get<bool>() ? tr("true") : tr("false");  // the JSON's own words in English
  return dumpJson(j);
}

void printExercise(const ExerciseInfo& e, bool json) {
  Answer a = e.solve();
  if (json) {
    std::cout << dumpJson(exerciseJson(e, a), 2) << "\n";
    return;
  }
  std::cout << (e.example ? tr("Example") : tr("Exercise")) << " " << e.id << "\n" << tr(e.question) << "\n\n";
  for (const auto& s : a.steps) std::cout << s << "\n";
  std::cout << "\n" << tr("Answer:") << " " << answerText(a.answer) << "\n";
}

std::string keysHelp() {
  std::string s = std::string(tr("Window keys (every chapter):")) + "\n";
  for (const auto& k : keyTable()) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "  %-10s %s\n", k.name, tr(k.help));
    s += buf;
  }
  s += std::string("  ") + tr("(each scene's own keys are listed by --list-params and in the panel)") + "\n";
  return s;
}

// The backends this build has, as --backend takes them.
#ifdef _WIN32
std::string backendChoices() { return "auto, window, hidden"; }
#elif defined(__EMSCRIPTEN__)
std::string backendChoices() { return "auto, window, webgl"; }
#else
std::string backendChoices() { return haveOSMesa() ? "auto, window, osmesa, egl" : "auto, window, egl"; }
#endif

// Every option, bound to where its value goes.
struct Parser {
  CLI::App app;
  std::string framesText, timeText, renderList, language;  // as typed, so that messages quote them
  std::vector<CLI::Option*> needValue;            // an empty value is a mistake, not "not given"
  CLI::Option *framesOpt = nullptr, *timeOpt = nullptr;

  Parser(RunConfig& cfg, Request& req) : app{tr(cfg.title) + "\n", cfg.chapter} {
    // CLI11's own words, in the language chosen (setLanguage ran before: chooseLanguage).
    app.get_formatter()->label("Usage", tr("Usage"));
    app.get_formatter()->label("OPTIONS", tr("OPTIONS"));
    app.option_defaults()->group(tr("Options"));
    app.set_help_flag("-h,--help", tr("Print this help (with the window keys) and exit"));
    app.add_flag("--version", req.version, tr("The suite's version and the folder the shaders are read from"));
    app.add_flag("--list-scenes", req.listScenes, tr("One line per scene: name, course section, description"));
    needValue.push_back(app.add_option("--scene", req.scene, tr("Scene to show: a name from --list-scenes, or 'all' (default: the first)")));
    app.add_flag("--headless", cfg.headless, tr("No window: render offscreen"));
    needValue.push_back(app.add_option("--backend", req.backend,
#ifdef _WIN32
        tr("auto|window|hidden (auto: a window, or with --headless a hidden window drawing offscreen)")));
#else
        haveOSMesa() ? tr("auto|window|osmesa|egl (auto: a window when there is a display, else osmesa, else egl)")
                     : tr("auto|window|egl (auto: a window when there is a display, else egl; this build has no OSMesa)")));
#endif
    needValue.push_back(app.add_option("--size", req.size, tr("Offscreen size WxH (default: the scene's own)")));
    needValue.push_back(app.add_option("--window-size", req.windowSize,
                                       tr("The window's size WxH, from 800x560 (default: the scene's beside the panel, at most 1600x1000)")));
    needValue.push_back(app.add_option("--screenshot", cfg.screenshot, tr("PNG path for one scene, or a folder ending in / receiving <scene>.png")));
    framesOpt = app.add_option("--frames", framesText, tr("Render N frames, then exit (window mode too)"));
    timeOpt = app.add_option("--time", timeText, tr("Clock value in seconds for animated scenes (each further frame adds 1/60 s)"));
    needValue.insert(needValue.end(), {framesOpt, timeOpt});
    app.add_option("--set", req.sets, tr("KEY=VALUE: a scene parameter (repeatable; see --list-params)"));
    app.add_flag("--list-params", req.listParams, tr("The scene's parameters with defaults and ranges, and its keys"));
    app.add_flag("--benchmark", cfg.benchmark, tr("Print frame-time statistics (frames, mean, p50, p99 ms)"));
    app.add_flag("--legacy", cfg.legacy, tr("Draw the course's own fixed-function code (the legacy twin): offscreen, or in a window with --backend window (key L switches there)"));
    needValue.push_back(app.add_option("--exercise", req.exercise, tr("Worked answer to a numbered exercise of the course, e.g. 2.4.1 (all: every one of the chapter)")));
    needValue.push_back(app.add_option("--example", req.example, tr("Worked answer to a numbered example of the course, e.g. 2.1")));
    app.add_flag("--json", req.json, tr("With --exercise/--example: print {id, question, answer, steps} as JSON"));
    app.add_flag("--list-exercises", req.listExercises, tr("The exercises and examples this chapter answers"));
    app.add_flag("--glossary", req.glossary, tr("The notes' Romanian terms with their English and GL names, and where each is shown (Markdown)"));
    app.add_flag("--print-gl", req.printGl, tr("Print the scene's fixed-function code (the course's calls) for the current parameters"));
    // --render-list is taken by runChapter before this parser; listed here for --help.
    app.add_option("--render-list", renderList,
                   tr("FILE: one headless render per line, each line a command's options (--scene S --set K=V --screenshot OUT.png), in one process; given alone"));
    needValue.push_back(app.add_option("--export-glut", req.exportGlut,
        tr("FILE.c: write the scene as a complete freeglut program in the course's style; a folder (ending in /) receives <scene>.c for every scene chosen")));
    app.add_flag("--no-labels", cfg.noLabels, tr("Render without the text labels (what an exported program draws)"));
    app.add_option("--lang", language, tr("en or ro: the language of everything printed (default: LANGUAGE, LC_ALL, LC_MESSAGES, LANG)"));
    app.footer("\n" + keysHelp());
  }
};

void checkFramesAndTime(const Parser& p, RunConfig& cfg) {
  if (p.framesOpt->count()) {
    char* end = nullptr;
    errno = 0;
    const long long n = std::strtoll(p.framesText.c_str(), &end, 10);
    if (*end || errno || n < 1 || n > kMaxFrames || !std::isdigit(static_cast<unsigned char>(p.framesText[0])))
      throw UsageError(fill(tr("invalid frame count '{}' (allowed: whole numbers 1..{})"), {p.framesText, std::to_string(kMaxFrames)}));
    cfg.frames = int(n);
    cfg.framesGiven = true;
  }
  if (p.timeOpt->count()) {
    char* end = nullptr;
    const double t = std::strtod(p.timeText.c_str(), &end);
    if (*end || !(t >= 0 && t <= 1e6)) throw UsageError(fill(tr("invalid time '{}' (allowed: 0..1000000 seconds)"), {p.timeText}));
    cfg.time = t;
  }
}

void checkBackend(const std::string& backend, RunConfig& cfg) {
  if (backend == "auto") cfg.backend = Backend::Auto;
  else if (backend == "window") cfg.backend = Backend::Window;
#ifdef _WIN32
  else if (backend == "hidden") cfg.backend = Backend::Hidden;
  else if (backend == "osmesa" || backend == "egl")
    throw UsageError(fill(tr("backend '{}' is not in the Windows build (Windows has no {}; headless renders use a hidden window; "
                             "allowed: {})"),
                          {backend, backend == "egl" ? "EGL" : "OSMesa", backendChoices()}));
#endif
#ifdef __EMSCRIPTEN__  // a browser: its WebGL 2 context, or the window over the page's canvas
  else if (backend == "webgl") cfg.backend = Backend::WebGL;
  else if (backend == "osmesa" || backend == "egl" || backend == "hidden")
    throw UsageError(fill(tr("unknown backend '{}' (allowed: {})"), {backend, backendChoices()}));
#endif
  else if (backend == "osmesa" && haveOSMesa()) cfg.backend = Backend::OSMesa;
  else if (backend == "egl") cfg.backend = Backend::EGL;
  else if (backend == "osmesa")
    throw UsageError(tr("backend 'osmesa' is not in this build (configured without OSMesa; allowed: auto, window, egl)"));
  else throw UsageError(fill(tr("unknown backend '{}' (allowed: {})"), {backend, backendChoices()}));
  if (cfg.backend == Backend::Window && cfg.headless) throw UsageError(tr("--backend window contradicts --headless"));
  const std::string twin = backendName(legacyBackend());
  // The twin draws in the build's compatibility context; a window (asked for by name) shows it.
  if (cfg.legacy && cfg.backend != Backend::Auto && cfg.backend != Backend::Window && cfg.backend != legacyBackend())
    throw UsageError(fill(tr("--legacy draws in {}'s compatibility context; --backend {} cannot carry it (allowed with --legacy: "
                             "auto, window, {})"),
                          {twin, backend, twin}));
}

// The informational flags answer alone: anything else given with them would mean nothing (and
// would look as if it had been done). Every option given is walked, so a new flag is covered too.
void refuseWith(const Request& req, const char* what, std::initializer_list<const char*> allowed) {
  for (const std::string& o : req.given) {
    if (o == what || o == "--help" || o == "--lang") continue;  // --lang: the language it prints in
    if (std::find_if(allowed.begin(), allowed.end(), [&](const char* x) { return o == x; }) != allowed.end()) continue;
    throw UsageError(fill(tr("{} means nothing with {} (it only prints; give it alone)"), {o, what}));
  }
}

bool given(const Request& req, const char* name) { return std::find(req.given.begin(), req.given.end(), name) != req.given.end(); }

// Which chapter answers a numbered exercise or example of the notes, by its section (COURSE.md):
// "5.6.1" -> lighting. "" for a number of no section the suite has.
std::string chapterOfSection(const std::string& id) {
  static const std::pair<const char*, const char*> prefixes[] = {
      {"6.4.1", "blending"}, {"6.4.2", "fog"}, {"6.3", "fog"}, {"8.1", "quadrics"}, {"8.2", "bezier"}, {"8.3", "bezier"},
      {"1.", "primitives"}, {"2.", "primitives"}, {"3.", "transforms"}, {"4.", "viewing"}, {"5.", "lighting"},
      {"6.", "blending"}, {"7.", "textures"}};
  for (const auto& [prefix, chapter] : prefixes)
    if (id.compare(0, std::strlen(prefix), prefix) == 0) return chapter;
  return "";
}

// --exercise ID / --example ID (or all).
void answerExercise(const Request& req, const std::string& chapter) {
  const bool isExample = req.exercise.empty();
  const std::string id = isExample ? req.example : req.exercise;
  if (id == "all") {  // every exercise (or example) of the chapter; with --json, one array
    Json all = Json::array();
    bool first = true;
    for (const ExerciseInfo* p : orderedExercises()) {
      const ExerciseInfo& e = *p;
      if (e.example != isExample) continue;
      if (req.json) {
        all.push_back(exerciseJson(e, e.solve()));
      } else {
        if (!first) std::cout << "\n";
        printExercise(e, false);
      }
      first = false;
    }
    if (req.json) std::cout << dumpJson(all, 2) << "\n";
    return;
  }
  std::string known;
  for (const ExerciseInfo* p : orderedExercises()) {
    const ExerciseInfo& e = *p;
    if (e.example != isExample) continue;
    if (e.id == id) { printExercise(e, req.json); return; }
    known += (known.empty() ? "" : ", ") + e.id;
  }
  // Another chapter's number (issue 46: primitives --exercise 5.6.1): say whose it is.
  if (const std::string owner = chapterOfSection(id); !owner.empty() && owner != chapter)
    throw UsageError(fill(isExample ? tr("{} is an example of {}, not of {}: run {} --example {}")
                                    : tr("{} is an exercise of {}, not of {}: run {} --exercise {}"),
                          {id, owner, chapter, owner, id}));
  const std::string allowed = known.empty() ? std::string(tr("none in this chapter")) : known + ", all";
  throw UsageError(fill(isExample ? tr("unknown example '{}' (allowed: {})") : tr("unknown exercise '{}' (allowed: {})"), {id, allowed}));
}

}  // namespace

// CLI11's own messages in our words and the language chosen (issue 46), for the errors a student
// meets: an option without its value, a value that is not a number, two options that exclude
// each other; anything else as CLI11 says it.
static std::string parseErrorMessage(const CLI::ParseError& e, const CLI::App& app) {
  std::string msg = e.what();
  std::replace(msg.begin(), msg.end(), '\n', ' ');
  const std::string kind = e.get_name();
  const std::string first = msg.substr(0, msg.find_first_of(": "));
  if (kind == "ArgumentMismatch" && first.compare(0, 2, "--") == 0) return fill(tr("{} needs a value (see --help)"), {first});
  if (kind == "ConversionError" && msg.find(" = ") != std::string::npos) {
    const size_t at = msg.find(": "), eq = msg.find(" = ");
    if (at != std::string::npos && at < eq)
      return fill(tr("invalid value '{}' for {} (see --help)"), {msg.substr(eq + 3), msg.substr(at + 2, eq - at - 2)});
  }
  if (kind == "ExcludesError" && msg.find(" excludes ") != std::string::npos)
    return fill(tr("{} and {}: one at a time (see --help)"), {first, msg.substr(msg.find(" excludes ") + 10)});
  (void)app;
  return msg + " " + tr("(see --help)");
}

bool parseCommandLine(int argc, char** argv, RunConfig& cfg, Request& req) {
  if (const std::string e = chooseLanguage(argc, argv); !e.empty()) throw UsageError(e);
  Parser p(cfg, req);
  // What CLI11 would call "extras" is checked here, in argv's order and our words (issue 46: "The
  // following arguments were not expected: lines --secne", the value before its option).
  p.app.allow_extras();
  try {
    p.app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << p.app.help();
    return false;
  } catch (const CLI::ParseError& e) {
    throw UsageError(parseErrorMessage(e, p.app));
  }
  if (const std::vector<std::string> rest = p.app.remaining(); !rest.empty()) {
    const auto opt = std::find_if(rest.begin(), rest.end(), [](const std::string& a) { return a.size() > 1 && a[0] == '-'; });
    if (opt == rest.end()) throw UsageError(fill(tr("unexpected argument '{}' (every option starts with --; see --help)"), {rest.front()}));
    const std::string name = opt->substr(0, opt->find('='));
    std::vector<std::string> names;
    for (const CLI::Option* o : p.app.get_options())
      for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
    const std::string near = closestWord(name, names);
    throw UsageError(near.empty() ? fill(tr("unknown option '{}' (see --help)"), {name})
                                  : fill(tr("unknown option '{}': did you mean {}? (see --help)"), {name, near}));
  }
  for (const CLI::Option* o : p.app.get_options())
    if (o->count() > 0) req.given.push_back(o->get_name());  // "--long" (the first long name)
  for (const CLI::Option* o : p.needValue)
    for (const std::string& r : o->results())
      if (r.empty()) throw UsageError(fill(tr("empty value for {} (it needs one; see --help)"), {o->get_name()}));
  checkFramesAndTime(p, cfg);
  // A scene key that the shared table already uses would never reach the scene.
  for (const auto& info : sceneRegistry())
    if (!info.keyConflict.empty()) throw std::runtime_error(info.keyConflict);
  // Every flag is checked, whatever else is asked (an informational flag included).
  checkBackend(req.backend, cfg);
  if (!req.windowSize.empty()) {
    parseSize(req.windowSize, cfg.windowWidth, cfg.windowHeight);
    if (cfg.windowWidth < 800 || cfg.windowHeight < 560)
      throw UsageError(fill(tr("invalid --window-size '{}' (at least 800x560: the panel and a scene beside it)"), {req.windowSize}));
    if (cfg.headless) throw UsageError(tr("--window-size sizes the window; with --headless, --size sets the picture's size"));
  }
  if (!req.size.empty()) {
    parseSize(req.size, cfg.width, cfg.height);
    cfg.sizeGiven = true;
  }
  for (const auto& kv : req.sets) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError(fill(tr("invalid --set '{}' (expected KEY=VALUE; see --list-params)"), {kv}));
    if (eq + 1 == kv.size()) throw UsageError(fill(tr("empty value in --set '{}' (expected KEY=VALUE; see --list-params)"), {kv}));
  }
  cfg.sets = req.sets;
  return true;
}

bool answerInformational(const RunConfig& cfg, const Request& req) {
  if (given(req, "--exercise") && given(req, "--example")) throw UsageError(tr("--exercise and --example: one at a time"));
  if (req.version) {
    refuseWith(req, "--version", {});
    const std::string root = shaderRoot();
    std::cout << cfg.chapter << " (gl-course-labs " << LAB_PROJECT_VERSION << ")\nshaders: "
              << (root.empty() ? "compiled into the program" : root) << "\n";
    return true;
  }
  if (req.glossary) {
    refuseWith(req, "--glossary", {});
    std::cout << glossaryMarkdown();
    return true;
  }
  if (req.listScenes) refuseWith(req, "--list-scenes", {"--legacy"});
  if (req.listExercises) refuseWith(req, "--list-exercises", {});
  if (!req.exercise.empty()) refuseWith(req, "--exercise", {"--json"});
  if (!req.example.empty()) refuseWith(req, "--example", {"--json"});
  if (req.listParams) refuseWith(req, "--list-params", {"--scene", "--set", "--size", "--legacy", "--headless", "--backend"});
  if (req.listScenes) {
    for (const auto* s : orderedScenes())
      if (!cfg.legacy || s->legacy) std::cout << s->name << "  " << s->section << "  " << tr(s->description) << "\n";
    return true;
  }
  if (req.listExercises) {
    for (const ExerciseInfo* e : orderedExercises())
      std::cout << (e->example ? "--example " : "--exercise ") << e->id << "  " << tr(e->question) << "\n";
    return true;
  }
  if (!req.exercise.empty() || !req.example.empty()) {
    answerExercise(req, cfg.chapter);
    return true;
  }
  if (req.json) throw UsageError(tr("--json goes with --exercise or --example"));
  return false;
}

void chooseScenes(RunConfig& cfg, const Request& req) {
  auto ordered = orderedScenes();
  if (ordered.empty()) throw UsageError(tr("this chapter has no scenes yet"));
  std::vector<const SceneInfo*> chosen;
  const std::string& scene = req.scene;
  if (scene.empty()) {
    chosen.push_back(ordered.front());
    if (cfg.legacy && !ordered.front()->legacy) {
      chosen.clear();
      for (auto* s : ordered)
        if (s->legacy) { chosen.push_back(s); break; }
    }
  } else if (scene == "all") {
    for (auto* s : ordered)
      if (!cfg.legacy || s->legacy) chosen.push_back(s);
  } else {
    for (auto* s : ordered)
      if (s->name == scene) chosen.push_back(s);
    if (chosen.empty()) {
      std::vector<std::string> names{"all"};
      for (auto* s : ordered) names.push_back(s->name);
      if (const std::string near = closestWord(scene, names); !near.empty())
        throw UsageError(fill(tr("unknown scene '{}': did you mean {}? (allowed: {}, all)"), {scene, near, sceneNames(false)}));
      throw UsageError(fill(tr("unknown scene '{}' (allowed: {}, all)"), {scene, sceneNames(false)}));
    }
    if (cfg.legacy && !chosen.front()->legacy)
      throw UsageError(fill(tr("scene '{}' has no legacy twin (scenes with one: {})"), {scene, sceneNames(true)}));
  }
  if (chosen.empty()) throw UsageError(tr("no scene of this chapter has a legacy twin"));
  for (auto* info : chosen) {
    SceneSlot slot;
    slot.info = info;
    instantiate(slot, cfg);
    cfg.scenes.push_back(std::move(slot));
  }
  // Every --set key must belong to a chosen scene (all of them, for a single scene).
  for (const auto& kv : req.sets) {
    std::string key = kv.substr(0, kv.find('='));
    bool any = false;
    for (auto& s : cfg.scenes) any = any || s.params.find(key);
    if (!any) {
      if (cfg.scenes.size() == 1) applySets(cfg.scenes.front(), {kv}, true);
      throw UsageError(fill(tr("unknown parameter '{}' (no chosen scene has it; see --list-params)"), {key}));
    }
  }
}

void printParams(const RunConfig& cfg) {
  std::cout << tr("values: integers as 12 or -3, hex parameters also as 0x00FF; numbers as 2, 0.5 or 1e-3; "
                  "booleans true or false; choices exactly as listed; no spaces") << "\n";
  for (auto& s : cfg.scenes) {
    std::cout << s.info->name << " (" << s.info->section << "): " << tr(s.info->description) << "\n";
    if (s.params.all().empty()) std::cout << "  " << tr("(no parameters)") << "\n";
    // The frame these values draw, described once, so that a parameter can tell whether it does
    // anything now (the panel hides one that does not).
    Frame f;
    f.width = s.width;
    f.height = s.height;
    f.time = cfg.time;
    (void)s.scene->describe(f);
    for (const auto& p : s.params.all()) {
      char buf[512];
      std::snprintf(buf, sizeof buf, "  %-16s %-14s %-28s %s%s\n", p.key.c_str(), p.defaultText.c_str(), p.rangeText().c_str(),
                    tr(p.help).c_str(), p.shown && !p.shown() ? tr(" [no effect with these values: hidden in the panel]") : "");
      std::cout << buf;
    }
    for (const auto& k : s.scene->keys()) std::cout << "  " << fill(tr("key {}: {} ({})"), {keyName(k.key), tr(k.help), k.param}) << "\n";
    for (const auto& d : s.scene->drags()) {
      const std::string params = d.paramX + (d.paramX.empty() || d.paramY.empty() ? "" : ", ") + d.paramY;
      std::cout << "  " << fill(d.button ? tr("right-drag: {} ({})") : tr("left-drag: {} ({})"), {tr(d.help), params}) << "\n";
    }
  }
}

}  // namespace lab
