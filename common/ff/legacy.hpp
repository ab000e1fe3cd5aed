// The legacy twin: the model's calls executed by Mesa's fixed-function pipeline in a
// compatibility context (the one LegacyContext makes current). GL-free header.
#pragma once
#include "common/ff/model.hpp"

namespace lab::ff {

void drawLegacy(const FrameDesc& frame, int width, int height);

}  // namespace lab::ff
