#include "labs/fog/fog.hpp"

#include "common/ff/print.hpp"

#include "common/math/viewing.hpp"

#include <cmath>

namespace fogscenes {

namespace gl = lab::ff::gl;

const std::vector<glm::dvec2>& cubes() {
  static const std::vector<glm::dvec2> c = {{1.6, -1}, {3.2, -4}, {4.8, -7}, {6.4, -10}, {8, -13}};
  return c;
}
double eyeDistance(const glm::dvec3& p) {
  const glm::dmat4 v = lab::view::viewingMatrix(lab::view::lookAtFrame(kEye, kTarget, {0, 1, 0}), kEye);
  return -(v * glm::dvec4(p, 1)).z;
}
glm::dvec3 faceCentre(const glm::dvec2& c) { return {c.x + 0.5, 0.5, c.y + 1}; }
glm::vec4 faceColour() { return {0.35f, 0.45f, 0.9f, 1}; }  // kit::cube's +z face
glm::vec4 fogged(const ff::Fog& fog, double d, const glm::vec4& c) {
  return lab::fog::apply(lab::fog::factor(fog.mode, d, fog.density, fog.start, fog.end), c, fog.color);
}
std::vector<std::pair<std::string, int>> modeChoices() {
  return {{"GL_LINEAR", int(gl::Linear)}, {"GL_EXP", int(gl::Exp)}, {"GL_EXP2", int(gl::Exp2)}};
}
std::string modeName(unsigned mode) { return mode == gl::Linear ? "GL_LINEAR" : mode == gl::Exp2 ? "GL_EXP2" : "GL_EXP"; }

void camera(ff::View& v, double aspect) {
  v.projection = {ff::perspective(40, std::round(aspect * 10000) / 10000, 0.5, 60)};
  v.view = {ff::lookAt(kEye, kTarget, {0, 1, 0})};
}

void row(Builder& b, const ff::Fog& fog) {
  b.state.depthTest = true;
  b.state.fog = true;
  b.state.fogParams = fog;
  for (const glm::dvec2& c : cubes()) {
    b.transform = {ff::translate(c.x, 0, c.y)};
    cube(b, false);
  }
  b.transform.clear();
  b.state.fog = false;
}

// The curve as an exported program draws it: lab::fog::factor's arithmetic, in double as there.
static const char* const kFogCurve =
    "/* f(z) of formula 6.2 for z = 0 .. zmax in 100 steps (6.3): GL_LINEAR (end - z) / (end - start),\n"
    " * GL_EXP e^(-density z), GL_EXP2 e^(-(density z)^2), each clamped to 0 .. 1. */\n"
    "void fog_curve (GLenum mode, float density, float start, float end, float zmax)\n"
    "{\n"
    "    glBegin (GL_LINE_STRIP);\n"
    "    for (int k = 0; k <= 100; k++) {\n"
    "        double z = (double) zmax * k / 100.0, f;\n"
    "        if (mode == GL_LINEAR) f = end == start ? 1 : (end - z) / ((double) end - start);\n"
    "        else if (mode == GL_EXP2) f = exp (-(density * z) * (density * z));\n"
    "        else f = exp (-density * z);\n"
    "        f = f < 0 ? 0 : f > 1 ? 1 : f;\n"
    "        glVertex2f ((GLfloat) z, (GLfloat) f);\n"
    "    }\n"
    "    glEnd ( );\n"
    "}\n";

void plot(Builder& b, const ff::Fog& fog, double zMax) {
  b.state = ff::State();
  b.view().projection = {ff::ortho2D(-0.05 * zMax, 1.05 * zMax, -0.1, 1.1)};
  b.color(0.6f, 0.6f, 0.6f);
  b.comment(lab::fill(lab::tr("the plot's frame: z from 0 to {} across, f from 0 to 1 up"), {ff::cNumber(float(zMax))}));
  b.begin(gl::LineLoop);
  b.vertex2f(0, 0); b.vertex2f(float(zMax), 0); b.vertex2f(float(zMax), 1); b.vertex2f(0, 1);
  b.end();
  b.state.lineWidth = 2;
  b.color(0.1f, 0.1f, 0.1f);
  b.comment(lab::fill(lab::tr("the fog factor f(z) of {} (formula 6.2), 100 chords"), {ff::enumName("fogmode", fog.mode)}));
  b.begin(gl::LineStrip);
  for (int k = 0; k <= 100; ++k) {
    const double z = zMax * k / 100.0;
    b.vertex2f(float(z), float(lab::fog::factor(fog.mode, z, fog.density, fog.start, fog.end)));
  }
  b.end(std::make_shared<const ff::Procedure>(ff::Procedure{
      "fog_curve", kFogCurve,
      "fog_curve (" + ff::enumName("fogmode", fog.mode) + ", " + ff::cNumber(fog.density) + ", " + ff::cNumber(fog.start) + ", " +
          ff::cNumber(fog.end) + ", " + ff::cNumber(float(zMax)) + ")",
      {}}));
  b.state.lineWidth = 1;
  b.state.pointSize = 6;
  b.color(0.35f, 0.45f, 0.9f);
  b.comment(lab::tr("each cube's f at its distance from the eye: how much of its own colour it keeps"));
  b.begin(gl::Points);
  for (const glm::dvec2& c : cubes()) {
    const double d = eyeDistance(faceCentre(c));
    if (d <= zMax) b.vertex2f(float(d), float(lab::fog::factor(fog.mode, d, fog.density, fog.start, fog.end)));
  }
  b.end();
  b.state = ff::State();
}

}  // namespace fogscenes
