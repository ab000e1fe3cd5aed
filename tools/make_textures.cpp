// make-textures OUTDIR: writes the small images the textures chapter reads (the project makes
// its own images; nothing is downloaded): bricks.png (64 x 64) and earth-grid.png (128 x 64).
#include <cstdio>
#include <filesystem>

#include "common/image/image.hpp"

int main(int argc, char** argv) {
  if (argc != 2) { std::fprintf(stderr, "usage: make-textures OUTDIR\n"); return 2; }
  std::filesystem::create_directories(argv[1]);
  // Bricks: 16 x 8 texel bricks, rows offset by half a brick, 2-texel mortar.
  lab::Image b = lab::Image::blank(64, 64, 0xb4aa9cff);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const int row = y / 8, xx = (x + (row % 2) * 8) % 16;
      if (y % 8 < 6 && xx < 14) {
        uint8_t* p = b.at(x, y);
        const int shade = ((x / 16 + row) * 37) % 40;
        p[0] = uint8_t(150 + shade); p[1] = uint8_t(60 + shade / 2); p[2] = uint8_t(45 + shade / 3);
      }
    }
  // A longitude / latitude grid, for spheres.
  lab::Image g = lab::Image::blank(128, 64, 0x2c5aa0ff);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 128; ++x)
      if (x % 16 == 0 || y % 16 == 0) { uint8_t* p = g.at(x, y); p[0] = 240; p[1] = 240; p[2] = 200; }
  for (auto [name, img] : {std::pair{"bricks.png", &b}, {"earth-grid.png", &g}}) {
    std::string e = lab::writePng((std::filesystem::path(argv[1]) / name).string(), *img);
    if (!e.empty()) { std::fprintf(stderr, "make-textures: %s\n", e.c_str()); return 3; }
  }
  return 0;
}
