// The window backend: GLFW, OpenGL 3.3 core, forward-compatible (so it runs on macOS too),
// with Dear ImGui's GLFW and OpenGL 3 backends (compiled into Debian's libimgui).
#include "common/gl/gl.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cstdlib>
#ifdef __EMSCRIPTEN__
#include <emscripten/emscripten.h>
#endif

#include "common/gl/context.hpp"

namespace lab {

struct Window::Impl {
  GLFWwindow* win = nullptr;
  std::vector<KeyEvent> keys;
  bool imgui = false;
  double lastX[2] = {0, 0}, lastY[2] = {0, 0};
  bool held[2] = {false, false};
};

static std::string g_glfwError;
static void onGlfwError(int, const char* msg) { g_glfwError = msg; }
static int g_glfwUsers = 0;

static void onKey(GLFWwindow* w, int key, int, int action, int mods) {
  auto* impl = static_cast<Window::Impl*>(glfwGetWindowUserPointer(w));
  if (impl && (action == GLFW_PRESS || action == GLFW_REPEAT)) impl->keys.push_back({key, mods});
}

// Every build's backends by name (this file is compiled on Linux, Windows and the web alike).
const char* backendName(Backend b) {
  switch (b) {
    case Backend::Auto: return "auto";
    case Backend::Window: return "window";
    case Backend::OSMesa: return "osmesa";
    case Backend::EGL: return "egl";
    case Backend::Hidden: return "hidden";
    case Backend::WebGL: return "webgl";
  }
  return "?";
}

bool acquireGlfw(std::string& error) {
  glfwSetErrorCallback(onGlfwError);
  if (g_glfwUsers == 0 && !glfwInit()) {
    error = "GLFW could not start: " + g_glfwError;
    return false;
  }
  ++g_glfwUsers;
  return true;
}

void releaseGlfw() {
  if (g_glfwUsers > 0 && --g_glfwUsers == 0) glfwTerminate();
}

std::string lastGlfwError() { return g_glfwError; }

bool Window::displayAvailable() {
#if defined(_WIN32) || defined(__EMSCRIPTEN__)
  return true;  // Windows always has its desktop; a page, its canvas
#endif
  const char* x = std::getenv("DISPLAY");
  const char* wl = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (wl && *wl);
}

std::unique_ptr<Window> Window::create(int width, int height, const std::string& title, std::string& error) {
  if (!acquireGlfw(error)) return nullptr;
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* win = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!win) {
    error = "GLFW could not open an OpenGL 3.3 core window: " + g_glfwError;
    releaseGlfw();
    return nullptr;
  }
  std::unique_ptr<Window> w(new Window());
  w->impl_ = std::make_unique<Impl>();
  w->impl_->win = win;
  glfwSetWindowUserPointer(win, w->impl_.get());
  glfwSetKeyCallback(win, onKey);  // ImGui chains to it (install_callbacks = true below)
  glfwMakeContextCurrent(win);
  glfwSwapInterval(1);
#ifndef LAB_WEBGL  // WebGL 2's calls are Emscripten's own
  if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress))) {
    error = "glad could not load OpenGL 3.3 core entry points in the window";
    return nullptr;
  }
#endif
  w->renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  w->version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the student's folder
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(win, true);
#ifdef LAB_WEBGL
  ImGui_ImplOpenGL3_Init("#version 300 es");
#else
  ImGui_ImplOpenGL3_Init("#version 330 core");
#endif
  w->impl_->imgui = true;
  return w;
}

Window::~Window() {
  if (!impl_) return;
  if (impl_->imgui) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  if (impl_->win) glfwDestroyWindow(impl_->win);
  releaseGlfw();
}

void Window::makeCurrent() {
  releaseLegacyCurrent();  // the twin's EGL context, where one is current
  glfwMakeContextCurrent(impl_->win);
}
bool Window::shouldClose() const { return glfwWindowShouldClose(impl_->win); }
void Window::requestClose() { glfwSetWindowShouldClose(impl_->win, GLFW_TRUE); }
#ifdef __EMSCRIPTEN__
// The page's size, which the canvas follows (Emscripten's GLFW sets the canvas's own size).
EM_JS(int, pageWidth, (), { return window.innerWidth; });
EM_JS(int, pageHeight, (), { return window.innerHeight; });
void Window::poll() {
  glfwPollEvents();
  int w = 0, h = 0;
  glfwGetWindowSize(impl_->win, &w, &h);
  if (pageWidth() > 0 && pageHeight() > 0 && (w != pageWidth() || h != pageHeight()))
    glfwSetWindowSize(impl_->win, pageWidth(), pageHeight());
}
#else
void Window::poll() { glfwPollEvents(); }
#endif
void Window::swap() { glfwSwapBuffers(impl_->win); }
void Window::framebufferSize(int& w, int& h) const { glfwGetFramebufferSize(impl_->win, &w, &h); }
void Window::setTitle(const std::string& t) { glfwSetWindowTitle(impl_->win, t.c_str()); }

std::vector<Window::KeyEvent> Window::takeKeys() {
  std::vector<KeyEvent> k;
  std::swap(k, impl_->keys);
  return k;
}

Window::Motion Window::takeDrag(int button) {
  const int b = button == 1 ? 1 : 0;
  double x = 0, y = 0;
  glfwGetCursorPos(impl_->win, &x, &y);
  const bool down = glfwGetMouseButton(impl_->win, b == 1 ? GLFW_MOUSE_BUTTON_RIGHT : GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS &&
                    !(impl_->imgui && ImGui::GetIO().WantCaptureMouse);
  Motion m;
  if (down && impl_->held[b]) m = {x - impl_->lastX[b], impl_->lastY[b] - y};  // GLFW's y grows downwards
  impl_->held[b] = down;
  impl_->lastX[b] = x;
  impl_->lastY[b] = y;
  return m;
}

void Window::imguiNewFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void Window::imguiRender() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace lab
