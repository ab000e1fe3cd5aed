// orientation — course section 2.1.3: the front and back of a convex polygon.
//
// Concept: three consecutive vertices fix the plane A x + B y + C z + D = 0 (the determinants of
// 2.1.3); a point is in front when pi(x, y, z) > 0. N = (A, B, C) points to the front, the way a
// right-handed screw advances when turned along the listing. Example 2.1's square (z = 1) and
// exercise 2.4.8's triangle (z = 0) are drawn as the viewer of gluOrtho2D sees them, from +z:
// glPolygonMode fills front faces and outlines back faces, so reversing the listing (O) turns
// the fill into an outline, exactly as the plane's sign says.
// Controls: O reverse the vertex order.
#include "common/geometry.hpp"
#include "labs/primitives/prim_scene.hpp"

namespace primitives {

class Orientation : public PrimScene<OrientationParams, legacyOrientation> {
public:
  void declare(lab::ParamList& l) override { l.add("reversed", p_.reversed, "list the vertices in the opposite order"); }
  std::vector<lab::SceneKey> keys() const override { return {{'O', "reversed", "reverse the vertex order"}}; }

  void draw(lab::Frame& f) override {
    auto& st = begin2D(f, 800, 400);
    st.frontMode = lab::kFill;  // glPolygonMode(GL_FRONT, GL_FILL)
    st.backMode = lab::kLine;   // glPolygonMode(GL_BACK, GL_LINE)
    st.lineWidth = 2;
    const glm::vec4 sq(0.25f, 0.5f, 0.85f, 1), tri(0.85f, 0.45f, 0.15f, 1);
    // Example 2.1: A1 (1,1,1), A2 (-1,1,1), A3 (-1,-1,1), A4 (1,-1,1), 110 pixels per unit.
    std::vector<Vertex> square = {V(310, 310, sq), V(90, 310, sq), V(90, 90, sq), V(310, 90, sq)};
    // Exercise 2.4.8: A (2,3,0), B (5,4,0), C (0,8,0): x 50 px, y 30 px per unit.
    std::vector<Vertex> triangle = {V(560, 170, tri), V(710, 200, tri), V(460, 320, tri)};
    if (p_.reversed) {
      std::reverse(square.begin(), square.end());
      triangle = {triangle[0], triangle[2], triangle[1]};
    }
    prim_->draw(Polygon, square);
    prim_->draw(Triangles, triangle);
    // The point (-1, 2, 6) of exercise 2.4.8 projects to (-1, 2).
    st.pointSize = 7;
    prim_->draw(Points, {V(410, 140, {0, 0, 0, 1})});
    orientationLabels(p_, f);
  }
};

LAB_SCENE(Orientation, "orientation", "2.1.3", "Front and back of a polygon from its plane equation: Example 2.1, exercise 2.4.8", 800, 400);

}  // namespace primitives
