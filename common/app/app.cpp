// The framework's main: the shared command line, headless rendering, screenshots, exercises.
#include "common/app/app.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>

#include "common/gl/gpu.hpp"
#include "common/image/files.hpp"
#include "common/app/keys.hpp"
#include "common/app/platform.hpp"
#include "common/app/text.hpp"

namespace fs = std::filesystem;

// Under AddressSanitizer (the asan preset): the chapter programs do not report leaks. Mesa's
// llvmpipe allocates from the shader code it compiles at run time, whose frames have no symbol
// or module name that a suppression could match, so every program that opens a context would
// "leak" there. Memory errors and undefined behaviour are still reported, and labgrade, the unit
// tests and the fuzz targets (no GL) keep leak detection. ASAN_OPTIONS can still override this.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

namespace lab {

std::vector<SceneInfo>& sceneRegistry() {
  static std::vector<SceneInfo> all;
  return all;
}
SceneRegistrar::SceneRegistrar(SceneInfo info) {
  // One look at a fresh instance (no GL needed): does it have a twin, do its keys collide?
  const auto scene = info.make();
  info.legacy = scene->hasLegacy();
  for (const auto& k : scene->keys())
    for (const auto& shared : keyTable())
      if (shared.key == k.key && info.keyConflict.empty())
        info.keyConflict = "scene " + info.name + " binds key " + keyName(k.key) + " for '" + k.help +
                           "', but every chapter uses it to " + shared.help + "; pick another key";
  ParamList params;
  scene->declare(params);
  for (const auto& d : scene->drags())
    for (const std::string& key : {d.paramX, d.paramY}) {
      const Param* p = key.empty() ? nullptr : params.find(key);
      if (!key.empty() && (!p || (p->type != Param::Type::Float && p->type != Param::Type::Int)) && info.keyConflict.empty())
        info.keyConflict = "scene " + info.name + " drags '" + key + "', which is not one of its number parameters";
    }
  sceneRegistry().push_back(std::move(info));
}
std::vector<ExerciseInfo>& exerciseRegistry() {
  static std::vector<ExerciseInfo> all;
  return all;
}
ExerciseRegistrar::ExerciseRegistrar(ExerciseInfo info) { exerciseRegistry().push_back(std::move(info)); }

namespace {

// Course sections compare as version numbers: 2.3.10 comes after 2.3.4.
bool sectionLess(const std::string& a, const std::string& b) {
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

std::string sceneNames(bool legacyOnly) {
  std::string s;
  for (const auto* i : orderedScenes())
    if (!legacyOnly || i->legacy) s += (s.empty() ? "" : ", ") + i->name;
  return s;
}

// A message stays one line whatever was typed: control characters are shown escaped (\n, \t,
// \x1B), as a C string would write them.
std::string printable(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (c < 0x20 || c == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02X", c);
      out += b;
    } else out += char(c);
  }
  return out;
}

void parseSize(const std::string& text, int& w, int& h) {
  static const std::regex re(R"((\d{1,6})x(\d{1,6}))");
  std::smatch m;
  if (!std::regex_match(text, m, re))
    throw UsageError("invalid size '" + text + "' (expected WxH, e.g. 1200x700, each 1.." +
                     std::to_string(kMaxRenderSide) + ")");
  w = std::stoi(m[1]);
  h = std::stoi(m[2]);
  if (w < 1 || h < 1 || w > kMaxRenderSide || h > kMaxRenderSide)
    throw UsageError("invalid size '" + text + "' (each side must be 1.." + std::to_string(kMaxRenderSide) +
                     ": a larger picture takes gigabytes and minutes on a laptop)");
}

void applySets(SceneSlot& slot, const std::vector<std::string>& sets, bool strict) {
  for (const auto& kv : sets) {
    auto eq = kv.find('=');
    std::string key = kv.substr(0, eq);
    Param* p = slot.params.find(key);
    if (!p) {
      if (strict) {
        std::string keys;
        for (const auto& q : slot.params.all()) keys += (keys.empty() ? "" : ", ") + q.key;
        throw UsageError("unknown parameter '" + key + "' for scene " + slot.info->name +
                         " (allowed: " + (keys.empty() ? "none" : keys) + ")");
      }
      continue;
    }
    std::string err = p->assign(kv.substr(eq + 1));
    if (!err.empty()) throw UsageError(err);
  }
}

static Json exerciseJson(const ExerciseInfo& e, const Answer& a) {
  Json j = Json::object();
  j.set("id", e.id).set("question", e.question).set("answer", a.answer);
  j.set("steps", Json::array(a.steps));
  return j;
}

void printExercise(const ExerciseInfo& e, bool json) {
  Answer a = e.solve();
  if (json) {
    std::cout << exerciseJson(e, a).dump(2) << "\n";
    return;
  }
  std::cout << (e.example ? "Example " : "Exercise ") << e.id << "\n" << e.question << "\n\n";
  for (const auto& s : a.steps) std::cout << s << "\n";
  std::cout << "\nAnswer: " << a.answer.dump() << "\n";
}

std::string keysHelp() {
  std::string s = "Window keys (every chapter):\n";
  for (const auto& k : keyTable()) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "  %-10s %s\n", k.name, k.help);
    s += buf;
  }
  s += "  (each scene's own keys are listed by --list-params and in the panel)\n";
  return s;
}

}  // namespace

double nowMs() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

std::string FrameStats::line(const std::string& scene) const {
  if (ms.empty()) return "";
  std::vector<double> s = ms;
  std::sort(s.begin(), s.end());
  double mean = 0;
  for (double v : s) mean += v;
  mean /= double(s.size());
  auto pct = [&](double p) { return s[std::min(s.size() - 1, size_t(p * double(s.size() - 1) + 0.5))]; };
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "benchmark %s: %zu frames, mean %.3f ms, p50 %.3f ms, p99 %.3f ms; init (shaders, buffers) %.2f ms, "
                "readback %.2f ms, PNG %.2f ms",
                scene.c_str(), s.size(), mean, pct(0.5), pct(0.99), initMs, readMs, pngMs);
  return buf;
}

void instantiate(SceneSlot& slot, const RunConfig& cfg) {
  slot.scene = slot.info->make();
  slot.params = ParamList();
  slot.scene->declare(slot.params);
  applySets(slot, cfg.sets, false);
  slot.width = cfg.sizeGiven ? cfg.width : slot.info->width;
  slot.height = cfg.sizeGiven ? cfg.height : slot.info->height;
}

std::string screenshotPathFor(const RunConfig& cfg, const SceneSlot& slot) {
  if (cfg.screenshot.empty()) return "";
  if (cfg.screenshotDir) return u8string(u8path(cfg.screenshot) / (slot.info->name + ".png"));
  return cfg.screenshot;
}

void saveScreenshot(const std::string& path, Image img, const SceneSlot& slot, const RunConfig& cfg,
                    const Frame& frame, const std::string& backend, const std::string& renderer, bool legacy) {
  const std::vector<Box> labelBoxes = cfg.noLabels ? std::vector<Box>{} : drawLabels(img, frame.labels);
  for (size_t i = 3; i < img.pixels.size(); i += 4) img.pixels[i] = 255;  // screenshots are opaque
  char t[32];
  std::snprintf(t, sizeof t, "%.6g", frame.time);
  img.metadata = {{"lab:chapter", cfg.chapter},
                  {"lab:scene", slot.info->name},
                  {"lab:section", slot.info->section},
                  {"lab:parameters", slot.params.summary()},
                  {"lab:backend", backend},
                  {"lab:renderer", renderer},
                  {"lab:legacy", legacy ? "true" : "false"},
                  {"lab:time", t},
                  {"lab:frames", std::to_string(frame.index + 1)},
                  {"Software", std::string("gl-course-labs ") + LAB_PROJECT_VERSION}};
  // Where the labels are: a student's program draws none, and is graded around them.
  if (!labelBoxes.empty()) img.metadata["lab:labels"] = formatBoxes(labelBoxes);
  std::string err = writePng(path, img);
  if (!err.empty()) throw UsageError(err);
}

// A path that names a folder: it ends in / (or, on Windows, in \ as well).
static bool endsInSeparator(const std::string& path) {
#ifdef _WIN32
  return !path.empty() && (path.back() == '/' || path.back() == '\\');
#else
  return !path.empty() && path.back() == '/';
#endif
}

// The backends this build has, as --backend takes them.
#ifdef _WIN32
static std::string backendChoices() { return "auto, window, hidden"; }
#else
static std::string backendChoices() { return haveOSMesa() ? "auto, window, osmesa, egl" : "auto, window, egl"; }
#endif
// What a twin's screenshot says it was drawn by: egl-legacy.
std::string legacyBackendLabel() { return std::string(backendName(legacyBackend())) + "-legacy"; }

static int renderHeadless(RunConfig& cfg, Context* ctx) {
  const std::string backend = cfg.legacy ? legacyBackendLabel() : backendName(ctx->backend());
  // A long run says how far it is (stderr, at most once a second, after the first 2 s), so
  // that a big --frames or --scene all is not mistaken for a hang.
  const double start = nowMs();
  double lastNote = start;
  size_t sceneNo = 0;
  auto progress = [&](const SceneSlot& slot, int frame) {
    const double now = nowMs();
    if (now - start < 2000 || now - lastNote < 1000) return;
    lastNote = now;
    std::cerr << cfg.chapter << ": " << slot.info->name << " (scene " << sceneNo << " of " << cfg.scenes.size()
              << "), frame " << frame + 1 << " of " << cfg.frames << ", " << int((now - start) / 1000) << " s\n";
  };
  for (auto& slot : cfg.scenes) {
    ++sceneNo;
    Frame frame;
    frame.width = slot.width;
    frame.height = slot.height;
    FrameStats stats;
    Image img;
    img.width = slot.width;
    img.height = slot.height;
    std::string renderer;
    if (cfg.legacy) {
      LegacyContext lc(slot.width, slot.height);
      renderer = lc.renderer;
      for (int i = 0; i < cfg.frames; ++i) {
        frame.index = i;
        frame.time = cfg.time + i / 60.0;
        frame.labels.clear();
        double t0 = nowMs();
        slot.scene->drawLegacy(frame);
        lc.finish();
        stats.ms.push_back(nowMs() - t0);
        progress(slot, i);
      }
      img.pixels = lc.read();
    } else {
      renderer = ctx->renderer;
      double tInit = nowMs();
      Framebuffer fb(slot.width, slot.height);
      slot.scene->init();
      checkGl(("initialising scene " + slot.info->name).c_str());
      stats.initMs = nowMs() - tInit;
      for (int i = 0; i < cfg.frames; ++i) {
        frame.index = i;
        frame.time = cfg.time + i / 60.0;
        frame.labels.clear();
        double t0 = nowMs();
        fb.bind();
        slot.scene->update(frame);
        slot.scene->draw(frame);
        glFinish();
        stats.ms.push_back(nowMs() - t0);
        checkGl(("drawing scene " + slot.info->name).c_str());
        progress(slot, i);
      }
      double tRead = nowMs();
      img.pixels = fb.read();
      stats.readMs = nowMs() - tRead;
    }
    std::string path = screenshotPathFor(cfg, slot);
    if (!path.empty()) {
      double tPng = nowMs();
      saveScreenshot(path, img, slot, cfg, frame, backend, renderer, cfg.legacy);
      stats.pngMs = nowMs() - tPng;
      std::cerr << cfg.chapter << ": " << slot.info->name << " -> " << path << "\n";
    }
    if (cfg.benchmark) std::cout << stats.line(slot.info->name) << "\n";
    slot.scene.reset();  // GL objects are freed while the context is still current
  }
  return kExitOk;
}

// --render-list keeps one headless context for all its lines (loading Mesa's driver and creating
// a context is most of a small render's time).
static bool g_keepContext = false;
static std::unique_ptr<Context> g_keptContext;

static int runOnce(int argc, char** argv, const char* chapter, const char* title) {
  RunConfig cfg;
  cfg.chapter = chapter;
  cfg.title = title;
  const std::string prog = chapter;
  auto fail = [&](int code, const std::string& msg) {
    std::cerr << prog << ": error: " << printable(msg) << "\n";
    return code;
  };

  CLI::App app{std::string(title) + "\n", chapter};
  app.set_help_flag("-h,--help", "Print this help (with the window keys) and exit");
  bool listScenes = false, listParams = false, json = false, listExercises = false;
  std::string scene, size, backend = "auto", exercise, example;
  std::vector<std::string> sets;
  app.add_flag("--list-scenes", listScenes, "One line per scene: name, course section, description");
  auto* sceneOpt = app.add_option("--scene", scene, "Scene to show: a name from --list-scenes, or 'all' (default: the first)");
  app.add_flag("--headless", cfg.headless, "No window: render offscreen");
  auto* backendOpt = app.add_option("--backend", backend,
#ifdef _WIN32
      "auto|window|hidden (auto: a window, or with --headless a hidden window drawing offscreen)");
#else
      haveOSMesa() ? "auto|window|osmesa|egl (auto: a window when there is a display, else osmesa, else egl)"
                   : "auto|window|egl (auto: a window when there is a display, else egl; this build has no OSMesa)");
#endif
  auto* sizeOpt = app.add_option("--size", size, "Offscreen size WxH (default: the scene's own)");
  auto* shotOpt = app.add_option("--screenshot", cfg.screenshot, "PNG path for one scene, or a folder ending in / receiving <scene>.png");
  std::string framesText, timeText;  // as typed, so that messages quote them
  auto* framesOpt = app.add_option("--frames", framesText, "Render N frames, then exit (window mode too)");
  auto* timeOpt = app.add_option("--time", timeText, "Clock value in seconds for animated scenes (each further frame adds 1/60 s)");
  app.add_option("--set", sets, "KEY=VALUE: a scene parameter (repeatable; see --list-params)");
  app.add_flag("--list-params", listParams, "The scene's parameters with defaults and ranges, and its keys");
  app.add_flag("--benchmark", cfg.benchmark, "Print frame-time statistics (frames, mean, p50, p99 ms)");
  app.add_flag("--legacy", cfg.legacy, "Draw the course's own fixed-function code (the legacy twin): offscreen, or in a window with --backend window (key L switches there)");
  auto* exerciseOpt = app.add_option("--exercise", exercise, "Worked answer to a numbered exercise of the course, e.g. 2.4.1 (all: every one of the chapter)");
  auto* exampleOpt = app.add_option("--example", example, "Worked answer to a numbered example of the course, e.g. 2.1");
  app.add_flag("--json", json, "With --exercise/--example: print {id, question, answer, steps} as JSON");
  app.add_flag("--list-exercises", listExercises, "The exercises and examples this chapter answers");
  bool printGl = false;
  std::string exportGlut;
  app.add_flag("--print-gl", printGl, "Print the scene's fixed-function code (the course's calls) for the current parameters");
  std::string renderList;  // taken by runChapter before this parser; listed here for --help
  app.add_option("--render-list", renderList,
                 "FILE: one headless render per line, each line a command's options (--scene S --set K=V --screenshot OUT.png), in one process; given alone");
  auto* exportOpt = app.add_option("--export-glut", exportGlut,
      "FILE.c: write the scene as a complete freeglut program in the course's style; a folder (ending in /) receives <scene>.c for every scene chosen");
  app.add_flag("--no-labels", cfg.noLabels, "Render without the text labels (what an exported program draws)");
  app.footer("\n" + keysHelp());
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    return fail(kExitUsage, msg + " (see --help)");
  }

  try {
    // An option given with an empty value is a mistake, not "not given".
    for (CLI::Option* o : {sceneOpt, backendOpt, sizeOpt, shotOpt, framesOpt, timeOpt, exerciseOpt, exampleOpt, exportOpt})
      for (const std::string& r : o->results())
        if (r.empty()) throw UsageError("empty value for " + o->get_name() + " (it needs one; see --help)");
    if (framesOpt->count()) {
      char* end = nullptr;
      errno = 0;
      const long long n = std::strtoll(framesText.c_str(), &end, 10);
      if (*end || errno || n < 1 || n > kMaxFrames || !std::isdigit(static_cast<unsigned char>(framesText[0])))
        throw UsageError("invalid frame count '" + framesText + "' (allowed: whole numbers 1.." + std::to_string(kMaxFrames) + ")");
      cfg.frames = int(n);
    }
    if (timeOpt->count()) {
      char* end = nullptr;
      const double t = std::strtod(timeText.c_str(), &end);
      if (*end || !(t >= 0 && t <= 1e6)) throw UsageError("invalid time '" + timeText + "' (allowed: 0..1000000 seconds)");
      cfg.time = t;
    }
    // A scene key that the shared table already uses would never reach the scene.
    for (const auto& info : sceneRegistry())
      if (!info.keyConflict.empty()) return fail(kExitRuntime, info.keyConflict);

    // Every flag is checked, whatever else is asked (an informational flag included).
    if (backend == "auto") cfg.backend = Backend::Auto;
    else if (backend == "window") cfg.backend = Backend::Window;
#ifdef _WIN32
    else if (backend == "hidden") cfg.backend = Backend::Hidden;
    else if (backend == "osmesa" || backend == "egl")
      throw UsageError("backend '" + backend + "' is not in the Windows build (Windows has no " +
                       (backend == "egl" ? "EGL" : "OSMesa") + "; headless renders use a hidden window; allowed: " +
                       backendChoices() + ")");
#endif
    else if (backend == "osmesa" && haveOSMesa()) cfg.backend = Backend::OSMesa;
    else if (backend == "egl") cfg.backend = Backend::EGL;
    else if (backend == "osmesa")
      throw UsageError("backend 'osmesa' is not in this build (configured without OSMesa; allowed: auto, window, egl)");
    else throw UsageError("unknown backend '" + backend + "' (allowed: " + backendChoices() + ")");
    if (cfg.backend == Backend::Window && cfg.headless) throw UsageError("--backend window contradicts --headless");
    const std::string twin = backendName(legacyBackend());
    // The twin draws in the build's compatibility context; a window (asked for by name) shows it.
    if (cfg.legacy && cfg.backend != Backend::Auto && cfg.backend != Backend::Window && cfg.backend != legacyBackend())
      throw UsageError("--legacy draws in " + twin + "'s compatibility context; --backend " + backend +
                       " cannot carry it (allowed with --legacy: auto, window, " + twin + ")");
    if (framesOpt->count()) cfg.framesGiven = true;
    if (!size.empty()) { parseSize(size, cfg.width, cfg.height); cfg.sizeGiven = true; }
    for (const auto& kv : sets) {
      const size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw UsageError("invalid --set '" + kv + "' (expected KEY=VALUE; see --list-params)");
      if (eq + 1 == kv.size())
        throw UsageError("empty value in --set '" + kv + "' (expected KEY=VALUE; see --list-params)");
    }
    cfg.sets = sets;

    // The informational flags answer alone: anything else given with them would mean nothing
    // (and would look as if it had been done).
    auto given = [&](const char* name) { return app.count(name) > 0; };
    // Every option CLI11 knows is walked (not a hand-kept list), so a new flag is covered too.
    auto refuseWith = [&](const char* what, std::initializer_list<const char*> allowed) {
      for (const CLI::Option* opt : app.get_options()) {
        const std::string o = opt->get_name();  // "--long" (the first long name)
        if (o == what || opt->count() == 0 || o == "--help") continue;
        if (std::find_if(allowed.begin(), allowed.end(), [&](const char* x) { return o == x; }) != allowed.end()) continue;
        throw UsageError(o + " means nothing with " + what + " (it only prints; give it alone)");
      }
    };
    if (given("--exercise") && given("--example")) throw UsageError("--exercise and --example: one at a time");
    if (listScenes) refuseWith("--list-scenes", {"--legacy"});
    if (listExercises) refuseWith("--list-exercises", {});
    if (!exercise.empty()) refuseWith("--exercise", {"--json"});
    if (!example.empty()) refuseWith("--example", {"--json"});
    if (listParams) refuseWith("--list-params", {"--scene", "--set", "--size", "--legacy", "--headless", "--backend"});
    if (listScenes) {
      for (const auto* s : orderedScenes())
        if (!cfg.legacy || s->legacy) std::cout << s->name << "  " << s->section << "  " << s->description << "\n";
      return kExitOk;
    }
    if (listExercises) {
      for (const auto& e : exerciseRegistry())
        std::cout << (e.example ? "--example " : "--exercise ") << e.id << "  " << e.question << "\n";
      return kExitOk;
    }
    if (!exercise.empty() || !example.empty()) {
      const bool isExample = exercise.empty();
      const std::string id = isExample ? example : exercise;
      std::string known;
      if (id == "all") {  // every exercise (or example) of the chapter; with --json, one array
        Json all = Json::array();
        bool first = true;
        for (const auto& e : exerciseRegistry()) {
          if (e.example != isExample) continue;
          if (json) {
            all.push(exerciseJson(e, e.solve()));
          } else {
            if (!first) std::cout << "\n";
            printExercise(e, false);
          }
          first = false;
        }
        if (json) std::cout << all.dump(2) << "\n";
        return kExitOk;
      }
      for (const auto& e : exerciseRegistry()) {
        if (e.example != isExample) continue;
        if (e.id == id) { printExercise(e, json); return kExitOk; }
        known += (known.empty() ? "" : ", ") + e.id;
      }
      throw UsageError(std::string("unknown ") + (isExample ? "example" : "exercise") + " '" + id +
                       "' (allowed: " + (known.empty() ? "none in this chapter" : known + ", all") + ")");
    }
    if (json) throw UsageError("--json goes with --exercise or --example");

    // Which scenes.
    auto ordered = orderedScenes();
    if (ordered.empty()) throw UsageError("this chapter has no scenes yet");
    std::vector<const SceneInfo*> chosen;
    if (scene.empty()) {
      chosen.push_back(ordered.front());
      if (cfg.legacy && !ordered.front()->legacy) {
        chosen.clear();
        for (auto* s : ordered) if (s->legacy) { chosen.push_back(s); break; }
      }
    } else if (scene == "all") {
      for (auto* s : ordered) if (!cfg.legacy || s->legacy) chosen.push_back(s);
    } else {
      for (auto* s : ordered) if (s->name == scene) chosen.push_back(s);
      if (chosen.empty()) throw UsageError("unknown scene '" + scene + "' (allowed: " + sceneNames(false) + ", all)");
      if (cfg.legacy && !chosen.front()->legacy)
        throw UsageError("scene '" + scene + "' has no legacy twin (scenes with one: " + sceneNames(true) + ")");
    }
    if (chosen.empty()) throw UsageError("no scene of this chapter has a legacy twin");
    for (auto* info : chosen) {
      SceneSlot slot;
      slot.info = info;
      instantiate(slot, cfg);
      cfg.scenes.push_back(std::move(slot));
    }
    // Every --set key must belong to a chosen scene (all of them, for a single scene).
    for (const auto& kv : sets) {
      std::string key = kv.substr(0, kv.find('='));
      bool any = false;
      for (auto& s : cfg.scenes) any = any || s.params.find(key);
      if (!any) {
        if (cfg.scenes.size() == 1) applySets(cfg.scenes.front(), {kv}, true);
        throw UsageError("unknown parameter '" + key + "' (no chosen scene has it; see --list-params)");
      }
    }
    if (listParams) {
      std::cout << "values: integers as 12 or -3, hex parameters also as 0x00FF; numbers as 2, 0.5 or 1e-3; "
                   "booleans true or false; choices exactly as listed; no spaces\n";
      for (auto& s : cfg.scenes) {
        std::cout << s.info->name << " (" << s.info->section << "): " << s.info->description << "\n";
        if (s.params.all().empty()) std::cout << "  (no parameters)\n";
        for (const auto& p : s.params.all()) {
          char buf[512];
          std::snprintf(buf, sizeof buf, "  %-16s %-14s %-28s %s\n", p.key.c_str(), p.defaultText.c_str(),
                        p.rangeText().c_str(), p.help.c_str());
          std::cout << buf;
        }
        for (const auto& k : s.scene->keys())
          std::cout << "  key " << keyName(k.key) << ": " << k.help << " (" << k.param << ")\n";
        for (const auto& d : s.scene->drags())
          std::cout << "  " << (d.button ? "right" : "left") << "-drag: " << d.help << " ("
                    << d.paramX << (d.paramX.empty() || d.paramY.empty() ? "" : ", ") << d.paramY << ")\n";
      }
      return kExitOk;
    }

    // Files the scenes read (textures): before any context, so a bad one is the only line.
    for (auto& s : cfg.scenes) s.scene->prepare();

    // The fixed-function code, printed or exported: no context needed.
    if (printGl || !exportGlut.empty()) {
      for (auto& s : cfg.scenes)
        if (!s.scene->printable())
          throw UsageError("scene '" + s.info->name + "' is not described by the fixed-function model (no code to print)");
      auto frameOf = [&](const SceneSlot& s) {
        Frame f;
        f.width = s.width;
        f.height = s.height;
        f.time = cfg.time;
        return f;
      };
      if (!exportGlut.empty()) {
        // One file, or a folder receiving <scene>.c for each scene (as --screenshot does).
        const bool toFolder = endsInSeparator(exportGlut);
        if (!toFolder && cfg.scenes.size() != 1)
          throw UsageError("--export-glut FILE.c writes one scene (choose it with --scene, or give a folder ending in /)");
        std::error_code ec;
        auto pathFor = [&](const SceneSlot& s) { return toFolder ? exportGlut + s.info->name + ".c" : exportGlut; };
        if (toFolder) {
          if (!fs::is_directory(u8path(exportGlut), ec)) throw UsageError("--export-glut folder '" + exportGlut + "' does not exist");
        } else {
          const fs::path out = u8path(exportGlut);
          const std::string ext = u8string(out.extension());
          if (ext != ".c" && ext != ".cpp" && ext != ".cc")
            throw UsageError("--export-glut '" + exportGlut + "' must end in .c, .cc or .cpp (or / for a folder)");
          const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
          if (!fs::is_directory(dir, ec)) throw UsageError("--export-glut folder '" + u8string(dir) + "' does not exist");
        }
        for (const auto& s : cfg.scenes)
          if (const std::string why = checkWritable(pathFor(s)); !why.empty())
            throw UsageError("cannot write --export-glut '" + pathFor(s) + "': " + why);
        for (auto& s : cfg.scenes) {
          const std::string path = pathFor(s);
          Frame f = frameOf(s);
          std::string header = s.info->section + ": " + s.info->description + "\n" + cfg.chapter + " --scene " + s.info->name;
          for (const auto& kv : cfg.sets) header += " --set " + kv;
          const std::string text = s.scene->exportGlut(f, cfg.chapter + " " + s.info->name, header);
          // Atomic: a temporary file renamed over the target, so a failure leaves no half-written file.
          const std::string tmp = path + ".tmp";
          {
            std::ofstream o(u8path(tmp), std::ios::binary);
            o << text;
            if (!o) {
              fs::remove(u8path(tmp), ec);
              throw UsageError("cannot write '" + path + "'");
            }
          }
          fs::rename(u8path(tmp), u8path(path), ec);
          if (ec) {
            fs::remove(u8path(tmp), ec);
            throw UsageError("cannot write '" + path + "'");
          }
          std::cerr << cfg.chapter << ": " << s.info->name << " -> " << path << "\n";
        }
      }
      if (printGl)
        for (auto& s : cfg.scenes) {
          Frame f = frameOf(s);
          std::cout << "/* " << cfg.chapter << " --scene " << s.info->name << " (" << s.info->section << "), "
                    << s.width << " x " << s.height << " */\n"
                    << s.scene->printGl(f);
        }
      return kExitOk;
    }

    // Where screenshots go: checked before any rendering, so a bad path leaves no file.
    if (!cfg.screenshot.empty()) {
      cfg.screenshotDir = endsInSeparator(cfg.screenshot);
      fs::path dir = cfg.screenshotDir ? u8path(cfg.screenshot) : u8path(cfg.screenshot).parent_path();
      if (dir.empty()) dir = ".";
      if (!cfg.screenshotDir) {
        if (cfg.scenes.size() > 1)
          throw UsageError("--screenshot '" + cfg.screenshot + "' names one file but " +
                           std::to_string(cfg.scenes.size()) + " scenes are chosen (end the path with / for a folder)");
        if (u8path(cfg.screenshot).extension() != ".png")
          throw UsageError("--screenshot '" + cfg.screenshot + "' must end in .png (or / for a folder)");
        std::error_code ec;
        if (fs::is_directory(u8path(cfg.screenshot), ec)) throw UsageError("--screenshot '" + cfg.screenshot + "' is a folder (end it with /)");
      }
      std::error_code ec;
      if (cfg.screenshotDir && !fs::exists(dir, ec)) {
        fs::create_directories(dir, ec);
        if (ec) throw UsageError("cannot create screenshot folder '" + u8string(dir) + "': " + ec.message());
      }
      if (!fs::is_directory(dir, ec)) throw UsageError("screenshot folder '" + u8string(dir) + "' does not exist");
      // Tried for real (a file created and removed), as root too, where access() says yes to
      // /sys and /proc: the error is the only line, before any context opens.
      const std::string first = screenshotPathFor(cfg, cfg.scenes.front());
      if (const std::string why = checkWritable(first); !why.empty())
        throw UsageError("cannot write --screenshot '" + first + "': " + why);
    }

    // Which context.
    const bool display = Window::displayAvailable();
    Backend want = cfg.backend;
    if (want == Backend::Auto) want = (!cfg.headless && !cfg.legacy && display) ? Backend::Window : defaultHeadless();
    if (want == Backend::Window) {
      if (!display) throw UsageError("--backend window needs a display (DISPLAY is not set; use --headless)");
      std::string err;
      int w = cfg.scenes.front().width, h = cfg.scenes.front().height;
      // Room for the scene at its own size, and the panel's column on the left.
      auto window = Window::create(std::min(w + 330, 1600), std::min(std::max(h, 560), 1000),
                                   prog + " - " + cfg.scenes.front().info->name, err);
      if (!window) return fail(kExitRuntime, err + " (is the display reachable? try --headless)");
      std::cerr << prog << ": backend window, renderer " << window->renderer << "\n";
      installDebugOutput();
      GLint maxDims[2] = {0, 0}, maxRb = 0;
      glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxDims);
      glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRb);
      for (auto& s : cfg.scenes)
        if (s.width > std::min(maxDims[0], maxRb) || s.height > std::min(maxDims[1], maxRb))
          throw UsageError("size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                           " is beyond this GL's limit " + std::to_string(std::min(maxDims[0], maxRb)) + "x" +
                           std::to_string(std::min(maxDims[1], maxRb)));
      // A window given one scene shows the whole chapter, starting there, so the scene keys
      // walk through every scene; with --frames it renders just the chosen ones.
      if (cfg.scenes.size() == 1 && !cfg.framesGiven && !cfg.legacy) {
        const std::string first = cfg.scenes.front().info->name;
        cfg.scenes.clear();
        for (auto* info : ordered) {
          if (info->name == first) cfg.firstScene = cfg.scenes.size();
          SceneSlot slot;
          slot.info = info;
          instantiate(slot, cfg);
          slot.scene->prepare();
          cfg.scenes.push_back(std::move(slot));
        }
      }
      return runWindow(cfg, *window);
    }

    if (!cfg.framesGiven) cfg.frames = 1;
    if (cfg.screenshot.empty()) {
      cfg.screenshot = "screenshots/" + cfg.chapter + "/";
      cfg.screenshotDir = true;
      std::error_code ec;
      fs::create_directories(u8path(cfg.screenshot), ec);
      if (ec) throw UsageError("cannot create '" + cfg.screenshot + "': " + ec.message());
      const std::string first = screenshotPathFor(cfg, cfg.scenes.front());
      if (const std::string why = checkWritable(first); !why.empty()) throw UsageError("cannot write '" + first + "': " + why);
    }
    if (cfg.legacy) {
      std::cerr << prog << ": backend " << backendName(legacyBackend()) << " (compatibility profile: the legacy twin)\n";
      return renderHeadless(cfg, nullptr);
    }
    std::string err;
    const double tCtx = nowMs();
    std::unique_ptr<Context> ctx;
    const bool reused = g_keepContext && g_keptContext && (cfg.backend == Backend::Auto || g_keptContext->backend() == want);
    if (reused) {
      ctx = std::move(g_keptContext);
      ctx->makeCurrent();
    } else {
      g_keptContext.reset();
      ctx = createHeadless(want, err);
    }
    struct Keep {  // hands the context back to the next line of a render list, whatever happens
      std::unique_ptr<Context>& ctx;
      ~Keep() { if (g_keepContext) g_keptContext = std::move(ctx); }
    } keep{ctx};
#ifndef _WIN32
    if (!ctx && cfg.backend == Backend::Auto) {  // osmesa failed: egl
      std::string err2;
      ctx = createHeadless(Backend::EGL, err2);
      if (!ctx) err += "; " + err2;
    }
#endif
    if (!ctx) return fail(kExitRuntime, err);
    if (!reused) std::cerr << prog << ": backend " << backendName(ctx->backend()) << ", renderer " << ctx->renderer << "\n";
    if (cfg.benchmark) std::cout << "benchmark context: " << backendName(ctx->backend()) << " created in " << (nowMs() - tCtx) << " ms\n";
    installDebugOutput();
    GLint maxDims[2] = {0, 0}, maxRb = 0;
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxDims);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRb);
    const int lw = std::min(maxDims[0], maxRb), lh = std::min(maxDims[1], maxRb);
    for (auto& s : cfg.scenes)
      if (s.width > lw || s.height > lh)
        throw UsageError("size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                         " is beyond this GL's limit " + std::to_string(lw) + "x" + std::to_string(lh) +
                         " (GL_MAX_VIEWPORT_DIMS / GL_MAX_RENDERBUFFER_SIZE)");
    return renderHeadless(cfg, ctx.get());
  } catch (const UsageError& e) {
    return fail(kExitUsage, e.what());
  } catch (const InputError& e) {
    return fail(e.exitCode, e.what());
  } catch (const GlFailure& e) {
    return fail(kExitRuntime, e.what());
  } catch (const std::exception& e) {
    return fail(kExitRuntime, e.what());
  }
}

// --render-list FILE: one headless render per line, each line the options of one command
// (`--scene faces --set front_face=GL_CW --screenshot out/faces-cw.png`), split at blanks, with
// `#` comments; all in one process and one GL context. Every line runs, and the first failing
// line's exit status is the program's.
static int runChapterArgs(int argc, char** argv, const char* chapter, const char* title);

int runChapter(int argc, char** argv, const char* chapter, const char* title) {
  platformStart(argc, argv);
  return platformFinish(runChapterArgs(argc, argv, chapter, title));
}

static int runChapterArgs(int argc, char** argv, const char* chapter, const char* title) {
  int listAt = 0;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--render-list") listAt = i;
  if (!listAt) return runOnce(argc, argv, chapter, title);
  const std::string prog = chapter;
  auto fail = [&](const std::string& msg) {
    std::cerr << prog << ": error: " << printable(msg) << "\n";
    return kExitUsage;
  };
  if (argc != 3 || listAt != 1) return fail("--render-list FILE takes no other option (each line has its own)");
  const std::string file = argv[2];
  std::ifstream in(u8path(file));
  if (file.empty() || !in) return fail("cannot read --render-list '" + file + "'");
  std::vector<std::vector<std::string>> lines;
  std::vector<int> numbers;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::vector<std::string> args{prog};
    for (std::string w; words >> w;) args.push_back(w);
    if (args.size() == 1) continue;
    if (std::find(args.begin(), args.end(), "--headless") == args.end()) args.insert(args.begin() + 1, "--headless");
    lines.push_back(args);
    numbers.push_back(n);
  }
  if (lines.empty()) return fail("--render-list '" + file + "' has no line to render");
  g_keepContext = true;
  int status = kExitOk, failed = 0;
  for (size_t k = 0; k < lines.size(); ++k) {
    std::vector<char*> av;
    for (auto& a : lines[k]) av.push_back(a.data());
    av.push_back(nullptr);
    const int rc = runOnce(int(lines[k].size()), av.data(), chapter, title);
    if (rc != kExitOk) {
      std::cerr << prog << ": --render-list line " << numbers[k] << " failed (exit " << rc << ")\n";
      if (status == kExitOk) status = rc;
      ++failed;
    }
  }
  g_keptContext.reset();
  g_keepContext = false;
  if (failed) std::cerr << prog << ": " << failed << " of " << lines.size() << " render-list lines failed\n";
  return status;
}

}  // namespace lab
