// The fixed-function primitive pipeline of course chapter 2, rebuilt on OpenGL 3.3 core.
//
// Legacy GL assembled glBegin/glEnd vertices into points, lines and polygons, and then applied
// state the core profile no longer has: GL_QUADS / GL_QUAD_STRIP / GL_POLYGON, glPolygonMode per
// face, flat shading by the *legacy* provoking vertex, wide lines, line stipple and polygon
// stipple. Primitives does the same here: primitive assembly and face classification run on the
// CPU (exactly as the GL 2.1 specification, sections 2.6 and 3.4-3.6, defines them) and what is
// left — points, 1-pixel lines and triangles — is drawn with one shader (shaders/common/prim.*).
#pragma once
#include <array>
#include <initializer_list>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "common/assembly.hpp"
#include "common/gpu.hpp"

namespace lab {

// glPolygonMode values: GL_POINT, GL_LINE, GL_FILL.
constexpr GLenum kPoint = 0x1B00, kLine = 0x1B01, kFill = 0x1B02;

struct Vertex {
  glm::vec3 position;
  glm::vec4 color{1, 1, 1, 1};
};

struct PrimitiveState {
  glm::mat4 mvp{1.0f};             // modelview-projection (e.g. gluOrtho2D's matrix)
  float pointSize = 1;             // glPointSize
  float lineWidth = 1;             // glLineWidth
  bool smooth = true;              // glShadeModel(GL_SMOOTH) / GL_FLAT
  bool lineStipple = false;        // glEnable(GL_LINE_STIPPLE)
  int stippleFactor = 1;           // glLineStipple(factor, pattern)
  uint16_t stipplePattern = 0xFFFF;
  bool polygonStipple = false;     // glEnable(GL_POLYGON_STIPPLE)
  std::array<uint8_t, 128> polygonPattern{};  // glPolygonStipple: 32 rows x 4 bytes, bottom row first
  GLenum frontMode = kFill, backMode = kFill;  // glPolygonMode(GL_FRONT / GL_BACK, ...)
  bool frontFaceCCW = true;        // glFrontFace(GL_CCW)
  bool cull = false;               // glEnable(GL_CULL_FACE)
  GLenum cullFace = 0x0405;        // GL_BACK (GL_FRONT 0x0404, GL_FRONT_AND_BACK 0x0408)
};

class PrimitiveRenderer {
public:
  PrimitiveRenderer();
  PrimitiveRenderer(const PrimitiveRenderer&) = delete;
  PrimitiveRenderer& operator=(const PrimitiveRenderer&) = delete;
  // Window size in pixels (for face orientation, wide lines and stipple counters).
  void viewport(int width, int height) { vw_ = width; vh_ = height; }
  PrimitiveState state;
  // One glBegin(mode) ... glEnd() block.
  void draw(GLenum mode, const std::vector<Vertex>& vertices);
  // glRect(x1, y1, x2, y2): a GL_POLYGON with vertices (x1,y1), (x2,y1), (x2,y2), (x1,y2).
  void rect(float x1, float y1, float x2, float y2, const glm::vec4& color);

public:
  struct GpuVertex { float x, y, z, w, r, g, b, a, dist; };

private:
  glm::vec2 toWindow(const glm::vec3& p) const;
  void emitPoint(const Vertex& v);
  void emitLine(const Vertex& a, const Vertex& b, float dist0, const glm::vec4* flat);
  void emitPolygon(const std::vector<Vertex>& poly, const std::vector<bool>& boundary, const glm::vec4* flat,
                   bool quad = false);
  void flush();
  Program program_;
  Mesh mesh_;
  int vw_ = 1, vh_ = 1;
  // Consecutive primitives of one kind share a draw call, in submission order.
  enum Kind { kPoints, kLines, kTriangles };
  enum Stipple { kNoStipple, kLineStipple, kPolygonStipple };
  struct Batch { Kind kind; Stipple stipple; size_t first, count; };
  std::vector<Batch> batches_;
  std::vector<GpuVertex> data_;
  void push(Kind k, Stipple s, std::initializer_list<GpuVertex> vs);
};

// The 2D projection of gluOrtho2D(left, right, bottom, top).
glm::mat4 ortho2D(float left, float right, float bottom, float top);

}  // namespace lab
