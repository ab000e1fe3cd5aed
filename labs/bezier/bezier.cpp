#include "common/ff/print.hpp"
#include "labs/bezier/bezier.hpp"

#include "common/math/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/math/hash.hpp"

namespace bezier {

namespace gl = lab::ff::gl;

namespace {
// drawCurve's loop in C, for exported programs: the same double arithmetic as bz::casteljau.
const char* const kBezierCurve =
    "/* A Bezier curve (8.2.1) as a strip of `segments` chords, each point b(k / segments) by de\n"
    " * Casteljau's algorithm: b_i^r = (1 - t) b_i^(r-1) + t b_(i+1)^(r-1), in place. */\n"
    "void bezier_curve (int count, const double b[][2], int segments)\n"
    "{\n"
    "    glBegin (GL_LINE_STRIP);\n"
    "    for (int k = 0; k <= segments; k++) {\n"
    "        double t = (double) k / segments, s = 1 - t, p[16][2];\n"
    "        for (int i = 0; i < count; i++) p[i][0] = b[i][0], p[i][1] = b[i][1];\n"
    "        for (int r = 1; r < count; r++)\n"
    "            for (int i = 0; i + r < count; i++) {\n"
    "                p[i][0] = s * p[i][0] + t * p[i + 1][0];\n"
    "                p[i][1] = s * p[i][1] + t * p[i + 1][1];\n"
    "            }\n"
    "        glVertex2f ((GLfloat) p[0][0], (GLfloat) p[0][1]);\n"
    "    }\n"
    "    glEnd ( );\n"
    "}\n";

// One curve's control points as a C array (named by their hash: the same points, the same name)
// and the call that draws them with bezier_curve.
std::shared_ptr<const ff::Procedure> curveProcedure(const std::vector<P2>& pts, int segments) {
  static const auto curve = std::make_shared<const ff::Procedure>(ff::Procedure{"bezier_curve", kBezierCurve, "", {}});
  uint64_t h = lab::kFnvOffset;
  for (const P2& p : pts) h = lab::fnv1a(&p, sizeof p, h);
  char name[32];
  std::snprintf(name, sizeof name, "points_%08x", unsigned(h ^ (h >> 32)));
  std::string def = "/* " + lab::fill(lab::tr("a curve's control points b_0 .. b_{} (8.2.1)"), {std::to_string(pts.size() - 1)}) +
                    " */\nstatic const double " + name + "[" + std::to_string(pts.size()) + "][2] = {\n";
  for (const P2& p : pts) def += "    {" + ff::cDouble(p.x) + ", " + ff::cDouble(p.y) + "},\n";
  def += "};\n";
  return std::make_shared<const ff::Procedure>(ff::Procedure{
      name, def, "bezier_curve (" + std::to_string(pts.size()) + ", " + name + ", " + std::to_string(segments) + ")", {}, {curve}});
}
}  // namespace

lab::Color levelColour(int r) {
  static const lab::Color c[] = {{0.35f, 0.35f, 0.35f, 1}, {0.1f, 0.6f, 0.2f, 1}, {0.9f, 0.5f, 0.05f, 1}, {0.6f, 0.2f, 0.75f, 1},
                                 {0.0f, 0.6f, 0.65f, 1},   {0.75f, 0.55f, 0.1f, 1}, {0.5f, 0.3f, 0.2f, 1}};
  return c[size_t(std::min(r, 6))];
}

bz::Polygon<double> polygon(const std::vector<P2>& pts) {
  bz::Polygon<double> b;
  for (const P2& p : pts) b.push_back({p.x, p.y});
  return b;
}

P2 at(const std::vector<P2>& pts, double t) {
  const auto p = bz::curve(polygon(pts), t);
  return {p[0], p[1]};
}

void plane(Builder& b, double x0, double x1, double y0, double y1) {
  b.state = ff::State();
  b.view().projection = {ff::ortho2D(x0, x1, y0, y1)};
  b.color(0.9f, 0.9f, 0.9f);
  b.commentIfNone(lab::tr("the unit grid (light grey)"));
  b.begin(gl::Lines);
  // Grid lines strictly inside the view: one on its very edge is half clipped, and two
  // rasterizers may disagree about which half.
  for (double g = std::floor(x0) + 1; g < x1; ++g) { b.vertex2f(float(g), float(y0)); b.vertex2f(float(g), float(y1)); }
  for (double g = std::floor(y0) + 1; g < y1; ++g) { b.vertex2f(float(x0), float(g)); b.vertex2f(float(x1), float(g)); }
  b.end();
  b.color(0.6f, 0.6f, 0.6f);
  b.comment(lab::tr("the axes x and y (grey)"));
  b.begin(gl::Lines);
  b.vertex2f(float(x0), 0); b.vertex2f(float(x1), 0);
  b.vertex2f(0, float(y0)); b.vertex2f(0, float(y1));
  b.end();
}

void drawHull(Builder& b, const std::vector<P2>& pts) {
  const std::vector<P2> h = lab::geo::convexHull(pts);
  if (h.size() < 3) return;
  b.comment(lab::tr("the convex hull of the control points (8.2.1 (iii))"));
  b.color(0.88f, 0.92f, 1.0f);
  b.begin(gl::Polygon);
  for (const P2& p : h) b.vertex2f(float(p.x), float(p.y));
  b.end();
}

void dot(Builder& b, P2 p, const lab::Color& c, float size) {
  const float saved = b.state.pointSize;
  b.state.pointSize = size;
  b.color(c[0], c[1], c[2]);
  b.commentIfNone(lab::fill(lab::tr("the point ({}, {})"), {ff::cNumber(float(p.x)), ff::cNumber(float(p.y))}));
  b.begin(gl::Points);
  b.vertex2f(float(p.x), float(p.y));
  b.end();
  b.state.pointSize = saved;
}

void drawPolygon(Builder& b, const std::vector<P2>& pts) {
  b.comment(lab::tr("the control polygon (b0, ..., bn)"));
  b.color(kPolygon[0], kPolygon[1], kPolygon[2]);
  b.begin(gl::LineStrip);
  for (const P2& p : pts) b.vertex2f(float(p.x), float(p.y));
  b.end();
  b.state.pointSize = 7;
  b.comment(lab::tr("the control points b0, ..., bn"));
  b.begin(gl::Points);
  for (const P2& p : pts) b.vertex2f(float(p.x), float(p.y));
  b.end();
  b.state.pointSize = 1;
}

void drawCurve(Builder& b, const std::vector<P2>& pts, int segments, const lab::Color& c, float width) {
  const bz::Polygon<double> poly = polygon(pts);
  b.comment(lab::fill(lab::tr("the Bezier curve (8.2.1), {}, each point by de Casteljau's algorithm"),
                      {lab::plural("{} chord", "{} chords", segments)}));
  b.state.lineWidth = width;
  b.color(c[0], c[1], c[2]);
  b.begin(gl::LineStrip);
  for (int k = 0; k <= segments; ++k) {
    const auto p = bz::casteljau(poly, double(k) / segments).back()[0];
    b.vertex2f(float(p[0]), float(p[1]));
  }
  if (pts.size() <= 16) b.end(curveProcedure(pts, segments));  // the C function's own array holds 16
  else b.end();
  b.state.lineWidth = 1;
}

void drawCasteljau(Builder& b, const std::vector<P2>& pts, double t) {
  const auto levels = bz::casteljau(polygon(pts), t);
  for (size_t r = 1; r < levels.size(); ++r) {
    const lab::Color c = levelColour(int(r));
    b.comment(lab::fill(lab::tr("de Casteljau level r = {}: b_i^{}(t)"), {std::to_string(r), std::to_string(r)}));
    b.color(c[0], c[1], c[2]);
    if (levels[r].size() > 1) {
      b.begin(gl::LineStrip);
      for (const auto& p : levels[r]) b.vertex2f(float(p[0]), float(p[1]));
      b.end();
    }
    b.state.pointSize = r + 1 == levels.size() ? 11 : 6;
    if (r + 1 == levels.size()) b.color(kPoint[0], kPoint[1], kPoint[2]);
    b.comment(r + 1 == levels.size() ? lab::tr("the last level: the curve's point b(t)") : lab::tr("its points"));
    b.begin(gl::Points);
    for (const auto& p : levels[r]) b.vertex2f(float(p[0]), float(p[1]));
    b.end();
    b.state.pointSize = 1;
  }
}

}  // namespace bezier
