// nonconvex — course section 2.1.2, "Poligoane": the three rules GL_POLYGON's vertices must keep
// (coplanar, no self-intersection, convex), and what a rasterizer makes of a polygon that breaks one.
//
// Concept: GL defines GL_POLYGON only for a planar, simple, convex polygon; for any other the
// pixels are the implementation's. Mesa (llvmpipe and softpipe alike) cuts it into a fan of
// triangles from P1: the dart's notch gets filled, the pentagram keeps its five points and has
// the two notches beside P1 filled too. Beside each, the same outline cut into convex pieces
// (GL_TRIANGLES, and the star's inner pentagon as a GL_POLYGON of its own), which every GL draws
// the same. The rules are checked by
// common/math/geometry: the rank of matrix (2.1), the sign test of 2.1.1 on every pair of edges
// that are not neighbours, and the turns (cross products). The pentagram turns left at every
// vertex: the turn test alone calls it convex, rule 2 is what rejects it.
// Controls: C convex pieces on / off (off: the right-hand copies as one GL_POLYGON, the mistake),
// O outline on / off.
#include <algorithm>
#include <cmath>

#include "common/math/geometry.hpp"
#include "labs/primitives/primitives.hpp"

namespace primitives {

using lab::geo::V2;

// The dart (a concave quadrilateral, P2 its reflex vertex) with its lower-left corner at (x, y),
// 32 pixels a unit; the pentagram of radius r about (x, y), P1 at the top, each vertex 144 degrees
// on from the last (computed in double, as the tests do).
std::vector<V2> dartAt(double x, double y) {
  std::vector<V2> v = {{0, 0}, {3, 1}, {6, 0}, {3, 4}};
  for (auto& p : v) p = V2(x, y) + 32.0 * p;
  return v;
}
std::vector<V2> pentagramAt(double x, double y, double r) {
  std::vector<V2> v;
  for (int k = 0; k < 5; ++k) {
    const double a = (90.0 + 144.0 * k) * 3.14159265358979323846 / 180.0;
    v.push_back({x + r * std::cos(a), y + r * std::sin(a)});
  }
  return v;
}

namespace {
constexpr double kDartX[2] = {30, 280}, kDartY = 260;  // the two copies of the dart
constexpr double kStarX[2] = {625, 865}, kStarY = 330, kStarR = 100;
const lab::Color kInk{0.1f, 0.1f, 0.1f, 1}, kGrey{0.3f, 0.3f, 0.3f, 1}, kRed{0.7f, 0.1f, 0.1f, 1};

// The star's five crossings sorted by angle about its centre: the inner pentagon.
std::vector<V2> innerPentagon(const std::vector<V2>& star, V2 centre) {
  std::vector<V2> q;
  for (const auto& c : lab::geo::selfCrossings(star)) q.push_back(c.point);
  std::sort(q.begin(), q.end(), [&](V2 a, V2 b) {
    return std::atan2(a.y - centre.y, a.x - centre.x) < std::atan2(b.y - centre.y, b.x - centre.x);
  });
  return q;
}
}  // namespace

class Nonconvex : public lab::kit::KitScene {
public:
  Nonconvex() : KitScene(Flat) {}
  void declare(lab::ParamList& l) override {
    l.add("pieces", pieces_, "draw the right-hand copies in convex pieces (off: as one GL_POLYGON, as on the left)");
    l.add("outline", outline_, "draw each polygon's outline P1 P2 ... P1 (GL_LINE_LOOP) over it");
  }
  std::vector<lab::SceneKey> keys() const override { return {{'C', "pieces", LAB_TEXT("convex pieces on / off")}, {'O', "outline", LAB_TEXT("outline on / off")}}; }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    ortho2D(b, 1000, 520);
    const std::vector<V2> darts[2] = {dartAt(kDartX[0], kDartY), dartAt(kDartX[1], kDartY)};
    const std::vector<V2> stars[2] = {pentagramAt(kStarX[0], kStarY, kStarR), pentagramAt(kStarX[1], kStarY, kStarR)};
    auto vtx = [&](V2 p) { b.vertex2f(float(p.x), float(p.y)); };
    auto polygon = [&](const std::vector<V2>& v, const char* what) {
      b.color(0.55f, 0.7f, 0.95f);
      b.comment(lab::tr(what));
      b.begin(gl::Polygon);
      for (const auto& p : v) vtx(p);
      b.end();
    };
    // Left of each pair: the polygon as given, one GL_POLYGON (the picture GL does not promise).
    polygon(darts[0], LAB_TEXT("the dart as one GL_POLYGON: not convex, so its pixels are the implementation's (Mesa: a fan from P1)"));
    polygon(stars[0], LAB_TEXT("the pentagram as one GL_POLYGON: its edges cross, so its pixels are the implementation's"));
    // Right: the same outlines in convex pieces, drawn alike by every GL.
    if (pieces_) {
      const auto& d = darts[1];
      b.comment(lab::tr("the dart in two convex pieces, cut along P2 P4 from its reflex vertex: (P1 P2 P4), (P2 P3 P4)"));
      b.begin(gl::Triangles);
      b.color(0.95f, 0.7f, 0.3f); vtx(d[0]); vtx(d[1]); vtx(d[3]);
      b.color(0.5f, 0.8f, 0.5f); vtx(d[1]); vtx(d[2]); vtx(d[3]);
      b.end();
      const auto& s = stars[1];
      const auto q = innerPentagon(s, {kStarX[1], kStarY});
      b.color(0.95f, 0.7f, 0.3f);
      b.comment(lab::tr("the pentagram's five tips: each vertex with the two crossings next to it (GL_TRIANGLES)"));
      b.begin(gl::Triangles);
      for (const auto& tip : s) {
        std::vector<V2> near = q;  // the two crossings nearest the tip are its triangle's base
        std::sort(near.begin(), near.end(), [&](V2 a, V2 c) { return glm::length(a - tip) < glm::length(c - tip); });
        vtx(tip); vtx(near[0]); vtx(near[1]);
      }
      b.end();
      b.color(0.5f, 0.8f, 0.5f);
      b.comment(lab::tr("the pentagram's inner pentagon, its five crossings in order: convex, so one GL_POLYGON"));
      b.begin(gl::Polygon);
      for (const auto& p : q) vtx(p);
      b.end();
    } else {
      polygon(darts[1], LAB_TEXT("the dart again as one GL_POLYGON (the mistake: no convex pieces)"));
      polygon(stars[1], LAB_TEXT("the pentagram again as one GL_POLYGON (the mistake: no convex pieces)"));
    }
    if (outline_) {
      b.color(0.1f, 0.1f, 0.1f);
      for (const auto* v : {&darts[0], &darts[1], &stars[0], &stars[1]}) {
        b.comment(lab::tr("the outline P1 P2 ... P1 the polygon was given by"));
        b.begin(gl::LineLoop);
        for (const auto& p : *v) vtx(p);
        b.end();
      }
    }
    labels(f, darts, stars);
  }

private:
  // The scene's text, in design units: the vertex names, and each rule checked.
  void labels(lab::Frame& f, const std::vector<V2> (&darts)[2], const std::vector<V2> (&stars)[2]) const {
    using namespace lab::geo;
    auto names = [&](const std::vector<V2>& v, V2 centre) {
      for (size_t i = 0; i < v.size(); ++i) {
        const V2 out = glm::normalize(v[i] - centre);  // each name just outside its vertex
        label(f, float(v[i].x + 14 * out.x) - 7, float(v[i].y + 14 * out.y) - 6, "P" + std::to_string(i + 1), kGrey);
      }
    };
    for (int k = 0; k < 2; ++k) {
      names(darts[k], darts[k][0] + V2(96, 46));
      names(stars[k], {kStarX[k], kStarY});
    }
    auto rules = [&](float x, const std::vector<V2>& v, const std::string& title) {
      std::vector<V3> v3;
      for (const auto& p : v) v3.push_back({p.x, p.y, 0});
      const auto cross = selfCrossings(v);
      const auto t = turns(v);
      label(f, x, 490, title);
      label(f, x, 190, lab::fill(lab::tr("1 coplanar: rank of (2.1) = {} (every z = 0): kept"), {std::to_string(coplanarityRank(v3))}), kGrey);
      const auto P = [](size_t k) { return "P" + std::to_string(k); };
      label(f, x, 172, cross.empty() ? std::string(lab::tr("2 no self-intersection: no two edges meet: kept"))
                                     : lab::fill(lab::tr("2 no self-intersection: {} crossings, [{}{}] x [{}{}] first: broken"),
                                                 {std::to_string(cross.size()), P(cross[0].i + 1), P(cross[0].i + 2), P(cross[0].j + 1),
                                                  P(cross[0].j + 2)}),
            cross.empty() ? kGrey : kRed);
      std::string right;
      for (size_t i = 0; i < t.size(); ++i)
        if (t[i] == Turn::Right) right += (right.empty() ? "P" : ", P") + std::to_string(i + 1);
      label(f, x, 154, convex(v) ? std::string(lab::tr("3 convex: every turn the same way: kept (rule 2 still fails)"))
                                 : lab::fill(lab::tr("3 convex: a right turn at {}: broken"), {right}),
            convex(v) ? kGrey : kRed);
    };
    rules(20, darts[0], lab::tr("a dart: simple but not convex"));
    rules(510, stars[0], lab::tr("a pentagram: every turn left, but not simple"));
    label(f, 20, 464, lab::tr("GL_POLYGON as given"));
    label(f, 255, 464, pieces_ ? lab::tr("convex pieces: GL_TRIANGLES") : lab::tr("GL_POLYGON again (the mistake)"));
    label(f, 510, 464, lab::tr("GL_POLYGON as given"));
    label(f, 745, 464, pieces_ ? "5 GL_TRIANGLES + 1 GL_POLYGON" : lab::tr("GL_POLYGON again (the mistake)"));
    label(f, 20, 100, lab::tr("GL draws GL_POLYGON right only when all three rules hold. For these two the left-hand pictures are Mesa's own"));
    label(f, 20, 82, lab::tr("(llvmpipe and softpipe cut the polygon into a fan of triangles from P1: the dart's notch is filled, the star"));
    label(f, 20, 64, lab::tr("keeps its five points and fills the two notches by P1 too); other GLs may differ. On the right, GL's promise:"));
    label(f, 20, 46, lab::tr("convex pieces, the dart cut along P2 P4 from the vertex where it turns right, the star as five tips and a pentagon."));
  }

  bool pieces_ = true, outline_ = true;
};

LAB_SCENE(Nonconvex, "nonconvex", "2.1.2", "GL_POLYGON's three rules: a dart and a pentagram drawn as given and in convex pieces", 1000, 520);

}  // namespace primitives
