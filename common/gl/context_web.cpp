// The browser's backends: a WebGL 2 context on the page's canvas (`#canvas`) carries the headless
// renders, drawing into a framebuffer object as the native headless backends do; the window is
// GLFW's (Emscripten's library_glfw.js, over the same canvas). There is no fixed-function GL in a
// browser, so no legacy twin: LegacyContext refuses with one sentence.
#include "common/gl/gl.hpp"

#include <emscripten/html5.h>

#include <stdexcept>

#include "common/i18n/i18n.hpp"

#include "common/gl/context.hpp"

namespace lab {

bool haveOSMesa() { return false; }
Backend defaultHeadless() { return Backend::WebGL; }
Backend legacyBackend() { return Backend::WebGL; }

namespace {
class WebGLCore : public Context {
public:
  ~WebGLCore() override {
    if (ctx_ > 0) emscripten_webgl_destroy_context(ctx_);
  }
  Backend backend() const override { return Backend::WebGL; }
  void makeCurrent() override { emscripten_webgl_make_context_current(ctx_); }
  bool open(std::string& error) {
    EmscriptenWebGLContextAttributes a;
    emscripten_webgl_init_context_attributes(&a);
    a.majorVersion = 2;  // WebGL 2 = OpenGL ES 3.0
    a.minorVersion = 0;
    a.antialias = false;  // the scene draws into its own framebuffer object, as OSMesa's did
    a.depth = true;
    a.preserveDrawingBuffer = true;
    ctx_ = emscripten_webgl_create_context("#canvas", &a);
    if (ctx_ <= 0) {
      error = "this browser gives no WebGL 2 context (error " + std::to_string(int(ctx_)) + ")";
      return false;
    }
    makeCurrent();
    renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return true;
  }

private:
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE ctx_ = 0;
};
}  // namespace

std::unique_ptr<Context> createHeadless(Backend which, std::string& error) {
  if (which != Backend::WebGL) {
    error = std::string("backend ") + backendName(which) + " is not in a browser (allowed: webgl)";
    return nullptr;
  }
  auto c = std::make_unique<WebGLCore>();
  if (c->open(error)) return c;
  return nullptr;
}

struct LegacyContext::Impl {};
LegacyContext::LegacyContext(int w, int h) : w_(w), h_(h) {
  throw std::runtime_error(tr("the legacy twin needs OpenGL's fixed-function pipeline, which a browser does not have"));
}
LegacyContext::~LegacyContext() = default;
void LegacyContext::makeCurrent() {}
void LegacyContext::finish() {}
std::vector<unsigned char> LegacyContext::read() { return {}; }
void releaseLegacyCurrent() {}

}  // namespace lab
