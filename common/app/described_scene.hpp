// A scene described by a chapter's own convenience description (a `Setup`: a camera, lights,
// textures, objects), which the chapter turns into the fixed-function model. Scenes then differ
// only in their parameters and the Setup they build; the framework draws the model with the
// modern renderer, the legacy twin, the printer and the exporter (common/app/scene.hpp). GL-free.
//
// `Chapter` provides:
//   using Setup = ...;
//   static lab::ff::FrameDesc describe(const Setup&, const Frame&);
#pragma once
#include "common/app/scene.hpp"

namespace lab {

template <class Chapter>
class DescribedScene : public Scene {
public:
  using Setup = typename Chapter::Setup;
  virtual Setup build(const Frame& f) const = 0;
  virtual void labels(const Setup&, Frame&) const {}

  ff::FrameDesc describe(Frame& f) const override {
    const Setup s = adjust(build(f));
    labels(s, f);
    return Chapter::describe(s, f);
  }

protected:
  // The last word on a Setup before it is drawn (e.g. parameters every scene of a chapter has).
  virtual Setup adjust(Setup s) const { return s; }
};

}  // namespace lab
