// The one walk over a FrameDesc: the calls of the course's OpenGL, in order, issued to an
// emitter. Only state that differs from what GL holds is emitted, so the printed code is the
// short program a student would write, and the modern renderer touches only what changed.
#pragma once
#include "common/ff/emitter.hpp"
#include "common/ff/model.hpp"

namespace lab::ff {

// width x height: the frame (the window) in pixels.
void walk(const FrameDesc& frame, Emitter& e, int width, int height);

}  // namespace lab::ff
