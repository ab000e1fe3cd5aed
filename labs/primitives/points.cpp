// points — course section 2.3.2, "Puncte": GL_POINTS and glPointSize.
//
// Concept: a point is one vertex; its attributes are its colour and its size. Example 2.2's
// three points (glVertex2i and glVertex2iv give the same vertices), and a row of sizes 1..10:
// a non-antialiased point of size w covers a w x w square of pixels.
// Controls: +/- (keys = and -) change point_size.
#include "labs/primitives/prim_scene.hpp"

namespace primitives {

class PointsScene : public PrimScene<PointsParams, legacyPoints> {
public:
  void declare(lab::ParamList& l) override {
    l.add("point_size", p_.pointSize, 1, 20, "glPointSize of Example 2.2's three points");
    l.add("vector_form", p_.vectorForm, "legacy twin: glVertex2iv(p) instead of glVertex2i(x, y) (same picture)");
  }
  std::vector<lab::SceneKey> keys() const override { return {{'=', "point_size", "point size +1"}, {'-', "point_size", "point size -1", -1}}; }

  void draw(lab::Frame& f) override {
    auto& st = begin2D(f, 640, 360);
    const glm::vec4 black(0, 0, 0, 1), blue(0, 0, 1, 1);
    // Example 2.2: (50,100), (70,80), (90,150), shifted right by 100 so the labels fit.
    st.pointSize = p_.pointSize;
    prim_->draw(Points, {V(150, 100, black), V(170, 80, black), V(190, 150, black)});
    // The sizes 1..10, one point each.
    for (int i = 1; i <= 10; ++i) {
      st.pointSize = float(i);
      prim_->draw(Points, {V(200.0f + 40.0f * float(i), 220, blue)});
    }
    pointsLabels(p_, f);
  }
};

LAB_SCENE(PointsScene, "points", "2.3.2", "GL_POINTS: Example 2.2's points and glPointSize 1..10", 640, 360);

}  // namespace primitives
