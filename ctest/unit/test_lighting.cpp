// Formula 5.1 on the CPU (common/math/lighting) against values worked out by hand (the lighting
// references' probes are ctest/probes/lighting.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "common/math/lighting.hpp"

using namespace lab;
using namespace lab::light;

TEST(Formula51, DefaultsFacingTheLight) {
  // GL_LIGHT0 defaults, default material, n = L = (0, 0, 1): 0.2 * 0.2 + 1 * 1 * 0.8 = 0.84.
  Lighting l;
  l.lights[0].enabled = true;
  Shade s = shade(l, Material{}, {0, 0, -5}, {0, 0, 1});
  EXPECT_NEAR(s.color().r, 0.84f, 1e-6f);
  EXPECT_NEAR(s.color().a, 1.0f, 1e-6f);
  // Light 1's defaults are black: enabling it adds nothing.
  l.lights[1].enabled = true;
  EXPECT_NEAR(shade(l, Material{}, {0, 0, -5}, {0, 0, 1}).color().g, 0.84f, 1e-6f);
}

TEST(Formula51, AttenuationSpotAndBackFacing) {
  Light L = Light::defaults(0);
  L.enabled = true;
  L.position = {0, 0, 5, 1};
  L.constantAttenuation = 1;
  L.linearAttenuation = 0.25f;
  L.quadraticAttenuation = 0.05f;
  LightTerms t = terms(L, Material{}, LightModel{}, {0, 0, 0}, {0, 0, 1});
  EXPECT_NEAR(t.attenuation, 1.0f / (1 + 1.25f + 1.25f), 1e-6f);  // d = 5
  L.spotDirection = {0, 0, -1};
  L.spotCutoff = 30;
  L.spotExponent = 2;
  // From (0,0,5) to (1,0,0): v_obj . v_light = 5 / sqrt(26) = 0.98058 > cos 30: inside, squared.
  t = terms(L, Material{}, LightModel{}, {1, 0, 0}, {0, 0, 1});
  EXPECT_NEAR(t.spot, 25.0f / 26.0f, 1e-5f);
  // From (0,0,5) to (5,0,0): 45 degrees off axis: outside a 30 degree cone.
  EXPECT_EQ(terms(L, Material{}, LightModel{}, {5, 0, 0}, {0, 0, 1}).spot, 0.0f);
  // The light below the surface: no diffuse and no specular (exercise 5.6.3's case).
  Material m;
  m.specular = {1, 1, 1, 1};
  t = terms(Light::defaults(0), m, LightModel{}, {0, 0, 0}, {0, 0, -1});
  EXPECT_LT(t.nDotL, 0);
  EXPECT_EQ(t.diffuse, glm::vec3(0));
  EXPECT_EQ(t.specular, glm::vec3(0));
}

TEST(Formula51, SpecularShininessZeroAndLocalViewer) {
  Material m;
  m.specular = {1, 1, 1, 1};
  m.shininess = 0;  // (n . H)^0 = 1 wherever n . L > 0
  Light L = Light::defaults(0);
  L.position = {1, 0, 1, 0};
  LightTerms t = terms(L, m, LightModel{}, {0, 0, -3}, glm::normalize(glm::vec3(1, 0, 1)));
  EXPECT_NEAR(t.specular.r, 1.0f, 1e-6f);
  // Infinite viewer: H = normalize(L + (0,0,1)); local viewer: V from the point to the eye.
  m.shininess = 100;
  L.position = {0, 0, 1, 0};
  const glm::vec3 P{2, 0, -2}, n{0, 0, 1};
  float infinite = terms(L, m, LightModel{}, P, n).specular.r;
  LightModel local;
  local.localViewer = true;
  float near = terms(L, m, local, P, n).specular.r;
  EXPECT_NEAR(infinite, 1.0f, 1e-6f);  // H = n exactly
  // H = normalize((0,0,1) + normalize(-P)) makes 22.5 degrees with n: cos^100 = 3.7e-4.
  EXPECT_NEAR(near, std::pow(std::cos(glm::radians(22.5f)), 100.0f), 1e-5f);
}

TEST(Formula51, ClampingAndSeparateSpecular) {
  Lighting l;
  l.lights[0].enabled = true;
  Material m;
  m.diffuse = {1, 1, 1, 1};
  m.specular = {1, 1, 1, 1};
  m.emission = {0.5f, 0.5f, 0.5f, 1};
  Shade s = shade(l, m, {0, 0, -3}, {0, 0, 1});
  EXPECT_EQ(s.primary.r, 1.0f);  // 0.5 + 0.04 + 1 + 1, clamped
  l.model.separateSpecular = true;
  s = shade(l, m, {0, 0, -3}, {0, 0, 1});
  EXPECT_EQ(s.primary.r, 1.0f);
  EXPECT_EQ(s.secondary.r, 1.0f);
  EXPECT_EQ(s.color().r, 1.0f);
}
