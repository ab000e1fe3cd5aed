#include "common/math/texture.hpp"

#include <algorithm>
#include <cmath>


namespace lab::tex {

Texels Texels::filled(int w, int h, glm::u8vec4 c) {
  Texels t;
  t.width = w;
  t.height = h;
  t.rgba.resize(size_t(w) * size_t(h) * 4);
  for (size_t i = 0; i < t.rgba.size(); i += 4) { t.rgba[i] = c.r; t.rgba[i + 1] = c.g; t.rgba[i + 2] = c.b; t.rgba[i + 3] = c.a; }
  return t;
}

// GL 2.1, 3.8.8: wrap an integer texel index i for a texture of n texels.
static int wrapIndex(int wrap, int i, int n) {
  switch (wrap) {
    case Repeat: return ((i % n) + n) % n;
    case MirroredRepeat: {
      int m = ((i % (2 * n)) + 2 * n) % (2 * n);
      return m < n ? m : 2 * n - 1 - m;
    }
    case ClampToEdge: return std::clamp(i, 0, n - 1);
    case ClampToBorder: return (i < 0 || i >= n) ? -1 : i;
    case Clamp: return (i < 0 || i >= n) ? -1 : i;  // s is clamped to [0, 1] first (below)
  }
  return i;
}

int nearestIndex(int wrap, float s, int n) {
  if (wrap == Clamp) {
    // GL_CLAMP clamps s to [0, 1]; for nearest that is the edge texel (i = n at s = 1 is n - 1).
    s = std::clamp(s, 0.0f, 1.0f);
    return std::min(int(std::floor(s * float(n))), n - 1);
  }
  return wrapIndex(wrap, int(std::floor(s * float(n))), n);
}

LinearTaps linearTaps(int wrap, float s, int n) {
  if (wrap == Clamp) s = std::clamp(s, 0.0f, 1.0f);  // and then the border may be sampled
  const float u = s * float(n) - 0.5f;
  const int i0 = int(std::floor(u));
  LinearTaps t;
  t.beta = u - float(i0);
  t.i0 = wrapIndex(wrap == Clamp ? ClampToBorder : wrap, i0, n);
  t.i1 = wrapIndex(wrap == Clamp ? ClampToBorder : wrap, i0 + 1, n);
  return t;
}

glm::vec4 sample(const Texels& t, int wrapS, int wrapT, int filter, glm::vec2 st, glm::vec4 border) {
  auto texel = [&](int i, int j) -> glm::vec4 {
    if (i < 0 || j < 0) return border;
    const uint8_t* p = t.at(i, j);
    return glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
  };
  if (filter == Nearest) return texel(nearestIndex(wrapS, st.x, t.width), nearestIndex(wrapT, st.y, t.height));
  LinearTaps a = linearTaps(wrapS, st.x, t.width), b = linearTaps(wrapT, st.y, t.height);
  return (1 - a.beta) * (1 - b.beta) * texel(a.i0, b.i0) + a.beta * (1 - b.beta) * texel(a.i1, b.i0) +
         (1 - a.beta) * b.beta * texel(a.i0, b.i1) + a.beta * b.beta * texel(a.i1, b.i1);
}

Texels halve(const Texels& t) {
  Texels h;
  h.width = std::max(1, t.width / 2);
  h.height = std::max(1, t.height / 2);
  h.rgba.resize(size_t(h.width) * size_t(h.height) * 4);
  for (int y = 0; y < h.height; ++y)
    for (int x = 0; x < h.width; ++x)
      for (int c = 0; c < 4; ++c) {
        int sum = 0, n = 0;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const int sx = std::min(2 * x + dx, t.width - 1), sy = std::min(2 * y + dy, t.height - 1);
            sum += t.at(sx, sy)[c];
            ++n;
          }
        h.at(x, y)[c] = uint8_t((sum + n / 2) / n);
      }
  return h;
}

std::vector<Texels> mipmaps(const Texels& base) {
  std::vector<Texels> levels{base};
  while (levels.back().width > 1 || levels.back().height > 1) levels.push_back(halve(levels.back()));
  return levels;
}

bool affineFromPoints(const glm::dvec2 model[3], const glm::dvec2 texture[3], Affine2& out) {
  // Columns (x, y, 1) of the three model points; M P = T  =>  M = T P^-1.
  glm::dmat3 P(glm::dvec3(model[0], 1), glm::dvec3(model[1], 1), glm::dvec3(model[2], 1));
  const double det = glm::determinant(P);
  if (std::fabs(det) < 1e-12) return false;
  glm::dmat3 T(glm::dvec3(texture[0], 1), glm::dvec3(texture[1], 1), glm::dvec3(texture[2], 1));
  out.m = T * glm::inverse(P);
  return true;
}

Texels checker(int w, int h, int cells, glm::u8vec4 a, glm::u8vec4 b) {
  Texels t = Texels::filled(w, h, a);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (((x * cells / w) + (y * cells / h)) % 2) {
        uint8_t* p = t.at(x, y);
        p[0] = b.r; p[1] = b.g; p[2] = b.b; p[3] = b.a;
      }
  return t;
}

Texels numberedGrid(int w, int h) {
  Texels t = Texels::filled(w, h, {0, 0, 0, 255});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = t.at(x, y);
      p[0] = uint8_t(40 + 215 * x / std::max(1, w - 1));  // red grows to the right
      p[1] = uint8_t(40 + 215 * y / std::max(1, h - 1));  // green grows upwards (t)
      p[2] = uint8_t(((x + y) % 2) ? 200 : 60);           // blue alternates: every texel shows
    }
  return t;
}

Texels rainbow1D(int n) {
  Texels t = Texels::filled(n, 1, {0, 0, 0, 255});
  for (int i = 0; i < n; ++i) {
    const float hue = 300.0f * float(i) / float(std::max(1, n - 1));  // red .. magenta
    const float c = 1, x = 1 - std::fabs(std::fmod(hue / 60.0f, 2.0f) - 1);
    glm::vec3 rgb = hue < 60 ? glm::vec3(c, x, 0) : hue < 120 ? glm::vec3(x, c, 0) : hue < 180 ? glm::vec3(0, c, x)
                  : hue < 240 ? glm::vec3(0, x, c) : glm::vec3(x, 0, c);
    uint8_t* p = t.at(i, 0);
    p[0] = uint8_t(std::lround(rgb.r * 255)); p[1] = uint8_t(std::lround(rgb.g * 255)); p[2] = uint8_t(std::lround(rgb.b * 255));
  }
  return t;
}

}  // namespace lab::tex
