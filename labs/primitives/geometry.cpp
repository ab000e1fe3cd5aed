// geometry — course sections 2.1.1 and 2.1.2: do two segments meet? Which way does a polygon turn?
//
// Concept: in the plane, [AB] and [CD] meet exactly when A and B lie on opposite sides of the
// line CD and C and D on opposite sides of AB: f(M) f(N) < 0 for the line's equation f. The four
// panels show a crossing, exercise 2.4.1 (all four points on y = x - 2: the products are 0 and
// [AB] lies inside [CD]), parallel segments and segments touching at an endpoint. The fifth shows
// exercise 2.4.5's polygon with each turn marked (green left, red right): one right turn at P4,
// so it is not convex. Everything drawn is computed by common/geometry.
// Controls: G supporting lines on/off.
#include "common/math/geometry.hpp"
#include "labs/primitives/primitives.hpp"

namespace primitives {

using namespace lab::geo;

class Geometry : public lab::kit::KitScene {
public:
  Geometry() : KitScene(Flat) {}
  void declare(lab::ParamList& l) override { l.add("lines", p_.showLines, "draw the supporting lines (light grey)"); }
  std::vector<lab::SceneKey> keys() const override { return {{'G', "lines", LAB_TEXT("supporting lines on / off")}}; }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    ortho2D(b, 1010, 500);
    for (int i = 0; i < 4; ++i) {
      const auto& c = kSegmentCases[i];
      const double ox = 10.0 + 200.0 * i + 20, oy = 290, s = 18;  // one unit = 18 pixels
      auto vtx = [&](double x, double y) { b.vertex2f(float(ox + x * s), float(oy + y * s)); };
      if (p_.showLines) {
        // The supporting lines, only 3 units past each endpoint: the segment is drawn on top.
        b.color(0.85f, 0.85f, 0.85f);
        auto ext = [&](const double* p, const double* q) {
          V2 d = glm::normalize(V2(q[0] - p[0], q[1] - p[1]));
          b.comment(lab::fill(lab::tr("case {}: the line through a segment, 3 units past its ends (light grey)"), {std::to_string(i + 1)}));
          b.begin(gl::Lines);
          vtx(p[0] - 3 * d.x, p[1] - 3 * d.y);
          vtx(p[0], p[1]);
          vtx(q[0], q[1]);
          vtx(q[0] + 3 * d.x, q[1] + 3 * d.y);
          b.end();
        };
        ext(c.a, c.b);
        ext(c.c, c.d);
      }
      b.state.lineWidth = 3;
      b.color(0.1f, 0.3f, 0.9f);
      b.comment(lab::fill(lab::tr("case {}: the segment [AB] (blue, 3 px)"), {std::to_string(i + 1)}));
      b.begin(gl::Lines); vtx(c.a[0], c.a[1]); vtx(c.b[0], c.b[1]); b.end();
      b.state.lineWidth = 1;
      b.color(0.9f, 0.4f, 0.1f);
      b.comment(lab::fill(lab::tr("case {}: the segment [CD] (orange)"), {std::to_string(i + 1)}));
      b.begin(gl::Lines); vtx(c.c[0], c.c[1]); vtx(c.d[0], c.d[1]); b.end();
      Intersection r = intersect2d({c.a[0], c.a[1]}, {c.b[0], c.b[1]}, {c.c[0], c.c[1]}, {c.d[0], c.d[1]});
      if (r.relation == Relation::CollinearOverlap) {
        // The common part of two collinear segments is itself a segment.
        b.state.lineWidth = 5;
        b.color(0.8f, 0, 0.6f);
        b.comment(lab::tr("their common part: collinear segments overlap in a segment (magenta)"));
        b.begin(gl::Lines); vtx(r.overlapFrom.x, r.overlapFrom.y); vtx(r.overlapTo.x, r.overlapTo.y); b.end();
        b.state.lineWidth = 1;
      } else if (r.intersects) {
        b.state.pointSize = 9;
        b.color(0.8f, 0, 0.6f);
        b.comment(lab::tr("their intersection point (magenta)"));
        b.begin(gl::Points); vtx(r.point.x, r.point.y); b.end();
      }
      b.state.pointSize = 5;
      b.comment(lab::tr("the endpoints A, B (blue) and C, D (orange)"));
      b.begin(gl::Points);
      b.color(0.1f, 0.3f, 0.9f); vtx(c.a[0], c.a[1]); vtx(c.b[0], c.b[1]);
      b.color(0.9f, 0.4f, 0.1f); vtx(c.c[0], c.c[1]); vtx(c.d[0], c.d[1]);
      b.end();
    }
    // Exercise 2.4.5: the polygon, each vertex green for a left turn, red for a right turn.
    std::vector<V2> poly;
    for (const auto& q : kTurnPolygon) poly.push_back({q[0], q[1]});
    const auto t = turns(poly);
    b.state.lineWidth = 2;
    b.color(0.2f, 0.2f, 0.2f);
    b.comment(lab::tr("exercise 2.4.5: the polygon"));
    b.begin(gl::LineLoop);
    for (const auto& q : poly) b.vertex2f(float(840 + q.x * 18), float(270 + q.y * 20));
    b.end();
    b.state.pointSize = 9;
    b.comment(lab::tr("its vertices: green where the boundary turns left, red where it turns right"));
    b.begin(gl::Points);
    for (size_t i = 0; i < poly.size(); ++i) {
      if (t[i] == Turn::Left) b.color(0, 0.65f, 0);
      else b.color(0.9f, 0, 0);
      b.vertex2f(float(840 + poly[i].x * 18), float(270 + poly[i].y * 20));
    }
    b.end();
    labels(f);
  }

private:
  // The scene's text, in design units.
  void labels(lab::Frame& f) const {
    using namespace lab::geo;
    for (int i = 0; i < 4; ++i) {
      const auto& c = kSegmentCases[i];
      const float ox = 10.0f + 200.0f * float(i);
      Intersection r = intersect2d({c.a[0], c.a[1]}, {c.b[0], c.b[1]}, {c.c[0], c.c[1]}, {c.d[0], c.d[1]});
      label(f, ox + 6, 470, lab::tr(c.title));
      label(f, ox + 6, 454, lab::tr(relationName(r.relation)), {0.2f, 0.2f, 0.6f, 1});
      char b[80];
      std::snprintf(b, sizeof b, "f_CD(A) f_CD(B) = %s", fmt(r.fA * r.fB).c_str());
      label(f, ox + 6, 250, b, {0.3f, 0.3f, 0.3f, 1});
      std::snprintf(b, sizeof b, "f_AB(C) f_AB(D) = %s", fmt(r.fC * r.fD).c_str());
      label(f, ox + 6, 234, b, {0.3f, 0.3f, 0.3f, 1});
      if (r.relation == Relation::CollinearOverlap)
        label(f, ox + 6, 218, lab::fill(lab::tr("common: {}-{}"), {fmt(V2(r.overlapFrom)), fmt(V2(r.overlapTo))}), {0.3f, 0.3f, 0.3f, 1});
      else if (r.intersects)
        label(f, ox + 6, 218, lab::fill(lab::tr("point {}"), {fmt(V2(r.point))}), {0.3f, 0.3f, 0.3f, 1});
      const char* names[4] = {"A", "B", "C", "D"};
      const double* pts[4] = {c.a, c.b, c.c, c.d};
      // One label a point: a common endpoint is named once, "B = C".
      for (int k = 0; k < 4; ++k) {
        bool earlier = false;
        for (int j = 0; j < k; ++j) earlier = earlier || (pts[j][0] == pts[k][0] && pts[j][1] == pts[k][1]);
        if (earlier) continue;
        std::string name = names[k];
        for (int j = k + 1; j < 4; ++j)
          if (pts[j][0] == pts[k][0] && pts[j][1] == pts[k][1]) name += std::string(" = ") + names[j];
        label(f, ox + 20 + float(pts[k][0]) * 18 + 4, 290 + float(pts[k][1]) * 18 + 4, name);
      }
    }
    // Exercise 2.4.5: the turns of P1..P6.
    std::vector<V2> poly;
    for (const auto& p : kTurnPolygon) poly.push_back({p[0], p[1]});
    auto t = turns(poly);
    label(f, 820, 470, lab::tr("exercise 2.4.5"));
    label(f, 820, 454, convex(poly) ? "convex" : lab::tr("not convex"), {0.2f, 0.2f, 0.6f, 1});
    for (size_t i = 0; i < poly.size(); ++i)
      label(f, 840 + float(poly[i].x) * 18 + 6, 270 + float(poly[i].y) * 20 + 5, "P" + std::to_string(i + 1));
    label(f, 820, 250, lab::tr("green: a left turn"), {0, 0.5f, 0, 1});
    label(f, 820, 234, lab::tr("red: a right turn"), {0.8f, 0, 0, 1});
    label(f, 20, 170, lab::tr("2.1.1: [AB] and [CD] meet <=> A, B lie on both sides of CD and C, D on both sides of AB:"));
    label(f, 20, 152, lab::tr("f(M) f(N) < 0 for f(x, y) = alpha x + beta y + gamma, the line's equation.  Products 0: a point on the line."));
    label(f, 20, 120, lab::tr("Exercise 2.4.1: A, B, C, D all satisfy y = x - 2: the sign test gives 0 four times, and [AB] lies inside [CD]."));
    label(f, 20, 88, lab::tr("2.1.2: a turn at P_i is the sign of (P_i - P_i-1) x (P_i+1 - P_i); a convex polygon turns one way only."));
  }

  GeometryParams p_;
};

LAB_SCENE(Geometry, "geometry", "2.1.1", "Segment intersection by the sign test (2D) and the turns of exercise 2.4.5's polygon", 1010, 500);

}  // namespace primitives
