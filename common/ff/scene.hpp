// A scene described by the fixed-function model: it builds the frame as data (describe), and the
// framework draws it with the modern renderer, runs it as the legacy twin, prints it
// (--print-gl) or exports it as a freeglut program (--export-glut). A chapter's scenes then hold
// parameters only, and no two pipelines can draw different scenes. GL-free.
#pragma once
#include <memory>

#include "common/ff/model.hpp"
#include "common/ff/modern.hpp"
#include "common/app/scene.hpp"

namespace lab {

class ModelScene : public Scene {
public:
  // The frame for the current parameters; the scene's text labels are added to `f`.
  virtual ff::FrameDesc describe(Frame& f) const = 0;

  void init() override { renderer_ = std::make_unique<ff::ModernRenderer>(); }
  void draw(Frame& f) override;
  bool hasLegacy() const override { return true; }
  void drawLegacy(Frame& f) override;
  bool printable() const override { return true; }
  std::string printGl(Frame& f) const override;
  std::string exportGlut(Frame& f, const std::string& title, const std::string& header) const override;

private:
  std::unique_ptr<ff::ModernRenderer> renderer_;
};

}  // namespace lab
