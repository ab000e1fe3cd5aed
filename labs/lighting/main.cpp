// lighting — course chapter 5: light sources, the lighting model, materials, formula 5.1 and
// shadows. Each scene builds a Setup (setup.hpp); renderer.cpp draws it with shaders, legacy.cpp
// with glLight / glMaterial / gluSphere.
#include "common/app/scene.hpp"

LAB_MAIN("lighting: course chapter 5 - light sources, lighting model, materials, formula 5.1, shadows")
