#include "common/math/assembly.hpp"

#include <algorithm>
#include <cmath>

namespace lab {

using namespace legacy_mode;

AssemblyCount countPrimitives(unsigned mode, int n) {
  AssemblyCount c;
  switch (mode) {
    case Points: c.points = n; break;
    case Lines: c.lines = n / 2; c.unused = n % 2; break;
    case LineStrip: c.lines = n >= 2 ? n - 1 : 0; c.unused = n == 1; break;
    case LineLoop: c.lines = n >= 2 ? n : 0; c.unused = n == 1; break;
    case Triangles: c.polygons = c.triangles = n / 3; c.unused = n % 3; break;
    case TriangleStrip:
    case TriangleFan: c.polygons = c.triangles = n >= 3 ? n - 2 : 0; c.unused = n < 3 ? n : 0; break;
    case Quads: c.polygons = n / 4; c.triangles = 2 * c.polygons; c.unused = n % 4; break;
    case QuadStrip: c.polygons = n >= 4 ? (n - 2) / 2 : 0; c.triangles = 2 * c.polygons;
      c.unused = n >= 4 ? n % 2 : n; break;
    case Polygon: c.polygons = n >= 3 ? 1 : 0; c.triangles = n >= 3 ? n - 2 : 0; c.unused = n < 3 ? n : 0; break;
  }
  return c;
}

int provokingVertex(unsigned mode, int i, int n) {
  switch (mode) {
    case Points: return i;
    case Lines: return 2 * i + 1;
    case LineStrip: return i + 1;
    case LineLoop: return i + 1 < n ? i + 1 : 0;  // the closing segment takes vertex 1 (0-based: 0)
    case Triangles: return 3 * i + 2;
    case TriangleStrip:
    case TriangleFan: return i + 2;
    case Quads: return 4 * i + 3;
    case QuadStrip: return 2 * i + 3;
    case Polygon: return 0;
  }
  return i;
}

std::array<int, 3> triangleVertices(unsigned mode, int i) {
  if (mode == Triangles) return {3 * i, 3 * i + 1, 3 * i + 2};
  if (mode == TriangleFan) return {0, i + 1, i + 2};
  if (i % 2 == 0) return {i, i + 1, i + 2};
  return {i + 1, i, i + 2};  // odd strip triangles keep the strip's orientation
}

std::array<int, 4> quadVertices(unsigned mode, int i) {
  if (mode == Quads) return {4 * i, 4 * i + 1, 4 * i + 2, 4 * i + 3};
  return {2 * i, 2 * i + 1, 2 * i + 3, 2 * i + 2};
}

glm::vec2 pointCentre(glm::vec2 win, float size) {
  const float w = std::max(1.0f, std::round(size));
  // Rasterizers snap window coordinates to a sub-pixel grid (1/256 px in llvmpipe) first;
  // doing so here keeps 99.99999 (float round-off of 100) from becoming 99.
  win = glm::round(win * 256.0f) / 256.0f;
  return int(w) % 2 == 1 ? glm::floor(win) + 0.5f : glm::floor(win + 0.5f);
}

glm::vec2 wideLineOffset(glm::vec2 a, glm::vec2 b, float width) {
  const glm::vec2 d = b - a;
  const float hw = std::round(width) * 0.5f;
  return std::fabs(d.x) >= std::fabs(d.y) ? glm::vec2(0, hw) : glm::vec2(hw, 0);
}

float stippleLength(glm::vec2 a, glm::vec2 b) {
  const glm::vec2 d = b - a;
  return std::max(std::fabs(d.x), std::fabs(d.y));
}

float signedArea(const glm::vec2* p, size_t n) {
  float area = 0;
  for (size_t i = 0; i < n; ++i) {
    const glm::vec2& q = p[(i + 1) % n];
    area += p[i].x * q.y - q.x * p[i].y;
  }
  return area;
}

bool culled(bool front, bool cullEnabled, unsigned cullFace) {
  constexpr unsigned kFront = 0x0404, kBack = 0x0405, kFrontAndBack = 0x0408;
  if (!cullEnabled) return false;
  if (cullFace == kFrontAndBack) return true;
  return front ? cullFace == kFront : cullFace == kBack;
}

}  // namespace lab
