// The fixed-function lighting of course chapter 5 (formula 5.1) on the CPU, exactly as the
// OpenGL 2.1 specification (section 2.14.1) defines it, with GL's defaults for every light,
// material and light-model parameter. GL-free: the exercises, the CPU probes of the lit
// references and the tests use it; shaders/common/ff_lighting.glsl is its GPU twin.
#pragma once
#include <array>

#include <glm/glm.hpp>

namespace lab::light {

constexpr int kMaxLights = 8;  // GL_MAX_LIGHTS is at least 8

// glLight: defaults of 5.1. Position and spot direction here are in *eye* coordinates, i.e.
// already multiplied by the modelview matrix in force when glLight was called.
struct Light {
  bool enabled = false;                            // glEnable(GL_LIGHTi)
  glm::vec4 ambient{0, 0, 0, 1};
  glm::vec4 diffuse{0, 0, 0, 1};                   // light 0: (1, 1, 1, 1)
  glm::vec4 specular{0, 0, 0, 1};                  // light 0: (1, 1, 1, 1)
  glm::vec4 position{0, 0, 1, 0};                  // w = 0: directional, towards +z
  glm::vec3 spotDirection{0, 0, -1};
  float spotExponent = 0, spotCutoff = 180;        // degrees; 180: no spot
  float constantAttenuation = 1, linearAttenuation = 0, quadraticAttenuation = 0;
  static Light defaults(int index);                // GL's initial state of GL_LIGHT0 + index
};

// glMaterial: defaults of 5.3.
struct Material {
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1};
  glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1};
  glm::vec4 specular{0, 0, 0, 1};
  glm::vec4 emission{0, 0, 0, 1};
  float shininess = 0;
};

// glLightModel: defaults of 5.2.
struct LightModel {
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1};
  bool localViewer = false;
  bool twoSide = false;
  bool separateSpecular = false;  // GL_SEPARATE_SPECULAR_COLOR vs GL_SINGLE_COLOR
};

struct Lighting {
  LightModel model;
  std::array<Light, kMaxLights> lights = defaultLights();
  static std::array<Light, kMaxLights> defaultLights();
};

// The terms of formula 5.1 for one light, for worked answers.
struct LightTerms {
  float attenuation = 1, spot = 1;
  glm::vec3 ambient{0}, diffuse{0}, specular{0};
  float nDotL = 0;
};

struct Shade {
  glm::vec4 primary{0};    // clamped to [0, 1]; includes specular unless separate specular
  glm::vec4 secondary{0};  // the separate specular colour (GL_SEPARATE_SPECULAR_COLOR), clamped
  glm::vec4 color() const { return glm::clamp(primary + glm::vec4(glm::vec3(secondary), 0), 0.0f, 1.0f); }
};

// Formula 5.1 at an eye-space position with a unit eye-space normal. (For a back face with
// two-sided lighting, pass the back material and the reversed normal.)
Shade shade(const Lighting& l, const Material& m, const glm::vec3& eyePos, const glm::vec3& eyeNormal);
LightTerms terms(const Light& light, const Material& m, const LightModel& model, const glm::vec3& eyePos,
                 const glm::vec3& eyeNormal);

}  // namespace lab::light
