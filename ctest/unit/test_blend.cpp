// Chapter 6 on the CPU (common/math/blend): formula 6.1's factors and equations, logic ops, and
// formula 6.2's fog factors, against values worked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "common/math/blend.hpp"

using namespace lab;

namespace {
constexpr unsigned SrcAlpha = 0x0302, OneMinusSrcAlpha = 0x0303, One = 1, Zero = 0, DstAlpha = 0x0304, SrcAlphaSaturate = 0x0308,
                   ConstantColor = 0x8001, FuncSubtract = 0x800A, FuncReverseSubtract = 0x800B, Min = 0x8007, Max = 0x8008;
void near4(const glm::vec4& a, const glm::vec4& b) {
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(a[k], b[k], 1e-6f) << "channel " << k;
}
}  // namespace

TEST(Blend, Exercise641) {
  // Background (0, 0, 0, 1); green, then red, alpha 0.5, GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA:
  // green: 0.5 (0, 1, 0) + 0.5 (0, 0, 0) = (0, 0.5, 0), alpha 0.5 * 0.5 + 0.5 * 1 = 0.75;
  // red:   0.5 (1, 0, 0) + 0.5 (0, 0.5, 0) = (0.5, 0.25, 0), alpha 0.25 + 0.375 = 0.625.
  blend::Func f;
  f.srcRGB = f.srcAlpha = SrcAlpha;
  f.dstRGB = f.dstAlpha = OneMinusSrcAlpha;
  const glm::vec4 g = blend::blend(f, {0, 1, 0, 0.5f}, {0, 0, 0, 1});
  near4(g, {0, 0.5f, 0, 0.75f});
  near4(blend::blend(f, {1, 0, 0, 0.5f}, g), {0.5f, 0.25f, 0, 0.625f});
  // In an 8-bit framebuffer: 127.5 rounds to 128, then 0.5 * 128 = 64.
  const blend::Pixel p1 = blend::blendPixel(f, {0, 1, 0, 0.5f}, {0, 0, 0, 255});
  EXPECT_EQ(p1, blend::Pixel(0, 128, 0, 191));
  EXPECT_EQ(blend::blendPixel(f, {1, 0, 0, 0.5f}, p1), blend::Pixel(128, 64, 0, 159));
}

TEST(Blend, FactorsEquationsAndClamping) {
  const glm::vec4 S(0.8f, 0.4f, 0.2f, 0.6f), D(0.5f, 0.5f, 1.0f, 0.3f), C(0.1f, 0.2f, 0.3f, 0.4f);
  // GL_SRC_ALPHA_SATURATE: f = min(As, 1 - Ad) = min(0.6, 0.7) = 0.6 on RGB, 1 on alpha.
  near4(blend::factor(SrcAlphaSaturate, S, D, C), {0.6f, 0.6f, 0.6f, 1});
  near4(blend::factor(ConstantColor, S, D, C), C);
  blend::Func f;
  f.srcRGB = f.srcAlpha = One;
  f.dstRGB = f.dstAlpha = One;
  near4(blend::blend(f, S, D), {1, 0.9f, 1, 0.9f});  // 1.3 and 1.2 clamped to 1
  f.equation = FuncSubtract;
  near4(blend::blend(f, S, D), {0.3f, 0, 0, 0.3f});  // -0.1 and -0.8 clamped to 0
  f.equation = FuncReverseSubtract;
  near4(blend::blend(f, S, D), {0, 0.1f, 0.8f, 0});
  // MIN and MAX ignore the factors: with GL_ZERO, GL_ZERO they still compare S and D.
  f.srcRGB = f.dstRGB = f.srcAlpha = f.dstAlpha = Zero;
  f.equation = Min;
  near4(blend::blend(f, S, D), {0.5f, 0.4f, 0.2f, 0.3f});
  f.equation = Max;
  near4(blend::blend(f, S, D), {0.8f, 0.5f, 1, 0.6f});
  // glBlendFuncSeparate: RGB by GL_DST_ALPHA, alpha by GL_ZERO / GL_ONE.
  blend::Func sep;
  sep.srcRGB = DstAlpha;
  sep.dstRGB = Zero;
  sep.srcAlpha = Zero;
  sep.dstAlpha = One;
  near4(blend::blend(sep, S, D), {0.24f, 0.12f, 0.06f, 0.3f});
}

TEST(Blend, LogicOps) {
  EXPECT_EQ(blend::logicOp(0x1506, 0xF0, 0x3C), 0xCC);  // GL_XOR
  EXPECT_EQ(blend::logicOp(0x1502, 0xF0, 0x3C), 0xC0);  // GL_AND_REVERSE: s & ~d
  EXPECT_EQ(blend::logicOp(0x150A, 0xF0, 0x3C), 0xC3);  // GL_INVERT: ~d
  EXPECT_EQ(blend::logicOp(0x1503, 0xF0, 0x3C), 0xF0);  // GL_COPY
  EXPECT_EQ(blend::logicOp(0x150F, 0x00, 0x00), 0xFF);  // GL_SET
  EXPECT_EQ(blend::logicFormula(0x150D), "~s | d");
}

TEST(Fog, Formula62AndExercise642) {
  // The defaults: GL_EXP, density 1: f(3) = e^-3 = 0.049787.
  EXPECT_NEAR(fog::factor(0x0800, 3, 1, 0, 1), 0.0497870684, 1e-9);
  EXPECT_NEAR(fog::factor(0x0801, 2, 0.5, 0, 1), std::exp(-1.0), 1e-12);  // (0.5 * 2)^2 = 1
  EXPECT_NEAR(fog::factor(0x2601, 7, 0, 5, 15), 0.8, 1e-12);             // (15 - 7) / 10
  EXPECT_EQ(fog::factor(0x2601, 2, 0, 5, 15), 1);                         // nearer than start: clamped
  EXPECT_EQ(fog::factor(0x2601, 20, 0, 5, 15), 0);                        // beyond end
  const glm::vec4 c = fog::apply(0.25, {1, 0, 0, 1}, {0.5f, 0.5f, 0.5f, 0});
  near4(c, {0.625f, 0.375f, 0.375f, 1});
}
