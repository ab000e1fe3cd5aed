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
#if defined(LINE_STIPPLE) && defined(LAB_WEBGL)
in vec2 vStipple;  // (s w, w): ff.vert
#elif defined(LINE_STIPPLE)
noperspective in float vStipple;
#endif

// glLineStipple(factor, pattern): fragment s along the line is drawn when bit floor(s / factor)
// mod 16 of the pattern is 1; bit 0 first.
uniform int uStippleFactor, uStipplePattern;
// glPolygonStipple: row y mod 32, bit x mod 32, in window coordinates.
uniform int uPolygonRows[32];
#ifdef TEXTURE  // (GLSL ES, WebGL 2's, has no 0 for an undefined name in #if)
#if TEXTURE == 1 && !defined(LAB_WEBGL)
uniform sampler1D uTexture;
#else  // 2D; in WebGL 2 a 1D texture too, as an N x 1 one
uniform sampler2D uTexture;
#endif
#endif
#if defined(BORDER_S) || defined(BORDER_T)
// WebGL 2 has no border colour: where it shows (GL_CLAMP_TO_BORDER; GL_CLAMP with a linear
// filter), the texels of level 0 are fetched and filtered here, a texel beyond the image on a
// border axis being the border colour (GL 3.3, 3.8.8 and 3.8.11); the other axis wraps as its
// mode says. (Level 0 alone: a border with mipmapped minification is not reproduced.)
uniform vec4 uBorderColor;
int wrapTexel(int i, int n, int mode) {
  if (mode == 0x2901) return ((i % n) + n) % n;  // GL_REPEAT
  if (mode == 0x8370) {                          // GL_MIRRORED_REPEAT
    int m = ((i % (2 * n)) + 2 * n) % (2 * n);
    return m < n ? m : 2 * n - 1 - m;
  }
  return clamp(i, 0, n - 1);                     // GL_CLAMP_TO_EDGE
}
vec4 texelAt(ivec2 ij, ivec2 n) {
#ifdef BORDER_S
  if (ij.x < 0 || ij.x >= n.x) return uBorderColor;
#else
  ij.x = wrapTexel(ij.x, n.x, WRAP_S);
#endif
#ifdef BORDER_T
  if (ij.y < 0 || ij.y >= n.y) return uBorderColor;
#else
  ij.y = wrapTexel(ij.y, n.y, WRAP_T);
#endif
  return texelFetch(uTexture, ij, 0);
}
vec4 sampleWithBorder(vec2 st) {
  ivec2 n = textureSize(uTexture, 0);
#ifdef LINEAR_FILTER  // the four nearest texel centres, weighted by the fractions
  vec2 u = st * vec2(n) - 0.5;
  ivec2 i = ivec2(floor(u));
  vec2 a = fract(u);
  return mix(mix(texelAt(i, n), texelAt(i + ivec2(1, 0), n), a.x),
             mix(texelAt(i + ivec2(0, 1), n), texelAt(i + ivec2(1, 1), n), a.x), a.y);
#else  // GL_NEAREST: the texel the coordinate falls in
  return texelAt(ivec2(floor(st * vec2(n))), n);
#endif
}
#endif
#ifdef SRC_FACTOR
uniform vec4 uSrcFactor;  // WebGL 2: the source's constant blend factor (modern_programs.cpp)
#endif
#ifdef LOGIC_OP
uniform sampler2D uDest;  // WebGL 2: the framebuffer before this draw, for the logic op
#endif
uniform vec4 uEnvColor;                   // GL_TEXTURE_ENV_COLOR
uniform vec4 uFogColor;
uniform float uFogDensity, uFogStart, uFogEnd;
uniform float uAlphaRef;

out vec4 fragColor;

void main() {
#ifdef LINE_STIPPLE
#ifdef LAB_WEBGL
  int s = int(floor(vStipple.x / vStipple.y));
#else
  int s = int(floor(vStipple));
#endif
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
#if (defined(BORDER_S) || defined(BORDER_T)) && TEXTURE == 1
  vec4 t = sampleWithBorder(vec2(st.s, 0.5));
#elif defined(BORDER_S) || defined(BORDER_T)
  vec4 t = sampleWithBorder(st.st);
#elif TEXTURE == 1 && defined(LAB_WEBGL)
  vec4 t = texture(uTexture, vec2(st.s, 0.5));
#elif TEXTURE == 1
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
#ifdef SRC_FACTOR
  c.rgb *= uSrcFactor.rgb;  // the blender then takes the source with GL_ONE
#endif
#ifdef LOGIC_OP
  // glLogicOp (GL 3.3, 4.1.11): bitwise on the framebuffer's 8-bit values, source s and
  // destination d; WebGL 2 has no logic ops, so the destination is read here.
  uvec4 s8 = uvec4(round(clamp(c, 0.0, 1.0) * 255.0));
  uvec4 d8 = uvec4(round(texelFetch(uDest, ivec2(gl_FragCoord.xy), 0) * 255.0));
#if LOGIC_OP == 0x1500
  uvec4 r = uvec4(0u);       // GL_CLEAR
#elif LOGIC_OP == 0x1501
  uvec4 r = s8 & d8;         // GL_AND
#elif LOGIC_OP == 0x1502
  uvec4 r = s8 & ~d8;        // GL_AND_REVERSE
#elif LOGIC_OP == 0x1503
  uvec4 r = s8;              // GL_COPY
#elif LOGIC_OP == 0x1504
  uvec4 r = ~s8 & d8;        // GL_AND_INVERTED
#elif LOGIC_OP == 0x1505
  uvec4 r = d8;              // GL_NOOP
#elif LOGIC_OP == 0x1506
  uvec4 r = s8 ^ d8;         // GL_XOR
#elif LOGIC_OP == 0x1507
  uvec4 r = s8 | d8;         // GL_OR
#elif LOGIC_OP == 0x1508
  uvec4 r = ~(s8 | d8);      // GL_NOR
#elif LOGIC_OP == 0x1509
  uvec4 r = ~(s8 ^ d8);      // GL_EQUIV
#elif LOGIC_OP == 0x150A
  uvec4 r = ~d8;             // GL_INVERT
#elif LOGIC_OP == 0x150B
  uvec4 r = s8 | ~d8;        // GL_OR_REVERSE
#elif LOGIC_OP == 0x150C
  uvec4 r = ~s8;             // GL_COPY_INVERTED
#elif LOGIC_OP == 0x150D
  uvec4 r = ~s8 | d8;        // GL_OR_INVERTED
#elif LOGIC_OP == 0x150E
  uvec4 r = ~(s8 & d8);      // GL_NAND
#else
  uvec4 r = uvec4(255u);     // GL_SET
#endif
  c = vec4(r & uvec4(255u)) / 255.0;
#endif
  fragColor = c;
}
