// The exercises and the worked example of chapter 7, computed by common/texture.
#include <cmath>
#include <cstdio>

#include "common/app/scene.hpp"
#include "common/math/texture.hpp"

namespace textures {

using namespace lab;

LAB_EXERCISE("7.4.1", "What happens to a 1D texture when texture coordinates outside [0.0, 1.0] are given?") {
  Answer a;
  const int n = 8;
  Json table = Json::array();
  a.steps.push_back("It depends on GL_TEXTURE_WRAP_S. For a texture of 8 texels and nearest filtering, the texel chosen:");
  for (float s : {-0.3f, 0.5f, 1.3f, 2.7f}) {
    const int rep = tex::nearestIndex(tex::Repeat, s, n), clamp = tex::nearestIndex(tex::Clamp, s, n);
    char b[160];
    std::snprintf(b, sizeof b, "  s = %4.1f:  GL_REPEAT -> texel %d (s - floor(s) = %.1f);  GL_CLAMP -> texel %d", double(s), rep,
                  double(s - std::floor(s)), clamp);
    a.steps.push_back(b);
    table.push_back(Json{{"s", std::round(double(s) * 1000) / 1000}, {"repeat", rep}, {"clamp", clamp}});
  }
  a.steps.push_back("GL_REPEAT (the default) ignores the integer part: the texture repeats along the primitive.");
  a.steps.push_back("GL_CLAMP clamps s to [0, 1]: the end texels stretch to the ends (with GL_LINEAR, blended half with the border).");
  a.steps.push_back("(The scene texture1d shows both, and GL_CLAMP_TO_EDGE.)");
  a.answer = Json{{"repeat", "fractional part of s: the texture repeats"},
                  {"clamp", "s clamped to [0, 1]: edge texels stretched"}, {"texel_for_s", table}};
  return a;
}

LAB_EXERCISE("7.4.2", "The model points (8, 7), (6, 11), (13, 13) get texture coordinates (0.2, 0.4), (0.6, 0.8), (0.2, 0.2). What are the texture coordinates of the point (10, 11)?") {
  const glm::dvec2 model[3] = {{8, 7}, {6, 11}, {13, 13}}, tex[3] = {{0.2, 0.4}, {0.6, 0.8}, {0.2, 0.2}};
  tex::Affine2 m;
  tex::affineFromPoints(model, tex, m);
  const glm::dvec2 st = m({10, 11});
  auto r = [](double v) { return std::round(v * 1e9) / 1e9; };
  Answer a;
  char b[200];
  a.steps.push_back("An affine map s = a x + b y + c, t = d x + e y + f: three equations each, from the three points.");
  std::snprintf(b, sizeof b, "s = %g x + %g y + %g", r(m.m[0][0]), r(m.m[1][0]), r(m.m[2][0]));
  a.steps.push_back(b);
  std::snprintf(b, sizeof b, "t = %g x + %g y + %g", r(m.m[0][1]), r(m.m[1][1]), r(m.m[2][1]));
  a.steps.push_back(b);
  std::snprintf(b, sizeof b, "At (10, 11): s = %g, t = %g.", r(st.x), r(st.y));
  a.steps.push_back(b);
  a.answer = Json::array({r(st.x), r(st.y)});
  return a;
}

LAB_EXAMPLE("7.3.3", "How can a texture cover a rectangle ABCD with sides in ratio 1:3 as well as possible, without distortion?") {
  // The notes take h_T / l_T = 1/2 (a ratio of powers of two near 1/3) and fill part of it.
  const int lT = 64, hT = 32;
  const double xi = lT / 3.0;
  const int rows = int(std::ceil(xi));
  const double tTop = xi / hT;
  Answer a;
  char b[200];
  a.steps.push_back("Texture sides are powers of two: take l_T = 64, h_T = 32 (h_T / l_T = 1/2).");
  std::snprintf(b, sizeof b, "The content must have the rectangle's ratio: xi / l_T = 1/3, so xi = 64/3 = %.4g rows.", xi);
  a.steps.push_back(b);
  std::snprintf(b, sizeof b, "Fill rows 0..%d (%d rows, enough for %.4g) with the content, the rest black.", rows - 1, rows, xi);
  a.steps.push_back(b);
  std::snprintf(b, sizeof b, "The top of the content is at t = xi / h_T = %.4g = 2/3.", tTop);
  a.steps.push_back(b);
  a.steps.push_back("So (0,0) -> A, (1,0) -> B, (1,2/3) -> C, (0,2/3) -> D. (The notes round xi to 21, then fill 22 rows: 22 = ceil(21.33).)");
  a.answer = Json{{"texture", Json::array({lT, hT})}, {"xi", xi}, {"rows", rows},
                  {"texcoords", Json::array({Json::array({0, 0}), Json::array({1, 0}), Json::array({1, tTop}), Json::array({0, tTop})})}};
  return a;
}

}  // namespace textures
