#version 330 core
// The fixed-function fragment stage, specialised per state: stipples (2.3.3, 2.3.4), per-fragment
// lighting (Phong, a modern extra), the texture environment (7.1), the colour sum, fog (6.3,
// formula 6.2) and the alpha test; blending, logic ops, the depth test and the colour mask are
// the same GL state in the core profile.
#if defined(LIGHTING) && defined(PER_FRAGMENT)
#include "common/ff_lighting.glsl"
#endif

#ifdef FLAT
#define SHADE flat
#else
#define SHADE smooth
#endif
#if defined(LIGHTING) && defined(PER_FRAGMENT)
in vec3 vEye, vNormal;
#endif
SHADE in vec4 vFront;
#ifdef SEPARATE_SPECULAR
SHADE in vec4 vFrontSpec;
#endif
#ifdef TWO_SIDE
SHADE in vec4 vBack;
#ifdef SEPARATE_SPECULAR
SHADE in vec4 vBackSpec;
#endif
#endif
#ifdef TEXTURE
in vec4 vTexCoord;
#endif
#ifdef FOG
in float vFog;
#endif
#ifdef LINE_STIPPLE
noperspective in float vStipple;
#endif

// glLineStipple(factor, pattern): fragment s along the line is drawn when bit floor(s / factor)
// mod 16 of the pattern is 1; bit 0 first.
uniform int uStippleFactor, uStipplePattern;
// glPolygonStipple: row y mod 32, bit x mod 32, in window coordinates.
uniform int uPolygonRows[32];
#if TEXTURE == 1
uniform sampler1D uTexture;
#elif TEXTURE == 2
uniform sampler2D uTexture;
#endif
uniform vec4 uEnvColor;                   // GL_TEXTURE_ENV_COLOR
uniform vec4 uFogColor;
uniform float uFogDensity, uFogStart, uFogEnd;
uniform float uAlphaRef;

out vec4 fragColor;

void main() {
#ifdef LINE_STIPPLE
  int s = int(floor(vStipple));
  if (((uStipplePattern >> ((s / uStippleFactor) % 16)) & 1) == 0) discard;
#endif
#ifdef POLYGON_STIPPLE
  if (((uPolygonRows[int(gl_FragCoord.y) % 32] >> (int(gl_FragCoord.x) % 32)) & 1) == 0) discard;
#endif
  vec4 primary, secondary;
#if defined(LIGHTING) && defined(PER_FRAGMENT)
  vec3 n = normalize(vNormal);
#ifdef TWO_SIDE
  if (!gl_FrontFacing) shade(true, vEye, -n, primary, secondary);
  else
#endif
  shade(false, vEye, n, primary, secondary);
#else
  primary = vFront;
  secondary = vec4(0.0);
#ifdef SEPARATE_SPECULAR
  secondary = vFrontSpec;
#endif
#ifdef TWO_SIDE
  if (!gl_FrontFacing) {
    primary = vBack;
#ifdef SEPARATE_SPECULAR
    secondary = vBackSpec;
#endif
  }
#endif
#endif
  vec4 c = primary;
#ifdef TEXTURE
  vec4 st = vTexCoord;
#ifdef CLAMP_S
  st.s = clamp(st.s, 0.0, 1.0);  // GL_CLAMP: the coordinate first, then the sampler's border / edge
#endif
#ifdef CLAMP_T
  st.t = clamp(st.t, 0.0, 1.0);
#endif
#if TEXTURE == 1
  vec4 t = texture(uTexture, st.s);
#else
  vec4 t = texture(uTexture, st.st);
#endif
#if ENV == 0x2100  // GL_MODULATE
  c = c * t;
#elif ENV == 0x1E01  // GL_REPLACE
  c = t;
#elif ENV == 0x2101  // GL_DECAL
  c = vec4(mix(c.rgb, t.rgb, t.a), c.a);
#elif ENV == 0x0BE2  // GL_BLEND
  c = vec4(mix(c.rgb, uEnvColor.rgb, t.rgb), c.a * t.a);
#elif ENV == 0x0104  // GL_ADD
  c = vec4(min(c.rgb + t.rgb, 1.0), c.a * t.a);
#endif
#endif
#ifdef SEPARATE_SPECULAR
  c = clamp(c + vec4(secondary.rgb, 0.0), 0.0, 1.0);  // the colour sum
#endif
#ifdef FOG  // formula 6.2: C = f Cf + (1 - f) Cfog
#if FOG == 0x2601
  float f = (uFogEnd - vFog) / (uFogEnd - uFogStart);
#elif FOG == 0x0800
  float f = exp(-uFogDensity * vFog);
#else
  float f = exp(-(uFogDensity * vFog) * (uFogDensity * vFog));
#endif
  c.rgb = mix(uFogColor.rgb, c.rgb, clamp(f, 0.0, 1.0));
#endif
#ifdef ALPHA_FUNC
#if ALPHA_FUNC == 0x0200
  discard;
#elif ALPHA_FUNC == 0x0201
  if (!(c.a < uAlphaRef)) discard;
#elif ALPHA_FUNC == 0x0202
  if (!(c.a == uAlphaRef)) discard;
#elif ALPHA_FUNC == 0x0203
  if (!(c.a <= uAlphaRef)) discard;
#elif ALPHA_FUNC == 0x0204
  if (!(c.a > uAlphaRef)) discard;
#elif ALPHA_FUNC == 0x0205
  if (!(c.a != uAlphaRef)) discard;
#elif ALPHA_FUNC == 0x0206
  if (!(c.a >= uAlphaRef)) discard;
#endif
#endif
  fragColor = c;
}
