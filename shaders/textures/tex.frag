#version 330 core
// GL_MODULATE: the fragment colour times the texel. GL_CLAMP, gone from the core profile, is
// rebuilt here: the coordinate is clamped to [0, 1] first, and the sampler clamps to the
// border (linear filters: at the edge half the border colour blends in, as GL_CLAMP did) or to
// the edge (nearest: the edge texel).
in vec2 vTexCoord;
in vec4 vColor;

uniform bool uOneD;
uniform sampler1D uTexture1D;
uniform sampler2D uTexture2D;
uniform bvec2 uClamp;  // GL_CLAMP on s, t

out vec4 fragColor;

void main() {
  vec2 st = vTexCoord;
  if (uClamp.x) st.x = clamp(st.x, 0.0, 1.0);
  if (uClamp.y) st.y = clamp(st.y, 0.0, 1.0);
  vec4 texel = uOneD ? texture(uTexture1D, st.x) : texture(uTexture2D, st);
  fragColor = vColor * texel;
}
