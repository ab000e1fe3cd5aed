// CPU probes of the blending references: every table cell, equation, logic operation, the
// transparency overlap, the depth tests' outcomes and exercise 6.4.1's overlap, predicted by
// common/math/blend (formula 6.1 with GL's clamping and 8-bit rounding) and found in the
// reference within 2 levels of 255; the exercise's pixel with the factors swapped is not.
#include <gtest/gtest.h>

#include "ctest/probes/probes.hpp"
#include "labs/blending/blending.hpp"

using namespace lab;

TEST(BlendingProbes, EveryPredictedPixelIsInTheReference) {
  const auto [scenes, probes] = lab::test::probeEveryScene("blending", 2);  // within 2 levels
  EXPECT_EQ(scenes, 5);
  EXPECT_GE(probes, 15 * 14 + 23 + 2 + 21 + 2);
}

TEST(BlendingProbes, Exercise641OverlapAndTheSwappedFactors) {
  auto c = lab::test::load("blending", "exercise");
  ASSERT_TRUE(c);
  const glm::dvec2 at = kit::windowOf(c->desc.views[0], glm::dvec4(320, 240, 0, 1));
  // The notes' answer (0.5, 0.25, 0), stored as (128, 64, 0).
  EXPECT_TRUE(lab::test::found(c->reference, at, {128 / 255.0f, 64 / 255.0f, 0, 1}));
  // GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA at alpha 0.4: green 0.6, then red 0.6 over 0.4 green.
  blend::Func f{0x0303, 0x0302, 0x0303, 0x0302, 0x8006, {}};
  const blend::Pixel p = blend::blendPixel(f, {1, 0, 0, 0.4f}, blend::blendPixel(f, {0, 1, 0, 0.4f}, {0, 0, 0, 255}));
  EXPECT_FALSE(lab::test::found(c->reference, at, {p.r / 255.0f, p.g / 255.0f, p.b / 255.0f, 1}));
}

LAB_LABELS_IN_ROMANIAN_TEST(BlendingProbes)
