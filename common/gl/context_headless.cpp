// Headless backends: OSMesa core profile (where the build has OSMesa) and EGL (device or
// surfaceless); the legacy twin's compatibility context on EGL's surfaceless platform.
// OSMesa is opened with dlopen when a context is first asked of it, not linked: libOSMesa brings
// in LLVM (100 MB, 420,000 relocations), which cost every start of a chapter 60 ms, --help and
// --list-scenes included. glad first: it guards <GL/gl.h>, which osmesa.h pulls in.
#include "common/gl/gl.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#if LAB_HAVE_OSMESA
#include <GL/osmesa.h>
#include <dlfcn.h>
#endif
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>

#include "common/gl/context.hpp"
#include "common/gl/twin_framebuffer.hpp"

namespace lab {

#if LAB_HAVE_OSMESA
bool haveOSMesa() { return true; }
static bool osmesaLoads();
// auto: OSMesa where the build has it and the library loads, else EGL: a build made with OSMesa
// still renders on a machine whose Mesa has none (25.1 and later), as `auto` promises.
Backend defaultHeadless() { return osmesaLoads() ? Backend::OSMesa : Backend::EGL; }
#else
bool haveOSMesa() { return false; }
Backend defaultHeadless() { return Backend::EGL; }
#endif
// Both builds: the twin's gl* and GLU's gl* calls go through GLVND's libOpenGL, which dispatches
// to the current EGL (or GLX) context; OSMesa's contexts are not GLVND's.
Backend legacyBackend() { return Backend::EGL; }

// One EGL display serves every context of its platform in a process (the core backend and the
// twin may both be open on the surfaceless one), so it is terminated when its last user goes.
static std::map<EGLDisplay, int>& displayUsers() {
  static std::map<EGLDisplay, int> users;
  return users;
}
static bool useDisplay(EGLDisplay d) {
  if (displayUsers()[d] == 0) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) {
      displayUsers().erase(d);
      return false;
    }
  }
  ++displayUsers()[d];
  return true;
}
static void leaveDisplay(EGLDisplay d) {
  auto it = displayUsers().find(d);
  if (it == displayUsers().end()) return;
  if (--it->second == 0) {
    displayUsers().erase(it);
    eglTerminate(d);
  }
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
#if LAB_HAVE_OSMESA
// An EGL context and an OSMesa one share libglapi's current context: each is released before
// the other is made current, so that neither EGL (GLVND) nor OSMesa believes a context is current
// that the other has replaced.
static void releaseEglCurrent() {
  releaseLegacyCurrent();
  if (eglGetCurrentContext() != EGL_NO_CONTEXT)
    eglMakeCurrent(eglGetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

namespace {
// The five OSMesa entry points, from libOSMesa opened local to us (its gl* symbols stay out of
// the process's global scope, where GLU would otherwise find them).
struct OSMesaApi {
  decltype(&::OSMesaCreateContextAttribs) createContextAttribs = nullptr;
  decltype(&::OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&::OSMesaDestroyContext) destroyContext = nullptr;
  decltype(&::OSMesaGetProcAddress) getProcAddress = nullptr;
  decltype(&::OSMesaGetCurrentContext) getCurrentContext = nullptr;
  std::string error;  // why it could not be opened, or empty
};
const OSMesaApi& osmesa() {
  static const OSMesaApi api = [] {
    OSMesaApi a;
    void* lib = nullptr;
    // LAB_OSMESA_LIBRARY names another libOSMesa (or, as the tests do, one that does not exist: a
    // machine without OSMesa).
    const char* chosen = std::getenv("LAB_OSMESA_LIBRARY");
    for (const char* name : {chosen ? chosen : "libOSMesa.so.8", chosen ? chosen : "libOSMesa.so"})
      if ((lib = dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
    if (!lib) {
      const char* why = dlerror();
      a.error = std::string("cannot load OSMesa (") + (why ? why : "libOSMesa.so.8") + "; install libosmesa6, or use --backend egl)";
      return a;
    }
    auto get = [&](auto& f, const char* name) {
      f = reinterpret_cast<std::remove_reference_t<decltype(f)>>(dlsym(lib, name));
      if (!f && a.error.empty()) a.error = std::string("libOSMesa has no ") + name;
    };
    get(a.createContextAttribs, "OSMesaCreateContextAttribs");
    get(a.makeCurrent, "OSMesaMakeCurrent");
    get(a.destroyContext, "OSMesaDestroyContext");
    get(a.getProcAddress, "OSMesaGetProcAddress");
    get(a.getCurrentContext, "OSMesaGetCurrentContext");
    return a;  // the library stays open for the process
  }();
  return api;
}
OSMesaContext g_osmesaCurrent = nullptr;  // the OSMesa context we made current, if any
}  // namespace
static bool osmesaLoads() { return osmesa().error.empty(); }

static void releaseOSMesaCurrent() {
  if (!g_osmesaCurrent) return;
  if (osmesa().getCurrentContext() == g_osmesaCurrent) osmesa().makeCurrent(nullptr, nullptr, 0, 0, 0);
  g_osmesaCurrent = nullptr;
}

class OSMesaCore : public Context {
public:
  ~OSMesaCore() override {
    if (!ctx_) return;
    if (g_osmesaCurrent == ctx_) releaseOSMesaCurrent();
    osmesa().destroyContext(ctx_);
  }
  Backend backend() const override { return Backend::OSMesa; }
  void makeCurrent() override { bind(); }
  bool open(std::string& error) {
    const OSMesaApi& api = osmesa();
    if (!api.error.empty()) {
      error = api.error;
      return false;
    }
    // OSMesa refuses forward-compatible contexts, so we ask for plain core 3.3.
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx_ = api.createContextAttribs(attribs, nullptr);
    if (!ctx_) {
      error = "OSMesa could not create an OpenGL 3.3 core context (install libosmesa6)";
      return false;
    }
    // Scenes draw into their own framebuffer object; the context's own buffer is a 1x1 stub.
    if (!bind()) {
      error = "OSMesaMakeCurrent failed";
      return false;
    }
    return loadGl(reinterpret_cast<GLADloadfunc>(api.getProcAddress), *this, error);
  }

private:
  bool bind() {
    releaseEglCurrent();
    if (glfwGetCurrentContext()) glfwMakeContextCurrent(nullptr);
    if (!osmesa().makeCurrent(ctx_, dummy_, GL_UNSIGNED_BYTE, 1, 1)) return false;
    g_osmesaCurrent = ctx_;
    return true;
  }
  OSMesaContext ctx_ = nullptr;
  unsigned char dummy_[4] = {};
};
#else
static void releaseOSMesaCurrent() {}
#endif

// ---- EGL ------------------------------------------------------------------------------------
class EglCore : public Context {
public:
  ~EglCore() override {
    if (display_ != EGL_NO_DISPLAY) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (ctx_ != EGL_NO_CONTEXT) eglDestroyContext(display_, ctx_);
      leaveDisplay(display_);
    }
  }
  Backend backend() const override { return Backend::EGL; }
  void makeCurrent() override {
    releaseOSMesaCurrent();
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_);
  }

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
    if (!useDisplay(d)) return false;
    if (!eglBindAPI(EGL_OPENGL_API)) { leaveDisplay(d); return false; }
    releaseOSMesaCurrent();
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
      leaveDisplay(d);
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
#if LAB_HAVE_OSMESA
    auto c = std::make_unique<OSMesaCore>();
    if (c->open(error)) return c;
#else
    error = "this build has no OSMesa (configured with LAB_WITH_OSMESA=OFF or without libosmesa6-dev); use egl";
#endif
  } else if (which == Backend::EGL) {
    auto c = std::make_unique<EglCore>();
    if (c->open(error)) return c;
  } else {
    error = "not a headless backend";
  }
  return nullptr;
}

// ---- The legacy twin's compatibility context: EGL -------------------------------------------
// Mesa's surfaceless platform (the same llvmpipe as OSMesa), a compatibility-profile context and
// the twin's framebuffer object (twin_framebuffer.hpp), its calls through eglGetProcAddress.
struct LegacyContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  TwinFramebuffer fb;
};

static LegacyContext::Impl* g_currentTwin = nullptr;  // the EGL twin context this thread has current

void releaseLegacyCurrent() {
  if (!g_currentTwin) return;
  if (eglGetCurrentContext() == g_currentTwin->context)  // not since replaced by another EGL context
    eglMakeCurrent(g_currentTwin->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  g_currentTwin = nullptr;
}

static void* eglProc(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

LegacyContext::LegacyContext(int w, int h) : impl_(std::make_unique<Impl>()), w_(w), h_(h) {
  Impl& e = *impl_;
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (getPlatformDisplay) e.display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (e.display == EGL_NO_DISPLAY || !useDisplay(e.display)) {
    e.display = EGL_NO_DISPLAY;
    throw std::runtime_error("EGL has no surfaceless display for the legacy twin (install libegl-mesa0)");
  }
  // Compatibility profile, no version asked: Mesa gives its highest (4.5 here), fixed function included.
  const EGLint attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
  if (eglBindAPI(EGL_OPENGL_API)) e.context = eglCreateContext(e.display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
  if (e.context == EGL_NO_CONTEXT) {
    leaveDisplay(e.display);
    e.display = EGL_NO_DISPLAY;
    throw std::runtime_error("EGL could not create a compatibility-profile context for the legacy twin");
  }
  makeCurrent();
  renderer = e.fb.rendererName();
}

LegacyContext::~LegacyContext() {
  Impl& e = *impl_;
  if (e.context == EGL_NO_CONTEXT) return;
  if (e.fb.made()) {
    makeCurrent();
    e.fb.destroy();
  }
  if (g_currentTwin == &e) releaseLegacyCurrent();
  eglDestroyContext(e.display, e.context);
  leaveDisplay(e.display);
}

void LegacyContext::makeCurrent() {
  Impl& e = *impl_;
  // A window's GLX context and an EGL context cannot both be current on one thread (GLVND).
  if (glfwGetCurrentContext()) glfwMakeContextCurrent(nullptr);
  releaseOSMesaCurrent();
  if (!eglMakeCurrent(e.display, EGL_NO_SURFACE, EGL_NO_SURFACE, e.context))
    throw std::runtime_error("eglMakeCurrent failed for the legacy context");
  g_currentTwin = &e;
  if (!e.fb.made()) e.fb.create(eglProc, w_, h_);  // first time current
}

void LegacyContext::finish() { impl_->fb.finish(); }

std::vector<unsigned char> LegacyContext::read() {
  Impl& e = *impl_;
  // The pixels live in the twin's framebuffer, not in client memory as OSMesa's do: read them in
  // the twin's context, and give a window back the context it had (a screenshot is taken there).
  GLFWwindow* window = glfwGetCurrentContext();
  if (g_currentTwin != &e || eglGetCurrentContext() != e.context) makeCurrent();
  std::vector<unsigned char> out = e.fb.read();
  if (window) {
    releaseLegacyCurrent();
    glfwMakeContextCurrent(window);
  }
  return out;
}

}  // namespace lab
