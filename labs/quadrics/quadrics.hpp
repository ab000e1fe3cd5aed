// What the quadrics scenes share (course 8.1): the notes' five conic examples of 8.1.1 and the
// quadrics table, a conic drawn in a 2D view (its grid, axes, centres and real curve), a quadric
// surface drawn lit in a 3D view, and the invariants as text. The mathematics is
// common/math/conic (GL-free); the scenes only write the course's calls with lab::ff::Builder.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "common/ff/print.hpp"
#include "common/kit/kit.hpp"
#include "common/math/conic.hpp"

namespace quadrics {

using namespace lab::kit;
namespace ff = lab::ff;
namespace cn = lab::conic;
using lab::proj::Rational;

// Example (i) .. (v) of 8.1.1, exactly as printed, with the numbers the notes print for them.
struct ConicExample {
  std::string id;    // "8.1.1-ii"
  cn::Equation equation;
  std::string notes; // what the notes print: "delta = 12, Delta = -140, r = 2, R = 3"
  Rational notesDelta, notesBigDelta;
  int notesR = 0, notesBigR = 0;
};
const std::vector<ConicExample>& conicExamples();

// One row of the notes' quadrics table: the canonical equation drawn, and what the notes print.
struct TableQuadric {
  std::string name;
  cn::Equation equation;
  std::string note;  // where the notes' row differs from its name
};
const std::vector<TableQuadric>& quadricTable();

// Colours: the curve, the centres, the canonical axes. Nothing else in a conic view has them.
constexpr lab::Color kCurve{0.1f, 0.25f, 0.85f, 1}, kCentre{1, 0, 1, 1}, kCanonical{1, 0.5f, 0, 1};

// The conic in the current view: gluOrtho2D over the square [c - half, c + half]^2, the unit grid,
// the axes x1 and x2, the canonical frame (orange), the centres (magenta) and the real curve
// (blue, 2 pixels wide), sampled to `tolerance` world units.
void drawConic(Builder& b, const cn::Equation& e, glm::dvec2 centre, double half, double tolerance);
// Points of the conic found by solving (8.1) for x2 at `count` values of x1 across the square
// (the quadratic formula, not the parametrisation the drawing uses): the probes.
std::vector<glm::dvec2> solvedPoints(const cn::Equation& e, glm::dvec2 centre, double half, int count);
// Where a conic's view is centred: its centre, its vertex, or a point of its line of centres.
glm::dvec2 viewCentre(const cn::Equation& e);

// A quadric, lit two-sided (outside warm, inside cool), cut by the cube [-half, half]^3, in a
// view whose camera orbits the origin; x3 points up on the screen (glRotatef (-90, 1, 0, 0)).
// An exported program draws the surface by calling the C function this returns (surface_export.cpp);
// nullptr where the patches are too fine for its grid.
void drawQuadric(Builder& b, const cn::Equation& e, double half, int resolution);
std::shared_ptr<const ff::Procedure> surfaceProcedure(const cn::Equation& e, const cn::Surface& s, double half,
                                                      const std::string& type);
void quadricCamera(ff::View& v, double yaw, double pitch, double distance, double aspect);

// Text for the panel: a matrix of fractions as rows "[ 1  1/2  0 ]".
std::vector<std::string> matrixRows(const lab::proj::Mat& m);
std::string numbers(const cn::Invariants& inv);  // "delta = 4, Delta = -40, r = 2, R = 3"

}  // namespace quadrics
