// geometry — course sections 2.1.1 and 2.1.2: do two segments meet? Which way does a polygon turn?
//
// Concept: in the plane, [AB] and [CD] meet exactly when A and B lie on opposite sides of the
// line CD and C and D on opposite sides of AB: f(M) f(N) < 0 for the line's equation f. The four
// panels show a crossing, exercise 2.4.1 (all four points on y = x - 2: the products are 0 and
// [AB] lies inside [CD]), parallel segments and segments touching at an endpoint. The fifth shows
// exercise 2.4.5's polygon with each turn marked (green left, red right): one right turn at P4,
// so it is not convex. Everything drawn is computed by common/geometry.
// Controls: G supporting lines on/off.
#include "common/geometry.hpp"
#include "labs/primitives/prim_scene.hpp"

namespace primitives {

using namespace lab::geo;

class Geometry : public PrimScene<GeometryParams, legacyGeometry> {
public:
  void declare(lab::ParamList& l) override { l.add("lines", p_.showLines, "draw the supporting lines (light grey)"); }
  std::vector<lab::SceneKey> keys() const override { return {{'G', "lines", "supporting lines on / off"}}; }

  void draw(lab::Frame& f) override {
    auto& st = begin2D(f, 1010, 500);
    const glm::vec4 ab(0.1f, 0.3f, 0.9f, 1), cd(0.9f, 0.4f, 0.1f, 1), grey(0.85f, 0.85f, 0.85f, 1), hit(0.8f, 0, 0.6f, 1);
    for (int i = 0; i < 4; ++i) {
      const auto& c = kSegmentCases[i];
      const float ox = 10.0f + 200.0f * float(i) + 20, oy = 290, s = 18;  // one unit = 18 pixels
      auto P = [&](const double* p, const glm::vec4& col) { return V(ox + float(p[0]) * s, oy + float(p[1]) * s, col); };
      if (p_.showLines) {
        // The supporting lines, 3 units past each endpoint.
        auto ext = [&](const double* a, const double* b) {
          V2 d = glm::normalize(V2(b[0] - a[0], b[1] - a[1]));
          double p0[2] = {a[0] - 3 * d.x, a[1] - 3 * d.y}, p1[2] = {b[0] + 3 * d.x, b[1] + 3 * d.y};
          // Only the extensions beyond the endpoints: the segment itself is drawn on top.
          prim_->draw(Lines, {P(p0, grey), P(a, grey), P(b, grey), P(p1, grey)});
        };
        ext(c.a, c.b);
        ext(c.c, c.d);
      }
      st.lineWidth = 3;
      prim_->draw(Lines, {P(c.a, ab), P(c.b, ab)});
      st.lineWidth = 1;
      prim_->draw(Lines, {P(c.c, cd), P(c.d, cd)});
      Intersection r = intersect2d({c.a[0], c.a[1]}, {c.b[0], c.b[1]}, {c.c[0], c.c[1]}, {c.d[0], c.d[1]});
      st.pointSize = 9;
      if (r.relation == Relation::CollinearOverlap) {
        // The common part of two collinear segments is itself a segment.
        double q0[2] = {r.overlapFrom.x, r.overlapFrom.y}, q1[2] = {r.overlapTo.x, r.overlapTo.y};
        st.lineWidth = 5;
        prim_->draw(Lines, {P(q0, hit), P(q1, hit)});
        st.lineWidth = 1;
      } else if (r.intersects) {
        double q[2] = {r.point.x, r.point.y};
        prim_->draw(Points, {P(q, hit)});
      }
      st.pointSize = 5;
      prim_->draw(Points, {P(c.a, ab), P(c.b, ab), P(c.c, cd), P(c.d, cd)});
    }
    // Exercise 2.4.5.
    std::vector<V2> poly;
    for (const auto& p : kTurnPolygon) poly.push_back({p[0], p[1]});
    auto t = turns(poly);
    std::vector<Vertex> loop, marks;
    for (size_t i = 0; i < poly.size(); ++i) {
      Vertex v = V(840 + float(poly[i].x) * 18, 270 + float(poly[i].y) * 20, {0.2f, 0.2f, 0.2f, 1});
      loop.push_back(v);
      v.color = t[i] == Turn::Left ? glm::vec4(0, 0.65f, 0, 1) : glm::vec4(0.9f, 0, 0, 1);
      marks.push_back(v);
    }
    st.lineWidth = 2;
    prim_->draw(LineLoop, loop);
    st.pointSize = 9;
    prim_->draw(Points, marks);
    geometryLabels(p_, f);
  }
};

LAB_SCENE(Geometry, "geometry", "2.1.1", "Segment intersection by the sign test (2D) and the turns of exercise 2.4.5's polygon", 1010, 500);

}  // namespace primitives
