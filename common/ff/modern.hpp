// The modern renderer of the fixed-function model: OpenGL 3.3 core, one specialised program per
// combination of state in use (which lights are on and of what kind, two-sided, local viewer,
// separate specular, texture target and environment, GL_CLAMP, fog mode, alpha test, stipples,
// flat shading), compiled once and cached, as Mesa does for its own fixed-function pipeline.
// GLU quadric meshes and texture objects are cached by content; uniforms are set only when
// what they hold changed. glBegin blocks are assembled on the CPU exactly as the GL 2.1
// specification assembles them (quads, polygons, polygon modes per face, wide lines, stipple
// counters, legacy point centres, the legacy provoking vertex).
#pragma once
#include <memory>

#include "common/ff/model.hpp"

namespace lab::ff {

class ModernRenderer {
public:
  ModernRenderer();
  ~ModernRenderer();
  ModernRenderer(const ModernRenderer&) = delete;
  ModernRenderer& operator=(const ModernRenderer&) = delete;
  // Draws into the bound framebuffer of width x height pixels.
  void draw(const FrameDesc& frame, int width, int height);

  struct Impl;

private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace lab::ff
