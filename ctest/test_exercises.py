#!/usr/bin/env python3
"""Each answer of `primitives --exercise ID --json` against the value worked out by hand."""
import json
import subprocess
import sys

exe = sys.argv[1]
failures = 0


def answer(kind, ident):
    out = subprocess.run([exe, "--" + kind, ident, "--json"], capture_output=True, text=True, check=True).stdout
    j = json.loads(out)
    assert j["id"] == ident and j["question"] and isinstance(j["steps"], list) and j["steps"], j
    return j["answer"]


def check(name, got, want):
    global failures
    if got != want:
        failures += 1
        print(f"FAIL {name}: got {got!r}, want {want!r}")
    else:
        print(f"ok   {name}: {got!r}")


a = answer("exercise", "2.4.1")   # all on y = x - 2: [AB] is inside [CD]
check("2.4.1 intersect", a["intersect"], True)
check("2.4.1 relation", a["relation"], "collinear-overlap")
check("2.4.1 common part", a["intersection"], [[3, 1], [5, 3]])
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
a = answer("example", "2.1")
check("Example 2.1", (a["A"], a["B"], a["C"], a["D"], a["point_0_0_2"], a["origin"]), (0, 0, 4, -4, "front", "back"))


sys.exit(1 if failures else 0)
