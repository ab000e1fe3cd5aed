// Course 8.1.1's five conic examples, each answered with its steps: the matrices a and A, delta
// and Delta by cofactors, r and R by elimination, the centres, the type from Proposition 8.1's
// table, and what the notes print (example (ii) as printed gives delta = 4, Delta = -40, not 12
// and -140). Computed by common/math/conic with exact fractions.
#include "common/app/scene.hpp"
#include "common/i18n/i18n.hpp"
#include "common/math/geometry.hpp"
#include "labs/quadrics/quadrics.hpp"

namespace quadrics {

using namespace lab;

namespace {

std::string p(const Rational& r) { return r.n < 0 ? "(" + r.str() + ")" : r.str(); }

Answer solve(const ConicExample& ex) {
  Answer a;
  const cn::Equation& e = ex.equation;
  const auto& A = e.A;
  a.steps.push_back(fill(tr("The equation: {}, so a11 = {}, a12 = {}, a22 = {}, a13 = {}, a23 = {}, a33 = {} (a12, a13, a23 are half "
                            "the coefficients of x1 x2, x1, x2)."),
                         {e.text(), A[0][0].str(), A[0][1].str(), A[1][1].str(), A[0][2].str(), A[1][2].str(), A[2][2].str()}));
  std::string ma = "a =", mA = "A =";
  for (const auto& r : matrixRows(e.a())) ma += "\n  " + r;
  for (const auto& r : matrixRows(e.A)) mA += "\n  " + r;
  a.steps.push_back(ma);
  a.steps.push_back(mA);
  const cn::Invariants inv = cn::invariants(e);
  a.steps.push_back("delta = det a = a11 a22 - a12^2 = " + p(A[0][0]) + "*" + p(A[1][1]) + " - " + p(A[0][1]) + "^2 = " + inv.delta.str() + ".");
  const Rational m1 = A[1][1] * A[2][2] - A[1][2] * A[2][1], m2 = A[1][0] * A[2][2] - A[1][2] * A[2][0], m3 = A[1][0] * A[2][1] - A[1][1] * A[2][0];
  a.steps.push_back(fill(tr("Delta = det A along the first row = a11 (a22 a33 - a23^2) - a12 (a12 a33 - a23 a13) + a13 (a12 a23 - a22 a13) = {}."),
                         {p(A[0][0]) + "*" + p(m1) + " - " + p(A[0][1]) + "*" + p(m2) + " + " + p(A[0][2]) + "*" + p(m3) + " = " +
                          inv.Delta.str()}));
  a.steps.push_back(fill(inv.Delta.isZero() ? tr("r = rank a = {}, R = rank A = {} (Delta = 0: a degenerate conic).")
                                            : tr("r = rank a = {}, R = rank A = {} (Delta != 0: a non-degenerate conic)."),
                         {std::to_string(inv.r), std::to_string(inv.R)}));
  const cn::Centres c = cn::centres(e, &a.steps);
  a.steps.push_back(fill(inv.delta.isZero() ? tr("Centres: {} (delta = 0: no unique centre).") : tr("Centres: {} (delta != 0: a unique centre)."),
                         {cn::centresInWords(c)}));
  const cn::Canonical k = cn::canonical(e);
  std::string canon;
  const std::string type = cn::type(k, &canon);
  a.steps.push_back(fill(tr("Proposition 8.1, row R = {}, r = {}: the canonical form {}, {} (the eigenvalues of a and the completed "
                            "squares give {})."),
                         {std::to_string(inv.R), std::to_string(inv.r), canon, cn::typeWithArticle(type), k.form()}));
  const bool agree = ex.notesDelta == inv.delta && ex.notesBigDelta == inv.Delta && ex.notesR == inv.r && ex.notesBigR == inv.R;
  a.steps.push_back(fill(agree ? tr("The notes print {}: the same.") : tr("The notes print {}: a misprint; the equation as printed gives the numbers above."),
                         {ex.notes}));
  Json j = Json::object();
  j["delta"] = inv.delta.value();
  j["Delta"] = inv.Delta.value();
  j[LAB_TEXT("delta_text")] = inv.delta.str();
  j[LAB_TEXT("Delta_text")] = inv.Delta.str();
  j["r"] = inv.r;
  j["R"] = inv.R;
  j[LAB_TEXT("type")] = type;
  j[LAB_TEXT("centre")] = c.text;
  Json pt = Json::array();
  for (const Rational& x : c.point) pt.push_back(x.value());
  j[LAB_TEXT("centre_point")] = pt;
  j[LAB_TEXT("notes_agree")] = agree;
  a.answer = j;
  return a;
}

const ConicExample& example(const char* id) {
  for (const auto& e : conicExamples())
    if (e.id == id) return e;
  throw std::logic_error(id);
}

}  // namespace

LAB_EXAMPLE("8.1.1-i", "x1^2/9 + x2^2/25 - 1 = 0: delta, Delta, r, R, the centre and the type.") { return solve(example("8.1.1-i")); }
LAB_EXAMPLE("8.1.1-ii", "2 x1^2 + 8 x1 x2 + 10 x2^2 - 2 x1 + 2 x2 - 5 = 0: delta, Delta, r, R, the centre and the type.") {
  return solve(example("8.1.1-ii"));
}
LAB_EXAMPLE("8.1.1-iii", "x1^2 - 2 x1 x2 - x2^2 + 4 x1 - 4 = 0: delta, Delta, r, R, the centre and the type.") {
  return solve(example("8.1.1-iii"));
}
LAB_EXAMPLE("8.1.1-iv", "x2^2 - 6 x1 = 0: delta, Delta, r, R, the centre and the type.") { return solve(example("8.1.1-iv")); }
LAB_EXAMPLE("8.1.1-v", "x1^2 + 2 x1 x2 + x2^2 - 4 = 0: delta, Delta, r, R, the centre and the type.") { return solve(example("8.1.1-v")); }

}  // namespace quadrics
