// The exercises of chapter 5 (5.6), answered with common/lighting: GL's defaults and formula 5.1.
#include <cmath>
#include <cstdio>

#include "common/math/geometry.hpp"
#include "common/math/lighting.hpp"
#include "common/app/scene.hpp"
#include "common/i18n/i18n.hpp"

namespace lighting {

using namespace lab;
using lab::geo::fmt;

// Floats as they are (lab::Json writes a float in its shortest form: 0.7f is 0.7, not 0.699999988).
static Json vec(const glm::vec3& v) { return Json::array({v.x, v.y, v.z}); }
static std::string str(const glm::vec3& v) { return fmt(glm::dvec3(v)); }
// Three decimals are what the inputs carry; this keeps float round-off out of the answers.
static glm::vec3 round3(glm::vec3 v) { return glm::round(v * 1000.0f) / 1000.0f; }

LAB_EXERCISE("5.6.1", "What is the default position vector of a light source?") {
  const light::Light l = light::Light::defaults(0);
  Answer a;
  a.steps.push_back(tr("GL_POSITION defaults to (0, 0, 1, 0) for every light (5.1's table)."));
  a.steps.push_back(tr("w = 0: a directional light, infinitely far along +z: it shines towards -z, onto whatever faces the viewer."));
  a.answer = Json::array({l.position.x, l.position.y, l.position.z, l.position.w});
  return a;
}

LAB_EXERCISE("5.6.2", "What RGB colour does a vertex get with GL_EMISSION (0.3, 0.4, 0.1), GL_AMBIENT (1.0, 0.4, 0.5), GL_LIGHT_MODEL_AMBIENT (0.4, 0.5, 0.2) and no light enabled?") {
  light::Lighting l;
  for (auto& L : l.lights) L.enabled = false;
  l.model.ambient = {0.4f, 0.5f, 0.2f, 1};
  light::Material m;
  m.emission = {0.3f, 0.4f, 0.1f, 1};
  m.ambient = {1.0f, 0.4f, 0.5f, 1};
  const glm::vec3 c = round3(glm::vec3(light::shade(l, m, {0, 0, 0}, {0, 0, 1}).color()));
  Answer a;
  a.steps.push_back(tr("No light: formula 5.1 keeps emission + ambient_light_model * ambient_material."));
  a.steps.push_back("= (0.3, 0.4, 0.1) + (0.4 * 1.0, 0.5 * 0.4, 0.2 * 0.5) = (0.3, 0.4, 0.1) + (0.4, 0.2, 0.1)");
  a.steps.push_back(fill(tr("= {} (within [0, 1]: no clamping)."), {str(c)}));
  a.answer = vec(c);
  return a;
}

LAB_EXERCISE("5.6.3", "Find the diffuse term at the vertex (2, 3, 4) with GL_DIFFUSE = (0.3, 0.4, 0.2), normal (0, 0, 1), and the light at (3, 4, 3).") {
  // The light's diffuse colour is not given: GL_LIGHT0's default, (1, 1, 1, 1).
  light::Light L = light::Light::defaults(0);
  L.enabled = true;
  L.position = {3, 4, 3, 1};
  light::Material m;
  m.diffuse = {0.3f, 0.4f, 0.2f, 1};
  const glm::vec3 V{2, 3, 4}, n{0, 0, 1};
  light::LightTerms t = light::terms(L, m, {}, V, n);
  const glm::vec3 Lvec = glm::normalize(glm::vec3(L.position) - V);
  Answer a;
  a.steps.push_back(fill(tr("L = (light - vertex) / |light - vertex| = (1, 1, -1) / sqrt(3) = {}."), {str(Lvec)}));
  a.steps.push_back(fill(tr("L . n = -1 / sqrt(3) = {} <= 0: the light is below the surface's tangent plane."), {fmt(t.nDotL)}));
  a.steps.push_back(tr("So the diffuse term is 0 (whatever the light's diffuse colour; GL_LIGHT0's default is (1, 1, 1))."));
  a.answer = Json{{LAB_TEXT("diffuse_term"), vec(t.diffuse)}, {LAB_TEXT("L_dot_n"), t.nDotL}};
  return a;
}

LAB_EXERCISE("5.6.4", "What is the default attenuation factor for a light at distance 5 from a vertex?") {
  light::Light L = light::Light::defaults(0);
  L.enabled = true;
  L.position = {5, 0, 0, 1};  // a positional light 5 units away
  light::LightTerms t = light::terms(L, {}, {}, {0, 0, 0}, {1, 0, 0});
  Answer a;
  a.steps.push_back(tr("Defaults: a0 = GL_CONSTANT_ATTENUATION = 1, a1 = GL_LINEAR_ATTENUATION = 0, a2 = GL_QUADRATIC_ATTENUATION = 0."));
  a.steps.push_back(fill(tr("1 / (a0 + a1 d + a2 d^2) = 1 / (1 + 0 * 5 + 0 * 25) = {}: no attenuation."), {fmt(t.attenuation)}));
  a.steps.push_back(tr("(And the default light is directional, w = 0, which is never attenuated.)"));
  a.answer = t.attenuation;
  return a;
}

}  // namespace lighting
