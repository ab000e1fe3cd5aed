// The scene interface every lab implements, and the registries the framework reads.
//
// A scene is a small struct of parameters plus init / update / draw. The framework owns main,
// the window or headless context, the offscreen framebuffer, the command line, input,
// screenshots and teardown; a scene only draws. This header is GL-free on purpose: the legacy
// twin (the course's fixed-function code, compiled against <GL/gl.h>) includes it too.
#pragma once
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/image/json.hpp"
#include "common/app/params.hpp"

namespace lab {

// A text label drawn over the scene by the framework (same pixels in the modern and legacy
// renders, in the window and in screenshots). x, y: pixels, origin at the bottom-left corner
// as in window coordinates; (x, y) is the left end of the text's baseline.
struct Label {
  float x = 0, y = 0;
  std::string text;
  Color color{0, 0, 0, 1};
};

// What a scene sees of the frame it draws: the offscreen size and the fixed-step clock.
struct Frame {
  int width = 0, height = 0;
  double time = 0;       // seconds; --time T sets it, each further frame adds 1/60
  int index = 0;         // frame number since the scene started
  std::vector<Label> labels;
  void label(float x, float y, std::string text, Color color = {0, 0, 0, 1}) {
    labels.push_back({x, y, std::move(text), color});
  }
};

// A scene-specific key: pressing it cycles a choice, toggles a bool or steps an int/float
// parameter. Data only, so the help text and the panel list it automatically.
struct SceneKey {
  int key;            // a key code from common/keys.hpp (letters are their upper-case ASCII)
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

class Scene {
public:
  virtual ~Scene() = default;
  // Bind the scene's parameters (called once, before init; no GL context needed).
  virtual void declare(ParamList&) {}
  // Scene-specific keys (window mode).
  virtual std::vector<SceneKey> keys() const { return {}; }
  // Mouse drags (window mode).
  virtual std::vector<SceneDrag> drags() const { return {}; }
  // Read files and check inputs, before any GL context exists (so a bad file is reported in
  // one line, before anything else): throw InputError. Called once, after --set.
  virtual void prepare() {}
  // Create GL objects. An OpenGL 3.3 core context is current; shaders are loaded here.
  virtual void init() {}
  // Advance animation to frame.time (fixed step: the same time always gives the same frame).
  virtual void update(const Frame&) {}
  // Draw into the bound offscreen framebuffer (viewport already set to frame.width x height).
  virtual void draw(Frame& frame) = 0;
  // The legacy twin: the course's fixed-function code, drawn in a compatibility context.
  virtual bool hasLegacy() const { return false; }
  virtual void drawLegacy(Frame&) {}
  // Scenes described by the fixed-function model (common/ff/scene.hpp): the frame's calls as
  // the course's C code (--print-gl), and as a complete freeglut program (--export-glut).
  virtual bool printable() const { return false; }
  virtual std::string printGl(Frame&) const { return {}; }
  virtual std::string exportGlut(Frame&, const std::string& /*title*/, const std::string& /*header*/) const { return {}; }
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

// LAB_SCENE(Type, "name", "section", "one-line description", width, height)
#define LAB_SCENE(Type, name, section, description, w, h)                                \
  static ::lab::SceneRegistrar LAB_CONCAT(lab_scene_, __LINE__)(::lab::SceneInfo{        \
      name, section, description, w, h, [] { return std::unique_ptr<::lab::Scene>(new Type); }, false, {}})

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
