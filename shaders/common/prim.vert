#version 330 core
// The shared vertex shader for chapter 2's primitives. Vertices arrive in clip coordinates:
// the CPU already applied the modelview-projection matrix (gluOrtho2D's for 2D scenes) while it
// assembled GL_QUADS, GL_POLYGON, wide lines and polygon modes, which the core profile lacks.
layout(location = 0) in vec4 aClip;  // already in clip coordinates: assembled on the CPU
layout(location = 1) in vec4 aColor;
layout(location = 2) in float aStippleDistance;  // pixels along the line's major axis (2.3.3)

uniform float uPointSize;  // glPointSize

out vec4 vColor;
noperspective out float vStippleDistance;  // counted in window pixels, so not perspective-corrected

void main() {
  gl_Position = aClip;
  gl_PointSize = uPointSize;
  vColor = aColor;
  vStippleDistance = aStippleDistance;
}
