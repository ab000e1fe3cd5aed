#include "common/math/assembly.hpp"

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

}  // namespace lab
