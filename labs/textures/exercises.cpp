// The exercises and the worked example of chapter 7, computed by common/texture.
#include <cmath>
#include <cstdio>

#include "common/app/scene.hpp"
#include "common/i18n/i18n.hpp"
#include "common/math/texture.hpp"

namespace textures {

using namespace lab;

// A number as printf writes it with `format`: the worked steps keep the C locale's decimal point.
static std::string pf(const char* format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

LAB_EXERCISE("7.4.1", "What happens to a 1D texture when texture coordinates outside [0.0, 1.0] are given?") {
  Answer a;
  const int n = 8;
  Json table = Json::array();
  a.steps.push_back(tr("It depends on GL_TEXTURE_WRAP_S. For a texture of 8 texels and nearest filtering, the texel chosen:"));
  for (float s : {-0.3f, 0.5f, 1.3f, 2.7f}) {
    const int rep = tex::nearestIndex(tex::Repeat, s, n), clamp = tex::nearestIndex(tex::Clamp, s, n);
    a.steps.push_back(fill(tr("  s = {}:  GL_REPEAT -> texel {} (s - floor(s) = {});  GL_CLAMP -> texel {}"),
                           {pf("%4.1f", s), std::to_string(rep), pf("%.1f", s - std::floor(s)), std::to_string(clamp)}));
    table.push_back(Json{{"s", std::round(double(s) * 1000) / 1000}, {LAB_TEXT("repeat"), rep}, {LAB_TEXT("clamp"), clamp}});
  }
  a.steps.push_back(tr("GL_REPEAT (the default) ignores the integer part: the texture repeats along the primitive."));
  a.steps.push_back(tr("GL_CLAMP clamps s to [0, 1]: the end texels stretch to the ends (with GL_LINEAR, blended half with the border)."));
  a.steps.push_back(tr("(The scene texture1d shows both, and GL_CLAMP_TO_EDGE.)"));
  a.answer = Json{{LAB_TEXT("repeat"), LAB_TEXT("fractional part of s: the texture repeats")},
                  {LAB_TEXT("clamp"), LAB_TEXT("s clamped to [0, 1]: edge texels stretched")}, {LAB_TEXT("texel_for_s"), table}};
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
  a.steps.push_back(tr("An affine map s = a x + b y + c, t = d x + e y + f: three equations each, from the three points."));
  std::snprintf(b, sizeof b, "s = %g x + %g y + %g", r(m.m[0][0]), r(m.m[1][0]), r(m.m[2][0]));
  a.steps.push_back(b);
  std::snprintf(b, sizeof b, "t = %g x + %g y + %g", r(m.m[0][1]), r(m.m[1][1]), r(m.m[2][1]));
  a.steps.push_back(b);
  a.steps.push_back(fill(tr("At (10, 11): s = {}, t = {}."), {pf("%g", r(st.x)), pf("%g", r(st.y))}));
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
  a.steps.push_back(tr("Texture sides are powers of two: take l_T = 64, h_T = 32 (h_T / l_T = 1/2)."));
  a.steps.push_back(fill(tr("The content must have the rectangle's ratio: xi / l_T = 1/3, so xi = 64/3 = {} rows."), {pf("%.4g", xi)}));
  a.steps.push_back(fill(tr("Fill rows 0..{} ({} rows, enough for {}) with the content, the rest black."),
                         {std::to_string(rows - 1), std::to_string(rows), pf("%.4g", xi)}));
  a.steps.push_back(fill(tr("The top of the content is at t = xi / h_T = {} = 2/3."), {pf("%.4g", tTop)}));
  a.steps.push_back(tr("So (0,0) -> A, (1,0) -> B, (1,2/3) -> C, (0,2/3) -> D. (The notes round xi to 21, then fill 22 rows: 22 = ceil(21.33).)"));
  a.answer = Json{{LAB_TEXT("texture"), Json::array({lT, hT})}, {"xi", xi}, {LAB_TEXT("rows"), rows},
                  {LAB_TEXT("texcoords"), Json::array({Json::array({0, 0}), Json::array({1, 0}), Json::array({1, tTop}), Json::array({0, tTop})})}};
  return a;
}

}  // namespace textures
