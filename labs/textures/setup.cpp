#include "labs/textures/setup.hpp"

#include <cstdlib>

namespace textures {

std::vector<Texels> levels(const Texture& t) {
  return t.mipmaps ? lab::tex::mipmaps(t.image) : std::vector<Texels>{t.image};
}

Quad rect(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1, int texture) {
  Quad q;
  q.corners[0] = {x0, y0}; q.corners[1] = {x1, y0}; q.corners[2] = {x1, y1}; q.corners[3] = {x0, y1};
  q.texcoords[0] = {s0, t0}; q.texcoords[1] = {s1, t0}; q.texcoords[2] = {s1, t1}; q.texcoords[3] = {s0, t1};
  q.texture = texture;
  return q;
}

void label(const Setup& s, lab::Frame& f, float x, float y, const std::string& text, lab::Color c) {
  f.label(x * float(f.width) / s.width, y * float(f.height) / s.height, text, c);
}

std::string textureDir() {
  if (const char* env = std::getenv("LAB_TEXTURE_DIR"); env && *env) return env;
  return LAB_TEXTURE_DIR_DEFAULT;
}

}  // namespace textures
