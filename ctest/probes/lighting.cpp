// CPU probes of the lighting references: pixels predicted by ray-casting the scene's spheres and
// shading the hit point with formula 5.1 (common/math/lighting), with no GL at all; and the
// planar shadow matrix of 5.5.
#include <gtest/gtest.h>

#include <cmath>

#include "common/math/lighting.hpp"
#include "ctest/probes/probes.hpp"
#include "labs/lighting/lighting.hpp"

using namespace lab;
using namespace lab::light;

TEST(LightingProbes, ShadowMatrixProjectsOntoThePlane) {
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
  Probed p{dynamic_cast<lighting::LitScene*>(sc.get())->setup(f), {}};
  p.reference = lab::test::reference("lighting", scene);
  return p;
}

// How many levels of 255 the reference's pixel (px, py) (window coordinates) is off `want`, at most.
int levelsOff(const Image& img, int px, int py, const glm::vec4& want) {
  const glm::ivec3 got = lab::test::pixel(img, px, py);
  int worst = 0;
  for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(got[k] - int(std::lround(want[k] * 255))));
  return worst;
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
        worst = std::max(worst, levelsOff(img, px, py, shade(eye, o.front, P, n).color()));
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
        worst = std::max(worst, levelsOff(img, px, py, shade(eye, o.front, P, n).color()));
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

// 5.2 on a textured sphere (GL_MODULATE): at each of GLU's vertices that lands on a pixel centre,
// well inside one square of the checkerboard, the pixel is primary x texel + secondary, with
// primary and secondary from formula 5.1 (common/math/lighting): GL_SINGLE_COLOR puts the
// specular term into primary (so the texel darkens the highlight), GL_SEPARATE_SPECULAR_COLOR
// into secondary (added after the texel). Left half single, right half separate.
TEST(LightingProbes, SeparateSpecularIsAddedAfterTheTexel) {
  ParamList params;
  auto sc = makeScene("separate_specular", params);
  ASSERT_TRUE(sc);
  Frame f;
  f.width = 1000;
  f.height = 600;
  const lighting::Setup s = dynamic_cast<lighting::LitScene*>(sc.get())->setup(f);
  const Image img = lab::test::reference("lighting", "separate_specular");
  ASSERT_EQ(img.width, 1000);
  ASSERT_EQ(s.sideBySide.size(), 2u);
  const lighting::Object& o = s.objects.at(0);
  const tex::Texels& tx = s.textures.at(size_t(o.texture)).image;
  const glm::mat4 view = lighting::viewMatrix(s.camera), proj = lighting::projectionMatrix(s.camera, 500.0f / 600.0f);
  QuadricStyle style;
  style.texture = true;
  int highlightDiffers = 0;
  for (int half = 0; half < 2; ++half) {
    lighting::Setup one = s;
    one.model = s.sideBySide[size_t(half)];
    const Lighting eye = lighting::eyeLighting(one);
    int probes = 0, worst = 0;
    for (const auto& prim : sphere(style, o.radius, o.slices, o.stacks))
      for (const auto& v : prim.vertices) {
        const glm::mat4 mv = view * o.model;
        const glm::vec3 P = glm::vec3(mv * glm::vec4(v.position, 1)), n = glm::normalize(glm::mat3(mv) * v.normal);
        if (glm::dot(n, glm::normalize(-P)) < 0.45f) continue;
        const glm::vec4 c = proj * glm::vec4(P, 1);
        const float wx = 500.0f * half + (c.x / c.w * 0.5f + 0.5f) * 500, wy = (c.y / c.w * 0.5f + 0.5f) * 600;
        const int px = int(wx), py = int(wy);
        if (std::fabs(wx - float(px) - 0.5f) > 0.25f || std::fabs(wy - float(py) - 0.5f) > 0.25f) continue;
        // GL_NEAREST: the texel under (s, t), if it is at least one texel inside its 16 x 8 square.
        const float tsx = v.texcoord.x * float(tx.width), tsy = v.texcoord.y * float(tx.height);
        const float inX = std::fmod(tsx, 16.0f), inY = std::fmod(tsy, 8.0f);
        if (inX < 1 || inX > 15 || inY < 1 || inY > 7) continue;
        const uint8_t* t = tx.at(int(tsx) % tx.width, int(tsy) % tx.height);
        const glm::vec4 texel(t[0] / 255.0f, t[1] / 255.0f, t[2] / 255.0f, 1);
        const Shade sh = shade(eye, o.front, P, n);
        const glm::vec4 want = glm::clamp(sh.primary * texel + glm::vec4(glm::vec3(sh.secondary), 0), 0.0f, 1.0f);
        worst = std::max(worst, levelsOff(img, px, py, want));
        // Where the specular term is strong the two control modes part: GL_SINGLE_COLOR's value
        // (the specular term inside primary, times the texel) is at least 40 levels darker.
        if (half == 1) {
          const glm::vec4 single = glm::clamp(sh.primary + glm::vec4(glm::vec3(sh.secondary), 0), 0.0f, 1.0f) * texel;
          if (want.b - single.b > 40.0f / 255) ++highlightDiffers;
        }
        ++probes;
      }
    EXPECT_GT(probes, 30) << "half " << half;
    EXPECT_LE(worst, 6) << "half " << half << " over " << probes << " vertex probes";
  }
  EXPECT_GT(highlightDiffers, 3) << "too few probes where the separate specular colour shows";
}

LAB_LABELS_IN_ROMANIAN_TEST(LightingProbes)
