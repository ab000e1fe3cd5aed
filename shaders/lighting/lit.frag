#version 330 core
// The colour sum of fixed-function GL: primary + secondary (separate specular), clamped.
#include "lighting/lighting.glsl"

in vec3 vEyePos, vEyeNormal;
in vec4 vFrontPrimary, vFrontSecondary, vBackPrimary, vBackSecondary;

uniform bool uPerFragment, uTwoSide, uLit;
uniform Material uFront, uBack;
uniform vec4 uColor;  // unlit geometry (planar shadows): glColor

out vec4 fragColor;

void main() {
  if (!uLit) { fragColor = uColor; return; }
  vec4 primary, secondary;
  if (uPerFragment) {
    vec3 n = normalize(vEyeNormal);
    if (uTwoSide && !gl_FrontFacing) shade(uBack, vEyePos, -n, primary, secondary);
    else shade(uFront, vEyePos, n, primary, secondary);
  } else if (gl_FrontFacing) {
    primary = vFrontPrimary; secondary = vFrontSecondary;
  } else {
    primary = vBackPrimary; secondary = vBackSecondary;
  }
  fragColor = clamp(primary + vec4(secondary.rgb, 0.0), 0.0, 1.0);
}
