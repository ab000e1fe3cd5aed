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

Texels bricks() {
  Texels t;
  t.width = t.height = 64;
  t.rgba.resize(64 * 64 * 4);
  for (int y = 0; y < 64; ++y)  // y counts rows from the top, as the image file had them
    for (int x = 0; x < 64; ++x) {
      uint8_t* p = &t.rgba[(size_t(63 - y) * 64 + size_t(x)) * 4];  // texels: bottom row first
      p[0] = 0xb4; p[1] = 0xaa; p[2] = 0x9c; p[3] = 0xff;             // mortar
      const int row = y / 8, xx = (x + (row % 2) * 8) % 16;
      if (y % 8 < 6 && xx < 14) {
        const int shade = ((x / 16 + row) * 37) % 40;
        p[0] = uint8_t(150 + shade); p[1] = uint8_t(60 + shade / 2); p[2] = uint8_t(45 + shade / 3);
      }
    }
  return t;
}

}  // namespace lab::tex
