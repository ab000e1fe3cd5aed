// Chapter 6's fog exercise (6.4.2), computed by common/math/blend's lab::fog.
#include <cmath>

#include "common/app/scene.hpp"
#include "common/i18n/i18n.hpp"
#include "common/math/blend.hpp"
#include "common/math/projective.hpp"

namespace fogscenes {

using namespace lab;
using lab::proj::num;

LAB_EXERCISE("6.4.2", "What is the default value of the fog factor f at z = 3?") {
  const double f = fog::factor(0x0800, 3, 1, 0, 1);  // GL_EXP, density 1 (start 0, end 1 unused)
  Answer a;
  a.steps.push_back(tr("The defaults of glFog: GL_FOG_MODE = GL_EXP, GL_FOG_DENSITY = 1 (start 0, end 1 and colour (0, 0, 0, 0) "
                       "do not enter GL_EXP)."));
  a.steps.push_back("GL_EXP: f = e^(-density z) = e^(-1 * 3) = e^-3.");
  a.steps.push_back(fill(tr("f = {} (already in [0, 1]: no clamping); so C = 0.0498 Ci + 0.9502 Cf: at z = 3 the "
                            "default fog has almost replaced the colour."),
                         {num(f, 6)}));
  a.answer = f;
  return a;
}

}  // namespace fogscenes
