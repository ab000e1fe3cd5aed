// What the bezier scenes share (course 8.2): control polygons as parameters, a 2D view of the
// plane in design units, and drawing helpers for polygons, hulls, curves and de Casteljau's
// construction. The mathematics is common/math/bezier (GL-free, exact with fractions for the
// exercises); the scenes write the course's calls with lab::ff::Builder.
#pragma once
#include <string>
#include <vector>

#include "common/kit/kit.hpp"
#include "common/math/bezier.hpp"

namespace bezier {

using namespace lab::kit;
namespace ff = lab::ff;
namespace bz = lab::bezier;
using P2 = glm::dvec2;

// Colours: the curve, its point b(t), the control polygon, de Casteljau's levels r = 1, 2, ...
constexpr lab::Color kCurve{0.1f, 0.25f, 0.85f, 1}, kPoint{1, 0, 1, 1}, kPolygon{0.35f, 0.35f, 0.35f, 1};
lab::Color levelColour(int r);

bz::Polygon<double> polygon(const std::vector<P2>& pts);
P2 at(const std::vector<P2>& pts, double t);  // b(t) by the Bernstein form (8.2)

// The view: gluOrtho2D over [x0, x1] x [y0, y1] with a unit grid (light grey) and the axes.
void plane(Builder& b, double x0, double x1, double y0, double y1);
void drawHull(Builder& b, const std::vector<P2>& pts);  // filled, pale
void drawPolygon(Builder& b, const std::vector<P2>& pts);  // the polygon and its points
// The curve as a line strip of `segments` chords, de Casteljau at each point (8.2.1).
void drawCurve(Builder& b, const std::vector<P2>& pts, int segments, const lab::Color& c, float width = 2);
// Every de Casteljau point b_i^r(t) and the segments between them, level by level, and b(t).
void drawCasteljau(Builder& b, const std::vector<P2>& pts, double t);
void dot(Builder& b, P2 p, const lab::Color& c, float size);

}  // namespace bezier
