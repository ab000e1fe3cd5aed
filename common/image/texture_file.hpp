// Texture images from files (course 7.3: an image file as a texture), read as PNG or JPEG (common/image/image.hpp).
#pragma once
#include <string>

#include "common/math/texture.hpp"

namespace lab::tex {

// Reads an image file into texels (bottom row first). "" or the reason it cannot be used:
// missing, unreadable, or a size GL cannot take (not 1..maxSize; not a power of two if required).
std::string load(const std::string& path, Texels& out, int maxSize);

// The project's own bricks (64 x 64 texels: 16 x 8 bricks, rows offset by half a brick, 2-texel
// mortar), made in code: the default image of `textures --scene texture2d`, on every platform
// with no file to find.
Texels bricks();

}  // namespace lab::tex
