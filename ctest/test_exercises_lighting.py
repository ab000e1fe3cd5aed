#!/usr/bin/env python3
"""Each answer of `lighting --exercise ID --json` against the value worked out by hand."""
import json
import subprocess

from exercise_cache import run_json
import sys

exe = sys.argv[1]
failures = 0


def answer(ident):
    out = run_json(exe, "--exercise", ident)
    j = json.loads(out)
    assert j["id"] == ident and j["question"] and j["steps"], j
    return j["answer"]


def check(name, got, want, tol=1e-6):
    global failures
    ok = all(abs(a - b) <= tol for a, b in zip(got, want)) and len(got) == len(want) if isinstance(want, list) else abs(got - want) <= tol
    print(("ok   " if ok else "FAIL ") + f"{name}: got {got!r}, want {want!r}")
    failures += not ok


check("5.6.1 default position", answer("5.6.1"), [0, 0, 1, 0])
# emission + model ambient * material ambient = (0.3,0.4,0.1) + (0.4,0.2,0.1)
check("5.6.2 colour", answer("5.6.2"), [0.7, 0.6, 0.2])
# ... and printed as the notes print it: 0.7, not float32's 0.6999999881 (issue 31).
printed = subprocess.run([exe, "--exercise", "5.6.2"], capture_output=True, text=True, check=True).stdout
ok = "Answer: (0.7, 0.6, 0.2)" in printed and "[0.7, 0.6, 0.2]" in json.dumps(json.loads(run_json(exe, "--exercise", "5.6.2"))["answer"])
print(("ok   " if ok else "FAIL ") + "5.6.2 printed in the notes' decimals: " + printed.strip().splitlines()[-1])
failures += not ok
a = answer("5.6.3")  # L = (1,1,-1)/sqrt(3): L . n = -0.57735 < 0, so no diffuse light
check("5.6.3 L.n", a["L_dot_n"], -0.5773503, 1e-6)
check("5.6.3 diffuse term", a["diffuse_term"], [0, 0, 0])
check("5.6.4 attenuation", answer("5.6.4"), 1.0)
sys.exit(1 if failures else 0)
