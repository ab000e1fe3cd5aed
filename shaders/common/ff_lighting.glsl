// Formula 5.1 of the course (OpenGL 2.1, 2.14.1), specialised: the program is compiled for the
// lights that are on, each with its own constant flags (positional? spot? attenuated?), so the
// GLSL compiler drops every branch a light does not need. LIGHTS expands to one call of light()
// per enabled light (common/ff/modern.cpp writes it). As in Mesa's own fixed-function programs,
// what does not vary per vertex is computed once on the CPU: the products of the light's and
// the material's colours, emission + global ambient, the unit direction and half vector of a
// directional light, the cosine of the spot cutoff. Its CPU twin is common/math/lighting.cpp.
struct FFLight {
  vec4 position;       // eye coordinates (a point light: w != 0)
  vec3 direction;      // a directional light: unit vector towards it (VP)
  vec3 halfVector;     // a directional light, infinite viewer: unit (VP + (0, 0, 1))
  vec3 spotDirection;  // unit, eye coordinates
  float spotExponent, spotCosCutoff;
  vec3 attenuation;    // constant, linear, quadratic
};
struct FFProducts {    // light colour x material colour, for one face
  vec3 ambient, diffuse, specular;
};
struct FFFace {
  vec3 scene;          // emission + global ambient x material ambient
  float alpha;         // the material's diffuse alpha
  float shininess;
};

#if NUM_LIGHTS > 0
uniform FFLight uLight[NUM_LIGHTS];
uniform FFProducts uFrontProducts[NUM_LIGHTS], uBackProducts[NUM_LIGHTS];
#endif
uniform FFFace uFrontFace, uBackFace;

void light(int i, bool positional, bool spotted, bool attenuated, bool back, vec3 V, vec3 n, inout vec3 sum,
           inout vec3 spec) {
#if NUM_LIGHTS > 0
  vec3 VP;
  float attenuation = 1.0;
  if (positional) {  // a point light: 1 / (a0 + a1 d + a2 d^2)
    VP = uLight[i].position.xyz / uLight[i].position.w - V;
    float d = length(VP);
    VP /= d;
    if (attenuated) attenuation = 1.0 / dot(uLight[i].attenuation, vec3(1.0, d, d * d));
  } else {
    VP = uLight[i].direction;
  }
  float spot = 1.0;
  if (spotted) {  // outside the cone: 0; inside: (v_obj . v_light)^a
    float s = dot(-VP, uLight[i].spotDirection);
    spot = s < uLight[i].spotCosCutoff ? 0.0
         : (uLight[i].spotExponent == 0.0 ? 1.0 : pow(max(s, 0.0), uLight[i].spotExponent));
  }
  FFProducts p = uFrontProducts[i];  // (GLSL ES has no ?: between structures)
  if (back) p = uBackProducts[i];
  float shininess = back ? uBackFace.shininess : uFrontFace.shininess;
  float nDotL = dot(n, VP);
  vec3 term = p.ambient + max(nDotL, 0.0) * p.diffuse;
  vec3 specular = vec3(0.0);
  if (nDotL > 0.0) {  // H = (L + V) / |L + V|, V = (0, 0, 1) for an infinite viewer
#ifdef LOCAL_VIEWER
    vec3 H = normalize(VP + normalize(-V));
#else
    vec3 H = positional ? normalize(VP + vec3(0.0, 0.0, 1.0)) : uLight[i].halfVector;
#endif
    float nh = max(dot(n, H), 0.0);
    float f = shininess == 0.0 ? 1.0 : pow(nh, shininess);  // pow(0, 0) is undefined in GLSL
    specular = f * p.specular;
  }
  sum += attenuation * spot * term;
#ifdef SEPARATE_SPECULAR
  spec += attenuation * spot * specular;
#else
  sum += attenuation * spot * specular;
#endif
#endif
}

// V: the point in eye coordinates; n: its normal (reversed for a back face).
void shade(bool back, vec3 V, vec3 n, out vec4 primary, out vec4 secondary) {
  vec3 sum = back ? uBackFace.scene : uFrontFace.scene;
  vec3 spec = vec3(0.0);
  LIGHTS
  primary = vec4(clamp(sum, 0.0, 1.0), clamp(back ? uBackFace.alpha : uFrontFace.alpha, 0.0, 1.0));
  secondary = vec4(clamp(spec, 0.0, 1.0), 0.0);
}
