#include "common/image/texture_file.hpp"

#include <algorithm>

#include "common/image/image.hpp"

namespace lab::tex {

std::string load(const std::string& path, Texels& out, int maxSize) {
  Image img;
  ReadResult r = readImage(path, img);
  if (!r.ok) return "texture '" + path + "': " + r.error;
  if (img.width > maxSize || img.height > maxSize)
    return "texture '" + path + "' is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
           ", larger than GL_MAX_TEXTURE_SIZE " + std::to_string(maxSize);
  out.width = img.width;
  out.height = img.height;
  out.rgba.resize(img.pixels.size());
  // Image rows come top first; GL wants the bottom row first.
  const size_t row = size_t(img.width) * 4;
  for (int y = 0; y < img.height; ++y)
    std::copy_n(&img.pixels[size_t(img.height - 1 - y) * row], row, &out.rgba[size_t(y) * row]);
  return "";
}

}  // namespace lab::tex
