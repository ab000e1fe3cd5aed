// Headless backends: OSMesa core profile and EGL (device or surfaceless).
// glad first: it guards <GL/gl.h>, which osmesa.h pulls in.
#include "common/gl/gl.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>

#include <cstring>
#include <stdexcept>

#include "common/gl/context.hpp"

namespace lab {

const char* backendName(Backend b) {
  switch (b) {
    case Backend::Auto: return "auto";
    case Backend::Window: return "window";
    case Backend::OSMesa: return "osmesa";
    case Backend::EGL: return "egl";
  }
  return "?";
}

static bool loadGl(GLADloadfunc getProc, Context& c, std::string& error) {
  if (!gladLoadGL(getProc)) {
    error = "glad could not load OpenGL 3.3 core entry points";
    return false;
  }
  c.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  c.version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return true;
}

// ---- OSMesa, core profile -------------------------------------------------------------------
class OSMesaCore : public Context {
public:
  ~OSMesaCore() override {
    if (ctx_) OSMesaDestroyContext(ctx_);
  }
  Backend backend() const override { return Backend::OSMesa; }
  void makeCurrent() override { OSMesaMakeCurrent(ctx_, dummy_, GL_UNSIGNED_BYTE, 1, 1); }
  bool open(std::string& error) {
    // OSMesa refuses forward-compatible contexts, so we ask for plain core 3.3.
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) {
      error = "OSMesa could not create an OpenGL 3.3 core context (install libosmesa6)";
      return false;
    }
    // Scenes draw into their own framebuffer object; the context's own buffer is a 1x1 stub.
    if (!OSMesaMakeCurrent(ctx_, dummy_, GL_UNSIGNED_BYTE, 1, 1)) {
      error = "OSMesaMakeCurrent failed";
      return false;
    }
    return loadGl(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress), *this, error);
  }

private:
  OSMesaContext ctx_ = nullptr;
  unsigned char dummy_[4] = {};
};

// ---- EGL ------------------------------------------------------------------------------------
class EglCore : public Context {
public:
  ~EglCore() override {
    if (display_ != EGL_NO_DISPLAY) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (ctx_ != EGL_NO_CONTEXT) eglDestroyContext(display_, ctx_);
      eglTerminate(display_);
    }
  }
  Backend backend() const override { return Backend::EGL; }
  void makeCurrent() override { eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_); }

  bool open(std::string& error) {
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto queryDeviceString =
        reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
    if (!getPlatformDisplay) {
      error = "EGL has no eglGetPlatformDisplayEXT (install libegl-mesa0)";
      return false;
    }
    // Prefer a hardware EGL device (a GPU server); software devices are skipped in favour of
    // Mesa's surfaceless platform, which is what a CI machine without a GPU has.
    if (queryDevices && queryDeviceString) {
      EGLDeviceEXT devices[16];
      EGLint n = 0;
      if (queryDevices(16, devices, &n)) {
        for (EGLint i = 0; i < n && display_ == EGL_NO_DISPLAY; ++i) {
          const char* ext = queryDeviceString(devices[i], EGL_EXTENSIONS);
          if (ext && std::strstr(ext, "EGL_MESA_device_software")) continue;
          EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
          if (d != EGL_NO_DISPLAY && tryDisplay(d)) display_ = d;
        }
      }
    }
    if (display_ == EGL_NO_DISPLAY) {
      EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (d != EGL_NO_DISPLAY && tryDisplay(d)) display_ = d;
    }
    if (display_ == EGL_NO_DISPLAY) {
      error = "EGL could not create an OpenGL 3.3 core context on any device or the surfaceless platform";
      return false;
    }
    return loadGl(reinterpret_cast<GLADloadfunc>(eglGetProcAddress), *this, error);
  }

private:
  bool tryDisplay(EGLDisplay d) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) return false;
    if (!eglBindAPI(EGL_OPENGL_API)) { eglTerminate(d); return false; }
    const EGLint cfgAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                 EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig cfg = nullptr;
    EGLint count = 0;
    eglChooseConfig(d, cfgAttribs, &cfg, 1, &count);  // surfaceless may offer none: cfg stays null
    const EGLint ctxAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext c = eglCreateContext(d, count > 0 ? cfg : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, ctxAttribs);
    if (c == EGL_NO_CONTEXT || !eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) {
      if (c != EGL_NO_CONTEXT) eglDestroyContext(d, c);
      eglTerminate(d);
      return false;
    }
    ctx_ = c;
    return true;
  }
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext ctx_ = EGL_NO_CONTEXT;
};

std::unique_ptr<Context> createHeadless(Backend which, std::string& error) {
  if (which == Backend::OSMesa) {
    auto c = std::make_unique<OSMesaCore>();
    if (c->open(error)) return c;
  } else if (which == Backend::EGL) {
    auto c = std::make_unique<EglCore>();
    if (c->open(error)) return c;
  } else {
    error = "not a headless backend";
  }
  return nullptr;
}

// ---- The legacy twin's compatibility context ------------------------------------------------
LegacyContext::LegacyContext(int w, int h) : w_(w), h_(h) {
  // OSMesaCreateContextExt gives a compatibility context: the fixed-function pipeline.
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!c) throw std::runtime_error("OSMesa could not create a compatibility context for the legacy twin");
  ctx_ = c;
  buffer_.assign(size_t(w) * size_t(h) * 4, 0);
  makeCurrent();
  auto getString = reinterpret_cast<const unsigned char* (*)(unsigned)>(OSMesaGetProcAddress("glGetString"));
  renderer = reinterpret_cast<const char*>(getString(0x1F01 /* GL_RENDERER */));
}

LegacyContext::~LegacyContext() {
  if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

void LegacyContext::makeCurrent() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), buffer_.data(), GL_UNSIGNED_BYTE, w_, h_))
    throw std::runtime_error("OSMesaMakeCurrent failed for the legacy context");
}

void LegacyContext::finish() {
  auto glFinishFn = reinterpret_cast<void (*)()>(OSMesaGetProcAddress("glFinish"));
  glFinishFn();
}

std::vector<unsigned char> LegacyContext::read() {
  finish();
  // OSMesa's buffer has the bottom row first (OSMESA_Y_UP); flip to top-first.
  std::vector<unsigned char> out(buffer_.size());
  const size_t row = size_t(w_) * 4;
  for (int y = 0; y < h_; ++y) std::memcpy(&out[size_t(y) * row], &buffer_[size_t(h_ - 1 - y) * row], row);
  return out;
}

}  // namespace lab
