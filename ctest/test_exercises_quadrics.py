#!/usr/bin/env python3
"""`quadrics --example 8.1.1-i .. 8.1.1-v --json` against values worked by hand.

(i)   x1^2/9 + x2^2/25 - 1: a = diag(1/9, 1/25), delta = 1/225, Delta = -1/225, r = 2, R = 3, centre
      (0, 0), an ellipse.
(ii)  2x1^2 + 8x1x2 + 10x2^2 - 2x1 + 2x2 - 5: delta = 2*10 - 4^2 = 4 and, along the first row,
      Delta = 2(10(-5) - 1) - 4(4(-5) - 1(-1)) + (-1)(4(1) - 10(-1)) = -102 + 76 - 14 = -40: the notes
      print 12 and -140 (a misprint). Centre: 2x + 4y = 1, 4x + 10y = -1 -> (7/2, -3/2). Ellipse
      (delta > 0, a11 Delta < 0).
(iii) x1^2 - 2x1x2 - x2^2 + 4x1 - 4: delta = -1 - 1 = -2, Delta = 12, centre x - y + 2 = 0, -x - y = 0
      -> (-1, 1), a hyperbola.
(iv)  x2^2 - 6x1: delta = 0, Delta = -9, r = 1, R = 3; the centre equations say -3 = 0: none;
      a parabola.
(v)   x1^2 + 2x1x2 + x2^2 - 4: delta = Delta = 0, r = 1, R = 2; a line of centres x1 + x2 = 0;
      (x1 + x2)^2 = 4: parallel lines.
"""
import json
import subprocess

from exercise_cache import run_json
import sys

exe = sys.argv[1]
want = {
    "8.1.1-i": (1 / 225, -1 / 225, "1/225", "-1/225", 2, 3, "ellipse", "the point (0, 0)", True),
    "8.1.1-ii": (4, -40, "4", "-40", 2, 3, "ellipse", "the point (7/2, -3/2)", False),
    "8.1.1-iii": (-2, 12, "-2", "12", 2, 3, "hyperbola", "the point (-1, 1)", True),
    "8.1.1-iv": (0, -9, "0", "-9", 1, 3, "parabola", "none (the system is incompatible)", True),
    "8.1.1-v": (0, 0, "0", "0", 1, 2, "parallel lines", None, True),
}
ok = True
for ex, (d, D, dt, Dt, r, R, typ, centre, agree) in want.items():
    out = run_json(exe, "--example", ex)
    j = json.loads(out)
    a = j["answer"]
    good = (j["id"] == ex and len(j["steps"]) >= 6 and abs(a["delta"] - d) < 1e-9 and abs(a["Delta"] - D) < 1e-9
            and a["delta_text"] == dt and a["Delta_text"] == Dt and a["r"] == r and a["R"] == R and a["type"] == typ
            and a["notes_agree"] == agree and (centre is None or a["centre"] == centre))
    if ex == "8.1.1-v":
        good = good and a["centre"].startswith("the line")
    # The type with its article, as English has it: "an ellipse", "a pair of parallel lines".
    article = {"ellipse": "an ellipse", "parallel lines": "a pair of parallel lines"}.get(typ, "a " + typ)
    good = good and any(", " + article + " (the eigenvalues" in s for s in j["steps"])
    if ex == "8.1.1-ii":  # the steps say what the notes print
        good = good and any("delta = 12, Delta = -140" in s and "misprint" in s for s in j["steps"])
    print(("ok   " if good else "FAIL ") + f"{ex}: delta {a['delta_text']}, Delta {a['Delta_text']}, r {a['r']}, R {a['R']}, "
          f"{a['type']}, centre {a['centre']}")
    ok = ok and good
# The text form prints the steps too.
text = subprocess.run([exe, "--example", "8.1.1-iii"], capture_output=True, text=True, check=True).stdout
ok = ok and "hyperbola" in text and "R2 <- " in text
sys.exit(0 if ok else 1)
