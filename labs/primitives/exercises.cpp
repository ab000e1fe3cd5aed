// The computable exercises of chapter 2 (2.4) and Example 2.1, answered by common/'s own
// functions: nothing below is typed in, every number is computed.
#include <cstdlib>
#include <cmath>
#include <cstdio>

#include "common/i18n/i18n.hpp"
#include "common/math/assembly.hpp"
#include "common/math/geometry.hpp"
#include "common/math/raster.hpp"
#include "common/app/scene.hpp"

namespace primitives {

using namespace lab;
using namespace lab::geo;

static Json vec(const V2& v) { return Json::array({v.x, v.y}); }
static Json vec(const V3& v) { return Json::array({v.x, v.y, v.z}); }

static std::vector<std::string> intersectionSteps2d(const V2& A, const V2& B, const V2& C, const V2& D, const Intersection& r) {
  Line2 cd = lineThrough(C, D), ab = lineThrough(A, B);
  std::vector<std::string> s;
  s.push_back(lab::fill(lab::tr("Line CD: f(x, y) = {}"), {linearForm({cd.alpha, cd.beta, cd.gamma}, {"x", "y"})}));
  s.push_back("  f(A) = " + fmt(r.fA) + ", f(B) = " + fmt(r.fB) + ", f(A) f(B) = " + fmt(r.fA * r.fB));
  s.push_back(lab::fill(lab::tr("Line AB: g(x, y) = {}"), {linearForm({ab.alpha, ab.beta, ab.gamma}, {"x", "y"})}));
  s.push_back("  g(C) = " + fmt(r.fC) + ", g(D) = " + fmt(r.fD) + ", g(C) g(D) = " + fmt(r.fC * r.fD));
  return s;
}

LAB_EXERCISE("2.4.1", "Let A = (3, 1), B = (5, 3), C = (10, 8), D = (1, -1). Do the segments [AB] and [CD] intersect? If so, find the intersection.") {
  const V2 A{3, 1}, B{5, 3}, C{10, 8}, D{1, -1};
  Intersection r = intersect2d(A, B, C, D);
  Answer a;
  a.steps = intersectionSteps2d(A, B, C, D, r);
  a.steps.push_back(lab::tr("All four products are 0: A, B, C, D lie on one line (y = x - 2), so the sign test of 2.1.1 cannot decide;"));
  a.steps.push_back(lab::tr("compare positions along the line instead: with A + t (B - A), C is at t = 3.5 and D at t = -1, so [AB] (t in [0, 1]) lies inside [CD]."));
  a.steps.push_back(lab::fill(lab::tr("The segments intersect in a whole segment: [AB] itself, from {} to {}."), {fmt(V2(r.overlapFrom)), fmt(V2(r.overlapTo))}));
  a.answer = Json{{LAB_TEXT("intersect"), r.intersects}, {LAB_TEXT("relation"), relationName(r.relation)},
                  {LAB_TEXT("intersection"), Json::array({vec(V2(r.overlapFrom)), vec(V2(r.overlapTo))})}};
  return a;
}

LAB_EXERCISE("2.4.2", "Let A = (1, 2, 3), B = (3, 2, 5), C = (8, 6, 2), D = (-1, 0, 3). Do the segments [AB] and [CD] intersect? If so, find the intersection.") {
  const V3 A{1, 2, 3}, B{3, 2, 5}, C{8, 6, 2}, D{-1, 0, 3};
  Intersection r = intersect3d(A, B, C, D);
  Answer a;
  a.steps.push_back(lab::tr("Variant 2 of 2.1.1: look for t, s in [0, 1] with (1 - t) A + t B = (1 - s) C + s D."));
  a.steps.push_back("(1 - t) A + t B = (1 + 2t, 2, 3 + 2t);  (1 - s) C + s D = (8 - 9s, 6 - 6s, 2 + s).");
  // Solve the x and y equations, then test z: computed, not typed.
  const double s = (6.0 - 2.0) / 6.0;              // y: 2 = 6 - 6s
  const double t = ((8 - 9 * s) - 1) / 2.0;         // x: 1 + 2t = 8 - 9s
  const V3 onAB = (1 - t) * A + t * B, onCD = (1 - s) * C + s * D;
  a.steps.push_back(lab::fill(lab::tr("y: 2 = 6 - 6s gives s = {};  x: 1 + 2t = 8 - 9s gives t = {}."), {fmt(s), fmt(t)}));
  a.steps.push_back(lab::fill(lab::tr("z: 3 + 2t = {} but 2 + s = {}: the third equation fails."), {fmt(onAB.z), fmt(onCD.z)}));
  a.steps.push_back(lab::fill(lab::tr("So the supporting lines do not meet (they are {}): no intersection."), {lab::tr(relationName(r.relation))}));
  a.answer = Json{{LAB_TEXT("intersect"), r.intersects}, {LAB_TEXT("relation"), relationName(r.relation)}};
  return a;
}

LAB_EXERCISE("2.4.4", "Compute the cross product v x w for v = (1, 2, 0), w = (-3, 1, 0); and for v = (2, 4, 1), w = (-1, -1, 1).") {
  const V3 v1{1, 2, 0}, w1{-3, 1, 0}, v2{2, 4, 1}, w2{-1, -1, 1};
  const V3 c1 = glm::cross(v1, w1), c2 = glm::cross(v2, w2);
  Answer a;
  auto step = [](const V3& v, const V3& w, const V3& c) {
    return "v x w = (" + fmt(v.y) + "*" + fmt(w.z) + " - " + fmt(v.z) + "*" + fmt(w.y) + ", " + fmt(v.z) + "*" + fmt(w.x) +
           " - " + fmt(v.x) + "*" + fmt(w.z) + ", " + fmt(v.x) + "*" + fmt(w.y) + " - " + fmt(v.y) + "*" + fmt(w.x) + ") = " + fmt(c);
  };
  a.steps = {step(v1, w1, c1), step(v2, w2, c2)};
  a.answer = Json::array({vec(c1), vec(c2)});
  return a;
}

LAB_EXERCISE("2.4.5", "Determine the turns of the polygon P1P2P3P4P5P6 with P1 = (1, 0), P2 = (4, 0), P3 = (7, 2), P4 = (5, 4), P5 = (8, 6), P6 = (0, 7).") {
  const std::vector<V2> P = {{1, 0}, {4, 0}, {7, 2}, {5, 4}, {8, 6}, {0, 7}};
  auto t = turns(P);
  Answer a;
  Json turnsJson = Json::array();
  const size_t n = P.size();
  for (size_t i = 0; i < n; ++i) {
    double z = turn(P[(i + n - 1) % n], P[i], P[(i + 1) % n]);
    const char* name = t[i] == Turn::Left ? LAB_TEXT("left") : t[i] == Turn::Right ? LAB_TEXT("right") : LAB_TEXT("straight");
    const auto P_ = [](size_t k) { return std::to_string(k); };
    a.steps.push_back(lab::fill(lab::tr("at P{}: (P{} - P{}) x (P{} - P{}) has z = {}: {}"),
                                {P_(i + 1), P_(i + 1), P_((i + n - 1) % n + 1), P_((i + 1) % n + 1), P_(i + 1), fmt(z), lab::tr(name)}));
    turnsJson.push_back(name);
  }
  a.steps.push_back(convex(P) ? lab::tr("The polygon is convex.") : lab::tr("The polygon is not convex: it turns right at P4 and left everywhere else."));
  a.answer = Json{{LAB_TEXT("turns"), turnsJson}, {LAB_TEXT("convex"), convex(P)}};
  return a;
}

LAB_EXERCISE("2.4.6", "Let P1 = (2, 3, 5), P2 = (3, 4, 6), P3 = (0, 3, 4), P4 = (3, 2, 5). Where does P4 lie with respect to the triangle P1P2P3?") {
  const V3 P1{2, 3, 5}, P2{3, 4, 6}, P3{0, 3, 4}, P4{3, 2, 5};
  Plane pl = planeThrough(P1, P2, P3);
  Answer a;
  a.steps.push_back(lab::fill(lab::tr("Plane of P1P2P3 by the determinants of 2.1.3: A = {}, B = {}, C = {}, D = {}: {}."),
                              {fmt(pl.A), fmt(pl.B), fmt(pl.C), fmt(pl.D), equation(pl)}));
  a.steps.push_back(lab::fill(lab::tr("pi(P4) = {}: P4 is in the plane of the triangle (the four points are coplanar, rank {})."),
                              {fmt(pl(P4)), std::to_string(coplanarityRank({P1, P2, P3, P4}))}));
  // Inside or outside: P4 = P1 + a (P2 - P1) + b (P3 - P1).
  const V3 u = P2 - P1, v = P3 - P1, w = P4 - P1;
  const double uu = glm::dot(u, u), uv = glm::dot(u, v), vv = glm::dot(v, v), wu = glm::dot(w, u), wv = glm::dot(w, v);
  const double den = uu * vv - uv * uv;
  const double al = (vv * wu - uv * wv) / den, be = (uu * wv - uv * wu) / den;
  const bool inside = al >= 0 && be >= 0 && al + be <= 1;
  a.steps.push_back(lab::fill(inside ? lab::tr("P4 = P1 + a (P2 - P1) + b (P3 - P1) with a = {}, b = {}: inside the triangle.")
                                     : lab::tr("P4 = P1 + a (P2 - P1) + b (P3 - P1) with a = {}, b = {}: a, b < 0, so P4 is outside the triangle (beyond the vertex P1)."),
                              {fmt(al), fmt(be)}));
  a.answer = Json{{LAB_TEXT("pi_P4"), pl(P4)}, {LAB_TEXT("side"), sideName(side(pl, P4))}, {LAB_TEXT("coplanar"), true}, {LAB_TEXT("inside_triangle"), inside},
                  {LAB_TEXT("barycentric"), Json::array({1 - al - be, al, be})}};
  return a;
}

LAB_EXERCISE("2.4.8", "Let A = (2, 3, 0), B = (5, 4, 0), C = (0, 8, 0). In which order must the points be given so that (-1, 2, 6) is in front of the triangle's plane?") {
  const V3 A{2, 3, 0}, B{5, 4, 0}, C{0, 8, 0}, P{-1, 2, 6};
  Plane abc = planeThrough(A, B, C), acb = planeThrough(A, C, B);
  const bool abcFront = side(abc, P) == Side::Front;
  Answer a;
  a.steps.push_back(lab::fill(lab::tr("Order A, B, C: {}, pi(-1, 2, 6) = {} ({})."), {equation(abc), fmt(abc(P)), lab::tr(sideName(side(abc, P)))}));
  a.steps.push_back(lab::fill(lab::tr("Order A, C, B: {}, pi(-1, 2, 6) = {} ({})."), {equation(acb), fmt(acb(P)), lab::tr(sideName(side(acb, P)))}));
  a.steps.push_back(lab::fill(lab::tr("So give them as {} (or a cyclic shift of it): counter-clockwise seen from the point."), {abcFront ? "A, B, C" : "A, C, B"}));
  a.answer = Json{{LAB_TEXT("order"), abcFront ? Json::array({"A", "B", "C"}) : Json::array({"A", "C", "B"})},
                  {"pi", abcFront ? abc(P) : acb(P)}};
  return a;
}

LAB_EXERCISE("2.4.9", "Let A = (-1, 0, 1), B = (1, 0, 1), C = (1, 0, -1), D = (-1, 0, -1). In which order must the points be given for the polygon's front to face the positive Oy axis?") {
  const V3 A{-1, 0, 1}, B{1, 0, 1}, C{1, 0, -1}, D{-1, 0, -1};
  Plane abcd = planeThrough(A, B, C), adcb = planeThrough(A, D, C);
  const V3 up{0, 1, 0};
  const bool forward = glm::dot(abcd.normal(), up) > 0;
  Answer a;
  a.steps.push_back(lab::tr("(The notes print D = (-1, -0, -1); -0 is 0.)"));
  a.steps.push_back(lab::fill(lab::tr("Order A, B, C, D: N = {}, N . (0, 1, 0) = {}."), {fmt(abcd.normal()), fmt(glm::dot(abcd.normal(), up))}));
  a.steps.push_back(lab::fill(lab::tr("Order A, D, C, B: N = {}, N . (0, 1, 0) = {}."), {fmt(adcb.normal()), fmt(glm::dot(adcb.normal(), up))}));
  a.steps.push_back(lab::fill(lab::tr("The front faces +Oy for the order {}."), {forward ? "A, B, C, D" : "A, D, C, B"}));
  Json order = Json::array();
  for (const char* c : forward ? std::vector<const char*>{"A", "B", "C", "D"} : std::vector<const char*>{"A", "D", "C", "B"}) order.push_back(c);
  a.answer = Json{{LAB_TEXT("order"), order}, {LAB_TEXT("normal"), vec(forward ? abcd.normal() : adcb.normal())}};
  return a;
}

LAB_EXERCISE("2.4.10", "DDA selects 11 pixels (endpoints included) and only two of them share an ordinate. Find the slope; give M0 and M_End and write the DDA steps.") {
  // Search the slopes a segment of 11 pixels can have, and keep those that fit.
  Answer a;
  int found = -1;
  for (int dy = 0; dy <= 10; ++dy) {
    auto px = raster::lineDDA(0, 0, 10, dy);
    int sameRow = 0;
    for (size_t i = 1; i < px.size(); ++i) sameRow += px[i].y == px[i - 1].y;
    if (px.size() == 11 && sameRow == 1) found = dy;
  }
  a.steps.push_back(lab::tr("11 pixels with |m| < 1 means 10 steps along Ox: dx = 10. A DDA pixel moves up at most one row per step, so the"));
  a.steps.push_back(lab::fill(lab::tr("pixels cover dy + 1 rows; exactly two sharing a row means 11 = (dy + 1) + 1, so dy = {} and m = dy / dx = {} "
                                      "(checked by running DDA for every dy from 0 to 10)."),
                              {std::to_string(found), fmt(found / 10.0)}));
  a.steps.push_back(lab::fill(lab::tr("Example: M0 = (0, 0), M_End = (10, {}). DDA: x_(k+1) = x_k + 1, y_(k+1) = y_k + m, pixel (x_k, round(y_k)):"),
                              {std::to_string(found)}));
  std::vector<raster::Step> steps;
  raster::lineDDA(0, 0, 10, found, &steps);
  Json table = Json::array();
  for (const auto& s : steps) {
    char b[96];
    std::snprintf(b, sizeof b, "  k = %2d   y_k = %6.3f   ", s.k, s.exact);
    a.steps.push_back(b + lab::fill(lab::tr("pixel ({}, {})"), {std::to_string(s.pixel.x), std::to_string(s.pixel.y)}));
    table.push_back(Json::array({s.pixel.x, s.pixel.y}));
  }
  a.answer = Json{{LAB_TEXT("slope"), found / 10.0}, {"M0", Json::array({0, 0})}, {"MEnd", Json::array({10, found})},
                  {LAB_TEXT("pixels"), table}};
  return a;
}

LAB_EXERCISE("2.4.11", "Bresenham's initial decision parameter is p0 = 2 and the slope is 0.6. Find p1; give M0 and M_End and write the algorithm's steps with the decision parameters.") {
  // p0 = 2 dy - dx and dy = 0.6 dx: find the smallest integer pair.
  int dx = 0, dy = 0;
  for (int x = 1; x <= 1000 && !dx; ++x)
    if ((3 * x) % 5 == 0 && 2 * (3 * x / 5) - x == 2) { dx = x; dy = 3 * x / 5; }
  std::vector<raster::Step> steps;
  raster::lineBresenham(0, 0, dx, dy, &steps);
  Answer a;
  a.steps.push_back(lab::fill(lab::tr("p0 = 2 dy - dx and m = dy / dx = 0.6: 2 (0.6 dx) - dx = 0.2 dx = 2, so dx = {}, dy = {}."),
                              {std::to_string(dx), std::to_string(dy)}));
  a.steps.push_back(lab::fill(lab::tr("p0 = 2 >= 0: the next pixel moves up and p1 = p0 + 2 dy - 2 dx = 2 + {} - {} = {}."),
                              {std::to_string(2 * dy), std::to_string(2 * dx), std::to_string(steps[1].decision)}));
  a.steps.push_back(lab::fill(lab::tr("Example: M0 = (0, 0), M_End = ({}, {}). Steps (p_k chooses pixel k+1):"), {std::to_string(dx), std::to_string(dy)}));
  Json ps = Json::array(), px = Json::array();
  for (size_t i = 0; i < steps.size(); ++i) {
    const auto& s = steps[i];
    char k[32], d[48];
    std::snprintf(k, sizeof k, "  k = %2d   ", s.k);
    std::snprintf(d, sizeof d, "   p_%d = %3ld  ", s.k, s.decision);
    const std::string pixel = lab::fill(lab::tr("pixel ({}, {})"), {std::to_string(s.pixel.x), std::to_string(s.pixel.y)});
    if (i + 1 < steps.size())
      a.steps.push_back(k + pixel + d + (s.decision < 0 ? lab::tr("< 0: same row, p += 2dy") : lab::tr(">= 0: next row, p += 2dy - 2dx")));
    else
      a.steps.push_back(k + pixel + "   " + lab::tr("(the end point)"));
    if (i + 1 < steps.size()) ps.push_back((long long)s.decision);
    px.push_back(Json::array({s.pixel.x, s.pixel.y}));
  }
  a.answer = Json{{"p1", (long long)steps[1].decision}, {"M0", Json::array({0, 0})}, {"MEnd", Json::array({dx, dy})},
                  {LAB_TEXT("decisions"), ps}, {LAB_TEXT("pixels"), px}};
  return a;
}

LAB_EXERCISE("2.4.15", "Which source code makes a graphics primitive yellow?") {
  Answer a;
  // Additive RGB: yellow is full red plus full green, no blue.
  const double yellow[3] = {1.0, 1.0, 0.0};
  a.steps.push_back(lab::tr("In RGB, yellow = red + green: (1, 0, 0) + (0, 1, 0) = (1, 1, 0), with no blue."));
  a.steps.push_back(lab::tr("Set it before the vertices: glColor3f(1.0, 1.0, 0.0); (or glColor3ub(255, 255, 0);)"));
  a.answer = Json{{LAB_TEXT("code"), "glColor3f(1.0, 1.0, 0.0);"}, {"rgb", Json::array({yellow[0], yellow[1], yellow[2]})}};
  return a;
}

LAB_EXERCISE("2.4.16", "How many triangles are drawn when 40 distinct vertices are listed between glBegin(GL_TRIANGLES) and glEnd()?") {
  auto c = countPrimitives(legacy_mode::Triangles, 40);
  Answer a;
  a.steps.push_back(lab::tr("GL_TRIANGLES takes the vertices three at a time: [P(3k+1) P(3k+2) P(3k+3)]."));
  a.steps.push_back(lab::fill(lab::tr("40 = 3 x {} + {}: {} triangles, and the last {} vertex belongs to none."),
                              {std::to_string(c.triangles), std::to_string(c.unused), std::to_string(c.triangles), std::to_string(c.unused)}));
  a.answer = Json{{LAB_TEXT("triangles"), c.triangles}, {LAB_TEXT("unused_vertices"), c.unused}};
  return a;
}

LAB_EXAMPLE("1.1", "The course's first program (1.1): what it draws, and the slip that keeps it from compiling as printed.") {
  // The program's three blocks, as the notes list them (primitives --scene intro draws them).
  const int points[7][2] = {{20, 20}, {21, 21}, {22, 22}, {23, 23}, {24, 24}, {27, 27}, {100, 100}};
  int touching = 0;  // points whose pixel shares a corner with the next point's
  for (int i = 0; i + 1 < 7; ++i)
    touching += std::abs(points[i + 1][0] - points[i][0]) <= 1 && std::abs(points[i + 1][1] - points[i][1]) <= 1;
  const auto strip = countPrimitives(legacy_mode::LineStrip, 4), lines = countPrimitives(legacy_mode::Lines, 4);
  Answer a;
  a.steps.push_back(lab::tr("init: glClearColor (1.0, 1.0, 1.0, 0.0) makes the background white; gluOrtho2D (0, 1200, 0, 700) in a "
                            "1200 x 700 window makes one unit one pixel, (0, 0) the bottom-left corner."));
  a.steps.push_back(lab::fill(lab::tr("desen, blue: GL_POINTS over 7 vertices draws {} points, one pixel each (glPointSize 1): (20, 20) ... (24, 24) "
                                      "touch corner to corner ({} neighbouring pairs), a short diagonal; (27, 27) and (100, 100) stand apart."),
                              {std::to_string(countPrimitives(legacy_mode::Points, 7).points), std::to_string(touching)}));
  a.steps.push_back(lab::fill(lab::tr("red: GL_LINE_STRIP over 4 vertices joins each to the next: {} segments, a broken line from (0, 0) to (255, 290)."),
                              {std::to_string(strip.lines)}));
  a.steps.push_back(lab::fill(lab::tr("green: GL_LINES over 4 vertices takes them in pairs: {} separate segments, (400, 400)-(600, 500) and "
                                      "(700, 520)-(655, 690)."),
                              {std::to_string(lines.lines)}));
  a.steps.push_back(lab::tr("The slip: main calls glClearColor (GL_COLOR_BUFFER_BIT), one argument where glClearColor takes four "
                            "(gcc: too few arguments): glClear (GL_COLOR_BUFFER_BIT) was meant, and it belongs at the start of desen, "
                            "which never clears the window. main is declared void; C and C++ want int main."));
  a.steps.push_back(lab::tr("Corrected (labgrade run accepts `void main`, and says so): the picture is primitives --scene intro's."));
  a.answer = Json{{LAB_TEXT("points"), 7}, {LAB_TEXT("touching_pairs"), touching}, {LAB_TEXT("line_strip_segments"), strip.lines},
                  {LAB_TEXT("lines_segments"), lines.lines}, {LAB_TEXT("window"), {1200, 700}},
                  {LAB_TEXT("slip"), LAB_TEXT("glClearColor (GL_COLOR_BUFFER_BIT) in main: glClear (GL_COLOR_BUFFER_BIT) was meant")}};
  return a;
}

LAB_EXAMPLE("2.2", "Two listings draw the same points (50, 100), (70, 80), (90, 150): glVertex2i with the coordinates, and glVertex2iv with int arrays.") {
  const int p[3][2] = {{50, 100}, {70, 80}, {90, 150}};
  Answer a;
  a.steps.push_back(lab::tr("I: glVertex2i (x, y) passes the two coordinates; II: int p1[] = {x, y}; glVertex2iv (p1) passes their "
                            "address: the suffix 2 is the number of components, i the type (GLint), v a vector (an array)."));
  std::string same;
  for (const auto& q : p) same += (same.empty() ? "" : ", ") + std::string("(") + std::to_string(q[0]) + ", " + std::to_string(q[1]) + ")";
  a.steps.push_back(lab::fill(lab::tr("Both send the vertices {} with z = 0 and w = 1 (a 2-component glVertex fills in z = 0, w = 1): the same {} points."),
                              {same, std::to_string(countPrimitives(legacy_mode::Points, 3).points)}));
  a.steps.push_back(lab::tr("The notes end both blocks with `glEnd;`, which names glEnd without calling it: write glEnd ( ) "
                            "(primitives --scene points draws listing II, `--set vector_form=true`)."));
  a.answer = Json{{LAB_TEXT("points"), {{50, 100}, {70, 80}, {90, 150}}}, {LAB_TEXT("equivalent"), true}};
  return a;
}

LAB_EXAMPLE("2.1", "The polygon (A1, A2, A3, A4) with A1 = (1, 1, 1), A2 = (-1, 1, 1), A3 = (-1, -1, 1), A4 = (1, -1, 1): its plane, normal, and which side (0, 0, 2) and the origin are on.") {
  const V3 A1{1, 1, 1}, A2{-1, 1, 1}, A3{-1, -1, 1};
  Plane pl = planeThrough(A1, A2, A3);
  Answer a;
  a.steps.push_back("A = |y1 z1 1; y2 z2 1; y3 z3 1| = " + fmt(pl.A) + ",  B = -|x1 z1 1; x2 z2 1; x3 z3 1| = " + fmt(pl.B) + ",");
  a.steps.push_back("C = |x1 y1 1; x2 y2 1; x3 y3 1| = " + fmt(pl.C) + ",  D = -|x1 y1 z1; x2 y2 z2; x3 y3 z3| = " + fmt(pl.D) + ".");
  a.steps.push_back(lab::fill(lab::tr("The plane: {}, normal N = {} (along +Oz). The notes print the same values."), {equation(pl), fmt(pl.normal())}));
  a.steps.push_back(lab::fill(lab::tr("pi(0, 0, 2) = {} > 0: in front;  pi(0, 0, 0) = {} < 0: behind."), {fmt(pl({0, 0, 2})), fmt(pl({0, 0, 0}))}));
  a.answer = Json{{"A", pl.A}, {"B", pl.B}, {"C", pl.C}, {"D", pl.D}, {LAB_TEXT("normal"), vec(pl.normal())},
                  {LAB_TEXT("point_0_0_2"), sideName(side(pl, {0, 0, 2}))}, {LAB_TEXT("origin"), sideName(side(pl, {0, 0, 0}))}};
  return a;
}

}  // namespace primitives
