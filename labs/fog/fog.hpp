// What the fog scenes share (course 6.3): rows of equal cubes receding from the eye, looked at
// straight down -z so that each front face has one eye distance, and the CPU model
// (common/math/blend's lab::fog) that predicts a fogged face: C = f Ci + (1 - f) Cf.
#pragma once
#include <string>
#include <vector>

#include "common/kit/kit.hpp"
#include "common/ff/print.hpp"
#include "common/math/blend.hpp"

namespace fogscenes {

using namespace lab::kit;
namespace ff = lab::ff;

// The row of cubes: (x, z) of each, receding to the right; the row camera looks along it.
const std::vector<glm::dvec2>& cubes();
const glm::dvec3 kEye{3, 2.5, 7}, kTarget{5, 0.5, -7};
// The eye distance of a world point (-z in eye coordinates), by the course's R T (4.1).
double eyeDistance(const glm::dvec3& p);
// A front face's centre: the probed point.
glm::dvec3 faceCentre(const glm::dvec2& cube);
// The front face's colour (the kit cube's +z face) and the fogged colour at eye distance d.
glm::vec4 faceColour();
glm::vec4 fogged(const ff::Fog& fog, double d, const glm::vec4& c);
std::vector<std::pair<std::string, int>> modeChoices();
std::string modeName(unsigned mode);

// The row camera (gluPerspective 40, gluLookAt from kEye to kTarget), and the row, fogged.
void camera(ff::View& v, double aspect);
void row(Builder& b, const ff::Fog& fog);
// A plot of f(z) for z in [0, zMax] in the current view (gluOrtho2D over [0, zMax] x [0, 1]),
// the cubes' distances marked.
void plot(Builder& b, const ff::Fog& fog, double zMax);

}  // namespace fogscenes
