// Section 2.1: segment intersection (2D sign test, 3D affine combinations), turns, convexity,
// coplanarity rank, the plane equation and front/back. Expected values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "common/math/geometry.hpp"

using namespace lab::geo;

TEST(Intersect2d, ProperCrossing) {
  // [(1,1),(9,7)] and [(1,8),(8,1)]: y = 1 + 3/4 (x - 1) and y = 9 - x meet at (5, 4).
  auto r = intersect2d({1, 1}, {9, 7}, {1, 8}, {8, 1});
  EXPECT_EQ(r.relation, Relation::Crossing);
  EXPECT_TRUE(r.intersects);
  EXPECT_NEAR(r.point.x, 5, 1e-12);
  EXPECT_NEAR(r.point.y, 4, 1e-12);
  EXPECT_LT(r.fA * r.fB, 0);
  EXPECT_LT(r.fC * r.fD, 0);
}

TEST(Intersect2d, Exercise241IsCollinearOverlap) {
  // All four points lie on y = x - 2; [AB] = [(3,1),(5,3)] lies inside [CD] = [(10,8),(1,-1)].
  auto r = intersect2d({3, 1}, {5, 3}, {10, 8}, {1, -1});
  EXPECT_EQ(r.relation, Relation::CollinearOverlap);
  EXPECT_DOUBLE_EQ(r.fA, 0);
  EXPECT_DOUBLE_EQ(r.fB, 0);
  EXPECT_NEAR(r.overlapFrom.x, 3, 1e-12);
  EXPECT_NEAR(r.overlapFrom.y, 1, 1e-12);
  EXPECT_NEAR(r.overlapTo.x, 5, 1e-12);
  EXPECT_NEAR(r.overlapTo.y, 3, 1e-12);
}

TEST(Intersect2d, CollinearDisjointAndParallel) {
  EXPECT_EQ(intersect2d({0, 0}, {1, 1}, {2, 2}, {3, 3}).relation, Relation::CollinearDisjoint);
  EXPECT_FALSE(intersect2d({0, 0}, {1, 1}, {2, 2}, {3, 3}).intersects);
  auto p = intersect2d({1, 2}, {8, 6}, {2, 0}, {9, 4});
  EXPECT_EQ(p.relation, Relation::Parallel);
  EXPECT_FALSE(p.intersects);
}

TEST(Intersect2d, TouchingAtAnEndpointAndMissing) {
  auto t = intersect2d({1, 1}, {5, 5}, {5, 5}, {9, 1});
  EXPECT_EQ(t.relation, Relation::Touching);
  EXPECT_NEAR(t.point.x, 5, 1e-12);
  // The lines cross at (5, 4) but the second segment stops short of it.
  auto d = intersect2d({1, 1}, {9, 7}, {1, 8}, {3, 6});
  EXPECT_EQ(d.relation, Relation::Disjoint);
  EXPECT_FALSE(d.intersects);
}

TEST(Intersect3d, Exercise242IsSkew) {
  // y gives s = 2/3, x gives t = 1/2, but z: 4 != 8/3.
  auto r = intersect3d({1, 2, 3}, {3, 2, 5}, {8, 6, 2}, {-1, 0, 3});
  EXPECT_EQ(r.relation, Relation::Skew);
  EXPECT_FALSE(r.intersects);
}

TEST(Intersect3d, CrossingInSpace) {
  // The diagonals of the square (0,0,1)-(2,0,1)-(2,2,1)-(0,2,1) meet at its centre.
  auto r = intersect3d({0, 0, 1}, {2, 2, 1}, {2, 0, 1}, {0, 2, 1});
  EXPECT_EQ(r.relation, Relation::Crossing);
  EXPECT_NEAR(r.point.x, 1, 1e-12);
  EXPECT_NEAR(r.point.y, 1, 1e-12);
  EXPECT_NEAR(r.point.z, 1, 1e-12);
  EXPECT_NEAR(r.t, 0.5, 1e-12);
  EXPECT_NEAR(r.s, 0.5, 1e-12);
}

TEST(Intersect3d, CollinearAndParallel) {
  EXPECT_EQ(intersect3d({0, 0, 0}, {2, 2, 2}, {1, 1, 1}, {3, 3, 3}).relation, Relation::CollinearOverlap);
  EXPECT_EQ(intersect3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}).relation, Relation::Parallel);
}

TEST(Turns, Exercise245) {
  std::vector<V2> p = {{1, 0}, {4, 0}, {7, 2}, {5, 4}, {8, 6}, {0, 7}};
  auto t = turns(p);
  ASSERT_EQ(t.size(), 6u);
  // z-components by hand: P1 21, P2 6, P3 10, P4 -10, P5 19, P6 55.
  EXPECT_DOUBLE_EQ(turn(p[2], p[3], p[4]), -10);
  EXPECT_DOUBLE_EQ(turn(p[0], p[1], p[2]), 6);
  EXPECT_EQ(t[3], Turn::Right);
  for (int i : {0, 1, 2, 4, 5}) EXPECT_EQ(t[size_t(i)], Turn::Left) << i;
  EXPECT_FALSE(convex(p));
}

TEST(Turns, ConvexAndDegenerate) {
  EXPECT_TRUE(convex({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_TRUE(convex({{0, 0}, {0, 1}, {1, 1}, {1, 0}}));  // clockwise is convex too
  EXPECT_FALSE(convex({{0, 0}, {1, 0}, {2, 0}}));         // collinear: a degenerate polygon
  EXPECT_FALSE(convex({{0, 0}, {1, 0}}));
}

TEST(SelfCrossings, DartPentagramSquare) {
  // The dart of primitives' nonconvex scene: not convex (a right turn at P2), but simple.
  const std::vector<V2> dart = {{0, 0}, {3, 1}, {6, 0}, {3, 4}};
  EXPECT_FALSE(convex(dart));
  EXPECT_TRUE(selfCrossings(dart).empty());
  // A bow tie: [P1P2] and [P3P4] cross at (3, 2), by hand: y = 2x/3 meets y = 4 - 2x/3.
  const auto bow = selfCrossings({{0, 0}, {6, 4}, {6, 0}, {0, 4}});
  ASSERT_EQ(bow.size(), 1u);
  EXPECT_EQ(bow[0].i, 0);
  EXPECT_EQ(bow[0].j, 2);
  EXPECT_NEAR(bow[0].point.x, 3, 1e-12);
  EXPECT_NEAR(bow[0].point.y, 2, 1e-12);
  // A pentagram turns left at every vertex, so rule 3's test passes it, yet its five edges cross
  // five times (each edge meets the two it is not next to).
  std::vector<V2> star;
  for (int k = 0; k < 5; ++k) {
    const double a = glm::radians(90.0 + 144.0 * k);
    star.push_back({std::cos(a), std::sin(a)});
  }
  EXPECT_TRUE(convex(star));
  EXPECT_EQ(selfCrossings(star).size(), 5u);
  EXPECT_TRUE(selfCrossings({{0, 0}, {1, 0}, {1, 1}, {0, 1}}).empty());  // a square: none
}

TEST(Coplanarity, Rank) {
  EXPECT_EQ(coplanarityRank({{2, 3, 5}, {3, 4, 6}, {0, 3, 4}, {3, 2, 5}}), 3);  // exercise 2.4.6: coplanar
  EXPECT_EQ(coplanarityRank({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}), 4);  // a tetrahedron
  EXPECT_EQ(coplanarityRank({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}), 2);             // collinear
}

TEST(Plane, Example21) {
  Plane p = planeThrough({1, 1, 1}, {-1, 1, 1}, {-1, -1, 1});
  EXPECT_DOUBLE_EQ(p.A, 0);
  EXPECT_DOUBLE_EQ(p.B, 0);
  EXPECT_DOUBLE_EQ(p.C, 4);
  EXPECT_DOUBLE_EQ(p.D, -4);
  EXPECT_EQ(side(p, {0, 0, 2}), Side::Front);
  EXPECT_EQ(side(p, {0, 0, 0}), Side::Back);
  EXPECT_EQ(equation(p), "4z - 4 = 0");
}

TEST(Plane, NormalIsTheCrossProductOfExercise247) {
  // Exercise 2.4.7: P1P2 x P2P3 = (A, B, C).
  V3 p1{2, 3, 5}, p2{5, 1, 2}, p3{-1, 4, 7};
  Plane pl = planeThrough(p1, p2, p3);
  V3 n = glm::cross(p2 - p1, p3 - p2);
  EXPECT_DOUBLE_EQ(pl.A, n.x);
  EXPECT_DOUBLE_EQ(pl.B, n.y);
  EXPECT_DOUBLE_EQ(pl.C, n.z);
  EXPECT_DOUBLE_EQ(pl(p1), 0);
  EXPECT_DOUBLE_EQ(pl(p2), 0);
  EXPECT_DOUBLE_EQ(pl(p3), 0);
}

TEST(Plane, Exercise248And249) {
  Plane abc = planeThrough({2, 3, 0}, {5, 4, 0}, {0, 8, 0});
  EXPECT_DOUBLE_EQ(abc.C, 17);
  EXPECT_DOUBLE_EQ(abc({-1, 2, 6}), 102);
  Plane abcd = planeThrough({-1, 0, 1}, {1, 0, 1}, {1, 0, -1});
  EXPECT_DOUBLE_EQ(abcd.B, 4);  // N = (0, 4, 0): towards +Oy
}

TEST(Hull, CounterClockwiseWithoutInnerOrEdgePoints) {
  // The square (0,0) (4,0) (4,4) (0,4) with a point inside (1,2), one on an edge (2,0) and a
  // repeated corner: the hull is the four corners, counter-clockwise from (0,0).
  const std::vector<V2> h = convexHull({{4, 4}, {1, 2}, {0, 0}, {2, 0}, {4, 0}, {0, 4}, {4, 4}});
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(h[0], V2(0, 0));
  EXPECT_EQ(h[1], V2(4, 0));
  EXPECT_EQ(h[2], V2(4, 4));
  EXPECT_EQ(h[3], V2(0, 4));
  EXPECT_TRUE(convex(h));
  // Collinear points have no area: the two ends.
  EXPECT_EQ(convexHull({{0, 0}, {1, 1}, {2, 2}}).size(), 2u);
}

TEST(Printing, LinearFormsAndArticlesAsTheNotesWriteThem) {
  EXPECT_EQ(linearForm({2, -2, -4}, {"x", "y"}), "2 x - 2 y - 4");  // not "2 x + -2 y + -4"
  EXPECT_EQ(linearForm({-1, 1, 0}, {"x", "y"}), "-x + y");
  EXPECT_EQ(linearForm({0, 0, 0}, {"x", "y"}), "0");
  EXPECT_EQ(linearForm({0, 0.5, 0, -1}, {"x", "y", "z"}, ""), "0.5y - 1");
  EXPECT_EQ(equation(planeThrough({1, 1, 1}, {-1, 1, 1}, {-1, -1, 1})), "4z - 4 = 0");  // Example 2.1
  EXPECT_EQ(withArticle("ellipse"), "an ellipse");
  EXPECT_EQ(withArticle("imaginary ellipse"), "an imaginary ellipse");
  EXPECT_EQ(withArticle("hyperbola"), "a hyperbola");
  EXPECT_EQ(withArticle("parallel lines"), "a pair of parallel lines");
  EXPECT_EQ(withArticle("double point"), "a double point");
}
