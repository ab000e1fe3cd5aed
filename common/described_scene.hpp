// A scene described by data. build() returns a GL-free Setup (a camera, lights, textures,
// objects: whatever the chapter needs), and the chapter draws that Setup twice: with shaders
// (the modern renderer) and with the course's fixed-function code (the legacy twin). Scenes
// then differ only in their parameters and the Setup they build, and the twin can never draw a
// different scene from the modern one. GL-free.
//
// `Chapter` provides:
//   using Setup = ...;            the description
//   using RendererPtr = ...;      an owning pointer to the chapter's (opaque) modern renderer
//   static RendererPtr makeRenderer();
//   static void drawModern(<renderer>&, const Setup&, const Frame&);
//   static void drawLegacy(const Setup&, const Frame&);
#pragma once
#include "common/scene.hpp"

namespace lab {

template <class Chapter>
class DescribedScene : public Scene {
public:
  using Setup = typename Chapter::Setup;
  virtual Setup build(const Frame& f) const = 0;
  virtual void labels(const Setup&, Frame&) const {}

  void init() override { renderer_ = Chapter::makeRenderer(); }
  void draw(Frame& f) override {
    const Setup s = adjust(build(f));
    Chapter::drawModern(*renderer_, s, f);
    labels(s, f);
  }
  bool hasLegacy() const override { return true; }
  void drawLegacy(Frame& f) override {
    const Setup s = adjust(build(f));
    Chapter::drawLegacy(s, f);
    labels(s, f);
  }

protected:
  // The last word on a Setup before it is drawn (e.g. parameters every scene of a chapter has).
  virtual Setup adjust(Setup s) const { return s; }

private:
  typename Chapter::RendererPtr renderer_;
};

}  // namespace lab
