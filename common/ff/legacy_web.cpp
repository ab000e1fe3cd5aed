// The legacy twin in a browser: WebGL 2 has no fixed-function pipeline (no glBegin, glLight,
// glFog, GLU) for the course's own code to run in, so there is no twin to draw; LegacyContext
// (common/gl/context_web.cpp) refuses first, with the sentence the window shows.
#include <stdexcept>

#include "common/i18n/i18n.hpp"

#include "common/ff/legacy.hpp"

namespace lab::ff {

void drawLegacy(const FrameDesc&, int, int) {
  throw std::runtime_error(tr("the legacy twin needs OpenGL's fixed-function pipeline, which a browser does not have"));
}

}  // namespace lab::ff
