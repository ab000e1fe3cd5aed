// The primitives chapter's shared data: the choices of its GL enums, the scenes' fixed vertices,
// the polygon stipple masks and the raster grid, which the scenes, exercises and tests read (GL-free).
#include <cstdio>

#include "common/math/assembly.hpp"
#include "common/math/geometry.hpp"
#include "labs/primitives/primitives.hpp"

namespace primitives {

std::vector<std::pair<std::string, int>> lineModeChoices() {
  return {{"GL_LINES", kLines}, {"GL_LINE_STRIP", kLineStrip}, {"GL_LINE_LOOP", kLineLoop}};
}
std::vector<std::pair<std::string, int>> polygonModeChoices() {
  return {{"GL_POINT", kModePoint}, {"GL_LINE", kModeLine}, {"GL_FILL", kModeFill}};
}
std::vector<std::pair<std::string, int>> shadeChoices() { return {{"GL_SMOOTH", kSmooth}, {"GL_FLAT", kFlat}}; }
std::vector<std::pair<std::string, int>> faceChoices() {
  return {{"GL_FRONT", kFront}, {"GL_BACK", kBack}, {"GL_FRONT_AND_BACK", kFrontAndBack}};
}

// ---- lines ----------------------------------------------------------------------------------
const Point2 kLineVertices[8] = {{20, 40}, {70, 230}, {130, 70}, {180, 250}, {240, 110},
                                 {260, 200}, {200, 170}, {40, 150}};
const std::array<float, 3> kLineColors[8] = {{1, 0, 0}, {0, 0.6f, 0}, {0, 0, 1}, {0.9f, 0.5f, 0},
                                             {0.6f, 0, 0.8f}, {0, 0.6f, 0.7f}, {0.5f, 0.5f, 0}, {0.8f, 0, 0.4f}};

// ---- stipple --------------------------------------------------------------------------------
const StippleRow kStippleRows[6] = {{1, 0x00FF, LAB_TEXT("dashes of 8")},
                                    {2, 0x00FF, LAB_TEXT("factor 2 doubles each bit")},
                                    {1, 0x0C0F, LAB_TEXT("the course's dash-dot")},
                                    {3, 0x0C0F, LAB_TEXT("... times 3")},
                                    {1, 0xAAAA, LAB_TEXT("every other pixel")},
                                    {0, 0, LAB_TEXT("the parameters 'factor' and 'pattern'")}};

// ---- shading --------------------------------------------------------------------------------

// ---- polygons -------------------------------------------------------------------------------
const PolyPanel kPolyPanels[8] = {
    {kTriangles, "GL_TRIANGLES", 10, 270},   {kTriangleStrip, "GL_TRIANGLE_STRIP", 260, 270},
    {kTriangleFan, "GL_TRIANGLE_FAN", 510, 270}, {kQuads, "GL_QUADS", 760, 270},
    {kQuadStrip, "GL_QUAD_STRIP", 10, 20},    {kPolygon, "GL_POLYGON", 260, 20},
    {-1, "glRect", 510, 20},                   {-2, LAB_TEXT("exercise 2.4.16"), 760, 20}};

std::vector<Point2> polygonVertices(int mode, int extra, int ox, int oy) {
  std::vector<Point2> v;
  switch (mode) {
    case kTriangles:
      v = {{20, 40}, {100, 40}, {60, 120}, {120, 120}, {200, 120}, {160, 40}};
      break;
    case kTriangleStrip:
      for (int i = 0; i < 6; ++i) v.push_back({20 + 40 * i, i % 2 ? 140 : 50});
      break;
    case kTriangleFan:
      v = {{110, 30}, {210, 60}, {200, 130}, {140, 175}, {70, 170}, {20, 110}};
      break;
    case kQuads:
      v = {{20, 40}, {100, 40}, {100, 110}, {20, 110}, {130, 60}, {210, 40}, {210, 130}, {130, 120}};
      break;
    case kQuadStrip:
      for (int i = 0; i < 8; ++i) v.push_back({20 + 60 * (i / 2), i % 2 ? 150 : 50});
      break;
    case kPolygon:
      v = {{80, 30}, {160, 30}, {210, 100}, {160, 170}, {80, 170}, {30, 100}};
      break;
    default: break;
  }
  // The leftovers of exercise 2.4.16: vertices that complete no primitive, parked on the right.
  for (int i = 0; i < extra && (mode == kTriangles || mode == kQuads || mode == kQuadStrip || mode == kTriangleStrip ||
                                mode == kTriangleFan);
       ++i)
    v.push_back({215 + 0 * i, 195 - 20 * i});
  for (auto& p : v) { p.x += ox; p.y += oy; }
  return v;
}

// ---- faces ----------------------------------------------------------------------------------

// ---- polygon stipple ------------------------------------------------------------------------
std::array<uint8_t, 128> stipplePattern(int which) {
  std::array<uint8_t, 128> p{};
  for (int row = 0; row < 32; ++row)
    for (int col = 0; col < 32; ++col) {
      bool on = false;
      switch (which) {
        case 0: on = ((row / 4) + (col / 4)) % 2 == 0; break;  // checker of 4x4 squares
        case 1: on = (row + col) % 8 < 3; break;                  // diagonal stripes
        case 2: on = (row % 2 == 0) && (col % 2 == 0); break;     // 25% halftone
        default: {
          // A block letter "F": stem and two arms, so the bottom-row-first order shows.
          on = (col >= 6 && col < 11 && row >= 3 && row < 29) || (row >= 24 && row < 29 && col >= 6 && col < 26) ||
               (row >= 14 && row < 18 && col >= 6 && col < 20);
        }
      }
      if (on) p[size_t(row * 4 + col / 8)] |= uint8_t(0x80 >> (col % 8));
    }
  return p;
}

// ---- geometry -------------------------------------------------------------------------------
const SegmentCase kSegmentCases[4] = {
    {LAB_TEXT("a crossing"), {1, 1}, {9, 7}, {1, 8}, {8, 1}},
    {LAB_TEXT("exercise 2.4.1"), {3, 1}, {5, 3}, {10, 8}, {1, -1}},
    {LAB_TEXT("parallel segments"), {1, 2}, {8, 6}, {2, 0}, {9, 4}},
    {LAB_TEXT("a common endpoint"), {1, 1}, {5, 5}, {5, 5}, {9, 1}},
};
const double kTurnPolygon[6][2] = {{1, 0}, {4, 0}, {7, 2}, {5, 4}, {8, 6}, {0, 7}};

// ---- orientation ----------------------------------------------------------------------------

// ---- raster ---------------------------------------------------------------------------------
std::vector<lab::raster::Pixel> rasterPixels(const RasterParams& p) {
  using namespace lab::raster;
  if (p.circle) return circleMidpoint(0, 0, p.radius);
  return line(Algorithm(p.algorithm), p.x0, p.y0, p.x1, p.y1);
}

GridView rasterGrid(const RasterParams& p, int width, int height) {
  int minX, maxX, minY, maxY;
  if (p.circle) { minX = minY = -p.radius; maxX = maxY = p.radius; }
  else { minX = std::min(p.x0, p.x1); maxX = std::max(p.x0, p.x1); minY = std::min(p.y0, p.y1); maxY = std::max(p.y0, p.y1); }
  GridView g;
  g.cols = maxX - minX + 3;
  g.rows = maxY - minY + 3;
  const int top = 60, bottom = 50;  // room for the labels
  g.cell = std::max(2, std::min((width - 40) / g.cols, (height - top - bottom) / g.rows));
  g.originX = (width - g.cell * g.cols) / 2 - (minX - 1) * g.cell;
  g.originY = bottom + ((height - top - bottom) - g.cell * g.rows) / 2 - (minY - 1) * g.cell;
  g.firstX = minX - 1;
  g.firstY = minY - 1;
  return g;
}

}  // namespace primitives
