// The scene interface every lab implements, and the registries the framework reads.
//
// A scene is a small struct of parameters plus describe(): its frame as the fixed-function model
// (common/ff/model.hpp). The framework owns main, the window or headless context, the offscreen
// framebuffer, the command line, input, screenshots, drawing and teardown. GL-free.
#pragma once
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/app/params.hpp"
#include "common/ff/model.hpp"
#include "common/image/json.hpp"

namespace lab {

// A text label drawn over the scene by the framework (same pixels in the modern and legacy
// renders, in the window and in screenshots). x, y: pixels, origin at the bottom-left corner
// as in window coordinates; (x, y) is the left end of the text's baseline.
struct Label {
  float x = 0, y = 0;
  std::string text;
  Color color{0, 0, 0, 1};
  bool monospace = false;  // code or a matrix's rows: its columns line up (common/app/text.hpp)
};

// What a scene sees of the frame it draws: the offscreen size and the fixed-step clock.
struct Frame {
  int width = 0, height = 0;
  double time = 0;       // seconds; --time T sets it, each further frame adds 1/60
  int index = 0;         // frame number since the scene started
  std::vector<Label> labels;
  // The text as the scene wrote it: in the language chosen where it wrote lab::tr("...") or
  // lab::fill(lab::tr("... {} ..."), {...}) (issue 32), never translated here (a point named
  // "D" is not a word).
  void label(float x, float y, std::string text, Color color = {0, 0, 0, 1}) {
    labels.push_back({x, y, std::move(text), color});
  }
  // A line of a listing (code, a matrix's rows) in a font of fixed width, so its columns line up.
  void codeLabel(float x, float y, std::string text, Color color = {0, 0, 0, 1}) {
    labels.push_back({x, y, std::move(text), color, true});
  }
};

// A scene-specific key: pressing it cycles a choice, toggles a bool or steps an int/float
// parameter. Data only, so the help text and the panel list it automatically.
struct SceneKey {
  int key;            // a key code from common/app/keys.hpp (letters are their upper-case ASCII)
  std::string param;  // the parameter it changes
  std::string help;
  double step = 1;    // for Int / Float parameters
};

// Thrown by a scene for bad input it can only see when it loads (a texture file that is
// missing, unreadable, or of a size GL cannot take): one line, exit status `code` (2 or 3).
struct InputError : std::runtime_error {
  InputError(const std::string& what, int code = 2) : std::runtime_error(what), exitCode(code) {}
  int exitCode;
};

// A mouse drag in the window: moving the mouse with the button held changes up to two Float or
// Int parameters, `perPixel` per pixel moved (right: +x, up: +y). Data only, like SceneKey: the
// help text and the panel list it, and every drag is also a parameter (--set) headless.
struct SceneDrag {
  int button = 0;       // 0 left, 1 right
  std::string paramX;   // changed by horizontal motion ("" for none)
  std::string paramY;   // changed by vertical motion ("" for none)
  double perPixel = 0.5;
  std::string help;
};

// A scene: a small struct of parameters that describes its frame as the fixed-function model.
// The framework does the rest with that description: draws it with the modern renderer, runs it
// as the legacy twin, prints it (--print-gl) and exports it as a freeglut program
// (--export-glut), so no two pipelines can draw different scenes.
class Scene {
public:
  virtual ~Scene() = default;
  // Bind the scene's parameters (called once; no GL context needed).
  virtual void declare(ParamList&) {}
  // Scene-specific keys (window mode).
  virtual std::vector<SceneKey> keys() const { return {}; }
  // Mouse drags (window mode).
  virtual std::vector<SceneDrag> drags() const { return {}; }
  // Read files and check inputs, before any GL context exists (so a bad file is reported in
  // one line, before anything else): throw InputError. Called once, after --set.
  virtual void prepare() {}
  // The frame for the current parameters at frame.time (fixed step: the same time always gives
  // the same frame); the scene's text labels are added to `frame`.
  virtual ff::FrameDesc describe(Frame& frame) const = 0;
  // Whether fixed-function GL can draw it as the legacy twin (not: per-fragment lighting).
  virtual bool hasLegacy() const { return true; }

  // The size the scene is designed at: LAB_SCENE's width and height, given once there. Scenes
  // that place views and labels in design units scale them from it to the frame's size.
  void setDesignSize(float w, float h) {
    designW_ = w;
    designH_ = h;
  }
  float designWidth() const { return designW_; }
  float designHeight() const { return designH_; }

private:
  float designW_ = 800, designH_ = 600;
};

struct SceneInfo {
  std::string name, section, description;
  int width = 800, height = 600;  // default offscreen size
  std::function<std::unique_ptr<Scene>()> make;
  bool legacy = false;
  std::string keyConflict;  // set when a scene key shadows a shared key (the program refuses to start)
};

std::vector<SceneInfo>& sceneRegistry();
struct SceneRegistrar {
  SceneRegistrar(SceneInfo info);
};

// Worked answers to the course's numbered exercises and examples.
struct Answer {
  Json answer;                     // numbers, vectors, booleans, vertex letters
  std::vector<std::string> steps;  // worked steps a student can follow
};
struct ExerciseInfo {
  std::string id;        // "2.4.1"
  bool example = false;  // --example (the notes' "Exemplul") vs --exercise
  std::string question;  // in English
  std::function<Answer()> solve;
};
std::vector<ExerciseInfo>& exerciseRegistry();
struct ExerciseRegistrar {
  ExerciseRegistrar(ExerciseInfo info);
};

// The framework's entry point; LAB_MAIN expands to main() calling it.
int runChapter(int argc, char** argv, const char* chapter, const char* title);

}  // namespace lab

#define LAB_CONCAT_(a, b) a##b
#define LAB_CONCAT(a, b) LAB_CONCAT_(a, b)

// LAB_SCENE(Type, "name", "section", "one-line description", width, height): the scene's
// default offscreen size, which is also its design size (Scene::designWidth / designHeight).
#define LAB_SCENE(Type, name, section, description, w, h)                                \
  static ::lab::SceneRegistrar LAB_CONCAT(lab_scene_, __LINE__)(::lab::SceneInfo{        \
      name, section, description, w, h,                                                  \
      [] {                                                                               \
        std::unique_ptr<::lab::Scene> s(new Type);                                       \
        s->setDesignSize(float(w), float(h));                                            \
        return s;                                                                        \
      },                                                                                 \
      false, {}})

// LAB_EXERCISE("2.4.1", "question") { ... return answer; }
#define LAB_ANSWER_(kind, id, question, fn)                                              \
  static ::lab::Answer fn();                                                              \
  static ::lab::ExerciseRegistrar LAB_CONCAT(fn, _reg)(::lab::ExerciseInfo{id, kind, question, fn}); \
  static ::lab::Answer fn()
#define LAB_EXERCISE(id, question) LAB_ANSWER_(false, id, question, LAB_CONCAT(lab_exercise_, __LINE__))
#define LAB_EXAMPLE(id, question) LAB_ANSWER_(true, id, question, LAB_CONCAT(lab_example_, __LINE__))

// The chapter's main(): one line in labs/<chapter>/main.cpp.
#define LAB_MAIN(title) \
  int main(int argc, char** argv) { return ::lab::runChapter(argc, argv, LAB_CHAPTER_NAME, title); }
