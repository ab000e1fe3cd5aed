// The base every primitives scene shares: its parameters, and a frame that starts like the
// course's init(): a white background (the colour buffer cleared) and gluOrtho2D over the scene's
// design size. A scene writes its frame with lab::ff::Builder in the course's own calls; the
// framework draws it modern, runs it as the legacy twin, prints it and exports it. GL-free.
#pragma once
#include "common/ff/builder.hpp"
#include "common/app/scene.hpp"
#include "labs/primitives/scenes.hpp"

namespace primitives {

namespace gl = lab::ff::gl;
using lab::ff::Builder;

template <class Params>
class PrimScene : public lab::Scene {
public:
  lab::ff::FrameDesc describe(lab::Frame& f) const override {
    lab::ff::FrameDesc d;
    d.clearColor = {1, 1, 1, 1};
    d.clearDepthBuffer = false;  // 2D: no depth buffer in use
    Builder b(d);
    build(b, f);
    return d;
  }

protected:
  // The frame's draws, in the course's calls; the labels are added to `f`.
  virtual void build(Builder& b, lab::Frame& f) const = 0;
  // gluOrtho2D (0, w, 0, h): one unit is one pixel of the design size, origin bottom-left.
  static void ortho2D(Builder& b, double w, double h) { b.view().projection = {lab::ff::ortho2D(0, w, 0, h)}; }
  Params p_;
};

}  // namespace primitives
