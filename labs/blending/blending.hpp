// What the blending scenes share (course chapter 6.1, 6.2): 2D frames in design units
// (gluOrtho2D over the design size, so a probe's world point is its pixel), filled rectangles,
// the notes' table of the 15 factors, the five equations and the 16 logic operations, and the
// CPU model (common/math/blend) that predicts each probed pixel.
#pragma once
#include <string>
#include <vector>

#include "common/kit/kit.hpp"
#include "common/ff/print.hpp"
#include "common/math/blend.hpp"

namespace blending {

using namespace lab::kit;
namespace ff = lab::ff;

// The notes' table, in its order: GL_ZERO ... GL_SRC_ALPHA_SATURATE.
const std::vector<unsigned>& factors();
const std::vector<unsigned>& equations();  // ADD, SUBTRACT, REVERSE_SUBTRACT, MIN, MAX
std::vector<std::pair<std::string, int>> factorChoices();
std::vector<std::pair<std::string, int>> equationChoices();
std::string name(const char* context, unsigned v);  // without the GL_ prefix

glm::vec4 color(const lab::Color& c);
// gluOrtho2D (0, w, 0, h) on the current view: one unit is one design pixel.
void flat(Builder& b, double w, double h);
// A filled rectangle (a GL_QUADS block, counter-clockwise) in colour c with the current state.
void rect(Builder& b, float x, float y, float w, float h, const glm::vec4& c);

}  // namespace blending
