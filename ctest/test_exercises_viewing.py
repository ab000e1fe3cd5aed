#!/usr/bin/env python3
"""Each answer of `viewing --exercise ID --json` against values worked by hand.

  4.3.1 gluLookAt (1, 1, 1, 2, 1, 1, 0, 1, 0): N = (-1, 0, 0) = n, u = V x n = (0, 0, 1),
        v = n x u = (0, 1, 0)
  4.3.2 V = (0, 1, 0)
  4.3.3 glOrtho (10, 30, 20, 40, 5, 10): 2/20 + 2/20 - 2/5 + 1 = 0.8
  4.3.4 6 = 4 + 2; gluPerspective fixes xwmin = -xwmax, ywmin = -ywmax: 4;
        gluPerspective (50, 4/3, 1, 30) = glFrustum (-0.62174, 0.62174, -0.46631, 0.46631, 1, 30)
"""
import json
import math
import subprocess

import exercise_check as ec
from exercise_check import close, report as check


def answer(ident):
    return ec.answer("exercise", ident)


a = answer("4.3.1")
check("4.3.1 frame", close(a["v"], [0, 1, 0]) and close(a["n"], [-1, 0, 0]) and close(a["u"], [0, 0, 1]), a)
steps = " ".join(ec.worked("exercise", "4.3.1")["steps"])
check("4.3.1 calls v the second axis of (u, v, n)", "v, the second axis of the frame (u, v, n)" in steps, steps[:160])
check("4.3.2 default vertical", close(answer("4.3.2"), [0, 1, 0]), answer("4.3.2"))
check("4.3.3 trace", abs(answer("4.3.3") - 0.8) < 1e-12, answer("4.3.3"))
a = answer("4.3.4")
t = math.tan(math.radians(25))
check("4.3.4 counts", a["frustum_parameters"] == 6 and a["perspective_parameters"] == 4 and a["fixed_by_symmetry"] == 2, a)
check("4.3.4 frustum", close(a["example_frustum"], [-4 / 3 * t, 4 / 3 * t, -t, t, 1, 30], 1e-9), a["example_frustum"])
ec.finish()
