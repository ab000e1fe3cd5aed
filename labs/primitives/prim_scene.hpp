// The base every primitives scene shares: its parameters, the primitive renderer, a 2D
// gluOrtho2D-style projection, and the legacy twin hook. (Modern code only: includes glad.)
#pragma once
#include <memory>

#include "common/draw2d.hpp"
#include "labs/primitives/scenes.hpp"

namespace primitives {

using lab::Vertex;
using namespace lab::legacy_mode;

inline Vertex V(float x, float y, const glm::vec4& c) { return {{x, y, 0}, c}; }
inline glm::vec4 rgb(const std::array<float, 3>& c) { return {c[0], c[1], c[2], 1}; }

template <class Params, void (*Legacy)(const Params&, lab::Frame&)>
class PrimScene : public lab::Scene {
public:
  void init() override { prim_ = std::make_unique<lab::PrimitiveRenderer>(); }
  bool hasLegacy() const override { return true; }
  void drawLegacy(lab::Frame& f) override { Legacy(p_, f); }

protected:
  // Clear to `background` and set up gluOrtho2D(0, designW, 0, designH) over the whole frame.
  lab::PrimitiveState& begin2D(const lab::Frame& f, float designW, float designH, glm::vec3 background = {1, 1, 1}) {
    glClearColor(background.r, background.g, background.b, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    prim_->viewport(f.width, f.height);
    prim_->state = lab::PrimitiveState();
    prim_->state.mvp = lab::ortho2D(0, designW, 0, designH);
    return prim_->state;
  }
  Params p_;
  std::unique_ptr<lab::PrimitiveRenderer> prim_;
};

}  // namespace primitives
