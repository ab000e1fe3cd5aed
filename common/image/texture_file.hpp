// Texture images from files (course 7.3: an image file as a texture), read as PNG or JPEG (common/image/image.hpp).
#pragma once
#include <string>

#include "common/math/texture.hpp"

namespace lab::tex {

// Reads an image file into texels (bottom row first). "" or the reason it cannot be used:
// missing, unreadable, or a size GL cannot take (not 1..maxSize; not a power of two if required).
std::string load(const std::string& path, Texels& out, int maxSize);

}  // namespace lab::tex
