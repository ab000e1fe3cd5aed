// Formula 5.1 on the CPU (common/lighting) against values worked out by hand, and CPU probes of
// the lighting references: pixels predicted by ray-casting the scene's spheres and shading the
// hit point, with no GL at all.
#include <gtest/gtest.h>

#include <cmath>

#include "common/image/image.hpp"
#include "ctest/unit/scene_registry.hpp"
#include "common/math/lighting.hpp"
#include "common/math/quadric.hpp"
#include "labs/lighting/lighting.hpp"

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

TEST(ShadowMatrix, ProjectsOntoThePlane) {
  // Light at (0, 10, 0), plane y = 0: the point (1, 5, 0) lands at (2, 0, 0).
  glm::mat4 m = lighting::shadowMatrix({0, 1, 0, 0}, {0, 10, 0, 1});
  glm::vec4 p = m * glm::vec4(1, 5, 0, 1);
  EXPECT_NEAR(p.x / p.w, 2, 1e-5);
  EXPECT_NEAR(p.y / p.w, 0, 1e-5);
}

namespace {

using lab::test::makeScene;

// Ray-casts every sphere of the scene at a grid of pixels well inside its outline and compares
// the reference pixel with formula 5.1 at the hit point. Returns the largest difference seen.
// A scene's Setup at its default parameters (800 x 600), and its committed reference image.
struct Probed {
  lighting::Setup setup;
  Image reference;
};
Probed probed(const std::string& scene) {
  ParamList params;
  auto sc = makeScene(scene, params);
  EXPECT_TRUE(sc) << scene;
  Frame f;
  f.width = 800;
  f.height = 600;
  Probed p{dynamic_cast<lighting::LitScene*>(sc.get())->build(f), {}};
  EXPECT_TRUE(readImage(std::string(LAB_REFERENCE_DIR) + "/lighting/" + scene + ".png", p.reference).ok) << scene;
  return p;
}

int probeSpheres(const std::string& scene, int minSlices, int& probes) {
  const auto [s, img] = probed(scene);
  const glm::mat4 view = lighting::viewMatrix(s.camera), proj = lighting::projectionMatrix(s.camera, 800.0f / 600.0f);
  const glm::mat4 invProj = glm::inverse(proj);
  const Lighting eye = lighting::eyeLighting(s);
  int worst = 0;
  probes = 0;
  for (const auto& o : s.objects) {
    if (o.kind != lighting::Object::Sphere || o.slices < minSlices) continue;
    const glm::vec3 c = glm::vec3(view * o.model * glm::vec4(0, 0, 0, 1));
    for (int py = 0; py < 600; py += 7)
      for (int px = 0; px < 800; px += 7) {
        // The eye ray through the pixel centre.
        glm::vec4 ndc((px + 0.5f) / 400.0f - 1, (py + 0.5f) / 300.0f - 1, -1, 1);
        glm::vec4 e = invProj * ndc;
        glm::vec3 d = glm::normalize(glm::vec3(e) / e.w);
        const float b = glm::dot(d, c), disc = b * b - (glm::dot(c, c) - o.radius * o.radius);
        if (disc <= 0) continue;
        const float t = b - std::sqrt(disc);
        const glm::vec3 P = t * d, n = glm::normalize(P - c);
        if (glm::dot(n, -d) < 0.45f) continue;  // near the outline, facets and edges dominate
        // Nothing else may stand in front (the scenes here keep spheres apart).
        const glm::vec4 want = shade(eye, o.front, P, n).color();
        const uint8_t* got = img.at(px, 599 - py);
        for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(int(got[k]) - int(std::lround(want[k] * 255))));
        ++probes;
      }
  }
  return worst;
}

}  // namespace

TEST(LightingProbes, PhongMatchesFormula51AtEveryProbedPixel) {
  int probes = 0;
  int worst = probeSpheres("phong", 40, probes);  // the fine sphere: its normals are the true ones
  EXPECT_GT(probes, 400);
  EXPECT_LE(worst, 3) << "over " << probes << " probes";
}

namespace {
// Gouraud: fixed-function GL evaluates formula 5.1 at the vertices, so the probes are the
// pixels where the sphere's own vertices (GLU-exact, common/quadric) land: there the picture
// shows the vertex's colour, up to the colour change across a fraction of a pixel.
int probeVertices(const std::string& scene, int& probes) {
  const auto [s, img] = probed(scene);
  const glm::mat4 view = lighting::viewMatrix(s.camera), proj = lighting::projectionMatrix(s.camera, 800.0f / 600.0f);
  const Lighting eye = lighting::eyeLighting(s);
  int worst = 0;
  probes = 0;
  for (const auto& o : s.objects) {
    if (o.kind != lighting::Object::Sphere || o.slices < 40) continue;
    for (const auto& prim : sphere({}, o.radius, o.slices, o.stacks))
      for (const auto& v : prim.vertices) {
        const glm::mat4 mv = view * o.model;
        const glm::vec3 P = glm::vec3(mv * glm::vec4(v.position, 1));
        const glm::vec3 n = glm::normalize(glm::mat3(mv) * v.normal);
        if (glm::dot(n, glm::normalize(-P)) < 0.45f) continue;
        glm::vec4 c = proj * glm::vec4(P, 1);
        const float wx = (c.x / c.w * 0.5f + 0.5f) * 800, wy = (c.y / c.w * 0.5f + 0.5f) * 600;
        const int px = int(wx), py = int(wy);
        if (px < 0 || py < 0 || px >= 800 || py >= 600) continue;
        // Only vertices that fall within a quarter pixel of a pixel centre: there the pixel is the
        // vertex's own colour, whatever the slope of the colour around it.
        if (std::fabs(wx - float(px) - 0.5f) > 0.25f || std::fabs(wy - float(py) - 0.5f) > 0.25f) continue;
        const glm::vec4 want = shade(eye, o.front, P, n).color();
        const uint8_t* got = img.at(px, 599 - py);
        for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(int(got[k]) - int(std::lround(want[k] * 255))));
        ++probes;
      }
  }
  return worst;
}

}  // namespace

TEST(LightingProbes, GouraudVerticesCarryFormula51) {
  for (const char* scene : {"defaults", "positional", "materials", "local_viewer", "gouraud_phong"}) {
    int probes = 0;
    int worst = probeVertices(scene, probes);
    EXPECT_GT(probes, 60) << scene;
    EXPECT_LE(worst, 6) << scene << " over " << probes << " vertex probes";
  }
}

TEST(LightingProbes, DiffuseOnlyPixelsMatchEverywhere) {
  // Without specular, per-vertex colours vary slowly: every probed pixel is within 3 levels.
  int probes = 0;
  int worst = probeSpheres("defaults", 40, probes);
  EXPECT_GT(probes, 1000);
  EXPECT_LE(worst, 3) << "over " << probes << " probes";
}
