// textures — course chapter 7: the four steps of texture mapping, 1D and 2D textures, texture
// objects, sub-images, wrap and filter rules, texture coordinates. Each scene builds a Setup
// (textures.hpp), which textures.cpp turns into the fixed-function model; the framework draws it
// with shaders and as the legacy twin.
#include "common/app/scene.hpp"

LAB_MAIN("textures: course chapter 7 - 1D and 2D textures, texture objects, sub-images, wrap and filter rules, "
         "texture coordinates")
