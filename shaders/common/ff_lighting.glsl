// Formula 5.1 of the course (OpenGL 2.1, 2.14.1), specialised: the program is compiled for the
// lights that are on, each with its own constant flags (positional? spot? attenuated?), so the
// GLSL compiler drops every branch a light does not need. LIGHTS expands to one call of light()
// per enabled light (common/ff/modern.cpp writes it). Its CPU twin is common/lighting.cpp.
struct FFLight {
  vec4 ambient, diffuse, specular;
  vec4 position;       // eye coordinates; w = 0: a direction
  vec3 spotDirection;  // eye coordinates
  float spotExponent, spotCutoff;  // degrees
  float constantAttenuation, linearAttenuation, quadraticAttenuation;
};
struct FFMaterial {
  vec4 ambient, diffuse, specular, emission;
  float shininess;
};

#if NUM_LIGHTS > 0
uniform FFLight uLight[NUM_LIGHTS];
#endif
uniform vec4 uModelAmbient;  // GL_LIGHT_MODEL_AMBIENT

void light(int i, bool positional, bool spotted, bool attenuated, FFMaterial m, vec3 V, vec3 n,
           inout vec3 sum, inout vec3 spec) {
#if NUM_LIGHTS > 0
  vec3 VP;
  float attenuation = 1.0;
  if (positional) {  // a point light: 1 / (a0 + a1 d + a2 d^2)
    VP = uLight[i].position.xyz / uLight[i].position.w - V;
    float d = length(VP);
    VP /= d;
    if (attenuated)
      attenuation = 1.0 / (uLight[i].constantAttenuation + uLight[i].linearAttenuation * d +
                           uLight[i].quadraticAttenuation * d * d);
  } else {
    VP = normalize(uLight[i].position.xyz);
  }
  float spot = 1.0;
  if (spotted) {  // outside the cone: 0; inside: (v_obj . v_light)^a
    float s = dot(-VP, normalize(uLight[i].spotDirection));
    spot = s < cos(radians(uLight[i].spotCutoff)) ? 0.0
         : (uLight[i].spotExponent == 0.0 ? 1.0 : pow(max(s, 0.0), uLight[i].spotExponent));
  }
  float nDotL = dot(n, VP);
  vec3 term = uLight[i].ambient.rgb * m.ambient.rgb + max(nDotL, 0.0) * uLight[i].diffuse.rgb * m.diffuse.rgb;
  vec3 specular = vec3(0.0);
  if (nDotL > 0.0) {  // H = (L + V) / |L + V|, V = (0, 0, 1) for an infinite viewer
#ifdef LOCAL_VIEWER
    vec3 VE = normalize(-V);
#else
    vec3 VE = vec3(0.0, 0.0, 1.0);
#endif
    float nh = max(dot(n, normalize(VP + VE)), 0.0);
    float f = m.shininess == 0.0 ? 1.0 : pow(nh, m.shininess);  // pow(0, 0) is undefined in GLSL
    specular = f * uLight[i].specular.rgb * m.specular.rgb;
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
void shade(FFMaterial m, vec3 V, vec3 n, out vec4 primary, out vec4 secondary) {
  vec3 sum = m.emission.rgb + uModelAmbient.rgb * m.ambient.rgb;  // emission + global ambient
  vec3 spec = vec3(0.0);
  LIGHTS
  primary = vec4(clamp(sum, 0.0, 1.0), clamp(m.diffuse.a, 0.0, 1.0));  // GL clamps vertex colours
  secondary = vec4(clamp(spec, 0.0, 1.0), 0.0);
}
