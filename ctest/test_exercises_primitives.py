#!/usr/bin/env python3
"""Each answer of `primitives --exercise ID --json` against the value worked out by hand."""
import json
import subprocess

import exercise_check as ec
from exercise_check import answer, check_equal as check


a = answer("exercise", "2.4.1")   # all on y = x - 2: [AB] is inside [CD]
check("2.4.1 intersect", a["intersect"], True)
check("2.4.1 relation", a["relation"], "collinear-overlap")
check("2.4.1 common part", a["intersection"], [[3, 1], [5, 3]])
# The lines' equations as the notes write them: "2 x - 2 y - 4", not "2 x + -2 y + -4".
steps = ec.worked("exercise", "2.4.1")["steps"]
check("2.4.1 line AB written", [s for s in steps if s.startswith("Line AB")], ["Line AB: g(x, y) = 2 x - 2 y - 4"])
a = answer("exercise", "2.4.2")   # s = 2/3 and t = 1/2 from y and x; z: 4 != 8/3
check("2.4.2", (a["intersect"], a["relation"]), (False, "skew"))
check("2.4.4", answer("exercise", "2.4.4"), [[0, 0, 7], [5, -3, 2]])
a = answer("exercise", "2.4.5")
check("2.4.5 turns", a["turns"], ["left", "left", "left", "right", "left", "left"])
check("2.4.5 convex", a["convex"], False)
a = answer("exercise", "2.4.6")   # plane -x - y + 2z - 5 = 0 holds at P4; P4 = 3 P1 - P2 - P3
check("2.4.6 pi(P4)", a["pi_P4"], 0)
check("2.4.6 inside", a["inside_triangle"], False)
check("2.4.6 barycentric", a["barycentric"], [3, -1, -1])
a = answer("exercise", "2.4.8")   # C coefficient 17, pi(-1, 2, 6) = 102
check("2.4.8", (a["order"], a["pi"]), (["A", "B", "C"], 102))
a = answer("exercise", "2.4.9")   # N = (0, 4, 0) for A B C D
check("2.4.9", (a["order"], a["normal"]), (["A", "B", "C", "D"], [0, 4, 0]))
a = answer("exercise", "2.4.10")  # dx = 10, dy = 9: m = 0.9
check("2.4.10 slope", a["slope"], 0.9)
ys = [p[1] for p in a["pixels"]]
check("2.4.10 one shared ordinate", len(ys) - len(set(ys)), 1)
check("2.4.10 11 pixels", len(a["pixels"]), 11)
a = answer("exercise", "2.4.11")  # dx = 10, dy = 6; p1 = 2 + 12 - 20 = -6
check("2.4.11 p1", a["p1"], -6)
check("2.4.11 ends", (a["M0"], a["MEnd"]), ([0, 0], [10, 6]))
check("2.4.11 decisions", a["decisions"], [2, -6, 6, -2, 10, 2, -6, 6, -2, 10])
check("2.4.15", answer("exercise", "2.4.15")["rgb"], [1, 1, 0])
a = answer("exercise", "2.4.16")  # 40 = 3 * 13 + 1
check("2.4.16", (a["triangles"], a["unused_vertices"]), (13, 1))
a = answer("example", "1.1")   # 7 points, (20,20)..(24,24) four touching pairs; 4 vertices: 3 strip segments, 2 lines
check("Example 1.1", (a["points"], a["touching_pairs"], a["line_strip_segments"], a["lines_segments"], a["window"]),
      (7, 4, 3, 2, [1200, 700]))
check("Example 1.1 names the slip", "glClear (GL_COLOR_BUFFER_BIT) was meant" in a["slip"], True)
a = answer("example", "2.2")   # listing I and II: the same three points
check("Example 2.2", (a["points"], a["equivalent"]), ([[50, 100], [70, 80], [90, 150]], True))
check("Example 2.2 says glEnd; calls nothing", any("glEnd;" in s for s in ec.worked("example", "2.2")["steps"]), True)
a = answer("example", "2.1")
check("Example 2.1", (a["A"], a["B"], a["C"], a["D"], a["point_0_0_2"], a["origin"]), (0, 0, 4, -4, "front", "back"))

# 2.4.3: (2.1) rank 3 <=> (2.2) dim 2; 2.4.6's points coplanar (det 0), Example 2.1's square with
# (0, 0, 2): rank 4, det = pi(0, 0, 2) = 4 z - 4 at z = 2 = 4.
a = answer("exercise", "2.4.3")
check("2.4.3 coplanar case", (a["cases"][0]["rank_2_1"], a["cases"][0]["dim_2_2"], a["cases"][0]["det"]), (3, 2, 0))
check("2.4.3 off-plane case", (a["cases"][1]["rank_2_1"], a["cases"][1]["dim_2_2"], abs(a["cases"][1]["det"]), a["cases"][1]["plane_value"]), (4, 3, 4, 4))
# 2.4.7: on 2.4.6's P1, P2, P3: (1, 1, 1) x (-3, -1, -2) = (1*-2 - 1*-1, 1*-3 - 1*-2, 1*-1 - 1*-3) = (-1, -1, 2)
a = answer("exercise", "2.4.7")
check("2.4.7 ABC = P1P2 x P2P3", (a["ABC"], a["cross"]), ([-1, -1, 2], [-1, -1, 2]))
check("2.4.7 random triples", a["random_equal"], a["random_checked"])
# Example 2.1's plane is 4z - 4 = 0 and pi(0, 0, 2) = 4: with the point in the first column the
# determinant is -pi = -4 (its x coefficient is -A), with it in the last column +pi = 4.
check("2.4.7 Example 2.1, the point first and last", (a["example_2_1_point_first"], a["example_2_1_point_last"]), (-4, 4))
# 2.4.12 b): (10, 10) - (14, 20): x = 10 + 0.4 k rounded half up: 10 10 11 11 12 12 12 13 13 14 14
a = answer("exercise", "2.4.12")
check("2.4.12 steep DDA", [p[0] for p in a["steep_dda"]], [10, 10, 11, 11, 12, 12, 12, 13, 13, 14, 14])
check("2.4.12 steep rows", [p[1] for p in a["steep_dda"]], list(range(10, 21)))
check("2.4.12 right to left", (a["right_to_left_dda_same"], a["right_to_left_bresenham_same"], a["octants"]), (True, True, 8))
# 2.4.13: r = 5: p0 = -4 -> (1, 5), p = -4 + 3 = -1 -> (2, 5), p = -1 + 5 = 4 -> (3, 4), p = 4 + 7 - 8 = 3
check("2.4.13 octant", answer("exercise", "2.4.13")["octant"], [[0, 5, -4], [1, 5, -1], [2, 5, 4], [3, 4, 3]])
# 2.4.14: the three algorithms draw the same number of pixels (max(|dx|, |dy|) + 1 each); times are reported.
a = answer("exercise", "2.4.14")
check("2.4.14 same pixel counts", (a["pixels"][0] == a["pixels"][1] == a["pixels"][2], a["segments"]), (True, 10000))
check("2.4.14 times measured", all(t > 0 for t in a["ms"]), True)
# The operations per pixel, by hand from 2.2: the direct equation multiplies, adds and rounds once
# (y = m x + n); DDA adds and rounds both coordinates, never multiplies; Bresenham has no floating
# point: one sign test per step (a segment of n + 1 pixels has n steps) and one or two integer
# additions besides the major axis's own.
d, dda, b = a["ops_per_pixel"]
check("2.4.14 direct per pixel", (d["float_mul"], d["float_add"], d["rounds"], d["sign_tests"]), (1, 1, 1, 0))
check("2.4.14 DDA per pixel", (dda["float_mul"], dda["float_add"], dda["rounds"], dda["int_add"]), (0, 2, 2, 0))
check("2.4.14 Bresenham: no floating point", (b["float_mul"], b["float_add"], b["rounds"]), (0, 0, 0))
check("2.4.14 Bresenham: a test and 2-3 additions a step", (0.98 < b["sign_tests"] < 1, 1.96 < b["int_add"] < 3), (True, True))
check("2.4.14 long segments", a["long_pixels"] > 5000000 and a["dda_differs"] >= 0, True)


ec.finish()
