// Windows' headless contexts: Windows has neither EGL nor OSMesa, so a headless render is drawn
// in a GLFW window that is never shown, into a framebuffer object of the scene's size (the
// window's own buffer is never read). The core backend ("hidden") asks for OpenGL 3.3 core; the
// legacy twin asks for a compatibility context, whose gl* and GLU calls go through Windows'
// opengl32 and glu32 to the same driver.
#include "common/gl/gl.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <stdexcept>

#include "common/gl/context.hpp"
#include "common/gl/twin_framebuffer.hpp"

namespace lab {

bool haveOSMesa() { return false; }
Backend defaultHeadless() { return Backend::Hidden; }
Backend legacyBackend() { return Backend::Hidden; }
void releaseLegacyCurrent() {}  // GLFW switches between its windows' contexts itself

// A window that is never shown, 16 x 16 (a scene draws into its own framebuffer object).
static GLFWwindow* hiddenWindow(bool core, std::string& error) {
  if (!acquireGlfw(error)) return nullptr;
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  if (core) {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  }
  GLFWwindow* w = glfwCreateWindow(16, 16, "lab (hidden)", nullptr, nullptr);
  if (!w) {
    error = std::string("could not open a hidden window with an OpenGL ") +
            (core ? "3.3 core" : "compatibility") + " context: " + lastGlfwError();
    releaseGlfw();
  }
  return w;
}

class HiddenCore : public Context {
public:
  ~HiddenCore() override {
    if (!win_) return;
    if (glfwGetCurrentContext() == win_) glfwMakeContextCurrent(nullptr);
    glfwDestroyWindow(win_);
    releaseGlfw();
  }
  Backend backend() const override { return Backend::Hidden; }
  void makeCurrent() override { glfwMakeContextCurrent(win_); }
  bool open(std::string& error) {
    win_ = hiddenWindow(true, error);
    if (!win_) return false;
    glfwMakeContextCurrent(win_);
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress))) {
      error = "glad could not load OpenGL 3.3 core entry points";
      return false;
    }
    renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return true;
  }

private:
  GLFWwindow* win_ = nullptr;
};

std::unique_ptr<Context> createHeadless(Backend which, std::string& error) {
  if (which == Backend::Hidden) {
    auto c = std::make_unique<HiddenCore>();
    if (c->open(error)) return c;
  } else {
    error = std::string("backend '") + backendName(which) +
            "' is not in the Windows build (headless renders use a hidden window: --backend hidden or auto)";
  }
  return nullptr;
}

// ---- The legacy twin: a hidden window's compatibility context and its framebuffer object -----
// The framebuffer's calls are newer than opengl32's OpenGL 1.1: they come through
// glfwGetProcAddress (wglGetProcAddress), with the twin's context current.
struct LegacyContext::Impl {
  GLFWwindow* win = nullptr;
  TwinFramebuffer fb;
};

static void* glfwProc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

LegacyContext::LegacyContext(int w, int h) : impl_(std::make_unique<Impl>()), w_(w), h_(h) {
  std::string error;
  impl_->win = hiddenWindow(false, error);
  if (!impl_->win) throw std::runtime_error(error + " (the legacy twin)");
  makeCurrent();
  renderer = impl_->fb.rendererName();
}

LegacyContext::~LegacyContext() {
  Impl& e = *impl_;
  if (!e.win) return;
  if (e.fb.made()) {
    glfwMakeContextCurrent(e.win);
    e.fb.destroy();
  }
  if (glfwGetCurrentContext() == e.win) glfwMakeContextCurrent(nullptr);
  glfwDestroyWindow(e.win);
  releaseGlfw();
}

void LegacyContext::makeCurrent() {
  glfwMakeContextCurrent(impl_->win);
  if (!impl_->fb.made()) impl_->fb.create(glfwProc, w_, h_);
}

void LegacyContext::finish() { impl_->fb.finish(); }

std::vector<unsigned char> LegacyContext::read() {
  GLFWwindow* previous = glfwGetCurrentContext();
  if (previous != impl_->win) makeCurrent();
  std::vector<unsigned char> out = impl_->fb.read();
  if (previous && previous != impl_->win) glfwMakeContextCurrent(previous);
  return out;
}

}  // namespace lab
