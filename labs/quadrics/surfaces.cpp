// table, quadric — course 8.1.1: the quadrics of the notes' table, and any quadric from its ten
// coefficients, classified by a, A, r and R and drawn lit.
//
// Concept: a quadric is (8.1) in x1, x2, x3: a is 3 x 3, A is 4 x 4, and r = rank a, R = rank A
// with the signs of the canonical form name it. `table` draws every canonical form of the notes'
// table in its own view (r and R computed from its A, not copied): each surface is cut by the
// cube [-1.6, 1.6]^3, lit two-sided (outside orange, inside blue), x3 up. The notes' hyperbolic
// paraboloid is printed x1^2 - x3^2 - 2 x3 = 0, which has R = 3 (a hyperbolic cylinder): the
// view draws x1^2 - x2^2 - 2 x3 = 0 and says so. `quadric` classifies and draws a general one.
// Controls: drag (or the panel's yaw, pitch) to orbit; `quadric`: the ten coefficients.
#include <cstdio>
#include <cstdlib>

#include "labs/quadrics/quadrics.hpp"

namespace quadrics {

class Table : public KitScene {
public:
  void declare(lab::ParamList& l) override {
    declareOrbit(l, yaw_, pitch_, LAB_TEXT("the camera's"), 89);
  }
  std::vector<Probe> probes(const lab::Frame&) const override { return {}; }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    const auto& table = quadricTable();
    for (size_t i = 0; i < table.size(); ++i) {
      const float x = 300.0f * float(i % 4), y = 800.0f - 262.0f * float(i / 4 + 1);
      newView(b, f, x + 4, y + 4, 292, 214);
      b.view().clear = true;
      b.view().clearColor = {0.97f, 0.97f, 0.97f, 1};
      quadricCamera(b.view(), yaw_, pitch_, 9.5, 292.0 / 214.0);
      drawQuadric(b, table[i].equation, 1.6, 12);
      const cn::Invariants inv = cn::invariants(table[i].equation);
      std::string canon;
      const std::string type = cn::type(cn::canonical(table[i].equation), &canon);
      label(f, x + 8, y + 246, lab::fill("{} (r = {}, R = {})", {lab::tr(table[i].name), std::to_string(inv.r), std::to_string(inv.R)}));
      label(f, x + 8, y + 230, table[i].equation.text(), {0.2f, 0.2f, 0.6f, 1});
      if (type != table[i].name) label(f, x + 8, y + 8, lab::fill(lab::tr("classified as {}!"), {lab::tr(type)}), {0.8f, 0, 0, 1});
      if (!table[i].note.empty()) label(f, x + 8, y + 8, lab::tr(table[i].note), {0.7f, 0.1f, 0.1f, 1});
    }
  }

private:
  float yaw_ = 35, pitch_ = 25;
};

LAB_SCENE(Table, "table", "8.1.1", "The notes' table of quadrics in canonical form, each with r and R computed, drawn lit", 1200, 800);

class General : public KitScene {
public:
  void declare(lab::ParamList& l) override {
    const char* names[10] = {"a11", "a22", "a33", "a12", "a13", "a23", "a14", "a24", "a34", "a44"};
    const char* helps[10] = {LAB_TEXT("the coefficient of x1^2"),       LAB_TEXT("the coefficient of x2^2"),
                             LAB_TEXT("the coefficient of x3^2"),       LAB_TEXT("half the coefficient of x1 x2"),
                             LAB_TEXT("half the coefficient of x1 x3"), LAB_TEXT("half the coefficient of x2 x3"),
                             LAB_TEXT("half the coefficient of x1"),    LAB_TEXT("half the coefficient of x2"),
                             LAB_TEXT("half the coefficient of x3"),    LAB_TEXT("the constant term")};
    for (int i = 0; i < 10; ++i) l.add(names[i], a_[i], -20, 20, helps[i]);
    l.add("half", half_, 0.5f, 20, "half the side of the cube that cuts the surface");
    declareOrbit(l, yaw_, pitch_, LAB_TEXT("the camera's"), 89);
  }
  cn::Equation equation() const {
    using cn::approx;
    return cn::quadric(approx(a_[0]), approx(a_[1]), approx(a_[2]), approx(a_[3]), approx(a_[4]), approx(a_[5]), approx(a_[6]),
                       approx(a_[7]), approx(a_[8]), approx(a_[9]));
  }
  bool valid() const {
    for (int i = 0; i < 6; ++i)
      if (a_[i] != 0) return true;
    return false;
  }
  std::vector<Probe> probes(const lab::Frame&) const override { return {}; }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    newView(b, f, 10, 10, 560, 630);
    b.view().clear = true;
    b.view().clearColor = {0.97f, 0.97f, 0.97f, 1};
    if (!valid()) {
      label(f, 590, 620, lab::tr("a = 0: not a quadric (the equation has degree < 2)"), {0.8f, 0, 0, 1});
      return;
    }
    const cn::Equation e = equation();
    quadricCamera(b.view(), yaw_, pitch_, 6.2 * half_, 560.0 / 630.0);
    // The half side as the panel writes it (0.7, not the float 0.69999999): what an export prints.
    drawQuadric(b, e, std::strtod(ff::cNumber(half_).c_str(), nullptr), 24);
    const cn::Invariants inv = cn::invariants(e);
    const cn::Canonical k = cn::canonical(e);
    std::string canon;
    const std::string type = cn::type(k, &canon);
    float y = 620;
    auto line = [&](const std::string& s, lab::Color col = {0, 0, 0, 1}) { label(f, 590, y, s, col); y -= 17; };
    std::string text = e.text();
    while (text.size() > 52) {  // wrap the long equation at a term
      size_t cut = text.rfind(" + ", 52), cut2 = text.rfind(" - ", 52);
      if (cut == std::string::npos || (cut2 != std::string::npos && cut2 > cut)) cut = cut2;
      if (cut == std::string::npos || cut == 0) break;
      line(text.substr(0, cut));
      text = "   " + text.substr(cut + 1);
    }
    line(text);
    y -= 6;
    line("a =");
    for (const auto& r : matrixRows(e.a())) line("  " + r);
    line("A =");
    for (const auto& r : matrixRows(e.A)) line("  " + r);
    y -= 6;
    line("det a = " + inv.delta.str() + ",  det A = " + inv.Delta.str());
    line(lab::fill(lab::tr("r = rank a = {},  R = rank A = {}"), {std::to_string(inv.r), std::to_string(inv.R)}));
    line(lab::fill(lab::tr("centre: {}"), {cn::centresInWords(cn::centres(e))}), {0.6f, 0, 0.6f, 1});
    y -= 6;
    // x1^2 + x2^2 + x3^2 = 0 is called a cone (imaginary), yet one real point lies on it: say so
    // beside the point drawn (issue 50).
    if (type == "imaginary cone")
      line(lab::fill(lab::tr("type: {}, whose only real point is the centre"), {lab::tr(type)}), {0.1f, 0.25f, 0.85f, 1});
    else
      line(lab::fill(lab::tr("type: {}"), {lab::tr(type)}), {0.1f, 0.25f, 0.85f, 1});
    line(lab::fill(lab::tr("canonical: {}"), {canon}));
    line(lab::fill(lab::tr("here: {}"), {k.form()}), {0.8f, 0.4f, 0, 1});
    if (!cn::realPointsExist(k)) line(lab::tr("no real points: nothing to draw"), {0.8f, 0, 0, 1});
    line(lab::tr("outside (the gradient's side): orange; inside: blue"), {0.4f, 0.4f, 0.4f, 1});
  }

private:
  float a_[10] = {1, 2, -1, 0.5f, 0, 0.3f, 0, 0, 0, -1};  // a tilted hyperboloid of one sheet
  float half_ = 2, yaw_ = 35, pitch_ = 20;
};

LAB_SCENE(General, "quadric", "8.1.1", "Any quadric from its ten coefficients: a, A, r, R, centre, type and canonical form, drawn lit", 1000, 650);

}  // namespace quadrics
