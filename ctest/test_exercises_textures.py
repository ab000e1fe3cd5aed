#!/usr/bin/env python3
"""Each answer of `textures --exercise/--example ID --json` against the value worked out by hand."""
import json
import subprocess

import exercise_check as ec
from exercise_check import answer, report as check


a = answer("exercise", "7.4.1")
# 8 texels, nearest: s = 1.3 -> floor(10.4) = 10 -> GL_REPEAT texel 2, GL_CLAMP texel 7; s = -0.3 -> 5 and 0.
rows = {r["s"]: (r["repeat"], r["clamp"]) for r in a["texel_for_s"]}
check("7.4.1 s=1.3", abs([k for k in rows if abs(k - 1.3) < 1e-6][0] - 1.3) < 1e-6 and rows[[k for k in rows if abs(k - 1.3) < 1e-6][0]] == (2, 7), rows)
check("7.4.1 s=-0.3", rows[[k for k in rows if abs(k + 0.3) < 1e-6][0]] == (5, 0), rows)
st = answer("exercise", "7.4.2")  # s = -0.075 x + 0.0625 y + 0.3625, t = -0.1 x + 0.05 y + 0.85
check("7.4.2", abs(st[0] - 0.3) < 1e-9 and abs(st[1] - 0.4) < 1e-9, st)
e = answer("example", "7.3.3")  # 64 x 32, xi = 64/3, 22 rows, t = 2/3
check("7.3.3", e["texture"] == [64, 32] and e["rows"] == 22 and abs(e["xi"] - 64 / 3) < 1e-6
      and abs(e["texcoords"][2][1] - 2 / 3) < 1e-6 and e["texcoords"][1] == [1, 0], e)
ec.finish()
