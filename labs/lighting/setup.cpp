#include "labs/lighting/setup.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace lighting {

glm::mat4 viewMatrix(const Camera& c) { return glm::lookAt(c.eye, c.center, c.up); }

glm::mat4 projectionMatrix(const Camera& c, float aspect) {
  return glm::perspective(glm::radians(c.fovy), aspect, c.znear, c.zfar);
}

glm::mat4 shadowMatrix(const glm::vec4& p, const glm::vec4& l) {
  // M = (p . l) I - l p^T: maps a point X to the intersection of the line from the light
  // through X with the plane p (for w = 0, a directional light, the parallel projection).
  const float d = glm::dot(p, l);
  glm::mat4 m(0.0f);
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) m[col][row] = (row == col ? d : 0.0f) - l[row] * p[col];
  return m;
}

lab::light::Lighting eyeLighting(const Setup& s) {
  lab::light::Lighting l;
  l.model = s.model;
  const glm::mat4 v = viewMatrix(s.camera);
  for (size_t i = 0; i < s.lights.size(); ++i) {
    l.lights[i] = s.lights[i];
    l.lights[i].position = v * s.lights[i].position;
    l.lights[i].spotDirection = glm::mat3(v) * s.lights[i].spotDirection;
  }
  return l;
}

glm::vec2 toWindow(const Setup& s, const lab::Frame& f, const glm::vec3& world) {
  glm::vec4 c = projectionMatrix(s.camera, float(f.width) / float(f.height)) * viewMatrix(s.camera) * glm::vec4(world, 1);
  return {(c.x / c.w * 0.5f + 0.5f) * float(f.width), (c.y / c.w * 0.5f + 0.5f) * float(f.height)};
}

Material material(glm::vec3 diffuse, glm::vec3 specular, float shininess) {
  Material m;
  m.ambient = glm::vec4(diffuse * 0.25f, 1);
  m.diffuse = glm::vec4(diffuse, 1);
  m.specular = glm::vec4(specular, 1);
  m.shininess = shininess;
  return m;
}

void label(lab::Frame& f, float x, float y, const std::string& text) {
  f.label(x * float(f.width) / 800.0f, y * float(f.height) / 600.0f, text, {1, 1, 1, 1});
}

void LitScene::declareCommon(lab::ParamList& l) {
  l.add("per_fragment", perFragment_, "evaluate formula 5.1 per fragment (Phong) instead of per vertex (Gouraud)");
}

void LitScene::init() { renderer_ = makeModernRenderer(); }

void LitScene::draw(lab::Frame& f) {
  Setup s = build(f);
  s.perFragment = perFragment_;
  drawModern(*renderer_, s, f);
  labels(s, f);
}

void LitScene::drawLegacy(lab::Frame& f) {
  Setup s = build(f);
  drawLegacySetup(s, f);  // the fixed-function pipeline lights per vertex only
  labels(s, f);
}

}  // namespace lighting
