// GLU's quadrics generated on the CPU for the core profile, with GLU's exact semantics: the
// same primitives, vertices, normals and texture coordinates in the same order as gluSphere,
// gluCylinder, gluDisk and gluPartialDisk emit them (libGLU's quad.c, SGI), for every draw style
// (GLU_POINT, GLU_LINE, GLU_SILHOUETTE, GLU_FILL), normal mode (GLU_NONE, GLU_FLAT, GLU_SMOOTH),
// orientation (GLU_OUTSIDE, GLU_INSIDE) and texture flag. GL-free; ctest/glu proves it against
// GLU itself. Course section 8.1.2 (the quadrics chapter) and chapter 5 (lit spheres) use it.
#pragma once
#include <vector>

#include <glm/glm.hpp>

namespace lab {

namespace glu {
constexpr int Smooth = 100000, Flat = 100001, None = 100002;                 // gluQuadricNormals
constexpr int Point = 100010, Line = 100011, Fill = 100012, Silhouette = 100013;  // gluQuadricDrawStyle
constexpr int Outside = 100020, Inside = 100021;                              // gluQuadricOrientation
}  // namespace glu

struct QuadricStyle {
  int drawStyle = glu::Fill;
  int normals = glu::Smooth;
  int orientation = glu::Outside;
  bool texture = false;  // gluQuadricTexture
};

// What one glVertex call carried: the current normal and texture coordinate at that moment.
struct QuadricVertex {
  glm::vec3 position;
  glm::vec3 normal{0, 0, 1};  // GL's initial current normal
  glm::vec2 texcoord{0, 0};   // GL's initial current texture coordinate (s, t)
};

// One glBegin(mode) ... glEnd() block (mode: GL_POINTS, GL_LINE_STRIP, GL_TRIANGLE_FAN, GL_QUAD_STRIP).
struct QuadricPrimitive {
  unsigned mode;
  std::vector<QuadricVertex> vertices;
};

using QuadricMesh = std::vector<QuadricPrimitive>;

// Invalid arguments give an empty mesh, as GLU reports GLU_INVALID_VALUE and draws nothing.
QuadricMesh sphere(const QuadricStyle& s, double radius, int slices, int stacks);
QuadricMesh cylinder(const QuadricStyle& s, double baseRadius, double topRadius, double height, int slices, int stacks);
QuadricMesh disk(const QuadricStyle& s, double innerRadius, double outerRadius, int slices, int loops);
QuadricMesh partialDisk(const QuadricStyle& s, double innerRadius, double outerRadius, int slices, int loops,
                        double startAngle, double sweepAngle);

// Triangles (for filled primitives), each vertex keeping its normal and texture coordinate:
// GL_QUAD_STRIP quad i is (2i, 2i+1, 2i+3, 2i+2) split into two triangles; a fan around vertex 0.
std::vector<QuadricVertex> triangles(const QuadricMesh& mesh);
// The same triangles as indices into the mesh's vertices taken in order (each vertex once).
std::vector<unsigned> triangleIndices(const QuadricMesh& mesh);

}  // namespace lab
