// The window run loop: the scene renders into its offscreen framebuffer, which is shown scaled
// to fit the window; the ImGui panel and the labels are drawn over it. Screenshots come from
// the offscreen framebuffer, so they equal the headless render of the same frame.
#include <imgui.h>

#include <algorithm>
#include <sstream>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "common/app/app.hpp"
#include "common/gl/gpu.hpp"
#include "common/image/files.hpp"
#include "common/app/keys.hpp"
#include "common/app/text.hpp"

namespace lab {

namespace {

constexpr float kPanelWidth = 330;  // window units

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

bool paramWidget(Param& p) {
  const char* k = p.key.c_str();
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
    case Param::Type::Color: return ImGui::ColorEdit4(k, static_cast<Color*>(p.ptr)->data());
    case Param::Type::Vec3:
      return ImGui::SliderFloat3(k, static_cast<Vec3*>(p.ptr)->data(), float(p.lo), float(p.hi));
    case Param::Type::Text:
      ImGui::Text("%s: %s", k, static_cast<std::string*>(p.ptr)->c_str());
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
    if (defaultsOf != s.info->name) {
      defaultsOf = s.info->name;
      defaults.clear();
      try {  // a fresh scene with its own defaults: no --set, no panel changes
        std::unique_ptr<Scene> fresh = s.info->make();
        ParamList unused;
        fresh->declare(unused);
        fresh->prepare();
        Frame f = frame;
        defaults = split(fresh->printGl(f));
      } catch (const std::exception&) {
      }
    }
    const std::string k = s.info->name + "|" + s.params.summary() + "|" + std::to_string(frame.time);
    if (k == key) return;
    key = k;
    lines.clear();
    Frame f = frame;
    const std::vector<std::string> now = split(s.scene->printGl(f));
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

int runWindow(RunConfig& cfg, Window& window) {
  CodeView code;
  size_t current = 0;
  bool panel = true, showLegacy = cfg.legacy;
  std::string message;
  std::unique_ptr<Framebuffer> fb;
  std::unique_ptr<LegacyContext> legacyCtx;
  Upload upload;
  Frame frame;
  FrameStats stats;
  int frameIndex = 0;

  auto startScene = [&](size_t i) {
    current = i;
    SceneSlot& s = cfg.scenes[current];
    if (!s.scene) {
      instantiate(s, cfg);
      s.scene->prepare();
    }
    fb = std::make_unique<Framebuffer>(s.width, s.height);
    legacyCtx.reset();
    s.scene->init();
    checkGl("initialising the scene");
    frameIndex = 0;
    if (showLegacy && !s.info->legacy) showLegacy = false;
    window.setTitle(cfg.chapter + " - " + s.info->name + " (" + s.info->section + ")" + (showLegacy ? " [legacy]" : ""));
  };
  auto switchScene = [&](size_t i) {
    cfg.scenes[current].scene.reset();
    startScene(i);
  };
  // When the window is given several scenes (--scene all) it shows them all; otherwise it shows
  // the whole chapter, starting at the chosen one, so Left / Right walk through every scene.
  startScene(cfg.firstScene);

  std::vector<double> frameMs;
  while (!window.shouldClose()) {
    window.poll();
    SceneSlot& slot = cfg.scenes[current];
    // Keys: the shared table first, then the scene's own.
    for (const auto& ev : window.takeKeys()) {
      if (ImGui::GetIO().WantCaptureKeyboard) continue;
      bool handled = false;
      for (const auto& k : keyTable()) {
        if (k.key != ev.key) continue;
        handled = true;
        switch (k.action) {
          case Action::NextScene: switchScene((current + 1) % cfg.scenes.size()); break;
          case Action::PrevScene: switchScene((current + cfg.scenes.size() - 1) % cfg.scenes.size()); break;
          case Action::Quit: window.requestClose(); break;
          case Action::TogglePanel: panel = !panel; break;
          case Action::ToggleLegacy:
            if (slot.info->legacy) showLegacy = !showLegacy;
            else message = "scene " + slot.info->name + " has no legacy twin";
            break;
          case Action::ReloadShaders: {
            message = "shaders reloaded";
            for (Program* p : Program::live()) {
              std::string e = p->reload();
              if (!e.empty()) { message = e + " (kept the last good program)"; std::cerr << message << "\n"; }
            }
            break;
          }
          case Action::Screenshot: {
            std::filesystem::create_directories("screenshots");
            char name[96];
            std::snprintf(name, sizeof name, "screenshots/%s-%s-%ld.png", cfg.chapter.c_str(),
                          slot.info->name.c_str(), long(std::time(nullptr)));
            Image img;
            img.width = fb->width();
            img.height = fb->height();
            img.pixels = showLegacy && legacyCtx ? legacyCtx->read() : fb->read();
            if (showLegacy) window.makeCurrent();
            try {
              saveScreenshot(name, img, slot, cfg, frame, showLegacy ? legacyBackendLabel() : std::string("window"), window.renderer, showLegacy);
              message = std::string("saved ") + u8string(std::filesystem::absolute(name));
            } catch (const std::exception& e) {
              message = e.what();
            }
            std::cerr << cfg.chapter << ": " << message << "\n";
            break;
          }
        }
        break;
      }
      if (!handled)
        for (const auto& sk : slot.scene->keys())
          if (sk.key == ev.key) applySceneKey(slot, sk, (ev.mods & 1) != 0);  // Shift steps back
    }
    // Mouse drags: each moves its parameters by its rate per pixel.
    for (const auto& d : cfg.scenes[current].scene->drags()) {
      const Window::Motion m = window.takeDrag(d.button);
      if (m.dx != 0 && !d.paramX.empty()) cfg.scenes[current].params.nudge(d.paramX, m.dx * d.perPixel);
      if (m.dy != 0 && !d.paramY.empty()) cfg.scenes[current].params.nudge(d.paramY, m.dy * d.perPixel);
    }
    SceneSlot& s = cfg.scenes[current];

    // Draw the frame (fixed-step clock: frame i shows time T + i/60, as headless does).
    frame = Frame();
    frame.width = s.width;
    frame.height = s.height;
    frame.index = frameIndex;
    frame.time = cfg.time + frameIndex / 60.0;
    double t0 = nowMs();
    GLuint source = 0;
    if (showLegacy) {
      if (!legacyCtx) legacyCtx = std::make_unique<LegacyContext>(s.width, s.height);
      legacyCtx->makeCurrent();
      s.scene->drawLegacy(frame);
      auto px = legacyCtx->read();
      window.makeCurrent();
      upload.set(px, s.width, s.height);
      source = upload.fbo();
    } else {
      fb->bind();
      s.scene->update(frame);
      s.scene->draw(frame);
      source = fb->id();
    }
    checkGl("drawing the scene");

    // Show it, scaled to fit, centred.
    int ww = 0, wh = 0;
    window.framebufferSize(ww, wh);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, ww, wh);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.12f, 0.12f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    // The panel takes a column on the left; the picture is fitted into the rest.
    const float fbScale = ImGui::GetIO().DisplayFramebufferScale.x > 0 ? ImGui::GetIO().DisplayFramebufferScale.x : 1;
    const int panelW = panel ? int(kPanelWidth * fbScale) : 0;
    const int areaW = std::max(1, ww - panelW);
    const float scale = std::min({float(areaW) / float(s.width), float(wh) / float(s.height), 1.0f});
    const int dw = int(float(s.width) * scale), dh = int(float(s.height) * scale);
    const int dx = panelW + (areaW - dw) / 2, dy = (wh - dh) / 2;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, s.width, s.height, dx, dy, dx + dw, dy + dh, GL_COLOR_BUFFER_BIT,
                      scale == 1.0f ? GL_NEAREST : GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    window.imguiNewFrame();
    {
      // Labels, placed where they land in the scaled picture (ImGui works in window units).
      ImGuiIO& io = ImGui::GetIO();
      const float sx = io.DisplayFramebufferScale.x > 0 ? io.DisplayFramebufferScale.x : 1;
      const float sy = io.DisplayFramebufferScale.y > 0 ? io.DisplayFramebufferScale.y : 1;
      ImDrawList* dl = ImGui::GetBackgroundDrawList();
      for (const auto& l : cfg.noLabels ? std::vector<Label>{} : frame.labels) {
        float px = (float(dx) + l.x * scale) / sx;
        float py = (float(wh - dy) - l.y * scale) / sy - kLabelHeight * 0.8f;
        dl->AddText(ImVec2(px, py), ImGui::ColorConvertFloat4ToU32(ImVec4(l.color[0], l.color[1], l.color[2], l.color[3])),
                    l.text.c_str());
      }
    }
    if (panel) {
      ImGui::SetNextWindowPos(ImVec2(0, 0));
      ImGui::SetNextWindowSize(ImVec2(kPanelWidth, ImGui::GetIO().DisplaySize.y));
      ImGui::Begin(cfg.chapter.c_str(), nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
      ImGui::Text("%s  (course %s)%s", s.info->name.c_str(), s.info->section.c_str(), showLegacy ? "  [legacy twin]" : "");
      ImGui::TextWrapped("%s", s.info->description.c_str());
      ImGui::Text("scene %zu/%zu  %dx%d  t=%.3f s  %.2f ms", current + 1, cfg.scenes.size(), s.width, s.height,
                  frame.time, frameMs.empty() ? 0.0 : frameMs.back());
      ImGui::Separator();
      for (auto& p : s.params.all()) {
        paramWidget(p);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (%s)", p.help.c_str(), p.rangeText().c_str());
      }
      if (s.scene->printable() && ImGui::CollapsingHeader("Fixed-function code (--print-gl)", ImGuiTreeNodeFlags_DefaultOpen)) {
        code.update(s, frame);
        ImGui::TextWrapped("* marks the lines your parameters changed");
        ImGui::BeginChild("code", ImVec2(0, ImGui::GetTextLineHeightWithSpacing() * 18), true,
                          ImGuiWindowFlags_HorizontalScrollbar);
        for (const auto& [text, changed] : code.lines) {
          if (changed) ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "* %s", text.c_str());
          else ImGui::Text("  %s", text.c_str());
        }
        ImGui::EndChild();
      }
      if (ImGui::CollapsingHeader("Keys", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (const auto& k : keyTable()) ImGui::TextWrapped("%-9s %s", k.name, k.help);
        for (const auto& k : s.scene->keys()) ImGui::TextWrapped("%-9s %s (Shift: back)", keyName(k.key).c_str(), k.help.c_str());
        for (const auto& d : s.scene->drags())
          ImGui::TextWrapped("%-9s %s", d.button ? "R-drag" : "L-drag", d.help.c_str());
      }
      if (!message.empty()) ImGui::TextWrapped("%s", message.c_str());
      ImGui::End();
    }
    window.imguiRender();
    window.swap();
    frameMs.push_back(nowMs() - t0);
    if (cfg.benchmark) stats.ms.push_back(frameMs.back());
    ++frameIndex;

    if (cfg.framesGiven && frameIndex >= cfg.frames) {
      // --frames N: the screenshot is the last frame drawn, exactly as headless renders it.
      std::string path = screenshotPathFor(cfg, s);
      if (!path.empty()) {
        Image img;
        img.width = s.width;
        img.height = s.height;
        img.pixels = showLegacy ? legacyCtx->read() : fb->read();
        saveScreenshot(path, img, s, cfg, frame, showLegacy ? legacyBackendLabel() : std::string("window"), window.renderer, showLegacy);
        std::cerr << cfg.chapter << ": " << s.info->name << " -> " << path << "\n";
      }
      if (cfg.benchmark) std::cout << stats.line(s.info->name) << "\n";
      stats.ms.clear();
      if (current + 1 < cfg.scenes.size()) switchScene(current + 1);
      else break;
    }
  }
  cfg.scenes[current].scene.reset();
  fb.reset();
  return kExitOk;
}

}  // namespace lab
