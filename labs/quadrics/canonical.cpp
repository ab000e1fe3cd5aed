// canonical — course 8.1.1, Proposition 8.1 (ii): the nine affine canonical forms of a conic, in
// one table, each drawn with the numbers that name it.
//
// Concept: any equation (8.1) can be brought, by an affine change of coordinates and a constant
// factor, to one of nine forms; R = rank A and r = rank a pick the row, the signs the name. Each
// cell draws its form (the unit grid, the axes, the centre in magenta, the real points in blue)
// and prints delta = det a, Delta = det A, r and R computed from its own matrix A, and the name
// common/math/conic's classification gives (in red where it would differ from the notes' row).
// Three forms have no real point: the imaginary ellipse, the imaginary parallel lines (their
// cells are empty but for the grid, and say so), and the double point is one point.
// `lambda` multiplies every equation by a constant: the curves and the types stay, delta becomes
// lambda^2 delta and Delta lambda^3 Delta (so delta and Delta are not invariants, only their signs
// up to lambda's and whether they vanish). `half` is each view's half-width.
// Controls: the panel's lambda and half; `conics` takes any six coefficients.
#include "labs/quadrics/quadrics.hpp"

namespace quadrics {

namespace {
// Proposition 8.1's table as the notes print it: R, r, the canonical equation's six coefficients
// (a11, a12, a22, a13, a23, a33 of (8.1)) and the name the notes give it.
struct CanonicalConic {
  int R, r;
  int a11, a12, a22, a13, a23, a33;
  const char* name;
};
constexpr CanonicalConic kForms[9] = {
    {3, 2, 1, 0, 1, 0, 0, -1, "ellipse"},           {3, 2, 1, 0, -1, 0, 0, -1, "hyperbola"},
    {3, 2, -1, 0, -1, 0, 0, -1, "imaginary ellipse"}, {3, 1, 1, 0, 0, 0, -1, 0, "parabola"},
    {2, 2, 1, 0, 1, 0, 0, 0, "double point"},       {2, 2, 1, 0, -1, 0, 0, 0, "secant lines"},
    {2, 1, 1, 0, 0, 0, 0, -1, "parallel lines"},    {2, 1, -1, 0, 0, 0, 0, -1, "imaginary parallel lines"},
    {1, 1, 1, 0, 0, 0, 0, 0, "double line"},
};
// Each form is drawn over [-half, half]^2 about its centre or vertex, in a view 5% wider:
// no line ends on the view's edge (where the last pixel a line lights is the rasterizer's choice).
constexpr double kMargin = 1.05;

cn::Equation equationOf(const CanonicalConic& c, Rational l) {
  return cn::conic(l * c.a11, l * c.a12, l * c.a22, l * c.a13, l * c.a23, l * c.a33);
}
// Cell i of the 3 x 3 table: its lower-left corner in design units (1200 x 800).
glm::vec2 cell(size_t i) { return {400.0f * float(i % 3), 770.0f - 250.0f * float(i / 3 + 1)}; }
}  // namespace

class Canonical : public KitScene {
public:
  Canonical() : KitScene(Still) {}
  void declare(lab::ParamList& l) override {
    l.add("lambda", lambda_, -4, 4, "every equation multiplied by lambda (not 0): the same curves, delta times lambda^2, Delta times lambda^3");
    l.add("half", half_, 1, 6, "half the width of each view (units)");
  }
  // Points solved from each form's own equation (the quadratic formula, not the drawing's
  // parametrisation), in its own view; a double point's is its centre.
  std::vector<Probe> probes(const lab::Frame&) const override {
    std::vector<Probe> out;
    for (size_t i = 0; i < 9; ++i) {
      const cn::Equation e = equationOf(kForms[i], lambda());
      const cn::Centres centres = cn::centres(e);
      for (const glm::dvec2& p : solvedPoints(e, viewCentre(e), half_, 16)) {
        // The magenta centre is drawn over the curve where they meet (secant lines, double point).
        if (centres.dimension == 0 && glm::length(p - glm::dvec2(centres.point[0].value(), centres.point[1].value())) < 0.2)
          continue;
        out.push_back({i, glm::dvec4(p, 0, 1), kCurve, std::string("a point of the ") + kForms[i].name});
      }
    }
    return out;
  }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    label(f, 10, 782, lab::tr("Proposition 8.1 (ii): every conic (8.1) is, after an affine change of coordinates and a constant "
                              "factor, one of these nine"));
    if (lambda().isZero()) {
      label(f, 10, 740, lab::tr("lambda = 0: every coefficient 0 is no equation of degree 2; any other lambda (-4 .. 4) draws the table"),
            {0.8f, 0, 0, 1});
      return;
    }
    for (size_t i = 0; i < 9; ++i) {
      const CanonicalConic& form = kForms[i];
      const cn::Equation e = equationOf(form, lambda());
      const glm::vec2 o = cell(i);
      newView(b, f, o.x + 8, o.y + 14, 210, 210);
      b.view().clear = true;
      b.view().clearColor = {1, 1, 1, 1};
      const glm::dvec2 c = viewCentre(e);
      drawConic(b, e, c, half_, 2 * half_ / 210 * 0.25);  // a quarter of a pixel
      const double shown = kMargin * half_;
      b.view().projection = {ff::ortho2D(c.x - shown, c.x + shown, c.y - shown, c.y + shown)};
      const cn::Invariants inv = cn::invariants(e);
      const cn::Canonical k = cn::canonical(e);
      const std::string type = cn::type(k);
      float y = o.y + 218;
      auto line = [&](const std::string& s, lab::Color c = {0, 0, 0, 1}) { label(f, o.x + 226, y, s, c); y -= 17; };
      const std::string name = lab::tr(form.name);  // a long name on two lines, clear of the next cell's view
      const size_t cut = name.size() > 20 ? name.rfind(' ') : std::string::npos;
      line(std::to_string(i + 1) + ". " + name.substr(0, cut), kCurve);
      if (cut != std::string::npos) line("   " + name.substr(cut + 1), kCurve);
      line(e.text(), {0.2f, 0.2f, 0.6f, 1});
      y -= 6;
      line("R = " + std::to_string(inv.R) + ", r = " + std::to_string(inv.r));
      line("delta = " + inv.delta.str() + ", Delta = " + inv.Delta.str());
      const int dim = cn::centres(e).dimension;
      line(dim == 0 ? lab::tr("centre: a point") : dim == 1 ? lab::tr("centre: a line") : lab::tr("centre: none"), kCentre);
      y -= 6;
      if (inv.R != form.R || inv.r != form.r || type != form.name)
        line(lab::fill(lab::tr("computed: {}!"), {lab::tr(type)}), {0.8f, 0, 0, 1});
      if (!cn::realPointsExist(k)) {
        line(lab::tr("no real point:"), {0.7f, 0.1f, 0.1f, 1});
        line(lab::tr("the set is empty"), {0.7f, 0.1f, 0.1f, 1});
      } else if (form.R == 2 && form.r == 2 && form.a22 > 0) {
        line(lab::tr("one real point:"), {0.3f, 0.3f, 0.3f, 1});
        line(lab::tr("the origin"), {0.3f, 0.3f, 0.3f, 1});
      }
    }
    label(f, 10, 8, lab::tr("Each form's numbers are computed from its own A; the equation times lambda has lambda^2 delta and "
                            "lambda^3 Delta: only r, R and signs name the type"),
          {0.3f, 0.3f, 0.3f, 1});
  }

private:
  Rational lambda() const { return Rational(lambda_); }
  int lambda_ = 1;
  float half_ = 2;
};

LAB_SCENE(Canonical, "canonical", "8.1.1", "Proposition 8.1's nine canonical conics in one table: each drawn with delta, Delta, r, R and its type", 1200, 800);

}  // namespace quadrics
