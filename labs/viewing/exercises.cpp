// Chapter 4's exercises (4.3.1-4.3.4), computed by common/math/viewing.
#include <cmath>
#include <cstdio>

#include "common/app/scene.hpp"
#include "common/i18n/i18n.hpp"
#include "common/math/projective.hpp"
#include "common/math/viewing.hpp"

namespace viewing {

using namespace lab;
using lab::proj::num;

namespace {

std::string str(const glm::dvec3& v) { return "(" + num(v.x, 4) + ", " + num(v.y, 4) + ", " + num(v.z, 4) + ")"; }
Json json(const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); }
std::string rows(const glm::dmat4& m) {
  std::string s;
  for (const std::string& r : lab::proj::rows(m, 4)) s += (s.empty() ? "" : "\n") + r;
  return s;
}

}  // namespace

LAB_EXERCISE("4.3.1", "After gluLookAt (1, 1, 1, 2, 1, 1, 0, 1, 0), find the unit vector that gives the vertical of the viewing plane.") {
  const glm::dvec3 P0(1, 1, 1), Pref(2, 1, 1), V(0, 1, 0);
  const view::ViewFrame f = view::lookAtFrame(P0, Pref, V);
  Answer a;
  a.steps.push_back(tr("The notes' question reads 'the unit vector that directs the unit vector of the viewing plane': the vertical "
                       "of the viewing plane is v, the second axis of the frame (u, v, n) of 4.1."));
  a.steps.push_back("N = P0 - Pref = (1, 1, 1) - (2, 1, 1) = " + str(f.N) + "; n = N / |N| = " + str(f.n) + ".");
  a.steps.push_back(fill(tr("u = V x n / |V x n| = (0, 1, 0) x (-1, 0, 0) / 1 = {} (here |V| = 1 and V is perpendicular "
                            "to N, so the notes' V x n / |V| gives the same)."),
                         {str(f.u)}));
  a.steps.push_back("v = n x u = (-1, 0, 0) x (0, 0, 1) = " + str(f.v) + ".");
  a.steps.push_back(tr("V = (0, 1, 0) already lies in the viewing plane (V . N = 0), so v = V / |V| = (0, 1, 0), as 4.1 says."));
  a.answer = Json{{"v", json(f.v)}, {"n", json(f.n)}, {"u", json(f.u)}};
  return a;
}

LAB_EXERCISE("4.3.2", "What are gluLookAt's default values for the vertical of the viewing plane?") {
  // The defaults of 4.1: the viewing frame GL starts with (the modelview is the identity).
  const glm::dvec3 P0(0, 0, 0), Pref(0, 0, -1), V(0, 1, 0);
  const view::ViewFrame f = view::lookAtFrame(P0, Pref, V);
  Answer a;
  a.steps.push_back(tr("4.1: the defaults are P0 = (0, 0, 0), Pref = (0, 0, -1), V = (0, 1, 0)."));
  a.steps.push_back(fill(tr("With them N = (0, 0, 1), and the frame is u = {}, v = {}, n = {}: the world's own axes, so R T is the "
                            "identity (the modelview GL starts with)."),
                         {str(f.u), str(f.v), str(f.n)}));
  a.answer = json(V);
  return a;
}

LAB_EXERCISE("4.3.3", "glOrtho (10, 30, 20, 40, 5, 10) is called: find the sum of the elements on its matrix's main diagonal.") {
  const glm::dmat4 m = view::ortho(10, 30, 20, 40, 5, 10);
  Answer a;
  a.steps.push_back(tr("Matrix (4.1) with xwmin = 10, xwmax = 30, ywmin = 20, ywmax = 40, z_near = -dnear = -5, z_far = -dfar = -10:"));
  a.steps.push_back(rows(m));
  a.steps.push_back(tr("2 / (30 - 10) = 0.1; 2 / (40 - 20) = 0.1; -2 / (z_near - z_far) = -2 / (-5 + 10) = -0.4; and 1."));
  const double trace = m[0][0] + m[1][1] + m[2][2] + m[3][3];
  a.steps.push_back(fill(tr("Trace = 0.1 + 0.1 - 0.4 + 1 = {}."), {num(trace, 4)}));
  a.answer = trace;
  return a;
}

LAB_EXERCISE("4.3.4", "Why does glFrustum need six parameters and gluPerspective only four?") {
  // Derive glFrustum's arguments from gluPerspective's, for the scene's own numbers.
  const double theta = 50, aspect = 4.0 / 3.0, n = 1, f = 30;
  const view::FrustumArgs fr = view::perspectiveFrustum(theta, aspect, n, f);
  const glm::dmat4 p = view::perspective(theta, aspect, n, f), q = view::frustum(fr.left, fr.right, fr.bottom, fr.top, fr.zNear, fr.zFar);
  double diff = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) diff = std::max(diff, std::fabs(p[c][r] - q[c][r]));
  Answer a;
  a.steps.push_back(tr("glFrustum (xwmin, xwmax, ywmin, ywmax, dnear, dfar) describes any truncated pyramid with its apex at the eye: "
                       "the near rectangle may sit anywhere in the near plane (an asymmetric frustum), so it takes 4 numbers, plus 2 "
                       "for the near and far planes."));
  a.steps.push_back(tr("gluPerspective (theta, aspect, dnear, dfar) only makes symmetric frustums, centred on the line of sight: "
                       "xwmin = -xwmax and ywmin = -ywmax, so two of the six are fixed, and the other two are given as an angle and "
                       "a ratio:"));
  a.steps.push_back("ywmax = dnear tan (theta / 2), ywmin = -ywmax, xwmax = aspect ywmax, xwmin = -xwmax.");
  char s[240];
  std::snprintf(s, sizeof s, "gluPerspective (50, 4/3, 1, 30): ywmax = tan 25 = %s, xwmax = %s: glFrustum (%s, %s, %s, %s, 1, 30).",
                num(fr.top, 4).c_str(), num(fr.right, 4).c_str(), num(fr.left, 4).c_str(), num(fr.right, 4).c_str(),
                num(fr.bottom, 4).c_str(), num(fr.top, 4).c_str());
  a.steps.push_back(fill(tr("For {}"), {s}));
  std::snprintf(s, sizeof s, "%.1e", diff);
  a.steps.push_back(fill(tr("The two matrices agree (largest difference {})."), {s}));
  a.answer = Json{{LAB_TEXT("frustum_parameters"), 6}, {LAB_TEXT("perspective_parameters"), 4}, {LAB_TEXT("fixed_by_symmetry"), 2},
                  {LAB_TEXT("example_frustum"), Json::array({fr.left, fr.right, fr.bottom, fr.top, fr.zNear, fr.zFar})}};
  return a;
}

}  // namespace viewing
