// The window run loop: the scene renders into its offscreen framebuffer, which is shown scaled
// to fit the window; the ImGui panel and the labels are drawn over it. Screenshots come from
// the offscreen framebuffer, so they equal the headless render of the same frame.
#include <cmath>
#include <imgui.h>

#include <algorithm>
#include <sstream>
#include <chrono>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <thread>
#ifdef __EMSCRIPTEN__
#include <emscripten/emscripten.h>
#endif

#include "common/app/app.hpp"
#include "common/ff/legacy.hpp"
#include "common/ff/modern.hpp"
#include "common/ff/print.hpp"
#include "common/gl/gpu.hpp"
#include "common/image/files.hpp"
#include "common/app/keys.hpp"
#include "common/app/text.hpp"
#include "common/i18n/i18n.hpp"

namespace lab {

namespace {

#ifdef __EMSCRIPTEN__
// ---- the page (common/web/chapter.html) ------------------------------------------------------
// Its address follows the scene and the parameters changed, so copying it reproduces the
// picture; what the window would write into a folder reaches the student as a download.
EM_JS(void, pageFollow, (const char* query), {
  history.replaceState(null, "", location.pathname + "?" + UTF8ToString(query));
  Module.canvas.dataset.address = UTF8ToString(query);  // what the tests read back
  // The first frame's time since the page began loading (bench/web_bench.js reads it).
  if (!Module.canvas.dataset.firstFrameMs) Module.canvas.dataset.firstFrameMs = performance.now().toFixed(0);
});
EM_JS(void, pageDownload, (const char* name, const char* path), {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([FS.readFile(UTF8ToString(path))]));
  a.download = UTF8ToString(name);
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 60000);
});
std::string uriComponent(const std::string& text) {  // as JavaScript's encodeURIComponent
  std::string out;
  for (unsigned char c : text) {
    if (std::isalnum(c) || std::strchr("-_.!~*'()", c)) {
      out += char(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}
#endif

constexpr float kPanelWidth = 330;  // window units
// The panel's colours for the scene's own keys and drags, and for the last message (F12's file,
// a shader reload): ctest/window/panel_shots.py looks for them in a screenshot of the window.
const ImVec4 kSceneKeyColour(0.55f, 0.95f, 0.55f, 1.0f), kMessageColour(1.0f, 0.85f, 0.3f, 1.0f);

// Shows a CPU image (the legacy twin's render) through a texture-backed framebuffer.
class Upload {
public:
  ~Upload() { release(); }
  void set(const std::vector<unsigned char>& topFirst, int w, int h) {
    if (w != w_ || h != h_) {
      release();
      w_ = w; h_ = h;
      glGenTextures(1, &tex_);
      glBindTexture(GL_TEXTURE_2D, tex_);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glGenFramebuffers(1, &fbo_);
      glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex_, 0);
    }
    std::vector<unsigned char> bottomFirst(topFirst.size());
    const size_t row = size_t(w) * 4;
    for (int y = 0; y < h; ++y)
      std::copy_n(&topFirst[size_t(h - 1 - y) * row], row, &bottomFirst[size_t(y) * row]);
    glBindTexture(GL_TEXTURE_2D, tex_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottomFirst.data());
  }
  GLuint fbo() const { return fbo_; }

private:
  void release() {
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (tex_) glDeleteTextures(1, &tex_);
    fbo_ = tex_ = 0;
  }
  GLuint tex_ = 0, fbo_ = 0;
  int w_ = 0, h_ = 0;
};

bool paramWidget(Param& p, const char* k) {
  switch (p.type) {
    case Param::Type::Bool: return ImGui::Checkbox(k, static_cast<bool*>(p.ptr));
    case Param::Type::Int:
      if (p.hex) return ImGui::InputInt(k, static_cast<int*>(p.ptr), 1, 16, ImGuiInputTextFlags_CharsHexadecimal);
      return ImGui::SliderInt(k, static_cast<int*>(p.ptr), int(p.lo), int(p.hi));
    case Param::Type::Float: return ImGui::SliderFloat(k, static_cast<float*>(p.ptr), float(p.lo), float(p.hi));
    case Param::Type::Choice: {
      int* v = static_cast<int*>(p.ptr);
      bool changed = false;
      if (ImGui::BeginCombo(k, p.valueText().c_str())) {
        for (const auto& c : p.choices)
          if (ImGui::Selectable(c.first.c_str(), c.second == *v)) { *v = c.second; changed = true; }
        ImGui::EndCombo();
      }
      return changed;
    }
    // 0..1, as glColor4f and the printed code write a colour (not ImGui's 0..255).
    case Param::Type::Color: return ImGui::ColorEdit4(k, static_cast<Color*>(p.ptr)->data(), ImGuiColorEditFlags_Float);
    case Param::Type::Vec3:
      return ImGui::SliderFloat3(k, static_cast<Vec3*>(p.ptr)->data(), float(p.lo), float(p.hi));
    case Param::Type::Text:
      ImGui::Text("%s", static_cast<std::string*>(p.ptr)->c_str());
      return false;
  }
  return false;
}

// A scene key steps its parameter: choices and bools cycle, numbers step and wrap.
void applySceneKey(SceneSlot& slot, const SceneKey& k, bool backwards) {
  Param* p = slot.params.find(k.param);
  if (!p) return;
  const double dir = backwards ? -1 : 1;
  switch (p->type) {
    case Param::Type::Bool: *static_cast<bool*>(p->ptr) = !*static_cast<bool*>(p->ptr); break;
    case Param::Type::Choice: {
      int* v = static_cast<int*>(p->ptr);
      size_t i = 0;
      while (i < p->choices.size() && p->choices[i].second != *v) ++i;
      size_t n = p->choices.size();
      i = backwards ? (i + n - 1) % n : (i + 1) % n;
      *v = p->choices[i].second;
      break;
    }
    case Param::Type::Int: {
      int* v = static_cast<int*>(p->ptr);
      int nv = *v + int(dir * k.step);
      if (nv > p->hi) nv = int(p->lo);
      if (nv < p->lo) nv = int(p->hi);
      *v = nv;
      break;
    }
    case Param::Type::Float: {
      float* v = static_cast<float*>(p->ptr);
      *v = float(std::clamp(double(*v) + dir * k.step, p->lo, p->hi));
      break;
    }
    default: break;
  }
}

}  // namespace

// The panel's view of the scene's fixed-function code: printed again only when a parameter or
// the clock changed; a line is marked when it is not in the longest common run of lines with the
// code of the scene's defaults (a line diff), so a changed glPointSize is marked even where the
// defaults print the same call elsewhere.
struct CodeView {
  std::string key, defaultsOf;
  std::vector<std::string> defaults;
  std::vector<std::pair<std::string, bool>> lines;
  static std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }
  void update(SceneSlot& s, const Frame& frame) {
    // The language is part of both keys: the comments are in it (the panel's switch changes it).
    if (defaultsOf != s.info->name + "|" + language()) {
      defaultsOf = s.info->name + "|" + language();
      defaults.clear();
      try {  // a fresh scene with its own defaults: no --set, no panel changes
        std::unique_ptr<Scene> fresh = s.info->make();
        ParamList unused;
        fresh->declare(unused);
        fresh->prepare();
        Frame f = frame;
        defaults = split(ff::printGl(fresh->describe(f), f.width, f.height));
      } catch (const std::exception&) {
      }
    }
    const std::string k = s.info->name + "|" + s.params.summary() + "|" + std::to_string(frame.time) + "|" + language();
    if (k == key) return;
    key = k;
    lines.clear();
    Frame f = frame;
    const std::vector<std::string> now = split(ff::printGl(s.scene->describe(f), f.width, f.height));
    const size_t n = defaults.size(), m = now.size();
    std::vector<std::vector<unsigned>> lcs(n + 1, std::vector<unsigned>(m + 1, 0));
    for (size_t i = n; i-- > 0;)
      for (size_t j = m; j-- > 0;)
        lcs[i][j] = defaults[i] == now[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
    size_t i = 0;
    for (size_t j = 0; j < m; ++j) {
      while (i < n && defaults[i] != now[j] && lcs[i + 1][j] >= lcs[i][j + 1]) ++i;
      const bool common = i < n && defaults[i] == now[j] && lcs[i][j] == lcs[i + 1][j + 1] + 1;
      lines.emplace_back(now[j], !defaults.empty() && !common);
      if (common) ++i;
    }
  }
};

// The window's loop: each frame takes the keys and drags, draws the scene (or its twin) into
// its framebuffer, shows it fitted beside the panel, and after --frames N saves the last one.
class WindowLoop {
public:
  WindowLoop(RunConfig& cfg, Window& window) : cfg_(cfg), window_(window), showLegacy_(cfg.legacy) {}

  // Native: the loop runs here until the window closes or --frames is reached.
  int run() {
    begin();
    while (!window_.shouldClose() && frame()) {
    }
    return finish();
  }

  // Before the first frame.
  void begin() {
    // When the window is given several scenes (--scene all) it shows them all; otherwise it
    // shows the whole chapter, starting at the chosen one, so Left / Right walk through every scene.
    startScene(cfg_.firstScene);
    // Fonts in the window's atlas, made before its first frame: ProggyClean (English labels and
    // code, as before) and DejaVu Sans (ă â î ș ț: the panel in both languages, Romanian labels).
    ImGuiIO& io = ImGui::GetIO();
    if (io.Fonts->Fonts.empty()) io.Fonts->AddFontDefault();
    romanianFont_ = addUnicodeFont(*io.Fonts, 13.0f);
    romanianMonoFont_ = addUnicodeFont(*io.Fonts, 13.0f, true);  // the code view's, its columns aligned
  }

  // One frame; false when --frames N was reached and no scene is left.
  bool frame() {
    window_.poll();
    handleKeys();
    applyDrags();
    SceneSlot& s = cfg_.scenes[current_];
    const double t0 = nowMs();
    const GLuint source = drawScene(s);
    const Placement at = present(source, s);
    window_.imguiNewFrame();
    const bool romanian = language() == "ro" && romanianFont_;
    if (romanian) ImGui::PushFont(romanianFont_);
    drawLabels(at);
    shownScale_ = at.scale;
    // The panel is DejaVu Sans in English too: its language switch says "Română" in both
    // (ProggyClean has no ă: it read "Român?", issue 46).
    const bool unicodePanel = panel_ && !romanian && romanianFont_;
    if (unicodePanel) ImGui::PushFont(romanianFont_);
    if (panel_) drawPanel(s);
    if (unicodePanel) ImGui::PopFont();
    if (romanian) ImGui::PopFont();
    window_.imguiRender();
    window_.swap();
    frameMs_.push_back(nowMs() - t0);
    if (cfg_.benchmark) stats_.ms.push_back(frameMs_.back());
#ifndef __EMSCRIPTEN__  // the browser calls each frame at the display's rate
    // At most 60 frames a second, the clock's own rate (frame i shows T + i/60): where the swap
    // does not wait for the display (Xvfb, Wine, a driver with vsync off) the loop drew as fast as
    // the CPU allows, animations ran fast and a laptop's cores stayed busy (1.4 cores for lighting
    // on llvmpipe). --benchmark is not paced: it measures the frame.
    if (!cfg_.benchmark)
      std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(1000.0 / 60 - (nowMs() - t0)));
#endif
    ++frameIndex_;
#ifdef __EMSCRIPTEN__
    followAddress(s);
#endif
    return !(cfg_.framesGiven && frameIndex_ >= cfg_.frames && !nextAfterFrames(s));
  }

  int finish() {
    cfg_.scenes[current_].scene.reset();
    modern_.reset();
    fb_.reset();
    return kExitOk;
  }

private:
#ifdef __EMSCRIPTEN__
  // The parameters changed from their defaults, as --set takes them.
  static std::vector<std::string> changedSets(const SceneSlot& s) {
    std::vector<std::string> sets;
    for (const Param& p : s.params.all())
      if (p.changed()) sets.push_back(p.key + "=" + p.valueText());
    return sets;
  }
  void followAddress(const SceneSlot& s) {
    std::string q = "scene=" + uriComponent(s.info->name);
    for (const std::string& kv : changedSets(s)) q += "&set=" + uriComponent(kv);
    if (language() == "ro") q += "&lang=ro";
    if (q != address_) pageFollow(q.c_str());
    address_ = q;
  }
  // The panel's export button: the scene as it is now, as --export-glut writes it.
  void exportToPage(SceneSlot& s) {
    std::error_code ec;
    std::filesystem::create_directories("exports", ec);
    const std::string path = "exports/" + s.info->name + ".c";
    const std::string text = exportProgram(cfg_, s, changedSets(s), frame_.time);
    if (const std::string e = writeFileAtomic(path, text); !e.empty()) {
      message_ = e;
      return;
    }
    pageDownload((s.info->name + ".c").c_str(), path.c_str());
    message_ = fill(tr("saved {}"), {s.info->name + ".c"});
  }
  std::string address_;
#endif
  // Where the picture landed in the window: its corner (framebuffer pixels), its scale.
  struct Placement {
    int dx = 0, dy = 0, wh = 0;
    float scale = 1;
  };
  float shownScale_ = 1;  // the picture's scale in the window, last frame

  // The twin's context goes first: its destructor makes it current to free its framebuffer and
  // leaves no context current, so the window's is made current again before any GL object of
  // the new scene is made (issue 46: L, then Right, made the next scene's programs in no context:
  // GL_INVALID_VALUE in glUseProgram, exit 3).
  void dropTwin() {
    if (!legacyCtx_) return;
    legacyCtx_.reset();
    window_.makeCurrent();
  }

  void startScene(size_t i) {
    dropTwin();
    current_ = i;
    SceneSlot& s = cfg_.scenes[current_];
    if (!s.scene) {
      instantiate(s, cfg_);
      s.scene->prepare();
    }
    fb_ = std::make_unique<Framebuffer>(s.width, s.height);
    modern_ = std::make_unique<ff::ModernRenderer>();
    checkGl("initialising the scene");
    frameIndex_ = 0;
    if (showLegacy_ && !s.info->legacy) showLegacy_ = false;
    showTitle();
  }

  // "primitives - lines (2.3.3) [legacy]": the scene, and whether the twin is shown (L changes it).
  void showTitle() {
    const SceneSlot& s = cfg_.scenes[current_];
    window_.setTitle(cfg_.chapter + " - " + s.info->name + " (" + s.info->section + ")" + (showLegacy_ ? " [legacy]" : ""));
  }

  void switchScene(size_t i) {
    dropTwin();
    cfg_.scenes[current_].scene.reset();
    modern_.reset();
    startScene(i);
  }

  // Keys: the shared table first, then the scene's own.
  void handleKeys() {
    for (const auto& ev : window_.takeKeys()) {
      if (ImGui::GetIO().WantCaptureKeyboard) continue;
      SceneSlot& slot = cfg_.scenes[current_];  // the scene now (an earlier key may have switched it)
      const auto shared = std::find_if(keyTable().begin(), keyTable().end(), [&](const auto& k) { return k.key == ev.key; });
      if (shared != keyTable().end()) {
        sharedKey(shared->action, slot);
        continue;
      }
      for (const auto& sk : slot.scene->keys())
        if (sk.key == ev.key) applySceneKey(slot, sk, (ev.mods & 1) != 0);  // Shift steps back
    }
  }

  void sharedKey(Action action, SceneSlot& slot) {
    switch (action) {
      case Action::NextScene: switchScene((current_ + 1) % cfg_.scenes.size()); break;
      case Action::PrevScene: switchScene((current_ + cfg_.scenes.size() - 1) % cfg_.scenes.size()); break;
      case Action::Quit: window_.requestClose(); break;
      case Action::TogglePanel: panel_ = !panel_; break;
      case Action::ToggleLegacy:
#ifdef __EMSCRIPTEN__
        message_ = tr("the legacy twin needs OpenGL's fixed-function pipeline, which a browser does not have");
        break;
#endif
        if (slot.info->legacy) {
          showLegacy_ = !showLegacy_;
          showTitle();
        } else {
          message_ = fill(tr("scene {} has no legacy twin"), {slot.info->name});
        }
        break;
      case Action::ReloadShaders:
        message_ = tr("shaders reloaded");
        for (Program* p : Program::live()) {
          std::string e = p->reload();
          if (!e.empty()) {
            message_ = e + " " + tr("(kept the last good program)");
            std::cerr << message_ << "\n";
          }
        }
        break;
      case Action::Screenshot: screenshot(slot); break;
    }
  }

  // F12: the picture as it is now, into screenshots/.
  void screenshot(SceneSlot& slot) {
    std::error_code ec;
    std::filesystem::create_directories("screenshots", ec);
    const std::string name = nextScreenshotName("screenshots", cfg_.chapter, slot.info->name);
    Image img;
    img.width = fb_->width();
    img.height = fb_->height();
    img.pixels = showLegacy_ && legacyCtx_ ? legacyCtx_->read() : fb_->read();
    if (showLegacy_) window_.makeCurrent();
    try {
      saveScreenshot(name, img, slot, cfg_, frame_, showLegacy_ ? legacyBackendLabel() : std::string("window"), window_.renderer, showLegacy_);
      message_ = fill(tr("saved {}"), {u8string(std::filesystem::absolute(u8path(name)))});
#ifdef __EMSCRIPTEN__
      pageDownload(u8string(u8path(name).filename()).c_str(), name.c_str());
      message_ = fill(tr("saved {}"), {u8string(u8path(name).filename())});
#endif
    } catch (const std::exception& e) {
      message_ = e.what();
    }
    std::cerr << cfg_.chapter << ": " << message_ << "\n";
  }

  // Mouse drags: each moves its parameters by its rate per pixel.
  void applyDrags() {
    SceneSlot& s = cfg_.scenes[current_];
    for (const auto& d : s.scene->drags()) {
      const Window::Motion m = window_.takeDrag(d.button);
      if (m.dx != 0 && !d.paramX.empty()) s.params.nudge(d.paramX, m.dx * d.perPixel);
      if (m.dy != 0 && !d.paramY.empty()) s.params.nudge(d.paramY, m.dy * d.perPixel);
    }
  }

  // The frame (fixed-step clock: frame i shows time T + i/60, as headless does), into the
  // scene's framebuffer or the twin's; the framebuffer to show.
  GLuint drawScene(SceneSlot& s) {
    frame_ = Frame();
    frame_.width = s.width;
    frame_.height = s.height;
    frame_.index = frameIndex_;
    frame_.time = cfg_.time + frameIndex_ / 60.0;
    GLuint source = 0;
    if (showLegacy_) {
      if (!legacyCtx_) legacyCtx_ = std::make_unique<LegacyContext>(s.width, s.height);
      legacyCtx_->makeCurrent();
      ff::drawLegacy(s.scene->describe(frame_), s.width, s.height);
      auto px = legacyCtx_->read();
      window_.makeCurrent();
      upload_.set(px, s.width, s.height);
      source = upload_.fbo();
    } else {
      fb_->bind();
      modern_->draw(s.scene->describe(frame_), s.width, s.height);
      source = fb_->id();
    }
    checkGl("drawing the scene");
    return source;
  }

  // Shows the picture scaled to fit (never enlarged), centred in the area right of the panel.
  Placement present(GLuint source, const SceneSlot& s) {
    int ww = 0, wh = 0;
    window_.framebufferSize(ww, wh);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, ww, wh);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.12f, 0.12f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const float fbScale = ImGui::GetIO().DisplayFramebufferScale.x > 0 ? ImGui::GetIO().DisplayFramebufferScale.x : 1;
    const int panelW = panel_ ? int(kPanelWidth * fbScale) : 0;
    const int areaW = std::max(1, ww - panelW);
    Placement at;
    at.wh = wh;
    at.scale = std::min({float(areaW) / float(s.width), float(wh) / float(s.height), 1.0f});
    const int dw = int(float(s.width) * at.scale), dh = int(float(s.height) * at.scale);
    at.dx = panelW + (areaW - dw) / 2;
    at.dy = (wh - dh) / 2;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, s.width, s.height, at.dx, at.dy, at.dx + dw, at.dy + dh, GL_COLOR_BUFFER_BIT,
                      at.scale == 1.0f ? GL_NEAREST : GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return at;
  }

  // Labels, placed where they land in the scaled picture (ImGui works in window units), their text
  // scaled with it: a picture shown smaller keeps its layout, labels included, instead of labels
  // at full size running over each other (F12 saves the picture at its own size, labels crisp).
  void drawLabels(const Placement& at) {
    if (cfg_.noLabels) return;
    ImGuiIO& io = ImGui::GetIO();
    const float sx = io.DisplayFramebufferScale.x > 0 ? io.DisplayFramebufferScale.x : 1;
    const float sy = io.DisplayFramebufferScale.y > 0 ? io.DisplayFramebufferScale.y : 1;
    const float size = kLabelHeight * at.scale / sy;
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    for (const auto& l : frame_.labels) {
      float px = (float(at.dx) + l.x * at.scale) / sx;
      float py = (float(at.wh - at.dy) - l.y * at.scale) / sy - size * 0.8f;
      // A listing's line or a matrix's row in Romanian: DejaVu Sans Mono, as drawLabels draws it.
      ImFont* font = l.monospace && language() == "ro" && romanianMonoFont_ ? romanianMonoFont_ : ImGui::GetFont();
      dl->AddText(font, size, ImVec2(px, py),
                  ImGui::ColorConvertFloat4ToU32(ImVec4(l.color[0], l.color[1], l.color[2], l.color[3])), l.text.c_str());
    }
  }

  // The panel: the scene, its parameters, its code with the changed lines marked, the keys.
  void drawPanel(SceneSlot& s) {
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, ImGui::GetIO().DisplaySize.y));
    ImGui::Begin(cfg_.chapter.c_str(), nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    // The language switch (--lang and the environment choose the first): every text of the panel,
    // the labels and the scene's description follow it at once.
    ImGui::TextUnformatted(tr("Language:"));
    ImGui::SameLine();
    if (ImGui::RadioButton("English", language() == "en")) setLanguage("en");
    ImGui::SameLine();
    if (ImGui::RadioButton("Rom\xc3\xa2n\xc4\x83", language() == "ro")) setLanguage("ro");
#ifdef __EMSCRIPTEN__  // F12's picture and --export-glut's program, as downloads
    if (ImGui::Button(tr("Screenshot (PNG)"))) screenshot(s);
    ImGui::SameLine();
    if (ImGui::Button(tr("freeglut program (.c)"))) exportToPage(s);
#endif
    ImGui::Text("%s  (%s)%s", s.info->name.c_str(), fill(tr("course {}"), {s.info->section}).c_str(),
                showLegacy_ ? (std::string("  ") + tr("[legacy twin]")).c_str() : "");
    ImGui::TextWrapped("%s", tr(s.info->description).c_str());
    char clock[32];
    std::snprintf(clock, sizeof clock, "%.3f", frame_.time);
    char frameMs[32];
    std::snprintf(frameMs, sizeof frameMs, "%.2f", frameMs_.empty() ? 0.0 : frameMs_.back());
    ImGui::TextUnformatted(fill(tr("scene {}/{}  {}x{}  t={} s  {} ms"), {std::to_string(current_ + 1), std::to_string(cfg_.scenes.size()),
                                std::to_string(s.width), std::to_string(s.height), clock, frameMs}).c_str());
    // What this scene adds to the shared keys, and the last thing done (F12's file, a shader
    // reload): at the top, where no scrolling or collapsed header can hide them.
    // The scene's own keys in green, the message in amber, both wrapped (a long path stays whole).
    ImGui::PushStyleColor(ImGuiCol_Text, kSceneKeyColour);
    for (const auto& k : s.scene->keys())
      ImGui::TextWrapped("%-9s %s %s", keyName(k.key).c_str(), tr(k.help).c_str(), tr("(Shift: back)"));
    for (const auto& d : s.scene->drags()) ImGui::TextWrapped("%-9s %s", d.button ? tr("R-drag") : tr("L-drag"), tr(d.help).c_str());
    ImGui::PopStyleColor();
    // A picture shown much smaller than its size says so, and how to see it whole.
    if (shownScale_ < 0.8f)
      ImGui::TextWrapped("%s", fill(tr("shown at {}% of {}x{}: Tab hides this panel, a larger window (--window-size) shows more; "
                                       "F12 saves it at full size"),
                                    {std::to_string(int(std::lround(shownScale_ * 100))), std::to_string(s.width), std::to_string(s.height)})
                                   .c_str());
    if (!message_.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, kMessageColour);
      ImGui::TextWrapped("%s", message_.c_str());
      ImGui::PopStyleColor();
    }
    ImGui::Separator();
    // Each parameter under its full name (the --set key), its widget the panel's whole width: a
    // label beside a widget is cut to a few letters in this column.
    for (auto& p : s.params.all()) {
      if (p.shown && !p.shown()) continue;  // it would change nothing in this picture
      ImGui::TextUnformatted(p.key.c_str());
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (%s)", tr(p.help).c_str(), p.rangeText().c_str());
      ImGui::SetNextItemWidth(-1);
      paramWidget(p, ("##" + p.key).c_str());
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (%s)", tr(p.help).c_str(), p.rangeText().c_str());
      if (p.inEffect)
        if (const std::string now = p.inEffect(frame_.time); !now.empty())
          ImGui::TextColored(ImVec4(0.6f, 0.8f, 1.0f, 1.0f), "  %s", fill(tr("in the picture now: {}"), {now}).c_str());
    }
    // ImGui keeps a header's state by its label: "###code" keeps it open across the language switch.
    if (ImGui::CollapsingHeader((std::string(tr("Fixed-function code (--print-gl)")) + "###code").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
      code_.update(s, frame_);
      ImGui::TextWrapped("%s", tr("* marks the lines your parameters changed"));
      // Wrapped at the column's edge (a long call continues on the next line), not cut off.
      ImGui::BeginChild("code", ImVec2(0, ImGui::GetTextLineHeightWithSpacing() * 18), true);
      ImGui::PushTextWrapPos(0.0f);
      const bool mono = romanianMonoFont_ != nullptr;  // DejaVu Sans Mono in both languages: the panel is DejaVu Sans
      if (mono) ImGui::PushFont(romanianMonoFont_);
      for (const auto& [text, changed] : code_.lines) {
        if (changed) ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "* %s", text.c_str());
        else ImGui::Text("  %s", text.c_str());
      }
      if (mono) ImGui::PopFont();
      ImGui::PopTextWrapPos();
      ImGui::EndChild();
    }
    if (ImGui::CollapsingHeader((std::string(tr("Keys (every chapter)")) + "###keys").c_str(), ImGuiTreeNodeFlags_DefaultOpen))
      for (const auto& k : keyTable()) ImGui::TextWrapped("%-9s %s", k.name, tr(k.help));
    ImGui::End();
  }

  // --frames N reached: the screenshot is the last frame drawn, exactly as headless renders it;
  // then the next chosen scene, or the end (false).
  bool nextAfterFrames(SceneSlot& s) {
    const std::string path = screenshotPathFor(cfg_, s);
    if (!path.empty()) {
      Image img;
      img.width = s.width;
      img.height = s.height;
      img.pixels = showLegacy_ ? legacyCtx_->read() : fb_->read();
      saveScreenshot(path, img, s, cfg_, frame_, showLegacy_ ? legacyBackendLabel() : std::string("window"), window_.renderer, showLegacy_);
      std::cerr << cfg_.chapter << ": " << s.info->name << " -> " << path << "\n";
    }
    if (cfg_.benchmark) std::cout << stats_.line(s.info->name) << "\n";
    stats_.ms.clear();
    if (current_ + 1 >= cfg_.scenes.size()) return false;
    switchScene(current_ + 1);
    return true;
  }

  RunConfig& cfg_;
  Window& window_;
  CodeView code_;
  size_t current_ = 0;
  bool panel_ = true, showLegacy_;
  ImFont* romanianFont_ = nullptr;      // DejaVu Sans in the window's atlas
  ImFont* romanianMonoFont_ = nullptr;  // DejaVu Sans Mono
  std::string message_;
  std::unique_ptr<Framebuffer> fb_;
  std::unique_ptr<ff::ModernRenderer> modern_;  // the scene's renderer (its caches), made when it starts
  std::unique_ptr<LegacyContext> legacyCtx_;
  Upload upload_;
  Frame frame_;
  FrameStats stats_;
  int frameIndex_ = 0;
  std::vector<double> frameMs_;
};

#ifdef __EMSCRIPTEN__
// In a browser the page owns the loop: each frame is a callback (requestAnimationFrame), and
// emscripten_set_main_loop leaves main's stack behind (it unwinds it without destructors), so
// what the loop keeps is moved to the heap first; the window is already there.
int runWindow(RunConfig& cfg, Window& window) {
  auto* loop = new WindowLoop(*new RunConfig(std::move(cfg)), window);
  loop->begin();
  emscripten_set_main_loop_arg(
      [](void* p) {
        auto* l = static_cast<WindowLoop*>(p);
        if (!l->frame()) {
          emscripten_cancel_main_loop();
          l->finish();
        }
      },
      loop, 0, true);
  return kExitOk;  // not reached: the browser calls the frames
}
#else
int runWindow(RunConfig& cfg, Window& window) { return WindowLoop(cfg, window).run(); }
#endif

}  // namespace lab
