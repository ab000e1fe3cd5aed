// Course 8.2.1's examples and 8.3's exercises, exactly (fractions), by common/math/bezier: the
// Bernstein form and de Casteljau both, each step as a student writes it.
#include <cmath>

#include "common/app/scene.hpp"
#include "common/i18n/i18n.hpp"
#include "common/math/bezier.hpp"
#include "common/math/projective.hpp"

namespace bezier {

using namespace lab;
using lab::proj::Rational;
using Q = Rational;
namespace bz = lab::bezier;

namespace {

std::string pt(const bz::Point<Q>& p) {
  std::string s = "(";
  for (size_t k = 0; k < p.size(); ++k) s += (k ? ", " : "") + p[k].str();
  return s + ")";
}
Json json(const bz::Point<Q>& p) {
  Json j = Json::array();
  for (const Q& x : p) j.push_back(x.value());
  return j;
}

// b(t) by (8.2), written out term by term.
std::string bernsteinSteps(const bz::Polygon<Q>& b, const Q& t) {
  const int n = int(b.size()) - 1;
  std::string s = "b(" + t.str() + ") =";
  for (int i = 0; i <= n; ++i)
    s += std::string(i ? " +" : "") + " B_" + std::to_string(i) + "^" + std::to_string(n) + "(" + t.str() + ") " + pt(b[size_t(i)]);
  s += " =";
  for (int i = 0; i <= n; ++i) s += std::string(i ? " +" : "") + " " + bz::bernstein(n, i, t).str() + " " + pt(b[size_t(i)]);
  return s + " = " + pt(bz::curve(b, t));
}

// The de Casteljau table: every b_i^r(t).
void casteljauSteps(const bz::Polygon<Q>& b, const Q& t, std::vector<std::string>& steps) {
  const auto levels = bz::casteljau(b, t);
  const Q s = Q(1) - t;
  for (size_t r = 1; r < levels.size(); ++r)
    for (size_t i = 0; i < levels[r].size(); ++i)
      steps.push_back("b_" + std::to_string(i) + "^" + std::to_string(r) + "(" + t.str() + ") = " + s.str() + " " + pt(levels[r - 1][i]) +
                      " + " + t.str() + " " + pt(levels[r - 1][i + 1]) + " = " + pt(levels[r][i]));
}

}  // namespace

LAB_EXAMPLE("8.2.1-curve", "The control polygon b0 = (1, 0), b1 = (1, 1), b2 = (0, 2): the curve in Bernstein form, b(1/3) and b(1/4).") {
  Answer a;
  const bz::Polygon<Q> b{{1, 0}, {1, 1}, {0, 2}};
  a.steps.push_back("n = 2: B_0^2 = (1 - t)^2, B_1^2 = 2 t (1 - t), B_2^2 = t^2.");
  a.steps.push_back("b(t) = (1 - t)^2 (1, 0) + 2t(1 - t) (1, 1) + t^2 (0, 2) = (1 - 2t + t^2 + 2t - 2t^2, 2t - 2t^2 + 2t^2) = (1 - t^2, 2t).");
  // check the closed form against (8.2) at several t
  bool same = true;
  for (int k = 0; k <= 12; ++k) {
    const Q t(k, 12);
    same = same && bz::curve(b, t) == bz::Point<Q>{Q(1) - t * t, Q(2) * t};
  }
  a.steps.push_back((same ? tr("Checked: (1 - t^2, 2t) equals (8.2) at t = 0, 1/12, ..., 1: yes.")
                            : tr("Checked: (1 - t^2, 2t) equals (8.2) at t = 0, 1/12, ..., 1: NO.")));
  a.steps.push_back(bernsteinSteps(b, Q(1, 3)));
  a.steps.push_back(bernsteinSteps(b, Q(1, 4)));
  a.steps.push_back(tr("The notes print b(1/3) = (8/9, 2/3) and b(1/4) = (15/16, 1/2): the same."));
  Json j = Json::object();
  j[LAB_TEXT("form")] = "(1 - t^2, 2t)";
  j["b(1/3)"] = json(bz::curve(b, Q(1, 3)));
  j["b(1/4)"] = json(bz::curve(b, Q(1, 4)));
  j[LAB_TEXT("closed_form_checked")] = same;
  a.answer = j;
  return a;
}

LAB_EXAMPLE("8.2.1-surface", "The bilinear net b00 = (0, 0, 0), b01 = (1, 0, 0), b10 = (0, 1, 0), b11 = (1, 1, 1): s(u, v) by the product of the matrices.") {
  Answer a;
  const bz::Net<Q> net{{{0, 0, 0}, {1, 0, 0}}, {{0, 1, 0}, {1, 1, 1}}};
  a.steps.push_back("m = n = 1: s(u, v) = (1 - u, u) [b00 b01; b10 b11] (1 - v, v)^T.");
  a.steps.push_back(tr("The right product first: [b00 b01] (1 - v, v)^T = (1 - v)(0, 0, 0) + v (1, 0, 0) = (v, 0, 0); "
                       "[b10 b11] (1 - v, v)^T = (1 - v)(0, 1, 0) + v (1, 1, 1) = (v, 1, v)."));
  a.steps.push_back(tr("Then (1 - u) (v, 0, 0) + u (v, 1, v) = (v, u, uv)."));
  bool same = true;
  for (int i = 0; i <= 6; ++i)
    for (int k = 0; k <= 6; ++k) {
      const Q u(i, 6), v(k, 6);
      same = same && bz::surface(net, u, v) == bz::Point<Q>{v, u, u * v} && bz::surfaceCasteljau(net, u, v) == bz::surface(net, u, v);
    }
  a.steps.push_back((same ? tr("Checked against the double sum and against de Casteljau on a 7 x 7 grid of (u, v): equal.")
                            : tr("Checked against the double sum and against de Casteljau on a 7 x 7 grid of (u, v): NOT equal.")));
  a.steps.push_back(fill(tr("For example s(1/2, 1/3) = {} = (1/3, 1/2, 1/6)."), {pt(bz::surface(net, Q(1, 2), Q(1, 3)))}));
  Json j = Json::object();
  j[LAB_TEXT("form")] = "(v, u, uv)";
  j["s(1/2,1/3)"] = json(bz::surface(net, Q(1, 2), Q(1, 3)));
  j[LAB_TEXT("checked")] = same;
  a.answer = j;
  return a;
}

LAB_EXERCISE("8.3.1", "The control polygon b0 = (1, 1), b2 = (2, 0), b3 = (0, 0): compute b(1/3) and decide whether (1, 1/3) is on the curve.") {
  Answer a;
  const bz::Polygon<Q> b{{1, 1}, {2, 0}, {0, 0}};
  a.steps.push_back(tr("The notes name the points b0, b2, b3, but a polygon of three points is a quadratic's b0, b1, b2: "
                       "b0 = (1, 1), b1 = (2, 0), b2 = (0, 0), n = 2."));
  a.steps.push_back("b(t) = (1 - t)^2 (1, 1) + 2t(1 - t) (2, 0) + t^2 (0, 0) = ((1 - t)^2 + 4t(1 - t), (1 - t)^2) = (1 + 2t - 3t^2, (1 - t)^2).");
  a.steps.push_back(bernsteinSteps(b, Q(1, 3)));
  casteljauSteps(b, Q(1, 3), a.steps);
  a.steps.push_back(tr("(1, 1/3) on the curve needs y = (1 - t)^2 = 1/3 with t in [0, 1]: 1 - t = 1/sqrt(3), t = 1 - 1/sqrt(3) ~ 0.42265 "
                       "(the other root, 1 + 1/sqrt(3), is outside [0, 1])."));
  const double t = 1 - 1 / std::sqrt(3.0), x = 1 + 2 * t - 3 * t * t;
  a.steps.push_back(fill(tr("There x = 1 + 2t - 3t^2 = 4/sqrt(3) - 1 ~ {} != 1, so (1, 1/3) is not on the curve."), {lab::proj::num(x, 5)}));
  a.steps.push_back(tr("(Equally: x = 1 means 2t - 3t^2 = 0, t = 0 or t = 2/3, where y = 1 or 1/9, never 1/3.)"));
  Json j = Json::object();
  j["b(1/3)"] = json(bz::curve(b, Q(1, 3)));
  j[LAB_TEXT("on_curve")] = false;
  j[LAB_TEXT("t_for_y")] = t;
  j[LAB_TEXT("x_there")] = x;
  a.answer = j;
  return a;
}

LAB_EXERCISE("8.3.2", "b0 = (2, 4), b1 = (4, 2), b2 = (4, 0): the de Casteljau points b_0^1(t), b_1^1(t), b_0^2(t) for t = 1/2 and t = 1/4.") {
  Answer a;
  const bz::Polygon<Q> b{{2, 4}, {4, 2}, {4, 0}};
  Json j = Json::object();
  for (const Q& t : {Q(1, 2), Q(1, 4)}) {
    a.steps.push_back("t = " + t.str() + ": b_i^r(t) = (1 - t) b_i^(r-1)(t) + t b_(i+1)^(r-1)(t) (8.2.1).");
    casteljauSteps(b, t, a.steps);
    const auto levels = bz::casteljau(b, t);
    Json row = Json::object();
    row["b_0^1"] = json(levels[1][0]);
    row["b_1^1"] = json(levels[1][1]);
    row["b_0^2"] = json(levels[2][0]);
    j["t=" + t.str()] = row;
    a.steps.push_back(fill(tr("Check by (8.2): {} = b_0^2({})."), {bernsteinSteps(b, t), t.str()}));
  }
  a.steps.push_back(std::string(tr("Table:")) + "\n  t      b_0^1       b_1^1      b_0^2\n  1/2    (3, 3)      (4, 1)     (7/2, 2)\n  1/4    (5/2, 7/2)  (4, 3/2)   (23/8, 3)");
  a.answer = j;
  return a;
}

LAB_EXERCISE("8.3.3", "The net b00 = (0, 0, 0), b01 = (2, 0, 0), b10 = (0, 2, 0), b11 = (2, 2, 0): the point s(1/2, 1/2).") {
  Answer a;
  const bz::Net<Q> net{{{0, 0, 0}, {2, 0, 0}}, {{0, 2, 0}, {2, 2, 0}}};
  a.steps.push_back("m = n = 1: s(u, v) = (1 - u)(1 - v) b00 + (1 - u) v b01 + u (1 - v) b10 + u v b11.");
  a.steps.push_back(tr("At u = v = 1/2 every weight is 1/4: s = 1/4 ((0, 0, 0) + (2, 0, 0) + (0, 2, 0) + (2, 2, 0)) = (1, 1, 0), "
                       "the centre of the square."));
  a.steps.push_back(tr("In general s(u, v) = (2v, 2u, 0): the net is a flat square, the surface the square itself."));
  a.steps.push_back(fill(tr("By de Casteljau: rows at v = 1/2: (1, 0, 0) and (1, 2, 0); between them at u = 1/2: {}."),
                         {pt(bz::surfaceCasteljau(net, Q(1, 2), Q(1, 2)))}));
  a.answer = json(bz::surface(net, Q(1, 2), Q(1, 2)));
  return a;
}

}  // namespace bezier
