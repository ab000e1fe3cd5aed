// Data and labels shared by each modern scene and its legacy twin (GL-free).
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

// Labels are placed in the scene's design units and scaled with --size.
static void put(lab::Frame& f, float designW, float designH, float x, float y, std::string text,
                lab::Color c = {0, 0, 0, 1}) {
  f.label(x * float(f.width) / designW, y * float(f.height) / designH, std::move(text), c);
}

static std::string hex4(int v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%04X", unsigned(v) & 0xFFFF);
  return b;
}

// ---- points ---------------------------------------------------------------------------------
void pointsLabels(const PointsParams& p, lab::Frame& f) {
  put(f, 640, 360, 20, 335, "Example 2.2: glVertex2i(50,100), (70,80), (90,150)" +
                              std::string(p.vectorForm ? " as glVertex2iv" : ""));
  put(f, 640, 360, 20, 40, "glPointSize(1) ... glPointSize(10); the three points use point_size");
  for (int i = 1; i <= 10; ++i) put(f, 640, 360, 200 + 40 * i - 4, 250, std::to_string(i));
}

// ---- lines ----------------------------------------------------------------------------------
const Point2 kLineVertices[8] = {{20, 40}, {70, 230}, {130, 70}, {180, 250}, {240, 110},
                                 {260, 200}, {200, 170}, {40, 150}};
const std::array<float, 3> kLineColors[8] = {{1, 0, 0}, {0, 0.6f, 0}, {0, 0, 1}, {0.9f, 0.5f, 0},
                                             {0.6f, 0, 0.8f}, {0, 0.6f, 0.7f}, {0.5f, 0.5f, 0}, {0.8f, 0, 0.4f}};
void linesLabels(const LinesParams& p, lab::Frame& f) {
  const char* names[3] = {"GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP"};
  for (int panel = 0; panel < 3; ++panel) {
    const float ox = 10.0f + 300.0f * float(panel), oy = 60;
    put(f, 900, 400, ox + 10, 370, names[panel]);
    for (int i = 0; i < p.vertices; ++i)
      put(f, 900, 400, ox + float(kLineVertices[i].x) + 6, oy + float(kLineVertices[i].y) - 4, "P" + std::to_string(i + 1),
          {0.3f, 0.3f, 0.3f, 1});
  }
  const int n = p.vertices;
  char b[200];
  std::snprintf(b, sizeof b, "%d vertices: GL_LINES draws %d segment%s%s, GL_LINE_STRIP %d, GL_LINE_LOOP %d.  %s, width %g",
                n, n / 2, n / 2 == 1 ? "" : "s", n % 2 ? " (the last vertex stays alone)" : "", n - 1, n,
                p.shade == kFlat ? "GL_FLAT" : "GL_SMOOTH", double(p.width));
  put(f, 900, 400, 20, 25, b);
}

// ---- stipple --------------------------------------------------------------------------------
const StippleRow kStippleRows[6] = {{1, 0x00FF, "dashes of 8"},
                                    {2, 0x00FF, "factor 2 doubles each bit"},
                                    {1, 0x0C0F, "the course's dash-dot"},
                                    {3, 0x0C0F, "... times 3"},
                                    {1, 0xAAAA, "every other pixel"},
                                    {0, 0, "the parameters 'factor' and 'pattern'"}};
void stippleLabels(const StippleParams& p, lab::Frame& f) {
  put(f, 800, 420, 20, 400, "glLineStipple(factor, pattern): bit 0 first");
  put(f, 800, 420, 330, 400, "GL_LINE_STRIP (counter runs on)");
  put(f, 800, 420, 570, 400, "GL_LINES (restarts each segment)");
  for (int r = 0; r < 6; ++r) {
    const int factor = r == 5 ? p.factor : kStippleRows[r].factor;
    const int pattern = r == 5 ? p.pattern : kStippleRows[r].pattern;
    const float y = 350.0f - 62.0f * float(r);
    put(f, 800, 420, 20, y + 4, "(" + std::to_string(factor) + ", " + hex4(pattern) + ")");
    put(f, 800, 420, 20, y - 12, kStippleRows[r].note, {0.35f, 0.35f, 0.35f, 1});
  }
}

// ---- shading --------------------------------------------------------------------------------
void shadingLabels(const ShadingParams& p, lab::Frame& f) {
  put(f, 900, 360, 20, 335, p.shade == kFlat
      ? "glShadeModel(GL_FLAT): each primitive takes the colour of its provoking vertex"
      : "glShadeModel(GL_SMOOTH): colours are interpolated across each primitive (affine interpolation)");
  const char* names[4] = {"GL_LINE_STRIP: P(i+1)", "GL_TRIANGLE_STRIP: P(i+2)", "GL_QUADS: P(4i)", "GL_POLYGON: P1"};
  for (int i = 0; i < 4; ++i) put(f, 900, 360, 20.0f + 220.0f * float(i), 30, names[i]);
}

// ---- polygons -------------------------------------------------------------------------------
const PolyPanel kPolyPanels[8] = {
    {kTriangles, "GL_TRIANGLES", 10, 270},   {kTriangleStrip, "GL_TRIANGLE_STRIP", 260, 270},
    {kTriangleFan, "GL_TRIANGLE_FAN", 510, 270}, {kQuads, "GL_QUADS", 760, 270},
    {kQuadStrip, "GL_QUAD_STRIP", 10, 20},    {kPolygon, "GL_POLYGON", 260, 20},
    {-1, "glRect", 510, 20},                   {-2, "exercise 2.4.16", 760, 20}};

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

void polygonsLabels(const PolygonsParams& p, lab::Frame& f) {
  for (const auto& panel : kPolyPanels) {
    put(f, 1010, 520, float(panel.x) + 8, float(panel.y) + 228, panel.name);
    if (panel.mode < 0) continue;
    auto v = polygonVertices(panel.mode, p.extra, panel.x, panel.y);
    for (size_t i = 0; i < v.size(); ++i)
      put(f, 1010, 520, float(v[i].x) + 4, float(v[i].y) + 4, std::to_string(i + 1), {0.2f, 0.2f, 0.2f, 1});
    const int n = int(v.size());
    // The same assembly rules the renderer draws with (common/assembly).
    const lab::AssemblyCount c = lab::countPrimitives(unsigned(panel.mode), n);
    const bool quads = panel.mode == kQuads || panel.mode == kQuadStrip;
    std::string b = std::to_string(n) + " vertices: " + std::to_string(c.polygons) +
                    (quads ? " quads" : panel.mode == kPolygon ? " polygon" : " triangles");
    if (c.unused) b += ", " + std::to_string(c.unused) + " unused";
    put(f, 1010, 520, float(panel.x) + 8, float(panel.y) + 212, b, {0.3f, 0.3f, 0.3f, 1});
  }
  // Exercise 2.4.16: 40 vertices between glBegin(GL_TRIANGLES) and glEnd().
  const auto& ex = kPolyPanels[7];
  const lab::AssemblyCount forty = lab::countPrimitives(kTriangles, 40);
  put(f, 1010, 520, float(ex.x) + 8, float(ex.y) + 180, "40 vertices in GL_TRIANGLES:");
  put(f, 1010, 520, float(ex.x) + 8, float(ex.y) + 160,
      "40 = 3 x " + std::to_string(forty.triangles) + " + " + std::to_string(forty.unused));
  put(f, 1010, 520, float(ex.x) + 8, float(ex.y) + 140,
      "-> " + std::to_string(forty.triangles) + " triangles, " + std::to_string(forty.unused) + " vertex unused");
  put(f, 1010, 520, float(ex.x) + 8, float(ex.y) + 110, "polygon mode: " +
      std::string(p.mode == kModeFill ? "GL_FILL" : p.mode == kModeLine ? "GL_LINE" : "GL_POINT"));
  put(f, 1010, 520, float(ex.x) + 8, float(ex.y) + 90, "glShadeModel(GL_FLAT): one colour");
  put(f, 1010, 520, float(ex.x) + 8, float(ex.y) + 74, "per primitive");
}

// ---- faces ----------------------------------------------------------------------------------
void facesLabels(const FacesParams& p, lab::Frame& f) {
  auto modeName = [](int m) { return m == kModeFill ? "GL_FILL" : m == kModeLine ? "GL_LINE" : "GL_POINT"; };
  put(f, 800, 400, 40, 375, "vertices listed counter-clockwise");
  put(f, 800, 400, 440, 375, "vertices listed clockwise");
  std::string s = std::string("glFrontFace(") + (p.frontFace == kCCW ? "GL_CCW" : "GL_CW") + ")  glPolygonMode(GL_FRONT, " +
                  modeName(p.frontMode) + ")  glPolygonMode(GL_BACK, " + modeName(p.backMode) + ")";
  put(f, 800, 400, 20, 40, s);
  put(f, 800, 400, 20, 20, p.cull ? std::string("glEnable(GL_CULL_FACE); glCullFace(") +
                                       (p.cullFace == kFront ? "GL_FRONT" : p.cullFace == kBack ? "GL_BACK" : "GL_FRONT_AND_BACK") + ")"
                                  : std::string("GL_CULL_FACE disabled"));
}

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
void polygonStippleLabels(const PolygonStippleParams& p, lab::Frame& f) {
  const char* names[4] = {"checker", "diagonal", "halftone", "letter F"};
  put(f, 640, 400, 20, 375, std::string("glPolygonStipple(") + names[p.pattern % 4] + "): a 32x32 mask fixed to the window, " +
                               (p.enabled ? "enabled" : "disabled"));
  put(f, 640, 400, 20, 20, "first byte = bottom row, most significant bit = leftmost pixel");
}

// ---- geometry -------------------------------------------------------------------------------
const SegmentCase kSegmentCases[4] = {
    {"a crossing", {1, 1}, {9, 7}, {1, 8}, {8, 1}},
    {"exercise 2.4.1", {3, 1}, {5, 3}, {10, 8}, {1, -1}},
    {"parallel segments", {1, 2}, {8, 6}, {2, 0}, {9, 4}},
    {"a common endpoint", {1, 1}, {5, 5}, {5, 5}, {9, 1}},
};
const double kTurnPolygon[6][2] = {{1, 0}, {4, 0}, {7, 2}, {5, 4}, {8, 6}, {0, 7}};

void geometryLabels(const GeometryParams&, lab::Frame& f) {
  using namespace lab::geo;
  for (int i = 0; i < 4; ++i) {
    const auto& c = kSegmentCases[i];
    const float ox = 10.0f + 200.0f * float(i);
    Intersection r = intersect2d({c.a[0], c.a[1]}, {c.b[0], c.b[1]}, {c.c[0], c.c[1]}, {c.d[0], c.d[1]});
    put(f, 1010, 500, ox + 6, 470, c.title);
    put(f, 1010, 500, ox + 6, 454, relationName(r.relation), {0.2f, 0.2f, 0.6f, 1});
    char b[80];
    std::snprintf(b, sizeof b, "f_CD(A) f_CD(B) = %s", fmt(r.fA * r.fB).c_str());
    put(f, 1010, 500, ox + 6, 250, b, {0.3f, 0.3f, 0.3f, 1});
    std::snprintf(b, sizeof b, "f_AB(C) f_AB(D) = %s", fmt(r.fC * r.fD).c_str());
    put(f, 1010, 500, ox + 6, 234, b, {0.3f, 0.3f, 0.3f, 1});
    if (r.relation == Relation::CollinearOverlap)
      put(f, 1010, 500, ox + 6, 218, "common: " + fmt(V2(r.overlapFrom)) + "-" + fmt(V2(r.overlapTo)), {0.3f, 0.3f, 0.3f, 1});
    else if (r.intersects)
      put(f, 1010, 500, ox + 6, 218, "point " + fmt(V2(r.point)), {0.3f, 0.3f, 0.3f, 1});
    const char* names[4] = {"A", "B", "C", "D"};
    const double* pts[4] = {c.a, c.b, c.c, c.d};
    for (int k = 0; k < 4; ++k)
      put(f, 1010, 500, ox + 20 + float(pts[k][0]) * 18 + 4, 290 + float(pts[k][1]) * 18 + 4, names[k]);
  }
  // Exercise 2.4.5: the turns of P1..P6.
  std::vector<V2> poly;
  for (const auto& p : kTurnPolygon) poly.push_back({p[0], p[1]});
  auto t = turns(poly);
  put(f, 1010, 500, 820, 470, "exercise 2.4.5");
  put(f, 1010, 500, 820, 454, convex(poly) ? "convex" : "not convex", {0.2f, 0.2f, 0.6f, 1});
  for (size_t i = 0; i < poly.size(); ++i)
    put(f, 1010, 500, 840 + float(poly[i].x) * 18 + 6, 270 + float(poly[i].y) * 20 + 5, "P" + std::to_string(i + 1));
  put(f, 1010, 500, 820, 250, "green: a left turn", {0, 0.5f, 0, 1});
  put(f, 1010, 500, 820, 234, "red: a right turn", {0.8f, 0, 0, 1});
  put(f, 1010, 500, 20, 170, "2.1.1: [AB] and [CD] meet <=> A, B lie on both sides of CD and C, D on both sides of AB:");
  put(f, 1010, 500, 20, 152, "f(M) f(N) < 0 for f(x, y) = alpha x + beta y + gamma, the line's equation.  Products 0: a point on the line.");
  put(f, 1010, 500, 20, 120, "Exercise 2.4.1: A, B, C, D all satisfy y = x - 2: the sign test gives 0 four times, and [AB] lies inside [CD].");
  put(f, 1010, 500, 20, 88, "2.1.2: a turn at P_i is the sign of (P_i - P_i-1) x (P_i+1 - P_i); a convex polygon turns one way only.");
}

// ---- orientation ----------------------------------------------------------------------------
void orientationLabels(const OrientationParams& p, lab::Frame& f) {
  using namespace lab::geo;
  // Example 2.1: A1..A4 at z = 1.
  Plane sq = planeThrough({1, 1, 1}, {-1, 1, 1}, {-1, -1, 1});
  if (p.reversed) sq = planeThrough({1, -1, 1}, {-1, -1, 1}, {-1, 1, 1});
  put(f, 800, 400, 30, 375, p.reversed ? "Example 2.1 reversed: A4 A3 A2 A1" : "Example 2.1: A1 A2 A3 A4 (z = 1)");
  put(f, 800, 400, 30, 359, "plane " + equation(sq) + ",  N = " + fmt(sq.normal()));
  put(f, 800, 400, 30, 343, "(0,0,2): " + std::string(sideName(side(sq, {0, 0, 2}))) + ",  (0,0,0): " + sideName(side(sq, {0, 0, 0})));
  // Exercise 2.4.8: A, B, C in z = 0 and the point (-1, 2, 6).
  V3 A{2, 3, 0}, B{5, 4, 0}, C{0, 8, 0};
  Plane tri = p.reversed ? planeThrough(A, C, B) : planeThrough(A, B, C);
  put(f, 800, 400, 430, 375, p.reversed ? "exercise 2.4.8: A C B" : "exercise 2.4.8: A B C");
  put(f, 800, 400, 430, 359, "plane " + equation(tri) + ",  N = " + fmt(tri.normal()));
  put(f, 800, 400, 430, 343, "pi(-1,2,6) = " + fmt(tri({-1, 2, 6})) + ": " + sideName(side(tri, {-1, 2, 6})));
  put(f, 800, 400, 30, 40, "Seen from +z (the viewer of gluOrtho2D): front faces are filled, back faces drawn as lines.");
  put(f, 800, 400, 30, 22, "A counter-clockwise listing puts N = (A, B, C) towards the viewer: the front (right-hand rule, 2.1.3).");
  const char* sqNames[4] = {"A1", "A2", "A3", "A4"};
  const float sqx[4] = {1, -1, -1, 1}, sqy[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i) put(f, 800, 400, 200 + sqx[i] * 110 + (sqx[i] > 0 ? 6 : -22), 200 + sqy[i] * 110 + (sqy[i] > 0 ? 4 : -14), sqNames[i]);
  put(f, 800, 400, 418, 136, "(-1, 2, 6)");
  const char* triNames[3] = {"A", "B", "C"};
  V3 tp[3] = {A, B, C};
  for (int i = 0; i < 3; ++i) put(f, 800, 400, 460 + float(tp[i].x) * 50 + 6, 80 + float(tp[i].y) * 30 + 2, triNames[i]);
}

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

void rasterLabels(const RasterParams& p, lab::Frame& f) {
  const char* names[3] = {"variant 1: the direct equation y = m x + n", "variant 2: DDA (y += m, then round)",
                          "variant 3: Bresenham (integer decision parameter)"};
  char b[160];
  if (p.circle) std::snprintf(b, sizeof b, "exercise 2.4.13: midpoint circle, r = %d, p0 = 1 - r, eight-way symmetry", p.radius);
  else std::snprintf(b, sizeof b, "%s from (%d,%d) to (%d,%d)", names[p.algorithm % 3], p.x0, p.y0, p.x1, p.y1);
  f.label(16, float(f.height) - 24, b);
  auto px = rasterPixels(p);
  std::snprintf(b, sizeof b, "%zu pixels selected (red); the ideal %s in black", px.size(), p.circle ? "circle" : "segment");
  f.label(16, float(f.height) - 42, b, {0.3f, 0.3f, 0.3f, 1});
  // Pixel coordinates along the grid's bottom and left edges (every other one when cells are small).
  const GridView g = rasterGrid(p, f.width, f.height);
  const int every = g.cell >= 28 ? 1 : g.cell >= 14 ? 2 : 5;
  for (int i = 1; i + 1 < g.cols; ++i) {
    int x = g.firstX + i;
    if (x % every) continue;
    std::string t = std::to_string(x);
    f.label(float(g.originX + x * g.cell) + float(g.cell) * 0.5f - 3.5f * float(t.size()), float(g.originY + g.firstY * g.cell) - 14, t,
            {0.4f, 0.4f, 0.4f, 1});
  }
  for (int j = 1; j + 1 < g.rows; ++j) {
    int y = g.firstY + j;
    if (y % every) continue;
    std::string t = std::to_string(y);
    f.label(float(g.originX + g.firstX * g.cell) - 8 - 7 * float(t.size()), float(g.originY + y * g.cell) + float(g.cell) * 0.5f - 4, t,
            {0.4f, 0.4f, 0.4f, 1});
  }
  if (!p.circle && p.x0 == 10 && p.y0 == 20 && p.x1 == 20 && p.y1 == 28)
    f.label(16, 10, "the course's figure 2.2: (10, 20) to (20, 28)", {0.3f, 0.3f, 0.3f, 1});
}

}  // namespace primitives
