// Primitive assembly facts of legacy OpenGL (GL 2.1, section 2.6.1 and table 2.12), GL-free so
// that the exercises, the legacy twins and the renderer share one definition.
#pragma once

namespace lab {

// Legacy primitive modes (same values as GL's): GL_QUADS etc. are not in the core header.
namespace legacy_mode {
constexpr unsigned Points = 0x0000, Lines = 0x0001, LineLoop = 0x0002, LineStrip = 0x0003, Triangles = 0x0004,
                   TriangleStrip = 0x0005, TriangleFan = 0x0006, Quads = 0x0007, QuadStrip = 0x0008,
                   Polygon = 0x0009;
}

// What a glBegin(mode) ... glEnd() block of n vertices produces: exercise 2.4.16's question,
// answered by the same code the renderer assembles with.
struct AssemblyCount {
  int points = 0, lines = 0, polygons = 0, triangles = 0, unused = 0;  // unused: leftover vertices
};
AssemblyCount countPrimitives(unsigned mode, int vertexCount);

// The legacy provoking vertex (GL 2.1 table 2.12), 0-based, of primitive i: the vertex whose
// colour a flat-shaded primitive takes.
int provokingVertex(unsigned mode, int primitive, int vertexCount);

}  // namespace lab
