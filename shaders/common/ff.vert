#version 330 core
// The fixed-function vertex stage, specialised per state (common/ff/modern.cpp sets the defines).
// CPU_INPUT: the vertices were assembled on the CPU (glBegin blocks: quads, polygons, polygon
// modes, wide lines, points) and arrive in clip and eye coordinates; otherwise a cached mesh
// (a GLU quadric) arrives in object coordinates with the modelview and projection matrices.
// LIGHTING (per vertex, as fixed-function GL): formula 5.1 for the front and back faces.
#ifdef LIGHTING
#include "common/ff_lighting.glsl"
#endif

#ifdef CPU_INPUT
layout(location = 0) in vec4 aClip;
layout(location = 1) in vec3 aEye;
#else
layout(location = 0) in vec3 aPosition;
uniform mat4 uModelView, uProjection;
uniform mat3 uNormalMatrix;  // the inverse transpose of the modelview's upper 3x3
#endif
layout(location = 2) in vec3 aNormal;
layout(location = 3) in vec4 aColor;     // glColor (a constant when the mesh has none)
layout(location = 4) in vec4 aTexCoord;
layout(location = 5) in float aStipple;  // pixels along a line's major axis (2.3.3)

uniform float uPointSize;

#ifdef FLAT
#define SHADE flat
#else
#define SHADE smooth
#endif
// Only what the fragment stage of this program reads is passed on.
#if defined(LIGHTING) && defined(PER_FRAGMENT)
out vec3 vEye, vNormal;
#endif
SHADE out vec4 vFront;
#ifdef SEPARATE_SPECULAR
SHADE out vec4 vFrontSpec;
#endif
#ifdef TWO_SIDE
SHADE out vec4 vBack;
#ifdef SEPARATE_SPECULAR
SHADE out vec4 vBackSpec;
#endif
#endif
#ifdef TEXTURE
out vec4 vTexCoord;
#endif
#ifdef FOG
out float vFog;
#endif
#ifdef LINE_STIPPLE
#ifdef LAB_WEBGL
// GLSL ES 3.00 has no noperspective: s w and w, both perspective-corrected, divide back to s
// interpolated linearly in the window (ff.frag).
out vec2 vStipple;
#else
noperspective out float vStipple;  // counted in window pixels, so not perspective-corrected
#endif
#endif

void main() {
#ifdef CPU_INPUT
  gl_Position = aClip;
  vec3 eye = aEye, n = aNormal;
#else
  vec4 e = uModelView * vec4(aPosition, 1.0);
  gl_Position = uProjection * e;
  vec3 eye = e.xyz, n = uNormalMatrix * aNormal;
#endif
#ifdef NORMALIZE
  n = normalize(n);
#endif
  gl_PointSize = uPointSize;
#if defined(LIGHTING) && defined(PER_FRAGMENT)
  vEye = eye;
  vNormal = n;
#endif
#ifdef TEXTURE
  vTexCoord = aTexCoord;
#endif
#if defined(LINE_STIPPLE) && defined(LAB_WEBGL)
  vStipple = vec2(aStipple, 1.0) * gl_Position.w;
#elif defined(LINE_STIPPLE)
  vStipple = aStipple;
#endif
#ifdef FOG
  vFog = abs(eye.z);  // Mesa's fog coordinate: the eye-plane distance
#endif
  vec4 front = aColor, frontSpec = vec4(0.0), back = aColor, backSpec = vec4(0.0);
#if defined(LIGHTING) && !defined(PER_FRAGMENT)
  shade(false, eye, n, front, frontSpec);
#ifdef TWO_SIDE
  shade(true, eye, -n, back, backSpec);  // back faces: the back material, the normal reversed
#endif
#endif
  vFront = front;
#ifdef SEPARATE_SPECULAR
  vFrontSpec = frontSpec;
#endif
#ifdef TWO_SIDE
  vBack = back;
#ifdef SEPARATE_SPECULAR
  vBackSpec = backSpec;
#endif
#endif
}
