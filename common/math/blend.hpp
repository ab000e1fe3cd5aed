// Course chapter 6 on the CPU, GL-free: blending (formula 6.1 with the 15 factors of the notes'
// table, the five equations, glBlendColor, glBlendFuncSeparate, the 16 logic operations) and fog
// (formula 6.2 with GL_LINEAR, GL_EXP, GL_EXP2), with GL's clamping and the 8-bit framebuffer's
// rounding, so that a test can predict a pixel of an RGBA8 picture. Enums are GL's values.
#pragma once
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

namespace lab::blend {

// A colour as an RGBA8 framebuffer holds it.
using Pixel = glm::u8vec4;
Pixel toPixel(const glm::vec4& c);     // clamp to [0, 1], round to the nearest of 255 levels
glm::vec4 toColor(const Pixel& p);     // p / 255

// The factor (Fr, Fg, Fb, Fa) of the notes' table for source S, destination D, constant C.
glm::vec4 factor(unsigned f, const glm::vec4& S, const glm::vec4& D, const glm::vec4& C);
bool validFactor(unsigned f);

struct Func {
  unsigned srcRGB = 1, dstRGB = 0, srcAlpha = 1, dstAlpha = 0;  // GL_ONE, GL_ZERO
  unsigned equation = 0x8006;                                  // GL_FUNC_ADD
  glm::vec4 constant{0, 0, 0, 0};                              // glBlendColor
};
// Formula 6.1 and its equations, clamped to [0, 1]: the colour before it is stored (MIN and
// MAX ignore the factors).
glm::vec4 blend(const Func& f, const glm::vec4& S, const glm::vec4& D);
// The stored pixel: the source as the fragment carries it, the destination as stored.
Pixel blendPixel(const Func& f, const glm::vec4& S, const Pixel& D);

// glLogicOp on the stored bits (GL_CLEAR 0x1500 ... GL_SET 0x150F), per channel.
uint8_t logicOp(unsigned op, uint8_t s, uint8_t d);
Pixel logicOp(unsigned op, const Pixel& s, const Pixel& d);
std::string logicFormula(unsigned op);  // "s & ~d"

}  // namespace lab::blend

namespace lab::fog {

// Formula 6.2's factor f(z), clamped to [0, 1]; z is the eye-space distance GL uses for
// fixed-function fog (the absolute eye z, Mesa's choice and the specification's allowed one).
double factor(unsigned mode, double z, double density, double start, double end);
// C = f Ci + (1 - f) Cf on RGB; alpha is kept.
glm::vec4 apply(double f, const glm::vec4& Ci, const glm::vec4& Cf);
std::string formula(unsigned mode);  // "f = e^(-density z)"

}  // namespace lab::fog
