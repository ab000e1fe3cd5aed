// What every transforms scene shares: the 3D kit (common/kit/kit.hpp: the orbiting camera, axes,
// the unit cube, markers, labels in design units, probes), under the chapter's names.
#pragma once
#include "common/kit/kit.hpp"

namespace transforms {

using namespace lab::kit;
using TransformScene = lab::kit::KitScene;

}  // namespace transforms
