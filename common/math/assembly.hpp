// Primitive assembly and rasterization facts of legacy OpenGL (GL 2.1, 2.6.1 and table 2.12;
// 3.3-3.5: points, wide and stippled lines, polygon facing and culling), GL-free so that the
// exercises, the modern renderer's CPU assembly (common/ff/modern_assembly.cpp) and the unit
// tests share one definition.
#pragma once
#include <array>
#include <cstddef>

#include <glm/glm.hpp>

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

// The vertices (0-based) of triangle i of a GL_TRIANGLES, GL_TRIANGLE_STRIP or GL_TRIANGLE_FAN
// block, in the order that keeps the block's orientation (an odd strip triangle swaps its first two).
std::array<int, 3> triangleVertices(unsigned mode, int i);
// The corners of quad i of a GL_QUADS or GL_QUAD_STRIP block, in order around the quad (a strip
// quad i is v2i, v2i+1, v2i+3, v2i+2).
std::array<int, 4> quadVertices(unsigned mode, int i);

// GL 3.3: the centre of a non-antialiased point of `size` (rounded, at least 1) at window position
// `win`: (floor(x) + 1/2, floor(y) + 1/2) for an odd width, (floor(x + 1/2), floor(y + 1/2)) for
// an even one. The position is first snapped to 1/256 pixel, as rasterizers do.
glm::vec2 pointCentre(glm::vec2 win, float size);
// GL 3.4.2: a wide line's edges are its centre line moved by this (window pixels) either way:
// half the rounded width vertically for an x-major line, horizontally for a y-major one.
glm::vec2 wideLineOffset(glm::vec2 a, glm::vec2 b, float width);
// GL 3.4.2: how far the stipple counter advances along segment ab: its major-axis length.
float stippleLength(glm::vec2 a, glm::vec2 b);
// GL 3.5.1: twice the signed area of a polygon in window coordinates (> 0: counter-clockwise).
float signedArea(const glm::vec2* corners, size_t n);
// GL 3.5.1: whether glCullFace (`cullFace`: GL_FRONT, GL_BACK or GL_FRONT_AND_BACK) discards a
// polygon that faces the front (`front`) or the back, culling enabled or not.
bool culled(bool front, bool cullEnabled, unsigned cullFace);

}  // namespace lab
