// What the scenes of the primitives chapter share: each scene's parameters (plain fields,
// GL enums as the model's values) and its fixed data; each scene's own file has its
// frame and its labels. GL-free.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/kit/kit.hpp"
#include "common/math/raster.hpp"

namespace primitives {

// GL enums as parameter values (ints, as parameters hold them): the model's own names
// (common/ff/model.hpp), not numbers written again.
namespace gl = lab::ff::gl;
enum : int {
  kPoints = int(gl::Points), kLines = int(gl::Lines), kLineLoop = int(gl::LineLoop), kLineStrip = int(gl::LineStrip),
  kTriangles = int(gl::Triangles), kTriangleStrip = int(gl::TriangleStrip), kTriangleFan = int(gl::TriangleFan),
  kQuads = int(gl::Quads), kQuadStrip = int(gl::QuadStrip), kPolygon = int(gl::Polygon),
  kModePoint = int(gl::Point), kModeLine = int(gl::Line), kModeFill = int(gl::Fill),
  kFront = int(gl::Front), kBack = int(gl::Back), kFrontAndBack = int(gl::FrontAndBack), kCW = int(gl::CW), kCCW = int(gl::CCW),
  kFlat = int(gl::Flat), kSmooth = int(gl::Smooth),
};
std::vector<std::pair<std::string, int>> lineModeChoices();
std::vector<std::pair<std::string, int>> polygonModeChoices();
std::vector<std::pair<std::string, int>> shadeChoices();
std::vector<std::pair<std::string, int>> faceChoices();

struct Point2 { int x, y; };

// ---- intro (1.1) ----------------------------------------------------------------------------
struct IntroParams {
  float pointSize = 1;  // the course's program leaves glPointSize at its default, 1
};

// ---- points (2.3.2) -------------------------------------------------------------------------
struct PointsParams {
  float pointSize = 6;
  bool vectorForm = false;  // Example 2.2: glVertex2i(50, 100) vs glVertex2iv(p1): the same points
};

// ---- lines (2.3.3) --------------------------------------------------------------------------
struct LinesParams {
  float width = 1;
  int shade = kSmooth;
  int vertices = 5;  // an odd count shows GL_LINES leaving the last vertex alone
};
// What every listing of 2.3 gets wrong (issue 31): it ends its block with `glEnd;`, which names
// the function without calling it; the scenes that draw those listings say so, along their bottom
// (not stipple, whose last row of lines runs there).
constexpr const char* kGlEndNote = LAB_TEXT("the notes' `glEnd;` calls nothing (the block stays open): write glEnd ( )");
extern const Point2 kLineVertices[8];
extern const std::array<float, 3> kLineColors[8];

// ---- stipple (2.3.3) ------------------------------------------------------------------------
struct StippleParams {
  int pattern = 0x00FF;  // the pattern of the last row (user row)
  int factor = 2;
  float width = 1;
};
struct StippleRow { int factor; uint16_t pattern; const char* note; };
extern const StippleRow kStippleRows[6];

// ---- shading (2.3.3, 2.3.4) -----------------------------------------------------------------
struct ShadingParams {
  int shade = kFlat;
};

// ---- polygons (2.3.4) -----------------------------------------------------------------------
struct PolygonsParams {
  int extra = 0;       // vertices beyond a full primitive: exercise 2.4.16's leftovers
  int mode = kModeFill;
};
struct PolyPanel { int mode; const char* name; int x, y; };
extern const PolyPanel kPolyPanels[8];
std::vector<Point2> polygonVertices(int mode, int extra, int ox, int oy);

// ---- faces (2.3.4) --------------------------------------------------------------------------
struct FacesParams {
  int frontMode = kModeFill, backMode = kModeLine;
  int frontFace = kCCW;
  bool cull = false;
  int cullFace = kBack;
};

// ---- polygon_stipple (2.3.4) ----------------------------------------------------------------
struct PolygonStippleParams {
  int pattern = 0;  // 0 checker, 1 diagonal, 2 halftone, 3 letter
  bool enabled = true;
};
std::array<uint8_t, 128> stipplePattern(int which);

// ---- geometry (2.1.1, 2.1.2) ----------------------------------------------------------------
struct GeometryParams {
  bool showLines = true;  // draw the supporting lines of the segments
};
struct SegmentCase { const char* title; double a[2], b[2], c[2], d[2]; };
extern const SegmentCase kSegmentCases[4];
extern const double kTurnPolygon[6][2];  // exercise 2.4.5

// ---- orientation (2.1.3) --------------------------------------------------------------------
struct OrientationParams {
  bool reversed = false;  // list the vertices the other way round
};

// ---- raster (2.2) ---------------------------------------------------------------------------
struct RasterParams {
  int algorithm = 2;  // 0 direct, 1 DDA, 2 Bresenham
  int x0 = 10, y0 = 20, x1 = 20, y1 = 28;  // the course's figure 2.2
  bool circle = false;                     // exercise 2.4.13: the midpoint circle instead
  int radius = 9;
};
// The magnified grid: pixel (i, j) is drawn as the cell with lower-left corner
// (originX + i cell, originY + j cell); the grid spans columns firstX.. and rows firstY..
struct GridView { int originX, originY, cell, cols, rows, firstX, firstY; };
GridView rasterGrid(const RasterParams&, int width, int height);
std::vector<lab::raster::Pixel> rasterPixels(const RasterParams&);

using lab::ff::Builder;

}  // namespace primitives
