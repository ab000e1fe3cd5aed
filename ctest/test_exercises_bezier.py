#!/usr/bin/env python3
"""`bezier --example / --exercise ... --json` against values worked by hand.

8.2.1-curve: b(t) = (1-t)^2 (1, 0) + 2t(1-t) (1, 1) + t^2 (0, 2) = (1 - t^2, 2t): b(1/3) = (8/9, 2/3),
             b(1/4) = (15/16, 1/2).
8.2.1-surface: s(u, v) = (v, u, uv); s(1/2, 1/3) = (1/3, 1/2, 1/6).
8.3.1: b0 = (1, 1), b1 = (2, 0), b2 = (0, 0) (printed b0, b2, b3): b(1/3) = 4/9 (1, 1) + 4/9 (2, 0) +
       1/9 (0, 0) = (4/3, 4/9); y = (1 - t)^2 = 1/3 at t = 1 - 1/sqrt 3, where x = 4/sqrt 3 - 1 != 1:
       (1, 1/3) is not on the curve.
8.3.2: t = 1/2: (3, 3), (4, 1), (7/2, 2); t = 1/4: (5/2, 7/2), (4, 3/2), (23/8, 3).
8.3.3: every weight 1/4: s(1/2, 1/2) = (1, 1, 0).
"""
import json
import math
import subprocess

import exercise_check as ec
import sys


def run(kind, i):
    j = ec.worked(kind, i)
    return j["answer"], j["steps"]


def close(a, b):
    return ec.close(a, b, 1e-9)


ok = True
a, _ = run("--example", "8.2.1-curve")
r = close(a["b(1/3)"], [8 / 9, 2 / 3]) and close(a["b(1/4)"], [15 / 16, 1 / 2]) and a["form"] == "(1 - t^2, 2t)" and a["closed_form_checked"]
print(("ok   " if r else "FAIL ") + f"8.2.1-curve: {a}")
ok &= r
a, _ = run("--example", "8.2.1-surface")
r = a["form"] == "(v, u, uv)" and close(a["s(1/2,1/3)"], [1 / 3, 1 / 2, 1 / 6]) and a["checked"]
print(("ok   " if r else "FAIL ") + f"8.2.1-surface: {a}")
ok &= r
a, steps = run("--exercise", "8.3.1")
t = 1 - 1 / math.sqrt(3)
r = (close(a["b(1/3)"], [4 / 3, 4 / 9]) and a["on_curve"] is False and abs(a["t_for_y"] - t) < 1e-9
     and abs(a["x_there"] - (4 / math.sqrt(3) - 1)) < 1e-9 and any("b0, b1, b2" in s for s in steps))
print(("ok   " if r else "FAIL ") + f"8.3.1: {a}")
ok &= r
a, _ = run("--exercise", "8.3.2")
r = (close(a["t=1/2"]["b_0^1"], [3, 3]) and close(a["t=1/2"]["b_1^1"], [4, 1]) and close(a["t=1/2"]["b_0^2"], [3.5, 2])
     and close(a["t=1/4"]["b_0^1"], [2.5, 3.5]) and close(a["t=1/4"]["b_1^1"], [4, 1.5]) and close(a["t=1/4"]["b_0^2"], [23 / 8, 3]))
print(("ok   " if r else "FAIL ") + f"8.3.2: {a}")
ok &= r
a, _ = run("--exercise", "8.3.3")
r = close(a, [1, 1, 0])
print(("ok   " if r else "FAIL ") + f"8.3.3: {a}")
ok &= r
sys.exit(0 if ok else 1)
