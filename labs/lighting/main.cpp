// lighting — course chapter 5: light sources, the lighting model, materials, formula 5.1 and
// shadows. Each scene builds a Setup (lighting.hpp), which lighting.cpp turns into the
// fixed-function model; the framework draws it with shaders and as the legacy twin.
#include "common/app/scene.hpp"

LAB_MAIN("lighting: course chapter 5 - light sources, lighting model, materials, formula 5.1, shadows")
