// orientation — course section 2.1.3: the front and back of a convex polygon.
//
// Concept: three consecutive vertices fix the plane A x + B y + C z + D = 0 (the determinants of
// 2.1.3); a point is in front when pi(x, y, z) > 0. N = (A, B, C) points to the front, the way a
// right-handed screw advances when turned along the listing. Example 2.1's square (z = 1) and
// exercise 2.4.8's triangle (z = 0) are drawn as the viewer of gluOrtho2D sees them, from +z:
// glPolygonMode fills front faces and outlines back faces, so reversing the listing (O) turns
// the fill into an outline, exactly as the plane's sign says.
// Controls: O reverse the vertex order.
#include "common/math/geometry.hpp"
#include "labs/primitives/primitives.hpp"

namespace primitives {

class Orientation : public PrimScene<OrientationParams> {
public:
  void declare(lab::ParamList& l) override { l.add("reversed", p_.reversed, "list the vertices in the opposite order"); }
  std::vector<lab::SceneKey> keys() const override { return {{'O', "reversed", "reverse the vertex order"}}; }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    ortho2D(b, 800, 400);
    b.state.polygonFront = gl::Fill;  // front faces filled, back faces outlined
    b.state.polygonBack = gl::Line;
    b.state.lineWidth = 2;
    b.color(0.25f, 0.5f, 0.85f);
    b.begin(gl::Polygon);  // A1 A2 A3 A4 (or reversed)
    if (!p_.reversed) { b.vertex2i(310, 310); b.vertex2i(90, 310); b.vertex2i(90, 90); b.vertex2i(310, 90); }
    else { b.vertex2i(310, 90); b.vertex2i(90, 90); b.vertex2i(90, 310); b.vertex2i(310, 310); }
    b.end();
    b.color(0.85f, 0.45f, 0.15f);
    b.begin(gl::Triangles);  // A B C (or A C B)
    b.vertex2i(560, 170);
    if (!p_.reversed) { b.vertex2i(710, 200); b.vertex2i(460, 320); }
    else { b.vertex2i(460, 320); b.vertex2i(710, 200); }
    b.end();
    b.state.polygonBack = gl::Fill;
    b.state.pointSize = 7;
    b.color(0, 0, 0);
    b.begin(gl::Points); b.vertex2i(410, 140); b.end();
    orientationLabels(p_, f);
  }
};

LAB_SCENE(Orientation, "orientation", "2.1.3", "Front and back of a polygon from its plane equation: Example 2.1, exercise 2.4.8", 800, 400);

}  // namespace primitives
