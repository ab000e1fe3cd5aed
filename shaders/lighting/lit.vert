#version 330 core
// Lit geometry (course chapter 5). Per vertex (the fixed-function default, Gouraud): formula
// 5.1 evaluated here for the front and the back face, then interpolated. Per fragment (Phong):
// only the eye-space position and normal are passed on.
#include "lighting/lighting.glsl"

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModelView, uProjection;
uniform mat3 uNormalMatrix;  // inverse transpose of the modelview's upper 3x3
uniform bool uPerFragment, uTwoSide, uLit;
uniform Material uFront, uBack;

out vec3 vEyePos, vEyeNormal;
out vec4 vFrontPrimary, vFrontSecondary, vBackPrimary, vBackSecondary;

void main() {
  vec4 eye = uModelView * vec4(aPosition, 1.0);
  vec3 n = normalize(uNormalMatrix * aNormal);
  gl_Position = uProjection * eye;
  vEyePos = eye.xyz;
  vEyeNormal = n;
  if (uLit && !uPerFragment) {
    shade(uFront, eye.xyz, n, vFrontPrimary, vFrontSecondary);
    // Two-sided lighting: back faces take the back material and the reversed normal.
    if (uTwoSide) shade(uBack, eye.xyz, -n, vBackPrimary, vBackSecondary);
    else { vBackPrimary = vFrontPrimary; vBackSecondary = vFrontSecondary; }
  }
}
