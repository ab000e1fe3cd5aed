// CPU probes of the fog references: every front face of the receding cubes, fogged by formula 6.2
// with its mode's factor at the face's eye distance (common/math/blend's lab::fog, the distance
// by the course's R T), found within 2 levels; the defaults' face at z = 3 is e^-3 of its colour
// (exercise 6.4.2). A prediction with the density 20% off is not found.
#include <gtest/gtest.h>

#include "ctest/probes/probes.hpp"
#include "labs/fog/fog.hpp"

using namespace lab;

TEST(FogProbes, EveryFoggedFaceIsInTheReference) {
  const auto [scenes, probes] = lab::test::probeEveryScene("fog", 2);
  EXPECT_EQ(scenes, 2);
  EXPECT_EQ(probes, 3 * 5 + 1);
}

TEST(FogProbes, TheWrongDensityIsNotFound) {
  auto c = lab::test::load("fog", "modes");
  ASSERT_TRUE(c);
  ff::Fog fog;  // GL_EXP in the middle view, density 0.12 (the scene's default); 0.144 is 20% more
  fog.density = 0.144f;
  fog.color = {0.75f, 0.75f, 0.8f, 1};
  int missed = 0;
  for (const glm::dvec2& cube : fogscenes::cubes()) {
    const glm::dvec3 p = fogscenes::faceCentre(cube);
    const glm::vec4 wrong = fogscenes::fogged(fog, fogscenes::eyeDistance(p), fogscenes::faceColour());
    missed += !lab::test::found(c->reference, kit::windowOf(c->desc.views[2], glm::dvec4(p, 1)), {wrong.r, wrong.g, wrong.b, 1}, 2);
  }
  EXPECT_GE(missed, 3);  // the nearest faces differ by several levels; the farthest are all fog either way
}

LAB_LABELS_IN_ROMANIAN_TEST(FogProbes)
