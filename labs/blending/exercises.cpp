// Chapter 6's blending exercise (6.4.1), computed by common/math/blend.
#include "common/app/scene.hpp"
#include "common/i18n/i18n.hpp"
#include "common/math/blend.hpp"
#include "common/math/projective.hpp"

namespace blending {

using namespace lab;
using lab::proj::num;

LAB_EXERCISE("6.4.1", "With glBlendFunc (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), a green square then a red one are drawn, both with alpha 0.5, over the background (0, 0, 0, 1). What RGB is in the overlap?") {
  blend::Func f{0x0302, 0x0303, 0x0302, 0x0303, 0x8006, {}};  // GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD
  const glm::vec4 D0(0, 0, 0, 1), green(0, 1, 0, 0.5f), red(1, 0, 0, 0.5f);
  const glm::vec4 D1 = blend::blend(f, green, D0), D2 = blend::blend(f, red, D1);
  auto v = [](const glm::vec4& c) { return "(" + num(c.r, 3) + ", " + num(c.g, 3) + ", " + num(c.b, 3) + ", " + num(c.a, 3) + ")"; };
  Answer a;
  a.steps.push_back(tr("Formula 6.1: phi = Fs S + Fd D, with Fs = (As, As, As, As) and Fd = (1 - As, ...), then clamped."));
  a.steps.push_back(fill(tr("Green over the background: 0.5 (0, 1, 0, 0.5) + 0.5 (0, 0, 0, 1) = {}."), {v(D1)}));
  a.steps.push_back(fill(tr("Red over that: 0.5 (1, 0, 0, 0.5) + 0.5 {} = {}."), {v(D1), v(D2)}));
  const blend::Pixel p = blend::blendPixel(f, red, blend::blendPixel(f, green, blend::toPixel(D0)));
  a.steps.push_back(fill(tr("RGB in the overlap: (0.5, 0.25, 0) (in an 8-bit framebuffer: 0.5 is stored as 128, so ({}, {}, {}) / 255; "
                            "`blending --scene exercise` shows it)."),
                         {std::to_string(p.r), std::to_string(p.g), std::to_string(p.b)}));
  a.answer = Json{{"rgb", Json::array({double(D2.r), double(D2.g), double(D2.b)})}, {"alpha", double(D2.a)},
                  {LAB_TEXT("stored"), Json::array({int(p.r), int(p.g), int(p.b)})}};
  return a;
}

}  // namespace blending
