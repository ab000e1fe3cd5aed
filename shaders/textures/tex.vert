#version 330 core
// Textured geometry (course chapter 7): positions with their texture coordinates (s, t). For
// the lit sphere, formula 5.1 per vertex gives the primary colour that GL_MODULATE multiplies.
#include "lighting/lighting.glsl"

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec2 aTexCoord;
layout(location = 2) in vec3 aNormal;

uniform mat4 uModelView, uProjection;
uniform mat3 uNormalMatrix;
uniform bool uLit;
uniform Material uMaterial;

out vec2 vTexCoord;
out vec4 vColor;

void main() {
  vec4 eye = uModelView * vec4(aPosition, 1.0);
  gl_Position = uProjection * eye;
  vTexCoord = aTexCoord;
  vColor = vec4(1.0);  // glColor's default: white, so GL_MODULATE shows the texel itself
  if (uLit) {
    vec4 secondary;
    shade(uMaterial, eye.xyz, normalize(uNormalMatrix * aNormal), vColor, secondary);
  }
}
