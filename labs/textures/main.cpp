// textures — course chapter 7: the four steps of texture mapping, 1D and 2D textures, texture
// objects, sub-images, wrap and filter rules, texture coordinates. Each scene builds a Setup
// (setup.hpp); renderer.cpp draws it with shaders, legacy.cpp with glTexImage2D and glTexCoord.
#include "common/app/scene.hpp"

LAB_MAIN("textures: course chapter 7 - 1D and 2D textures, texture objects, sub-images, wrap and filter rules, "
         "texture coordinates")
