// bernstein — course 8.2.1: the Bernstein polynomials B_i^n(t) = C(n, i) t^i (1 - t)^(n - i).
//
// Concept: for a chosen degree n the n + 1 polynomials are plotted on [0, 1], each in its own
// colour, with their sum (black dots): 1 for every t (a partition of unity, which makes the Bézier
// curve (8.2) an affine combination of its control points). B_i^n peaks at t = i / n; only B_0^n
// is 1 at t = 0 and only B_n^n at t = 1 (why the curve starts at b_0 and ends at b_n). The
// vertical line is the chosen t, with every B_i^n(t) printed.
// Controls: the panel's n and t.
#include <cstdio>

#include "labs/bezier/bezier.hpp"

namespace bezier {

namespace gl = lab::ff::gl;

lab::Color basisColour(int i) {
  static const lab::Color c[] = {{0.85f, 0.1f, 0.1f, 1}, {0.1f, 0.55f, 0.1f, 1}, {0.1f, 0.25f, 0.85f, 1}, {0.85f, 0.5f, 0.0f, 1},
                                 {0.55f, 0.1f, 0.7f, 1},  {0.0f, 0.6f, 0.65f, 1}, {0.6f, 0.4f, 0.1f, 1},  {0.9f, 0.2f, 0.6f, 1},
                                 {0.3f, 0.5f, 0.3f, 1},   {0.2f, 0.2f, 0.5f, 1},  {0.5f, 0.5f, 0.0f, 1}};
  return c[size_t(i) % 11];
}

class Bernstein : public KitScene {
public:
  Bernstein() : KitScene(Still) {}
  void declare(lab::ParamList& l) override {
    l.add("n", n_, 1, 10, "the degree n");
    l.add("t", t_, 0, 1, "the parameter marked with the vertical line");
  }
  std::vector<Probe> probes(const lab::Frame&) const override {
    std::vector<Probe> out;
    for (int i = 0; i <= n_; ++i)  // each polynomial at its peak t = i / n, where no other crosses it
      out.push_back({0, glm::dvec4(double(i) / n_, bz::bernstein(n_, i, double(i) / n_), 0, 1), basisColour(i), "B_i^n at its peak"});
    return out;
  }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    newView(b, f, 30, 40, 640, 540);
    b.view().projection = {ff::ortho2D(-0.05, 1.05, -0.06, 1.1)};
    b.color(0.85f, 0.85f, 0.85f);
    b.comment(lab::tr("the grid of tenths over [0, 1] x [0, 1]"));
    b.begin(gl::Lines);
    for (int k = 0; k <= 10; ++k) {
      b.vertex2f(k / 10.0f, 0); b.vertex2f(k / 10.0f, 1);
      b.vertex2f(0, k / 10.0f); b.vertex2f(1, k / 10.0f);
    }
    b.end();
    b.comment(lab::tr("the sum of the B_i^n at t = 0, 1/40, ..., 1: 1 every time (black dots)"));
    b.state.pointSize = 4;
    b.color(0, 0, 0);
    b.begin(gl::Points);
    for (int k = 0; k <= 40; ++k) {
      double s = 0;
      for (int i = 0; i <= n_; ++i) s += bz::bernstein(n_, i, k / 40.0);
      b.vertex2f(k / 40.0f, float(s));
    }
    b.end();
    b.state.pointSize = 1;
    b.state.lineWidth = 2;
    for (int i = 0; i <= n_; ++i) {
      const lab::Color c = basisColour(i);
      b.comment("B_" + std::to_string(i) + "^" + std::to_string(n_) + "(t)");
      b.color(c[0], c[1], c[2]);
      b.begin(gl::LineStrip);
      for (int k = 0; k <= 64; ++k) b.vertex2f(k / 64.0f, float(bz::bernstein(n_, i, k / 64.0)));
      b.end();
    }
    b.state.lineWidth = 1;
    b.color(0.4f, 0.4f, 0.4f);
    b.comment(lab::tr("the chosen t: a vertical line through every B_i^n(t)"));
    b.begin(gl::Lines);
    b.vertex2f(t_, -0.05f); b.vertex2f(t_, 1.08f);
    b.end();
    label(f, 30, 20, "t = 0", {0.4f, 0.4f, 0.4f, 1});
    label(f, 640, 20, "t = 1", {0.4f, 0.4f, 0.4f, 1});
    float y = 570;
    auto line = [&](const std::string& s, lab::Color c = {0, 0, 0, 1}) { label(f, 700, y, s, c); y -= 18; };
    line("B_i^n(t) = C(n, i) t^i (1 - t)^(n - i)");
    line("n = " + std::to_string(n_) + ", t = " + lab::proj::num(t_, 3));
    y -= 8;
    double sum = 0;
    for (int i = 0; i <= n_; ++i) {
      const double v = bz::bernstein(n_, i, double(t_));
      sum += v;
      char s[120];
      std::snprintf(s, sizeof s, "B_%d^%d(t) = %lld t^%d (1-t)^%d = %.5f", i, n_, bz::binomial(n_, i), i, n_ - i, v);
      line(s, basisColour(i));
    }
    y -= 8;
    char s[80];
    std::snprintf(s, sizeof s, "sum = %.12f", sum);
    line(s);
    line(lab::tr("(black dots: the sum at 41 values of t)"), {0.4f, 0.4f, 0.4f, 1});
  }

private:
  int n_ = 3;
  float t_ = 0.3f;
};

LAB_SCENE(Bernstein, "bernstein", "8.2.1", "The Bernstein polynomials of degree n plotted, their values at t and their sum 1", 1000, 600);

}  // namespace bezier
