// composition — course 3.2 and exercise 3.4.4: the order of composition.
//
// Concept: maps compose by matrix products, and products do not commute. GL multiplies the
// modelview on the right by each call's matrix, so the call written LAST acts FIRST on the
// vertices:   glTranslatef (t); glScalef (s);   draws  M = T S:  x -> S x + t  (scale, then move)
//             glScalef (s); glTranslatef (t);   draws  M = S T:  x -> S (x + t) (move, then scale)
// Exercise 3.4.4's translation t = (2, 3, 1) and scaling (-1, 3, 5) are the defaults: the unit
// cube lands in two different places, with the vertex (1, 1, 1) marked (magenta) in each.
// Controls: the panel's t and s; `swap` writes the right-hand calls in the left-hand order (the
// mistake the grader must catch); drag to orbit both cameras.
#include "labs/transforms/transforms.hpp"

namespace transforms {

namespace ff = lab::ff;

class Composition : public TransformScene {
public:
  void declare(lab::ParamList& l) override {
    l.vec3("t", t_, -5, 5, "the translation vector t");
    l.vec3("s", s_, -5, 5, "the scaling factors");
    l.add("swap", swap_, "write the right view's calls in the left view's order (a mistake)");
    declareOrbit(l, yaw_, pitch_, LAB_TEXT("the cameras'"));
  }

  glm::dmat4 T() const { return lab::proj::translation({t_[0], t_[1], t_[2]}); }
  glm::dmat4 S() const { return lab::proj::scaling({s_[0], s_[1], s_[2]}); }
  std::vector<Probe> probes(const lab::Frame&) const override {
    const glm::dvec4 p(1, 1, 1, 1);
    return {{0, T() * S() * p, kMagenta, "(1, 1, 1) under T S"}, {1, S() * T() * p, kMagenta, "(1, 1, 1) under S T"}};
  }

protected:
  void side(Builder& b, const lab::Frame& f, int which) const {
    newView(b, f, 500.0f * float(which), 0, 500, 600);
    b.view().clear = true;
    b.view().clearColor = which ? glm::vec4(0.95f, 0.96f, 1, 1) : glm::vec4(1, 0.97f, 0.95f, 1);
    setCamera(b.view(), Camera::orbit(yaw_, pitch_, 30, {0, 5, 3}), 500.0 / 600.0);
    b.state.depthTest = true;
    grid(b, 12, 1, {0.85f, 0.85f, 0.85f, 1});
    cube(b, true);
    axes(b, 4);
    const ff::MatrixOp t = ff::translate(t_[0], t_[1], t_[2]), s = ff::scale(s_[0], s_[1], s_[2]);
    const bool translateFirstInCode = which == 0 || swap_;
    b.comment(translateFirstInCode ? lab::tr("written: translate, then scale; applied: scale first") : lab::tr("written: scale, then translate; applied: translate first"));
    b.transform = translateFirstInCode ? ff::Transform{t, s} : ff::Transform{s, t};
    cube(b, false);
    marker(b, {1, 1, 1, 1}, kMagenta);
    b.transform.clear();
  }

  void build(Builder& b, lab::Frame& f) const override {
    side(b, f, 0);
    side(b, f, 1);
    using lab::proj::num;
    const auto n3 = [](const lab::Vec3& v) { return num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]); };
    const glm::dvec4 p(1, 1, 1, 1);
    for (int which = 0; which < 2; ++which) {
      const float x = 12 + 500.0f * float(which);
      const bool ts = which == 0 || swap_;
      label(f, x, 580, ts ? "glTranslatef (" + n3(t_) + ");" : "glScalef (" + n3(s_) + ");");
      label(f, x, 562, ts ? "glScalef (" + n3(s_) + ");" : "glTranslatef (" + n3(t_) + ");");
      label(f, x, 544, ts ? lab::tr("M = T S: x -> S x + t (scale first)") : lab::tr("M = S T: x -> S (x + t) (translate first)"));
      const glm::dmat4 m = ts ? T() * S() : S() * T();
      matrixLabel(f, x, 120, "", m);
      label(f, x, 120, ts ? "T S =" : "S T =");
      label(f, x, 30, "(1, 1, 1) -> " + str(glm::dvec3(m * p)) + " (magenta)", {0.6f, 0, 0.6f, 1});
    }
    label(f, 12, 10, lab::tr("3.2: the call written last acts first on the vertices (3.4.4)"));
  }

private:
  lab::Vec3 t_{2, 3, 1}, s_{-1, 3, 5};
  bool swap_ = false;
  float yaw_ = 50, pitch_ = 22;
};

LAB_SCENE(Composition, "composition", "3.2", "Translate-then-scale against scale-then-translate (exercise 3.4.4), both products printed", 1000, 600);

}  // namespace transforms
