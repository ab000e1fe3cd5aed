// Formula 5.1 of the course (OpenGL 2.1, section 2.14.1): the fixed-function lighting equation
// with GL's defaults, shared by lit.vert (per vertex, Gouraud) and lit.frag (per fragment, Phong).
// Its CPU twin is common/lighting.cpp.
struct Light {
  bool enabled;
  vec4 ambient, diffuse, specular;
  vec4 position;        // eye coordinates; w = 0: a direction
  vec3 spotDirection;   // eye coordinates
  float spotExponent, spotCutoff;  // degrees; 180: no spot
  float constantAttenuation, linearAttenuation, quadraticAttenuation;
};
struct Material {
  vec4 ambient, diffuse, specular, emission;
  float shininess;
};

uniform Light uLights[8];
uniform vec4 uModelAmbient;      // GL_LIGHT_MODEL_AMBIENT
uniform bool uLocalViewer;       // GL_LIGHT_MODEL_LOCAL_VIEWER
uniform bool uSeparateSpecular;  // GL_LIGHT_MODEL_COLOR_CONTROL = GL_SEPARATE_SPECULAR_COLOR

// V: the point in eye coordinates; n: its unit normal (reversed for a back face).
void shade(Material m, vec3 V, vec3 n, out vec4 primary, out vec4 secondary) {
  vec3 sum = m.emission.rgb + uModelAmbient.rgb * m.ambient.rgb;  // emission + global ambient
  vec3 spec = vec3(0.0);
  for (int i = 0; i < 8; ++i) {
    if (!uLights[i].enabled) continue;
    vec3 VP;
    float attenuation = 1.0;
    if (uLights[i].position.w != 0.0) {  // a point light: 1 / (a0 + a1 d + a2 d^2)
      VP = uLights[i].position.xyz / uLights[i].position.w - V;
      float d = length(VP);
      VP /= d;
      attenuation = 1.0 / (uLights[i].constantAttenuation + uLights[i].linearAttenuation * d +
                           uLights[i].quadraticAttenuation * d * d);
    } else {
      VP = normalize(uLights[i].position.xyz);
    }
    float spot = 1.0;
    if (uLights[i].spotCutoff != 180.0) {  // outside the cone: 0; inside: (v_obj . v_light)^a
      float s = dot(-VP, normalize(uLights[i].spotDirection));
      spot = s < cos(radians(uLights[i].spotCutoff)) ? 0.0
           : (uLights[i].spotExponent == 0.0 ? 1.0 : pow(max(s, 0.0), uLights[i].spotExponent));
    }
    float nDotL = dot(n, VP);
    vec3 term = uLights[i].ambient.rgb * m.ambient.rgb + max(nDotL, 0.0) * uLights[i].diffuse.rgb * m.diffuse.rgb;
    vec3 specular = vec3(0.0);
    if (nDotL > 0.0) {  // H = (L + V) / |L + V|, V = (0, 0, 1) for an infinite viewer
      vec3 VE = uLocalViewer ? normalize(-V) : vec3(0.0, 0.0, 1.0);
      float nh = max(dot(n, normalize(VP + VE)), 0.0);
      float f = m.shininess == 0.0 ? 1.0 : pow(nh, m.shininess);  // pow(0, 0) is undefined in GLSL
      specular = f * uLights[i].specular.rgb * m.specular.rgb;
    }
    sum += attenuation * spot * term;
    if (uSeparateSpecular) spec += attenuation * spot * specular;
    else sum += attenuation * spot * specular;
  }
  primary = vec4(clamp(sum, 0.0, 1.0), clamp(m.diffuse.a, 0.0, 1.0));  // GL clamps vertex colours
  secondary = vec4(clamp(spec, 0.0, 1.0), 0.0);
}
