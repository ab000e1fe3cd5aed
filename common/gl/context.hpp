// GL contexts: one interface, the backends (window, osmesa, egl on Linux; window and hidden on
// Windows), one loader (glad) fed with each backend's GetProcAddress; plus the
// compatibility-profile context that runs the legacy twins (EGL on Linux, a hidden window on
// Windows). Only common/ includes GLFW, OSMesa or EGL.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace lab {

// Hidden: Windows' headless backend, a GLFW window never shown, drawing into a framebuffer object.
// WebGL: the browser's (a WebGL 2 context on the page's canvas, drawing into a framebuffer object).
enum class Backend { Auto, Window, OSMesa, EGL, Hidden, WebGL };
const char* backendName(Backend b);

// Whether this build has OSMesa (CMake LAB_WITH_OSMESA and the library found; it is loaded when
// a context is first asked of it). Without it, EGL is the headless backend.
bool haveOSMesa();
// The headless backend --backend auto means: osmesa where built, else egl (hidden on Windows).
Backend defaultHeadless();
// The backend that carries the legacy twin (egl on Linux, hidden on Windows), as screenshots say.
Backend legacyBackend();

class Context {
public:
  virtual ~Context() = default;
  virtual Backend backend() const = 0;
  virtual void makeCurrent() = 0;
  // GL_RENDERER / GL_VERSION of the loaded context.
  std::string renderer, version;
};

// Headless OpenGL 3.3 core (WebGL 2 in a browser): OSMesa (OSMesaCreateContextAttribs, core profile) or EGL
// (an EGL device where a GPU offers one, else Mesa's surfaceless platform). Loads glad.
// Returns null and sets `error` when the backend cannot give a 3.3 core context.
std::unique_ptr<Context> createHeadless(Backend which, std::string& error);

// A GLFW window with an OpenGL 3.3 core, forward-compatible context, and the ImGui backends.
class Window : public Context {
public:
  static std::unique_ptr<Window> create(int width, int height, const std::string& title, std::string& error);
  static bool displayAvailable();
  ~Window() override;
  Backend backend() const override { return Backend::Window; }
  void makeCurrent() override;
  bool shouldClose() const;
  void requestClose();
  void poll();
  void swap();
  void framebufferSize(int& w, int& h) const;
  void setTitle(const std::string& title);
  struct KeyEvent { int key; int mods; };
  std::vector<KeyEvent> takeKeys();  // presses since the last call (ImGui may claim them)
  // How far the mouse moved (pixels, right and up positive) with `button` (0 left, 1 right) held
  // since the last call; zero when the button is up or ImGui wants the mouse.
  struct Motion { double dx = 0, dy = 0; };
  Motion takeDrag(int button);
  void imguiNewFrame();              // platform half of ImGui's frame
  void imguiRender();                // renders ImGui's draw data into the default framebuffer

  struct Impl;  // GLFW state, in context_window.cpp

private:
  Window() = default;
  std::unique_ptr<Impl> impl_;
};

// The legacy twin's context: compatibility profile on EGL's surfaceless platform (Mesa's
// fixed-function pipeline on the same llvmpipe), drawing into a framebuffer object of its size.
// glBegin / glLight / glFog / GLU all work here, through GLVND's libOpenGL; nothing goes through
// glad.
class LegacyContext {
public:
  LegacyContext(int width, int height);  // throws std::runtime_error when no such context opens
  ~LegacyContext();
  void makeCurrent();
  void finish();                          // glFinish in this context
  std::vector<unsigned char> read();      // RGBA8, top row first
  std::string renderer;

  struct Impl;  // its context and framebuffer (context_headless.cpp, context_hidden.cpp)

private:
  std::unique_ptr<Impl> impl_;
  [[maybe_unused]] int w_, h_;  // (a browser has no twin: context_web.cpp keeps them unused)
};

// GLVND lets a thread have one current context across GLX and EGL: the window makes its own
// current through this, which first releases the twin's EGL context (nothing to do on Windows).
void releaseLegacyCurrent();

// GLFW started once for every window of the process (on Windows the headless contexts are
// windows too): the first acquire calls glfwInit, the last release glfwTerminate.
bool acquireGlfw(std::string& error);
void releaseGlfw();
std::string lastGlfwError();  // GLFW's last error message

}  // namespace lab
