#include "common/math/blend.hpp"

#include <algorithm>
#include <cmath>

namespace lab::blend {

namespace {
// GL's enum values (the model's lab::ff::gl holds the same).
constexpr unsigned Zero = 0, One = 1, SrcColor = 0x0300, OneMinusSrcColor = 0x0301, SrcAlpha = 0x0302,
                   OneMinusSrcAlpha = 0x0303, DstAlpha = 0x0304, OneMinusDstAlpha = 0x0305, DstColor = 0x0306,
                   OneMinusDstColor = 0x0307, SrcAlphaSaturate = 0x0308, ConstantColor = 0x8001,
                   OneMinusConstantColor = 0x8002, ConstantAlpha = 0x8003, OneMinusConstantAlpha = 0x8004;
constexpr unsigned FuncAdd = 0x8006, Min = 0x8007, Max = 0x8008, FuncSubtract = 0x800A, FuncReverseSubtract = 0x800B;
}  // namespace

Pixel toPixel(const glm::vec4& c) {
  Pixel p;
  for (int k = 0; k < 4; ++k) p[k] = uint8_t(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
  return p;
}
glm::vec4 toColor(const Pixel& p) { return glm::vec4(p) / 255.0f; }

bool validFactor(unsigned f) {
  return f == Zero || f == One || (f >= SrcColor && f <= SrcAlphaSaturate) || (f >= ConstantColor && f <= OneMinusConstantAlpha);
}

glm::vec4 factor(unsigned f, const glm::vec4& S, const glm::vec4& D, const glm::vec4& C) {
  const glm::vec4 one(1);
  switch (f) {
    case Zero: return glm::vec4(0);
    case One: return one;
    case SrcColor: return S;
    case OneMinusSrcColor: return one - S;
    case SrcAlpha: return glm::vec4(S.a);
    case OneMinusSrcAlpha: return glm::vec4(1 - S.a);
    case DstAlpha: return glm::vec4(D.a);
    case OneMinusDstAlpha: return glm::vec4(1 - D.a);
    case DstColor: return D;
    case OneMinusDstColor: return one - D;
    case SrcAlphaSaturate: {
      const float s = std::min(S.a, 1 - D.a);
      return {s, s, s, 1};
    }
    case ConstantColor: return C;
    case OneMinusConstantColor: return one - C;
    case ConstantAlpha: return glm::vec4(C.a);
    case OneMinusConstantAlpha: return glm::vec4(1 - C.a);
  }
  return glm::vec4(0);
}

glm::vec4 blend(const Func& f, const glm::vec4& S, const glm::vec4& D) {
  const glm::vec4 fsRGB = factor(f.srcRGB, S, D, f.constant), fdRGB = factor(f.dstRGB, S, D, f.constant);
  const glm::vec4 fsA = factor(f.srcAlpha, S, D, f.constant), fdA = factor(f.dstAlpha, S, D, f.constant);
  const glm::vec4 fs(fsRGB.r, fsRGB.g, fsRGB.b, fsA.a), fd(fdRGB.r, fdRGB.g, fdRGB.b, fdA.a);
  glm::vec4 r;
  switch (f.equation) {
    case FuncSubtract: r = fs * S - fd * D; break;
    case FuncReverseSubtract: r = fd * D - fs * S; break;
    case Min: r = glm::min(S, D); break;  // GL ignores the factors for MIN and MAX
    case Max: r = glm::max(S, D); break;
    default: r = fs * S + fd * D; break;
  }
  return glm::clamp(r, 0.0f, 1.0f);
}

Pixel blendPixel(const Func& f, const glm::vec4& S, const Pixel& D) {
  // The source is clamped to [0, 1] as a fixed-point framebuffer requires; the result rounded.
  return toPixel(blend(f, glm::clamp(S, 0.0f, 1.0f), toColor(D)));
}

uint8_t logicOp(unsigned op, uint8_t s, uint8_t d) {
  const unsigned S = s, D = d;
  unsigned r = 0;
  switch (op - 0x1500) {
    case 0x0: r = 0; break;             // GL_CLEAR
    case 0x1: r = S & D; break;         // GL_AND
    case 0x2: r = S & ~D; break;        // GL_AND_REVERSE
    case 0x3: r = S; break;             // GL_COPY
    case 0x4: r = ~S & D; break;        // GL_AND_INVERTED
    case 0x5: r = D; break;             // GL_NOOP
    case 0x6: r = S ^ D; break;         // GL_XOR
    case 0x7: r = S | D; break;         // GL_OR
    case 0x8: r = ~(S | D); break;      // GL_NOR
    case 0x9: r = ~(S ^ D); break;      // GL_EQUIV
    case 0xA: r = ~D; break;            // GL_INVERT
    case 0xB: r = S | ~D; break;        // GL_OR_REVERSE
    case 0xC: r = ~S; break;            // GL_COPY_INVERTED
    case 0xD: r = ~S | D; break;        // GL_OR_INVERTED
    case 0xE: r = ~(S & D); break;      // GL_NAND
    case 0xF: r = 0xFF; break;          // GL_SET
  }
  return uint8_t(r & 0xFF);
}

Pixel logicOp(unsigned op, const Pixel& s, const Pixel& d) {
  return {logicOp(op, s.r, d.r), logicOp(op, s.g, d.g), logicOp(op, s.b, d.b), logicOp(op, s.a, d.a)};
}

std::string logicFormula(unsigned op) {
  static const char* f[16] = {"0", "s & d", "s & ~d", "s", "~s & d", "d", "s ^ d", "s | d",
                              "~(s | d)", "~(s ^ d)", "~d", "s | ~d", "~s", "~s | d", "~(s & d)", "1"};
  return op >= 0x1500 && op <= 0x150F ? f[op - 0x1500] : "?";
}

}  // namespace lab::blend

namespace lab::fog {

double factor(unsigned mode, double z, double density, double start, double end) {
  z = std::fabs(z);
  double f = 1;
  switch (mode) {
    case 0x2601: f = end == start ? 1 : (end - z) / (end - start); break;  // GL_LINEAR
    case 0x0801: f = std::exp(-(density * z) * (density * z)); break;      // GL_EXP2
    default: f = std::exp(-density * z); break;                            // GL_EXP
  }
  return std::clamp(f, 0.0, 1.0);
}

glm::vec4 apply(double f, const glm::vec4& Ci, const glm::vec4& Cf) {
  const float g = float(f);
  return {g * Ci.r + (1 - g) * Cf.r, g * Ci.g + (1 - g) * Cf.g, g * Ci.b + (1 - g) * Cf.b, Ci.a};
}

std::string formula(unsigned mode) {
  switch (mode) {
    case 0x2601: return "f = (end - z) / (end - start)";
    case 0x0801: return "f = e^(-(density z)^2)";
    default: return "f = e^(-density z)";
  }
}

}  // namespace lab::fog
