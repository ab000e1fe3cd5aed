// The framework's main: the shared command line, headless rendering, screenshots, exercises.
#include "common/app/app.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "common/ff/legacy.hpp"
#include "common/ff/modern.hpp"
#include "common/ff/print.hpp"
#include "common/gl/gpu.hpp"
#include "common/image/files.hpp"
#include "common/app/keys.hpp"
#include "common/app/platform.hpp"
#include "common/app/text.hpp"
#include "common/i18n/i18n.hpp"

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

void applySets(SceneSlot& slot, const std::vector<std::string>& sets, bool strict) {
  for (const auto& kv : sets) {
    auto eq = kv.find('=');
    std::string key = kv.substr(0, eq);
    Param* p = slot.params.find(key);
    if (!p) {
      if (strict) {
        std::string keys;
        for (const auto& q : slot.params.all()) keys += (keys.empty() ? "" : ", ") + q.key;
        throw UsageError(fill(tr("unknown parameter '{}' for scene {} (allowed: {})"),
                              {key, slot.info->name, keys.empty() ? std::string(tr("none")) : keys}));
      }
      continue;
    }
    std::string err = p->assign(kv.substr(eq + 1));
    if (!err.empty()) throw UsageError(err);
  }
}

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

std::string nextScreenshotName(const std::string& dir, const std::string& chapter, const std::string& scene) {
  const std::string prefix = chapter + "-" + scene + "-";
  long highest = 0;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(u8path(dir), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = u8string(it->path().filename());
    if (name.size() <= prefix.size() + 4 || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - 4, 4, ".png") != 0)
      continue;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - 4);
    if (digits.empty() || digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), ::isdigit)) continue;
    highest = std::max(highest, std::stol(digits));
  }
  char n[24];
  std::snprintf(n, sizeof n, "%03ld", highest + 1);
  return u8string(u8path(dir) / (prefix + n + ".png"));
}

void saveScreenshot(const std::string& path, Image img, const SceneSlot& slot, const RunConfig& cfg,
                    const Frame& frame, const std::string& backend, const std::string& renderer, bool legacy) {
  std::vector<std::string> cut;
  const std::vector<Box> labelBoxes = cfg.noLabels ? std::vector<Box>{} : drawLabels(img, frame.labels, &cut);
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
                  {"lab:lang", language()},  // the labels' language (issue 32): the references are "en"
                  {"Software", std::string("gl-course-labs ") + LAB_PROJECT_VERSION}};
  // Where the labels are: a student's program draws none, and is graded around them.
  if (!labelBoxes.empty()) img.metadata["lab:labels"] = formatBoxes(labelBoxes);
  // Labels cut off at the picture's edge (a translation too long for its place): the Romanian
  // layout test (i18n.labels_fit) fails on them.
  if (!cut.empty()) {
    std::string texts;
    for (const std::string& t : cut) texts += (texts.empty() ? "" : " | ") + t;
    img.metadata["lab:labels_cut"] = texts;
  }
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
        ff::drawLegacy(slot.scene->describe(frame), slot.width, slot.height);
        lc.finish();
        stats.ms.push_back(nowMs() - t0);
        progress(slot, i);
      }
      img.pixels = lc.read();
    } else {
      renderer = ctx->renderer;
      double tInit = nowMs();
      Framebuffer fb(slot.width, slot.height);
      ff::ModernRenderer modern;  // its GL objects are freed at the scene's end, the context still current
      checkGl(("initialising scene " + slot.info->name).c_str());
      stats.initMs = nowMs() - tInit;
      for (int i = 0; i < cfg.frames; ++i) {
        frame.index = i;
        frame.time = cfg.time + i / 60.0;
        frame.labels.clear();
        double t0 = nowMs();
        fb.bind();
        modern.draw(slot.scene->describe(frame), slot.width, slot.height);
#ifdef LAB_WEBGL
        // WebGL's finish returns at once (the browser queues the calls for its GPU process):
        // reading one pixel back waits for the frame, so the time is the frame's.
        unsigned char pixel[4];
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
#else
        glFinish();
#endif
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
    slot.scene.reset();
  }
  return kExitOk;
}

// --render-list keeps one headless context for all its lines (loading Mesa's driver and creating
// a context is most of a small render's time).
static bool g_keepContext = false;
static std::unique_ptr<Context> g_keptContext;

std::string exportProgram(const RunConfig& cfg, SceneSlot& s, const std::vector<std::string>& sets, double time) {
  Frame f;
  f.width = s.width;
  f.height = s.height;
  f.time = time;
  std::string header = s.info->section + ": " + tr(s.info->description) + "\n" + cfg.chapter + " --scene " + s.info->name;
  for (const auto& kv : sets) header += " --set " + kv;
  // An animated scene (its frame changes with the clock) is exported as one frame, and says so.
  Frame later = f;
  later.time += 1;
  ff::FrameDesc now = s.scene->describe(f);
  if (ff::printGl(now, s.width, s.height) != ff::printGl(s.scene->describe(later), s.width, s.height)) {
    char t[64];
    std::snprintf(t, sizeof t, "%g", f.time);
    header += "\n" + fill(tr("One frame of an animation: the scene at t = {} s (--time T exports another; the chapter's "
                              "window animates it)"),
                           {t});
  }
  // The notes name their section where a program starts drawing: an export whose comments do
  // not name the scene's section gets it on its first comment.
  ff::Draw* first = nullptr;
  bool named = false;
  for (ff::View& v : now.views)
    for (ff::Draw& d : v.draws) {
      named = named || d.comment.find(s.info->section) != std::string::npos;
      if (!first && !d.comment.empty()) first = &d;
    }
  if (first && !named) first->comment += " (" + s.info->section + ")";
  ff::ExportOptions o;
  o.title = cfg.chapter + " " + s.info->name;
  o.header = header;
  return ff::exportGlut(now, s.width, s.height, o);
}

// The fixed-function code, printed (--print-gl) or exported (--export-glut): no context needed.
static void printOrExport(RunConfig& cfg, const Request& req) {
  auto frameOf = [&](const SceneSlot& s) {
    Frame f;
    f.width = s.width;
    f.height = s.height;
    f.time = cfg.time;
    return f;
  };
  const std::string& exportGlut = req.exportGlut;
  if (!exportGlut.empty()) {
    // One file, or a folder receiving <scene>.c for each scene (as --screenshot does).
    const bool toFolder = endsInSeparator(exportGlut);
    if (!toFolder && cfg.scenes.size() != 1)
      throw UsageError(tr("--export-glut FILE.c writes one scene (choose it with --scene, or give a folder ending in /)"));
    std::error_code ec;
    auto pathFor = [&](const SceneSlot& s) { return toFolder ? exportGlut + s.info->name + ".c" : exportGlut; };
    if (toFolder) {  // made where missing, as --screenshot DIR/ is (issue 46)
      if (!fs::exists(u8path(exportGlut), ec)) {
        fs::create_directories(u8path(exportGlut), ec);
        if (ec) throw UsageError(fill(tr("cannot create --export-glut folder '{}': {}"), {exportGlut, ec.message()}));
      }
      if (!fs::is_directory(u8path(exportGlut), ec)) throw UsageError(fill(tr("--export-glut folder '{}' does not exist"), {exportGlut}));
    } else {
      const fs::path out = u8path(exportGlut);
      const std::string ext = u8string(out.extension());
      if (ext != ".c" && ext != ".cpp" && ext != ".cc")
        throw UsageError(fill(tr("--export-glut '{}' must end in .c, .cc or .cpp (or / for a folder)"), {exportGlut}));
      const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
      if (!fs::is_directory(dir, ec)) throw UsageError(fill(tr("--export-glut folder '{}' does not exist"), {u8string(dir)}));
    }
    for (const auto& s : cfg.scenes)
      if (const std::string why = checkWritable(pathFor(s)); !why.empty())
        throw UsageError(fill(tr("cannot write --export-glut '{}': {}"), {pathFor(s), why}));
    for (auto& s : cfg.scenes) {
      const std::string path = pathFor(s);
      const std::string text = exportProgram(cfg, s, cfg.sets, cfg.time);
      // Whole or not at all: a failure leaves no half-written file.
      if (const std::string e = writeFileAtomic(path, text); !e.empty()) throw UsageError(e);
      std::cerr << cfg.chapter << ": " << s.info->name << " -> " << path << "\n";
    }
  }
  if (req.printGl)
    for (auto& s : cfg.scenes) {
      Frame f = frameOf(s);
      std::cout << "/* " << cfg.chapter << " --scene " << s.info->name << " (" << s.info->section << "), " << s.width << " x "
                << s.height << " */\n"
                << ff::printGl(s.scene->describe(f), s.width, s.height);
    }
}

// Where screenshots go: checked before any rendering, so a bad path leaves no file.
static void checkScreenshotPath(RunConfig& cfg) {
  cfg.screenshotDir = endsInSeparator(cfg.screenshot);
  fs::path dir = cfg.screenshotDir ? u8path(cfg.screenshot) : u8path(cfg.screenshot).parent_path();
  if (dir.empty()) dir = ".";
  if (!cfg.screenshotDir) {
    if (cfg.scenes.size() > 1)
      throw UsageError(fill(tr("--screenshot '{}' names one file but {} scenes are chosen (end the path with / for a folder)"),
                            {cfg.screenshot, std::to_string(cfg.scenes.size())}));
    if (u8path(cfg.screenshot).extension() != ".png")
      throw UsageError(fill(tr("--screenshot '{}' must end in .png (or / for a folder)"), {cfg.screenshot}));
    std::error_code ec;
    if (fs::is_directory(u8path(cfg.screenshot), ec)) throw UsageError(fill(tr("--screenshot '{}' is a folder (end it with /)"), {cfg.screenshot}));
  }
  std::error_code ec;
  if (cfg.screenshotDir && !fs::exists(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec) throw UsageError(fill(tr("cannot create screenshot folder '{}': {}"), {u8string(dir), ec.message()}));
  }
  if (!fs::is_directory(dir, ec)) throw UsageError(fill(tr("screenshot folder '{}' does not exist"), {u8string(dir)}));
  // Tried for real (a file created and removed), as root too, where access() says yes to
  // /sys and /proc: the error is the only line, before any context opens.
  const std::string first = screenshotPathFor(cfg, cfg.scenes.front());
  if (const std::string why = checkWritable(first); !why.empty())
    throw UsageError(fill(tr("cannot write --screenshot '{}': {}"), {first, why}));
}

// The GL's largest framebuffer: every chosen scene must fit (checked once, whichever context).
static void checkGlLimits(const RunConfig& cfg) {
  installDebugOutput();
  GLint maxDims[2] = {0, 0}, maxRb = 0;
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxDims);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRb);
  const int lw = std::min(maxDims[0], maxRb), lh = std::min(maxDims[1], maxRb);
  for (auto& s : cfg.scenes)
    if (s.width > lw || s.height > lh)
      throw UsageError(fill(tr("size {}x{} is beyond this GL's limit {}x{} (GL_MAX_VIEWPORT_DIMS / GL_MAX_RENDERBUFFER_SIZE)"),
                            {std::to_string(s.width), std::to_string(s.height), std::to_string(lw), std::to_string(lh)}));
}

// A window (there is a display): the scene at its own size beside the panel's column.
static int showWindow(RunConfig& cfg) {
  const std::string& prog = cfg.chapter;
  std::string err;
  int w = cfg.scenes.front().width, h = cfg.scenes.front().height;
  auto window = Window::create(cfg.windowWidth > 0 ? cfg.windowWidth : std::min(w + 330, 1600),
                               cfg.windowWidth > 0 ? cfg.windowHeight : std::min(std::max(h, 560), 1000),
                               prog + " - " + cfg.scenes.front().info->name, err);
  if (!window) throw std::runtime_error(err + " (is the display reachable? try --headless)");
  std::cerr << prog << ": backend window, renderer " << window->renderer << "\n";
  checkGlLimits(cfg);
  // A window given one scene shows the whole chapter, starting there, so the scene keys
  // walk through every scene; with --frames it renders just the chosen ones. --legacy too: it
  // showed one scene only ("scene 1/1", issue 46); scenes without a twin show the modern picture.
  if (cfg.scenes.size() == 1 && !cfg.framesGiven) {
    const std::string first = cfg.scenes.front().info->name;
    cfg.scenes.clear();
    for (auto* info : orderedScenes()) {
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

// Offscreen: the default screenshot folder, then the twin's context or a headless one (a render
// list's earlier line may hand its context on).
static int renderOffscreen(RunConfig& cfg, Backend want) {
  const std::string& prog = cfg.chapter;
  if (!cfg.framesGiven) cfg.frames = 1;
  if (cfg.screenshot.empty()) {
    cfg.screenshot = "screenshots/" + cfg.chapter + "/";
    cfg.screenshotDir = true;
    std::error_code ec;
    fs::create_directories(u8path(cfg.screenshot), ec);
    if (ec) throw UsageError(fill(tr("cannot create '{}': {}"), {cfg.screenshot, ec.message()}));
    const std::string first = screenshotPathFor(cfg, cfg.scenes.front());
    if (const std::string why = checkWritable(first); !why.empty()) throw UsageError(fill(tr("cannot write '{}': {}"), {first, why}));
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
    ~Keep() {
      if (g_keepContext) g_keptContext = std::move(ctx);
    }
  } keep{ctx};
#ifndef _WIN32
  if (!ctx && cfg.backend == Backend::Auto) {  // osmesa failed: egl
    std::string err2;
    ctx = createHeadless(Backend::EGL, err2);
    if (!ctx) err += "; " + err2;
  }
#endif
  if (!ctx) throw std::runtime_error(err);
  if (!reused) std::cerr << prog << ": backend " << backendName(ctx->backend()) << ", renderer " << ctx->renderer << "\n";
  if (cfg.benchmark) std::cout << "benchmark context: " << backendName(ctx->backend()) << " created in " << (nowMs() - tCtx) << " ms\n";
  checkGlLimits(cfg);
  return renderHeadless(cfg, ctx.get());
}

// One command line: parsed and checked, then answered (informational flags, --list-params,
// --print-gl, --export-glut) or rendered (a window, or offscreen).
static int runOnce(int argc, char** argv, const char* chapter, const char* title) {
  RunConfig cfg;
  cfg.chapter = chapter;
  cfg.title = title;
  auto fail = [&](int code, const std::string& msg) {
    // "error:" in the language the command line chose ("eroare:"); labgrade renders with --lang en
    // and reads the English word (tools/class_references.cpp).
    std::cerr << chapter << ": " << tr("error:") << " " << printable(msg) << "\n";
    return code;
  };
  try {
    Request req;
    if (!parseCommandLine(argc, argv, cfg, req)) return kExitOk;  // --help
    if (answerInformational(cfg, req)) return kExitOk;
    chooseScenes(cfg, req);
    if (req.listParams) {
      printParams(cfg);
      return kExitOk;
    }
    // Files the scenes read (textures): before any context, so a bad one is the only line.
    for (auto& s : cfg.scenes) s.scene->prepare();
    if (req.printGl || !req.exportGlut.empty()) {
      printOrExport(cfg, req);
      return kExitOk;
    }
    if (!cfg.screenshot.empty()) checkScreenshotPath(cfg);
    const bool display = Window::displayAvailable();
    Backend want = cfg.backend;
    if (want == Backend::Auto) want = (!cfg.headless && !cfg.legacy && display) ? Backend::Window : defaultHeadless();
    if (want == Backend::Window) {
      if (!display) throw UsageError(tr("--backend window needs a display (DISPLAY is not set; use --headless)"));
      return showWindow(cfg);
    }
    return renderOffscreen(cfg, want);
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
