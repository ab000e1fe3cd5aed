// points — course section 2.3.2, "Puncte": GL_POINTS and glPointSize.
//
// Concept: a point is one vertex; its attributes are its colour and its size. Example 2.2's
// three points (glVertex2i and glVertex2iv give the same vertices), and a row of sizes 1..10:
// a non-antialiased point of size w covers a w x w square of pixels.
// Controls: +/- (keys = and -) change point_size.
#include "labs/primitives/primitives.hpp"

namespace primitives {

class PointsScene : public lab::kit::KitScene {
public:
  PointsScene() : KitScene(Flat) {}
  void declare(lab::ParamList& l) override {
    l.add("point_size", p_.pointSize, 1, 20, "glPointSize of Example 2.2's three points");
    l.add("vector_form", p_.vectorForm, "legacy twin: glVertex2iv(p) instead of glVertex2i(x, y) (same picture)");
  }
  std::vector<lab::SceneKey> keys() const override { return {{'=', "point_size", LAB_TEXT("point size +1")}, {'-', "point_size", LAB_TEXT("point size -1"), -1}}; }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    b.frame().governs = lab::ff::governs::PointSize;  // its parameters' calls, written even at GL's defaults
    ortho2D(b, 640, 360);
    // Example 2.2: (50,100), (70,80), (90,150), shifted right by 100 so the labels fit.
    b.state.pointSize = p_.pointSize;
    b.color(0, 0, 0);
    b.comment(p_.vectorForm ? lab::tr("Example 2.2 II: int p1[] = {150, 100}; glVertex2iv (p1); ... gives these vertices") : lab::tr("Example 2.2: three points, (50, 100), (70, 80), (90, 150), moved right by 100"));
    b.begin(gl::Points);
    b.vertex2i(150, 100);
    b.vertex2i(170, 80);
    b.vertex2i(190, 150);
    b.end();
    // The sizes 1..10, one point each: a w x w square of pixels.
    b.color(0, 0, 1);
    for (int i = 1; i <= 10; ++i) {
      b.state.pointSize = float(i);
      b.comment(lab::fill(lab::tr("glPointSize ({}): a point {} wide"), {std::to_string(i), lab::plural("{} pixel", "{} pixels", i)}));
      b.begin(gl::Points);
      b.vertex2i(200 + 40 * i, 220);
      b.end();
    }
    labels(f);
  }

private:
  // The scene's text, in design units.
  void labels(lab::Frame& f) const {
    label(f, 20, 6, lab::tr(kGlEndNote), {0.6f, 0.1f, 0.1f, 1});
    label(f, 20, 335, p_.vectorForm ? lab::tr("Example 2.2: glVertex2i(50,100), (70,80), (90,150) as glVertex2iv")
                                    : lab::tr("Example 2.2: glVertex2i(50,100), (70,80), (90,150)"));
    label(f, 20, 40, lab::tr("glPointSize(1) ... glPointSize(10); the three points use point_size"));
    for (int i = 1; i <= 10; ++i) label(f, 200 + 40 * i - 4, 250, std::to_string(i));
  }

  PointsParams p_;
};

LAB_SCENE(PointsScene, "points", "2.3.2", "GL_POINTS: Example 2.2's points and glPointSize 1..10", 640, 360);

}  // namespace primitives
