// Chapter 2's exercises 2.4.3, 2.4.7, 2.4.12, 2.4.13 and 2.4.14: conditions (2.1) and (2.2), the
// plane's normal, the other octants of the line algorithms, the midpoint circle, and the line
// algorithms' robustness and speed. Computed by common/math (geometry, raster, projective).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <random>

#include "common/i18n/i18n.hpp"
#include "common/app/scene.hpp"
#include "common/math/geometry.hpp"
#include "common/math/projective.hpp"
#include "common/math/raster.hpp"

namespace primitives {

using namespace lab;
using namespace lab::geo;

namespace {

// An integer in [lo, hi] from the generator's own output, which the standard fixes (unlike
// std::uniform_int_distribution's mapping, which differs between libstdc++ and libc++): the same
// random segments natively, on Windows and in a browser. The modulo's bias is below 1e-7.
int uniformInt(std::mt19937& rng, int lo, int hi) { return lo + int(rng() % uint32_t(hi - lo + 1)); }

// The 4 x N matrix of (2.1): rows 1, x, y, z, exactly.
proj::Mat matrix21(const std::vector<V3>& p) {
  proj::Mat m(4);
  for (const V3& q : p) {
    m[0].push_back(1);
    m[1].push_back((long long)std::llround(q.x));
    m[2].push_back((long long)std::llround(q.y));
    m[3].push_back((long long)std::llround(q.z));
  }
  return m;
}
// The dimension of <P1P2, ..., P1PN> (2.2): the rank of the 3 x (N - 1) matrix of the vectors.
int dim22(const std::vector<V3>& p) {
  proj::Mat m(3);
  for (size_t i = 1; i < p.size(); ++i)
    for (int k = 0; k < 3; ++k) m[size_t(k)].push_back((long long)std::llround(p[i][k] - p[0][k]));
  return proj::eliminate(m, {}).rank();
}
std::string pixels(const std::vector<raster::Pixel>& px) {
  std::string s;
  for (const auto& p : px) s += (s.empty() ? "" : " ") + ("(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")");
  return s;
}
Json json(const std::vector<raster::Pixel>& px) {
  Json j = Json::array();
  for (const auto& p : px) j.push_back(Json::array({p.x, p.y}));
  return j;
}

}  // namespace

LAB_EXERCISE("2.4.3", "Show that conditions (2.1) and (2.2) are equivalent. What does it mean geometrically when the equality in (2.1) becomes an inequality?") {
  Answer a;
  a.steps.push_back(lab::tr("(2.1): rank [1 ... 1; x_P1 ... x_PN; y_P1 ... y_PN; z_P1 ... z_PN] = 3. Subtract column 1 from every other "
                    "column (the rank does not change): the columns become (1, P1) and (0, P1Pi), i = 2..N."));
  a.steps.push_back(lab::tr("The first row is now (1, 0, ..., 0), so the rank is 1 + rank [P1P2 ... P1PN] = 1 + dim <P1P2, ..., P1PN>: "
                    "rank 3 in (2.1) exactly when the dimension in (2.2) is 2."));
  // On the chapter's own points: exercise 2.4.6's four points (coplanar) and Example 2.1's square
  // with the point (0, 0, 2) (not coplanar).
  Json cases = Json::array();
  const std::vector<std::pair<std::string, std::vector<V3>>> sets = {
      {LAB_TEXT("2.4.6's P1..P4"), {{2, 3, 5}, {3, 4, 6}, {0, 3, 4}, {3, 2, 5}}},
      {LAB_TEXT("Example 2.1's A1, A2, A3 and (0, 0, 2)"), {{1, 1, 1}, {-1, 1, 1}, {-1, -1, 1}, {0, 0, 2}}}};
  for (const auto& [name, pts] : sets) {
    const proj::Mat m = matrix21(pts);
    const int rank = proj::eliminate(m, {}).rank(), dim = dim22(pts);
    const proj::Rational det = proj::det(m);
    const Plane pl = planeThrough(pts[0], pts[1], pts[2]);
    const double pi4 = pl(pts[3]);
    a.steps.push_back(lab::fill(lab::tr("{}: rank (2.1) = {}, dim (2.2) = {}; the 4 x 4 determinant = {}, the plane of the first three at the fourth: pi = {}"),
                                {lab::tr(name), std::to_string(rank), std::to_string(dim), det.str(), fmt(pi4)}) +
                      (det.isZero() && pi4 == 0 ? std::string(" ") + lab::tr("(both 0: the fourth point is on the plane)")
                       : det.value() == pi4 || det.value() == -pi4 ? std::string(" ") + lab::tr("(the same up to sign: the determinant is the plane equation)") : std::string()));
    cases.push_back(Json{{LAB_TEXT("points"), name}, {LAB_TEXT("rank_2_1"), rank}, {LAB_TEXT("dim_2_2"), dim}, {"det", det.value()},
                         {LAB_TEXT("plane_value"), pi4}});
  }
  a.steps.push_back(lab::tr("An inequality: rank 4 (dim 3): the points are not coplanar; for four points the determinant is not 0, and its "
                    "sign tells on which side of the plane of the first three the fourth lies: the front (pi > 0) or the back "
                    "(pi < 0) of 2.1.3. Rank < 3 (dim < 2) instead: the points are collinear (or all equal): no plane at all."));
  a.answer = Json{{LAB_TEXT("equivalent"), true}, {LAB_TEXT("cases"), cases}};
  return a;
}

LAB_EXERCISE("2.4.7", "For three non-collinear points P1, P2, P3, expand the determinant of (2.1) into A x + B y + C z + D = 0 and check that P1P2 x P2P3 = (A, B, C).") {
  Answer a;
  a.steps.push_back(lab::tr("Let A = y1 (z2 - z3) + y2 (z3 - z1) + y3 (z1 - z2), and cyclically B = z1 (x2 - x3) + z2 (x3 - x1) + "
                    "z3 (x1 - x2), C = x1 (y2 - y3) + x2 (y3 - y1) + x3 (y1 - y2), D = -det [x1 x2 x3; y1 y2 y3; z1 z2 z3] "
                    "(2.1.3's determinants, with the sign that makes the front counter-clockwise), and pi(x, y, z) = A x + B y + "
                    "C z + D."));
  a.steps.push_back(lab::tr("Expanding det [1 1 1 1; x x1 x2 x3; y y1 y2 y3; z z1 z2 z3] along its first column, the coefficient of x is "
                    "(-1)^(2+1) det [1 1 1; y1 y2 y3; z1 z2 z3] = -A: with the point (x, y, z) in the first column the "
                    "determinant is -pi(x, y, z). With the point in the last column, det [1 1 1 1; x1 x2 x3 x; y1 y2 y3 y; "
                    "z1 z2 z3 z] (three column swaps away), it is +pi(x, y, z), and its coefficients are A, B, C, D."));
  // Example 2.1's square and the point (0, 0, 2): the two determinants, computed.
  const V3 E1{1, 1, 1}, E2{-1, 1, 1}, E3{-1, -1, 1}, Q{0, 0, 2};
  auto column = [](const V3& p) { return glm::dvec4(1, p.x, p.y, p.z); };
  const double first = glm::determinant(glm::dmat4(column(Q), column(E1), column(E2), column(E3)));
  const double last = glm::determinant(glm::dmat4(column(E1), column(E2), column(E3), column(Q)));
  const Plane ex21 = planeThrough(E1, E2, E3);
  a.steps.push_back(lab::fill(lab::tr("Example 2.1's A1, A2, A3 with the point (0, 0, 2): the point first gives {}, the point last {}; the plane is {}, "
                                      "and pi(0, 0, 2) = {}."),
                              {fmt(first), fmt(last), equation(ex21), fmt(ex21(Q))}));
  a.steps.push_back(lab::tr("P1P2 x P2P3 has first coordinate (y2 - y1)(z3 - z2) - (z2 - z1)(y3 - y2) = y2 z3 - y2 z2 - y1 z3 + y1 z2 - z2 y3 + "
                    "z2 y2 + z1 y3 - z1 y2 = y1 (z2 - z3) + y2 (z3 - z1) + y3 (z1 - z2) = A (the y2 z2 terms cancel); B and C "
                    "follow by the cyclic change x -> y -> z -> x."));
  const V3 P1{2, 3, 5}, P2{3, 4, 6}, P3{0, 3, 4};
  const Plane pl = planeThrough(P1, P2, P3);
  const V3 c = glm::cross(P2 - P1, P3 - P2);
  a.steps.push_back(lab::fill(lab::tr("On exercise 2.4.6's P1, P2, P3: (A, B, C) = {}, P1P2 x P2P3 = {}."), {fmt(pl.normal()), fmt(c)}));
  // And on many integer triples: exact in double for these sizes.
  std::mt19937 rng(7);
  const auto d = [&](std::mt19937& r) { return uniformInt(r, -50, 50); };
  int checked = 0, agree = 0;
  while (checked < 1000) {
    const V3 a1(d(rng), d(rng), d(rng)), a2(d(rng), d(rng), d(rng)), a3(d(rng), d(rng), d(rng));
    if (glm::length(glm::cross(a2 - a1, a3 - a1)) == 0) continue;  // collinear: no plane
    ++checked;
    agree += planeThrough(a1, a2, a3).normal() == glm::cross(a2 - a1, a3 - a2);
  }
  a.steps.push_back(lab::fill(lab::tr("And on {} random non-collinear integer triples: equal {} times."), {std::to_string(checked), std::to_string(agree)}));
  a.answer = Json{{"ABC", Json::array({pl.A, pl.B, pl.C})}, {LAB_TEXT("cross"), Json::array({c.x, c.y, c.z})},
                  {LAB_TEXT("random_checked"), checked}, {LAB_TEXT("random_equal"), agree},
                  {LAB_TEXT("example_2_1_point_first"), first}, {LAB_TEXT("example_2_1_point_last"), last}};
  return a;
}

LAB_EXERCISE("2.4.12", "a) How do DDA and Bresenham run from right to left? b) Write them for 0 < dx < dy. What other cases can occur?") {
  Answer a;
  Json j = Json::object();
  // a) Right to left: figure 2.2's segment (10, 20) - (20, 28), given from its right end.
  const auto ltrD = raster::lineDDA(10, 20, 20, 28), rtlD = raster::lineDDA(20, 28, 10, 20);
  const auto ltrB = raster::lineBresenham(10, 20, 20, 28), rtlB = raster::lineBresenham(20, 28, 10, 20);
  auto sameSet = [](std::vector<raster::Pixel> p, std::vector<raster::Pixel> q) {
    auto less = [](const raster::Pixel& u, const raster::Pixel& v) { return u.x < v.x || (u.x == v.x && u.y < v.y); };
    std::sort(p.begin(), p.end(), less);
    std::sort(q.begin(), q.end(), less);
    return p == q;
  };
  a.steps.push_back(lab::tr("a) From right to left the major coordinate decreases: DDA takes x_(k+1) = x_k - 1, y_(k+1) = y_k - m; Bresenham "
                    "keeps its integer test with dx = x_End - x_0 < 0 handled by stepping -1 (or simply swaps the two end points and "
                    "runs left to right)."));
  a.steps.push_back(lab::fill(sameSet(ltrD, rtlD) ? lab::tr("Figure 2.2's segment from (20, 28) to (10, 20): DDA {} (the same pixels as left to right).")
                                                  : lab::tr("Figure 2.2's segment from (20, 28) to (10, 20): DDA {} (differs from left to right at a tie)."),
                              {pixels(rtlD)}));
  a.steps.push_back(lab::fill(sameSet(ltrB, rtlB) ? lab::tr("Bresenham {} (the same pixels as left to right).")
                                                  : lab::tr("Bresenham {} (differs from left to right where the decision is 0: the tie goes the other way)."),
                              {pixels(rtlB)}));
  j[LAB_TEXT("right_to_left_dda_same")] = sameSet(ltrD, rtlD);
  j[LAB_TEXT("right_to_left_bresenham_same")] = sameSet(ltrB, rtlB);
  // b) Steep: (10, 10) - (14, 20): dx = 4 < dy = 10.
  std::vector<raster::Step> sd, sb;
  const auto dda = raster::lineDDA(10, 10, 14, 20, &sd), bres = raster::lineBresenham(10, 10, 14, 20, &sb);
  a.steps.push_back(lab::tr("b) 0 < dx < dy: the roles of x and y swap: y steps by 1, DDA adds 1/m = dx / dy to x and rounds it; Bresenham "
                    "uses p_0 = 2 dx - dy, p < 0: same column, p += 2 dx; else next column, p += 2 dx - 2 dy."));
  a.steps.push_back(lab::tr("On (10, 10) - (14, 20): dx = 4, dy = 10, 1/m = 0.4, p_0 = 2*4 - 10 = -2."));
  for (size_t k = 0; k < sd.size(); ++k) {
    char b[160];
    std::snprintf(b, sizeof b, "  k = %2zu   DDA x = %5.2f -> (%d, %d)   Bresenham p = %3ld -> (%d, %d)", k, sd[k].exact, sd[k].pixel.x,
                  sd[k].pixel.y, sb[k].decision, sb[k].pixel.x, sb[k].pixel.y);
    a.steps.push_back(b);
  }
  a.steps.push_back(lab::tr("The other cases: the eight octants by the sign of dx, the sign of dy and |m| < 1 or > 1 (and the special "
                    "cases dx = 0, dy = 0, |m| = 1). Each reduces to the first octant (0 < dy < dx) by swapping x and y when "
                    "|m| > 1 and by stepping -1 instead of +1 along an axis whose difference is negative."));
  j[LAB_TEXT("steep_dda")] = json(dda);
  j[LAB_TEXT("steep_bresenham")] = json(bres);
  j[LAB_TEXT("octants")] = 8;
  a.answer = j;
  return a;
}

LAB_EXERCISE("2.4.13", "Explain how Bresenham's method adapts to other curves (circle, ellipse, ...).") {
  Answer a;
  const int r = 5;
  std::vector<raster::Step> oct;
  raster::circleMidpoint(0, 0, r, &oct);
  a.steps.push_back(lab::tr("Bresenham's idea: step along the major axis and decide the other coordinate by the sign of an integer decision "
                    "parameter: the curve's implicit function F at the midpoint between the two candidate pixels, updated by "
                    "increments."));
  a.steps.push_back(lab::tr("Circle: F(x, y) = x^2 + y^2 - r^2. In the octant from (0, r) while x <= y, x steps by 1 and y stays or drops by "
                    "1: p_0 = F(1, r - 1/2) = 5/4 - r, taken as 1 - r in integers; p < 0: keep y, p += 2 x_(k+1) + 1; else y -= 1, "
                    "p += 2 x_(k+1) + 1 - 2 y_(k+1). The other seven octants are mirror images (x, y) -> (+-x, +-y), (+-y, +-x)."));
  a.steps.push_back(lab::tr("For r = 5:"));
  Json table = Json::array();
  for (const auto& s : oct) {
    char b[96];
    std::snprintf(b, sizeof b, "   p = %ld", s.decision);
    a.steps.push_back("  k = " + std::to_string(s.k) + "   " + lab::fill(lab::tr("pixel ({}, {})"), {std::to_string(s.pixel.x), std::to_string(s.pixel.y)}) + b);
    table.push_back(Json::array({s.pixel.x, s.pixel.y, (long long)s.decision}));
  }
  a.steps.push_back(lab::tr("Ellipse: F(x, y) = b^2 x^2 + a^2 y^2 - a^2 b^2. Only the four quadrants are symmetric, so each quadrant has two "
                    "regions: while the slope is above -1 (2 b^2 x < 2 a^2 y) x steps by 1 with p_0 = b^2 - a^2 b + a^2 / 4; then y "
                    "steps by -1 with a second decision parameter started at the last point of region 1. The same increments idea "
                    "gives parabolas and other conics."));
  a.answer = Json{{LAB_TEXT("radius"), r}, {LAB_TEXT("octant"), table}};
  return a;
}

LAB_EXERCISE("2.4.14", "Show the difference in robustness and efficiency of the three algorithms of 2.2.") {
  Answer a;
  // The same random segments for every algorithm: speed as ratios within this run.
  std::mt19937 rng(2024);
  const auto d = [&](std::mt19937& r) { return uniformInt(r, 0, 500); };
  std::vector<std::array<int, 4>> segs(10000);
  for (auto& s : segs) s = {d(rng), d(rng), d(rng), d(rng)};
  // The cost that does not move with the machine: the operations each algorithm performs,
  // counted beside them (raster::Ops), per pixel over all the segments.
  raster::Ops ops[3];
  size_t total[3];
  for (int alg = 0; alg < 3; ++alg) {
    size_t n = 0;
    for (const auto& s : segs) n += raster::line(raster::Algorithm(alg), s[0], s[1], s[2], s[3], nullptr, &ops[alg]).size();
    total[alg] = n;
  }
  // And the time, which does: the median of 7 repeats of each (in turns), with its spread.
  constexpr int kRepeats = 7;
  std::vector<double> times[3];
  for (int r = 0; r < kRepeats; ++r)
    for (int alg = 0; alg < 3; ++alg) {
      const auto t0 = std::chrono::steady_clock::now();
      size_t n = 0;
      for (const auto& s : segs) n += raster::line(raster::Algorithm(alg), s[0], s[1], s[2], s[3]).size();
      times[alg].push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      if (n != total[alg]) times[alg].back() = -1;  // (the work is used: the compiler cannot drop it)
    }
  double ms[3], lo[3], hi[3];
  for (int alg = 0; alg < 3; ++alg) {
    std::sort(times[alg].begin(), times[alg].end());
    ms[alg] = times[alg][kRepeats / 2];
    lo[alg] = times[alg].front();
    hi[alg] = times[alg].back();
  }
  // Robustness: long segments, DDA's accumulated floating-point additions against Bresenham's integers.
  size_t differ = 0, pixelsLong = 0;
  const int longSegments = 50;
  for (int k = 0; k < longSegments; ++k) {
    const int x1 = 100000 + k * 37, y1 = 61803 + k * 101;
    const auto p = raster::lineDDA(0, 0, x1, y1), q = raster::lineBresenham(0, 0, x1, y1);
    pixelsLong += q.size();
    for (size_t i = 0; i < p.size() && i < q.size(); ++i) differ += !(p[i] == q[i]);
  }
  const auto f2 = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    return std::string(b);
  };
  // A clock too coarse to see the work (a browser's may be) gives no ratio rather than nan.
  const auto ratio = [&](double a, double b) { return b > 0 ? f2(a / b) : std::string("-"); };
  a.steps.push_back(lab::tr("Efficiency, on 10,000 random segments of up to 500 pixels: the operations per pixel, counted by the code:"));
  const char* names[3] = {"direct", "DDA", "Bresenham"};
  for (int alg = 0; alg < 3; ++alg) {
    const double px = double(total[alg]);
    a.steps.push_back(lab::fill(lab::tr("  {}: {} float multiplications, {} float additions, {} roundings, {} integer additions, {} sign tests"),
                                {names[alg], f2(ops[alg].floatMul / px), f2(ops[alg].floatAdd / px), f2(ops[alg].rounds / px),
                                 f2(ops[alg].intAdd / px), f2(ops[alg].tests / px)}));
  }
  a.steps.push_back(lab::fill(lab::tr("Their time on this machine, the median of {} runs (the spread in brackets; it moves with the machine, the "
                                      "counts do not): direct {} ms [{}-{}], DDA {} ms [{}-{}], Bresenham {} ms [{}-{}]: DDA / "
                                      "Bresenham = {}, direct / Bresenham = {}"),
                              {std::to_string(kRepeats), f2(ms[0]), f2(lo[0]), f2(hi[0]), f2(ms[1]), f2(lo[1]), f2(hi[1]), f2(ms[2]),
                               f2(lo[2]), f2(hi[2]), ratio(ms[1], ms[2]), ratio(ms[0], ms[2])}));
  a.steps.push_back(lab::tr("  The direct equation multiplies at every step; DDA adds a float and rounds; Bresenham adds integers and tests a "
                    "sign. The ratios move with the machine (bench/bench_lines measures them with Google Benchmark); what does not "
                    "move is that Bresenham needs no floating point at all."));
  a.steps.push_back(lab::fill(lab::tr("Robustness: {} segments of about 100,000 pixels each ({} pixels): DDA's pixel differs from Bresenham's "
                                      "exact integer choice {} times."),
                              {std::to_string(longSegments), std::to_string(pixelsLong), std::to_string(differ)}));
  a.steps.push_back(lab::tr("  DDA adds m to y at each step, so the rounding error of m (and of every sum) accumulates over a long segment "
                    "and can flip a pixel near a tie; Bresenham's integer decision parameter is exact on every length."));
  Json perPixel = Json::array();
  for (int alg = 0; alg < 3; ++alg) {
    const double px = double(total[alg]);
    perPixel.push_back(Json{{LAB_TEXT("float_mul"), ops[alg].floatMul / px}, {LAB_TEXT("float_add"), ops[alg].floatAdd / px},
                            {LAB_TEXT("rounds"), ops[alg].rounds / px}, {LAB_TEXT("int_add"), ops[alg].intAdd / px},
                            {LAB_TEXT("sign_tests"), ops[alg].tests / px}});
  }
  a.answer = Json{{LAB_TEXT("segments"), 10000},
                  {LAB_TEXT("pixels"), Json::array({(long long)total[0], (long long)total[1], (long long)total[2]})},
                  {LAB_TEXT("ops_per_pixel"), perPixel},
                  {"ms", Json::array({ms[0], ms[1], ms[2]})}, {LAB_TEXT("long_pixels"), (long long)pixelsLong},
                  {LAB_TEXT("dda_differs"), (long long)differ}};
  return a;
}

}  // namespace primitives
