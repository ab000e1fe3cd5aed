// conics — course 8.1.1: a conic (8.1) from its six coefficients, its matrices a and A, the
// numbers delta, Delta, r, R, its centres and its type from Proposition 8.1, drawn.
//
// Concept: a11 x1^2 + 2 a12 x1 x2 + a22 x2^2 + 2 a13 x1 + 2 a23 x2 + a33 = 0 is read through
// a = [a11 a12; a12 a22] and A = [a a13; a23; a13 a23 a33]: delta = det a decides whether the
// centre is unique (a x + b = 0), R and r pick the row of Proposition 8.1's table, the signs
// pick the name. The curve is drawn from the canonical form (the eigenvectors of a, orange, from
// the centre or vertex): both branches of a hyperbola, a parabola to the edges, degenerate
// conics as lines or a point. The centre is magenta (a dashed line when there is a line of
// centres). The five examples of 8.1.1 are presets; `custom` uses the six coefficients.
// Proposition 8.1 (i) as printed says delta, Delta, r and R do not change under an affine change
// of coordinates; `affine` shows the numbers after x1 = 2 x1' + x2', x2 = x2' + 1 (det M = 2):
// delta and Delta are multiplied by det(M)^2 = 4, only r, R, the sign of delta and whether Delta
// is 0 stay (common/math/conic affineChange: A' = T^T A T).
// Controls: the panel's preset, coefficients, affine and half-width of the view.
#include <cstdio>

#include "labs/quadrics/quadrics.hpp"

namespace quadrics {

class Conics : public KitScene {
public:
  Conics() : KitScene(Still) {}
  void declare(lab::ParamList& l) override {
    std::vector<std::pair<std::string, int>> presets{{"custom", 0}};
    for (size_t i = 0; i < conicExamples().size(); ++i) presets.push_back({conicExamples()[i].id, int(i) + 1});
    l.choice("preset", preset_, presets, LAB_TEXT("an example of 8.1.1, or custom: the six coefficients below"));
    l.add("a11", a_[0], -20, 20, "the coefficient of x1^2");
    l.add("a12", a_[1], -20, 20, "half the coefficient of x1 x2");
    l.add("a22", a_[2], -20, 20, "the coefficient of x2^2");
    l.add("a13", a_[3], -20, 20, "half the coefficient of x1");
    l.add("a23", a_[4], -20, 20, "half the coefficient of x2");
    l.add("a33", a_[5], -50, 50, "the constant term");
    l.add("half", half_, 0.5f, 50, "half the width of the view (units)");
    l.add("affine", affine_, "show delta, Delta, r, R after the change x1 = 2 x1' + x2', x2 = x2' + 1 (det M = 2)");
  }
  cn::Equation equation() const {
    if (preset_ > 0) return conicExamples()[size_t(preset_ - 1)].equation;
    using cn::approx;
    return cn::conic(approx(a_[0]), approx(a_[1]), approx(a_[2]), approx(a_[3]), approx(a_[4]), approx(a_[5]));
  }
  bool valid() const {  // (a11, a12, a22) != (0, 0, 0): of degree 2
    const cn::Equation e = equation();
    return !(e.A[0][0].isZero() && e.A[0][1].isZero() && e.A[1][1].isZero());
  }
  std::vector<Probe> probes(const lab::Frame&) const override {
    std::vector<Probe> out;
    if (!valid()) return out;
    const cn::Equation e = equation();
    const glm::dvec2 c = viewCentre(e);
    const cn::Centres centres = cn::centres(e);
    for (const glm::dvec2& p : solvedPoints(e, c, half_, 40)) {
      if (centres.dimension == 0 && glm::length(p - glm::dvec2(centres.point[0].value(), centres.point[1].value())) < 0.08 * half_) continue;
      out.push_back({0, glm::dvec4(p, 0, 1), kCurve, "a solution of (8.1)"});
    }
    if (centres.dimension == 0) {
      const glm::dvec2 p(centres.point[0].value(), centres.point[1].value());
      if (std::abs(p.x - c.x) < half_ && std::abs(p.y - c.y) < half_) out.push_back({0, glm::dvec4(p, 0, 1), kCentre, "the centre"});
    }
    return out;
  }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    newView(b, f, 20, 20, 610, 610);
    b.view().clear = true;
    b.view().clearColor = {1, 1, 1, 1};
    if (!valid()) {
      label(f, 650, 620, lab::tr("(a11, a12, a22) = (0, 0, 0): not a conic (the equation has degree < 2)"), {0.8f, 0, 0, 1});
      return;
    }
    const cn::Equation e = equation();
    const glm::dvec2 c = viewCentre(e);
    drawConic(b, e, c, half_, 2 * half_ / 610 * 0.25);  // a quarter of a pixel
    const cn::Invariants inv = cn::invariants(e);
    const cn::Canonical k = cn::canonical(e);
    std::string canon;
    const std::string type = cn::type(k, &canon);
    float y = 620;
    auto line = [&](const std::string& s, lab::Color col = {0, 0, 0, 1}) { label(f, 650, y, s, col); y -= 17; };
    line(preset_ > 0 ? lab::fill(lab::tr("8.1.1 example {}:"), {conicExamples()[size_t(preset_ - 1)].id.substr(6)}) : "(8.1):");
    line(e.text());
    y -= 6;
    const auto aRows = matrixRows(e.a()), ARows = matrixRows(e.A);
    line("a =");
    for (const auto& r : aRows) line("  " + r);
    line("A =");
    for (const auto& r : ARows) line("  " + r);
    y -= 6;
    line("delta = det a = " + inv.delta.str());
    line("Delta = det A = " + inv.Delta.str());
    line(lab::fill(lab::tr("r = rank a = {},  R = rank A = {}"), {std::to_string(inv.r), std::to_string(inv.R)}));
    line(lab::fill(lab::tr("centre: {}"), {cn::centresInWords(cn::centres(e))}), kCentre);
    y -= 6;
    line(lab::fill(lab::tr("type (Proposition 8.1): {}"), {lab::tr(type)}), kCurve);
    line(lab::fill(lab::tr("canonical: {}"), {canon}));
    line(lab::fill(lab::tr("here: {}"), {k.form()}), kCanonical);
    if (preset_ > 0) {
      const ConicExample& ex = conicExamples()[size_t(preset_ - 1)];
      y -= 6;
      const bool agree = ex.notesDelta == inv.delta && ex.notesBigDelta == inv.Delta && ex.notesR == inv.r && ex.notesBigR == inv.R;
      const lab::Color col = agree ? lab::Color{0.1f, 0.5f, 0.1f, 1} : lab::Color{0.8f, 0, 0, 1};
      line(lab::tr("the notes print:"), col);
      line("  " + ex.notes, col);
      line(agree ? lab::tr("(the same)") : lab::tr("(a misprint: the printed equation gives"), col);
      if (!agree) line(lab::tr(" the numbers above, det a and det A)"), col);
    }
    if (affine_) {  // Proposition 8.1 (i) corrected: the numbers after an affine change
      const cn::Equation moved = cn::affineChange(e, lab::proj::ints({{2, 1}, {0, 1}}), {0, 1});
      const cn::Invariants after = cn::invariants(moved);
      const lab::Color col{0.55f, 0.2f, 0.1f, 1};
      y -= 6;
      line(lab::tr("after x1 = 2 x1' + x2', x2 = x2' + 1 (det M = 2):"), col);
      line("  delta' = " + after.delta.str() + " = det(M)^2 delta", col);
      line("  Delta' = " + after.Delta.str() + " = det(M)^2 Delta", col);
      line(lab::fill(lab::tr("  r' = {}, R' = {}, {}: the same"), {std::to_string(after.r), std::to_string(after.R), lab::tr(cn::type(cn::canonical(moved)))}), col);
      line(lab::tr("8.1 (i) says all four stay: only r, R, the"), col);
      line(lab::tr("sign of delta and Delta = 0 or not do"), col);
    }
    label(f, 650, 28,
          lab::fill(lab::tr("view: [{}, {}] x [{}, {}], grid 1"), {lab::proj::num(c.x - half_, 2), lab::proj::num(c.x + half_, 2),
                                                                    lab::proj::num(c.y - half_, 2), lab::proj::num(c.y + half_, 2)}),
          {0.4f, 0.4f, 0.4f, 1});
  }

private:
  int preset_ = 0;
  float a_[6] = {2, 4, 10, -1, 1, -5};  // example (ii) as printed
  float half_ = 6;
  bool affine_ = true;
};

LAB_SCENE(Conics, "conics", "8.1.1", "A conic from its six coefficients: a, A, delta, Delta, r, R, centres, Proposition 8.1's type, drawn", 1000, 650);

}  // namespace quadrics
