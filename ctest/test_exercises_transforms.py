#!/usr/bin/env python3
"""Each answer of `transforms --exercise ID --json` (and --example) against values worked by hand.

Hand work (see also ctest/unit/test_projective.cpp):
  3.1   (1,-1,-1) x (3,-1,1) = (-2,-4,2) ~ (1,2,-1): [1, 2, -1, 0]
  3.2   A P = [4,3,0,3], A Q = [8,20,0,0], A R = [-1,5,1,-2]; last row (1,1,-1,2)
  3.4.1 k = 2, lambda^2 - lambda = 6: lambda = 3 or -2
  3.4.2 (2,1,2) x (-1,1,-3) = (-5,4,3): [5, -4, -3, 0] up to sign
  3.4.3 X0 = 0, X1 + X2 - X3 = 0: a projective line, dimension 1
  3.4.4 S T = [-1 0 0 -2; 0 3 0 9; 0 0 5 5; 0 0 0 1], T S = [-1 0 0 2; 0 3 0 3; 0 0 5 1; 0 0 0 1]
  3.4.5 q1 q2 = 6 + 11i - 7j - 13k
"""
import json
import subprocess

import exercise_check as ec
from exercise_check import answer, report as check


def proportional(a, b):
    """Both name the same projective point: a x b = 0 for every pair of coordinates."""
    return any(a) and any(b) and all(a[i] * b[j] == a[j] * b[i] for i in range(len(a)) for j in range(len(a)))


a = answer("--example", "3.1")
check("3.1 point at infinity", proportional(a, [1, 2, -1, 0]) and a[3] == 0, a)
a = answer("--example", "3.2")
check("3.2 images", a["P"] == [4, 3, 0, 3] and a["Q"] == [8, 20, 0, 0] and a["R"] == [-1, 5, 1, -2], a)
check("3.2 plane to infinity", a["plane_to_infinity"] == [1, 1, -1, 2], a["plane_to_infinity"])
a = answer("--exercise", "3.4.1")
check("3.4.1 lambda", sorted(a) == [-2, 3], a)
a = answer("--exercise", "3.4.2")
check("3.4.2 point at infinity", proportional(a, [-5, 4, 3, 0]) and a[3] == 0, a)
a = answer("--exercise", "3.4.3")
A = [[1, 2, 0, 1], [0, 1, 3, -1], [1, 0, 0, -1], [1, 1, -1, 2]]
img = lambda x: [sum(r[k] * x[k] for k in range(4)) for r in A]
check("3.4.3 dimension", a["dimension"] == 1, a["dimension"])
check("3.4.3 real -> infinity", all(x[3] == 1 and img(x)[3] == 0 for x in a["real_to_infinity"]) and len(a["real_to_infinity"]) >= 2, a["real_to_infinity"])
check("3.4.3 infinity -> real", all(x[3] == 0 and img(x)[3] != 0 for x in a["infinity_to_real"]) and len(a["infinity_to_real"]) >= 2, a["infinity_to_real"])
basis = a["kept_at_infinity_basis"]
check("3.4.3 kept at infinity", len(basis) == 2 and all(v[3] == 0 and v[0] + v[1] - v[2] == 0 and img(v)[3] == 0 for v in basis)
      and not proportional(basis[0], basis[1]), basis)
a = answer("--exercise", "3.4.4")
check("3.4.4 S T", a["translate_then_scale"] == [[-1, 0, 0, -2], [0, 3, 0, 9], [0, 0, 5, 5], [0, 0, 0, 1]], a["translate_then_scale"])
check("3.4.4 T S", a["scale_then_translate"] == [[-1, 0, 0, 2], [0, 3, 0, 3], [0, 0, 5, 1], [0, 0, 0, 1]], a["scale_then_translate"])
a = answer("--exercise", "3.4.5")
check("3.4.5 q1 q2", a == [6, 11, -7, -13], a)
ec.finish()
