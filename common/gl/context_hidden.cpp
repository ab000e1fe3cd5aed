// Windows' headless contexts: Windows has neither EGL nor OSMesa, so a headless render is drawn
// in a GLFW window that is never shown, into a framebuffer object of the scene's size (the
// window's own buffer is never read). The core backend ("hidden") asks for OpenGL 3.3 core; the
// legacy twin asks for a compatibility context, whose gl* and GLU calls go through Windows'
// opengl32 and glu32 to the same driver.
#include "common/gl/gl.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstring>
#include <stdexcept>

#include "common/gl/context.hpp"

namespace lab {

bool haveOSMesa() { return false; }
Backend defaultHeadless() { return Backend::Hidden; }
Backend legacyBackend() { return Backend::Hidden; }
void releaseLegacyCurrent() {}  // GLFW switches between its windows' contexts itself

const char* backendName(Backend b) {
  switch (b) {
    case Backend::Auto: return "auto";
    case Backend::Window: return "window";
    case Backend::OSMesa: return "osmesa";
    case Backend::EGL: return "egl";
    case Backend::Hidden: return "hidden";
  }
  return "?";
}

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

// ---- The legacy twin: a hidden window's compatibility context and a framebuffer object -------
// The framebuffer calls are newer than opengl32's OpenGL 1.1: they come through
// glfwGetProcAddress (wglGetProcAddress), which needs the twin's context current.
struct LegacyContext::Impl {
  GLFWwindow* win = nullptr;
  GLuint fbo = 0, color = 0, depth = 0;
  bool framed = false;
  PFNGLGENFRAMEBUFFERSPROC genFramebuffers = nullptr;
  PFNGLBINDFRAMEBUFFERPROC bindFramebuffer = nullptr;
  PFNGLGENRENDERBUFFERSPROC genRenderbuffers = nullptr;
  PFNGLBINDRENDERBUFFERPROC bindRenderbuffer = nullptr;
  PFNGLRENDERBUFFERSTORAGEPROC renderbufferStorage = nullptr;
  PFNGLFRAMEBUFFERRENDERBUFFERPROC framebufferRenderbuffer = nullptr;
  PFNGLCHECKFRAMEBUFFERSTATUSPROC checkFramebufferStatus = nullptr;
  PFNGLDELETEFRAMEBUFFERSPROC deleteFramebuffers = nullptr;
  PFNGLDELETERENDERBUFFERSPROC deleteRenderbuffers = nullptr;
  PFNGLVIEWPORTPROC viewport = nullptr;
  PFNGLSCISSORPROC scissor = nullptr;
  PFNGLPIXELSTOREIPROC pixelStorei = nullptr;
  PFNGLREADPIXELSPROC readPixels = nullptr;
  PFNGLFINISHPROC finish = nullptr;
  PFNGLGETSTRINGPROC getString = nullptr;
};

template <class F>
static void loadProc(F& f, const char* name) {
  f = reinterpret_cast<F>(glfwGetProcAddress(name));
  if (!f) throw std::runtime_error(std::string("the driver has no ") + name + " for the legacy twin's framebuffer");
}

LegacyContext::LegacyContext(int w, int h) : impl_(std::make_unique<Impl>()), w_(w), h_(h) {
  std::string error;
  impl_->win = hiddenWindow(false, error);
  if (!impl_->win) throw std::runtime_error(error + " (the legacy twin)");
  makeCurrent();
  renderer = reinterpret_cast<const char*>(impl_->getString(0x1F01 /* GL_RENDERER */));
}

LegacyContext::~LegacyContext() {
  Impl& e = *impl_;
  if (!e.win) return;
  if (e.framed) {
    glfwMakeContextCurrent(e.win);
    e.deleteFramebuffers(1, &e.fbo);
    e.deleteRenderbuffers(1, &e.color);
    e.deleteRenderbuffers(1, &e.depth);
  }
  if (glfwGetCurrentContext() == e.win) glfwMakeContextCurrent(nullptr);
  glfwDestroyWindow(e.win);
  releaseGlfw();
}

void LegacyContext::makeCurrent() {
  Impl& e = *impl_;
  glfwMakeContextCurrent(e.win);
  if (e.framed) return;
  loadProc(e.genFramebuffers, "glGenFramebuffers");
  loadProc(e.bindFramebuffer, "glBindFramebuffer");
  loadProc(e.genRenderbuffers, "glGenRenderbuffers");
  loadProc(e.bindRenderbuffer, "glBindRenderbuffer");
  loadProc(e.renderbufferStorage, "glRenderbufferStorage");
  loadProc(e.framebufferRenderbuffer, "glFramebufferRenderbuffer");
  loadProc(e.checkFramebufferStatus, "glCheckFramebufferStatus");
  loadProc(e.deleteFramebuffers, "glDeleteFramebuffers");
  loadProc(e.deleteRenderbuffers, "glDeleteRenderbuffers");
  loadProc(e.viewport, "glViewport");
  loadProc(e.scissor, "glScissor");
  loadProc(e.pixelStorei, "glPixelStorei");
  loadProc(e.readPixels, "glReadPixels");
  loadProc(e.finish, "glFinish");
  loadProc(e.getString, "glGetString");
  e.genFramebuffers(1, &e.fbo);
  e.bindFramebuffer(GL_FRAMEBUFFER, e.fbo);
  e.genRenderbuffers(1, &e.color);
  e.bindRenderbuffer(GL_RENDERBUFFER, e.color);
  e.renderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w_, h_);
  e.framebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, e.color);
  e.genRenderbuffers(1, &e.depth);
  e.bindRenderbuffer(GL_RENDERBUFFER, e.depth);
  e.renderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w_, h_);
  e.framebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, e.depth);
  e.bindRenderbuffer(GL_RENDERBUFFER, 0);
  if (e.checkFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("the legacy twin's framebuffer is incomplete at " + std::to_string(w_) + "x" +
                             std::to_string(h_));
  // As on Linux: both boxes cover the twin's buffer, as a fresh context of its size would have.
  e.viewport(0, 0, w_, h_);
  e.scissor(0, 0, w_, h_);
  e.framed = true;
}

void LegacyContext::finish() { impl_->finish(); }

std::vector<unsigned char> LegacyContext::read() {
  Impl& e = *impl_;
  GLFWwindow* previous = glfwGetCurrentContext();
  if (previous != e.win) makeCurrent();
  finish();
  std::vector<unsigned char> rows(size_t(w_) * size_t(h_) * 4), out(rows.size());
  e.pixelStorei(GL_PACK_ALIGNMENT, 4);
  e.readPixels(0, 0, w_, h_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const size_t row = size_t(w_) * 4;
  for (int y = 0; y < h_; ++y) std::memcpy(&out[size_t(y) * row], &rows[size_t(h_ - 1 - y) * row], row);
  if (previous && previous != e.win) glfwMakeContextCurrent(previous);
  return out;
}

}  // namespace lab
