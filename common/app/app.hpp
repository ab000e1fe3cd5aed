// Internal to the framework: what the command line decided, and the two run loops.
#pragma once
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/gl/context.hpp"
#include "common/image/image.hpp"
#include "common/app/scene.hpp"

namespace lab {

// Exit codes, the same in every chapter.
constexpr int kExitOk = 0, kExitUsage = 2, kExitRuntime = 3;

// What a 2-core laptop without a GPU can honour: a render of 8192 x 8192 takes about 1 GB and
// several seconds on llvmpipe (16384 x 16384 took 4.4 GB and 30 s); 10,000 frames of the
// heaviest scene (lighting spot) take one to two minutes, with progress lines on stderr.
constexpr int kMaxRenderSide = 8192;
constexpr int kMaxFrames = 10000;

// A usage error: one line, exit 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One scene, instantiated with its parameters bound and --set applied.
struct SceneSlot {
  const SceneInfo* info = nullptr;
  std::unique_ptr<Scene> scene;
  ParamList params;
  int width = 0, height = 0;
};

struct RunConfig {
  std::string chapter, title;
  std::vector<SceneSlot> scenes;
  std::vector<std::string> sets;  // --set KEY=VALUE, re-applied when the window recreates a scene
  bool sizeGiven = false;
  int width = 0, height = 0;
  int windowWidth = 0, windowHeight = 0;  // --window-size (0: the scene's own beside the panel)
  std::string screenshot;   // "" none; ends with '/': a folder
  bool screenshotDir = false;
  int frames = 1;
  bool framesGiven = false;
  double time = 0;
  bool benchmark = false;
  bool legacy = false;
  bool noLabels = false;  // --no-labels: the picture an exported program draws
  Backend backend = Backend::Auto;
  bool headless = false;
  size_t firstScene = 0;  // the window starts here
};

// What the command line asked for beyond what the renderer carries (common/app/cli.cpp).
struct Request {
  std::string scene, size, windowSize, backend = "auto", exercise, example, exportGlut;
  std::vector<std::string> sets;
  bool listScenes = false, listParams = false, listExercises = false, json = false, printGl = false, version = false, glossary = false;
  std::vector<std::string> given;  // the long name of every option given ("--scene", ...)
};

// The shared command line: parsed into cfg and req, every value checked (--frames, --time,
// --backend, --size, the form of each --set), whatever else is asked. Returns false when it
// printed --help. Throws UsageError, or std::runtime_error when a scene key shadows a shared key.
bool parseCommandLine(int argc, char** argv, RunConfig& cfg, Request& req);
// --list-scenes, --list-exercises, --exercise, --example: answered alone (true), or nothing to do.
bool answerInformational(const RunConfig& cfg, const Request& req);
// The scenes --scene names, each instantiated with --set applied; every --set key must belong
// to one of them.
void chooseScenes(RunConfig& cfg, const Request& req);
// --list-params: the chosen scenes' parameters, keys and drags.
void printParams(const RunConfig& cfg);

// The chapter's scenes in the course's order (sections compare as version numbers).
std::vector<const SceneInfo*> orderedScenes();
// A message kept on one line: control characters escaped as a C string writes them.
std::string printable(const std::string& s);
// --set KEY=VALUE applied to a slot; strict: a key the scene lacks is an error.
void applySets(SceneSlot& slot, const std::vector<std::string>& sets, bool strict);

// Makes and binds a fresh scene of the slot's kind (used when the window switches scenes).
void instantiate(SceneSlot& slot, const RunConfig& cfg);

// Screenshot metadata + labels, then an atomic PNG write. Throws UsageError on a write failure.
void saveScreenshot(const std::string& path, Image img, const SceneSlot& slot, const RunConfig& cfg,
                    const Frame& frame, const std::string& backend, const std::string& renderer, bool legacy);

std::string screenshotPathFor(const RunConfig& cfg, const SceneSlot& slot);
// F12's file in `dir`: <chapter>-<scene>-NNN.png, NNN (001, 002, ...) one past the highest already
// there, so that pictures sort in the order they were taken and none is overwritten.
std::string nextScreenshotName(const std::string& dir, const std::string& chapter, const std::string& scene);
std::string legacyBackendLabel();  // "egl-legacy": the twin's compatibility context

int runWindow(RunConfig& cfg, Window& window);
// The scene as a complete freeglut program (--export-glut; the web page's export button): its
// parameters as now, `sets` (KEY=VALUE) named in its header, the frame at `time`.
std::string exportProgram(const RunConfig& cfg, SceneSlot& s, const std::vector<std::string>& sets, double time);

// Milliseconds on a steady clock, for frame times.
double nowMs();

struct FrameStats {
  std::vector<double> ms;
  double initMs = 0, readMs = 0, pngMs = 0;
  std::string line(const std::string& scene) const;
};

}  // namespace lab
