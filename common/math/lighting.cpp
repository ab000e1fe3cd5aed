#include "common/math/lighting.hpp"

#include <cmath>

namespace lab::light {

Light Light::defaults(int index) {
  Light l;
  if (index == 0) {
    l.diffuse = {1, 1, 1, 1};
    l.specular = {1, 1, 1, 1};
  }
  return l;
}

std::array<Light, kMaxLights> Lighting::defaultLights() {
  std::array<Light, kMaxLights> a;
  for (int i = 0; i < kMaxLights; ++i) a[size_t(i)] = Light::defaults(i);
  return a;
}

LightTerms terms(const Light& L, const Material& m, const LightModel& model, const glm::vec3& V, const glm::vec3& n) {
  LightTerms t;
  // VP: from the vertex towards the light (directional: the direction itself).
  glm::vec3 VP;
  if (L.position.w != 0) {
    VP = glm::vec3(L.position) / L.position.w - V;
    const float d = glm::length(VP);
    VP /= d;
    t.attenuation = 1.0f / (L.constantAttenuation + L.linearAttenuation * d + L.quadraticAttenuation * d * d);
  } else {
    VP = glm::normalize(glm::vec3(L.position));
  }
  // The spotlight effect: 0 outside the cone, (v_obj . v_light)^exponent inside.
  if (L.spotCutoff != 180.0f) {
    const float s = glm::dot(-VP, glm::normalize(L.spotDirection));
    t.spot = s < std::cos(glm::radians(L.spotCutoff)) ? 0.0f : std::pow(std::max(s, 0.0f), L.spotExponent);
  }
  t.nDotL = glm::dot(n, VP);
  const float diffuse = std::max(t.nDotL, 0.0f);
  t.ambient = glm::vec3(L.ambient) * glm::vec3(m.ambient);
  t.diffuse = diffuse * glm::vec3(L.diffuse) * glm::vec3(m.diffuse);
  if (t.nDotL > 0) {
    // H = (L + V) / |L + V|, with V = (0, 0, 1) unless the viewer is local.
    const glm::vec3 VE = model.localViewer ? glm::normalize(-V) : glm::vec3(0, 0, 1);
    const glm::vec3 h = glm::normalize(VP + VE);
    const float nh = std::max(glm::dot(n, h), 0.0f);
    const float f = m.shininess == 0 ? 1.0f : std::pow(nh, m.shininess);  // x^0 = 1, 0^0 included
    t.specular = f * glm::vec3(L.specular) * glm::vec3(m.specular);
  }
  return t;
}

Shade shade(const Lighting& l, const Material& m, const glm::vec3& V, const glm::vec3& n) {
  glm::vec3 primary = glm::vec3(m.emission) + glm::vec3(l.model.ambient) * glm::vec3(m.ambient);
  glm::vec3 secondary(0);
  for (const Light& L : l.lights) {
    if (!L.enabled) continue;
    LightTerms t = terms(L, m, l.model, V, n);
    const float k = t.attenuation * t.spot;
    primary += k * (t.ambient + t.diffuse);
    (l.model.separateSpecular ? secondary : primary) += k * t.specular;
  }
  Shade s;
  s.primary = glm::vec4(glm::clamp(primary, 0.0f, 1.0f), glm::clamp(m.diffuse.a, 0.0f, 1.0f));
  s.secondary = glm::vec4(glm::clamp(secondary, 0.0f, 1.0f), 0.0f);
  return s;
}

}  // namespace lab::light
