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

class Orientation : public lab::kit::KitScene {
public:
  Orientation() : KitScene(Flat) {}
  void declare(lab::ParamList& l) override { l.add("reversed", p_.reversed, "list the vertices in the opposite order"); }
  std::vector<lab::SceneKey> keys() const override { return {{'O', "reversed", LAB_TEXT("reverse the vertex order")}}; }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    ortho2D(b, 800, 400);
    b.state.polygonFront = gl::Fill;  // front faces filled, back faces outlined
    b.state.polygonBack = gl::Line;
    b.state.lineWidth = 2;
    b.color(0.25f, 0.5f, 0.85f);
    b.comment(p_.reversed ? lab::tr("Example 2.1's square listed A4 A3 A2 A1: clockwise seen from +z, a back face, outlined") : lab::tr("Example 2.1's square A1 A2 A3 A4: counter-clockwise seen from +z, a front face, filled"));
    b.begin(gl::Polygon);  // A1 A2 A3 A4 (or reversed)
    if (!p_.reversed) { b.vertex2i(310, 310); b.vertex2i(90, 310); b.vertex2i(90, 90); b.vertex2i(310, 90); }
    else { b.vertex2i(310, 90); b.vertex2i(90, 90); b.vertex2i(90, 310); b.vertex2i(310, 310); }
    b.end();
    b.color(0.85f, 0.45f, 0.15f);
    b.comment(p_.reversed ? lab::tr("exercise 2.4.8's triangle listed A C B: a back face, outlined") : lab::tr("exercise 2.4.8's triangle A B C: a front face, filled"));
    b.begin(gl::Triangles);  // A B C (or A C B)
    b.vertex2i(560, 170);
    if (!p_.reversed) { b.vertex2i(710, 200); b.vertex2i(460, 320); }
    else { b.vertex2i(460, 320); b.vertex2i(710, 200); }
    b.end();
    b.state.polygonBack = gl::Fill;
    b.state.pointSize = 7;
    b.color(0, 0, 0);
    b.comment(lab::tr("the point (-1, 2, 6), whose side of the triangle's plane pi tells"));
    b.begin(gl::Points); b.vertex2i(410, 140); b.end();
    labels(f);
  }

private:
  // The scene's text, in design units.
  void labels(lab::Frame& f) const {
    using namespace lab::geo;
    // Example 2.1: A1..A4 at z = 1.
    Plane sq = planeThrough({1, 1, 1}, {-1, 1, 1}, {-1, -1, 1});
    if (p_.reversed) sq = planeThrough({1, -1, 1}, {-1, -1, 1}, {-1, 1, 1});
    label(f, 30, 375, p_.reversed ? lab::tr("Example 2.1 reversed: A4 A3 A2 A1") : lab::tr("Example 2.1: A1 A2 A3 A4 (z = 1)"));
    label(f, 30, 359, lab::fill(lab::tr("plane {},  N = {}"), {equation(sq), fmt(sq.normal())}));
    label(f, 30, 343, "(0,0,2): " + lab::tr(std::string(sideName(side(sq, {0, 0, 2})))) + ",  (0,0,0): " + lab::tr(std::string(sideName(side(sq, {0, 0, 0})))));
    // Exercise 2.4.8: A, B, C in z = 0 and the point (-1, 2, 6).
    V3 A{2, 3, 0}, B{5, 4, 0}, C{0, 8, 0};
    Plane tri = p_.reversed ? planeThrough(A, C, B) : planeThrough(A, B, C);
    label(f, 430, 375, p_.reversed ? lab::tr("exercise 2.4.8: A C B") : lab::tr("exercise 2.4.8: A B C"));
    label(f, 430, 359, lab::fill(lab::tr("plane {},  N = {}"), {equation(tri), fmt(tri.normal())}));
    label(f, 430, 343, "pi(-1,2,6) = " + fmt(tri({-1, 2, 6})) + ": " + lab::tr(sideName(side(tri, {-1, 2, 6}))));
    label(f, 30, 40, lab::tr("Seen from +z (the viewer of gluOrtho2D): front faces are filled, back faces drawn as lines."));
    label(f, 30, 22, lab::tr("A counter-clockwise listing puts N = (A, B, C) towards the viewer: the front (right-hand rule, 2.1.3)."));
    const char* sqNames[4] = {"A1", "A2", "A3", "A4"};
    const float sqx[4] = {1, -1, -1, 1}, sqy[4] = {1, 1, -1, -1};
    for (int i = 0; i < 4; ++i) label(f, 200 + sqx[i] * 110 + (sqx[i] > 0 ? 6 : -22), 200 + sqy[i] * 110 + (sqy[i] > 0 ? 4 : -14), sqNames[i]);
    label(f, 418, 136, "(-1, 2, 6)");
    const char* triNames[3] = {"A", "B", "C"};
    V3 tp[3] = {A, B, C};
    for (int i = 0; i < 3; ++i) label(f, 460 + float(tp[i].x) * 50 + 6, 80 + float(tp[i].y) * 30 + 2, triNames[i]);
  }

  OrientationParams p_;
};

LAB_SCENE(Orientation, "orientation", "2.1.3", "Front and back of a polygon from its plane equation: Example 2.1, exercise 2.4.8", 800, 400);

}  // namespace primitives
