#!/usr/bin/env python3
"""Each answer of `lighting --exercise ID --json` against the value worked out by hand."""
import json
import subprocess

import exercise_check as ec
from exercise_check import check_close as check
from exercise_cache import run_json

exe = ec.exe


def answer(ident):
    return ec.answer("exercise", ident)


check("5.6.1 default position", answer("5.6.1"), [0, 0, 1, 0])
# emission + model ambient * material ambient = (0.3,0.4,0.1) + (0.4,0.2,0.1)
check("5.6.2 colour", answer("5.6.2"), [0.7, 0.6, 0.2])
# ... and printed as the notes print it: 0.7, not float32's 0.6999999881 (issue 31).
printed = subprocess.run([exe, "--exercise", "5.6.2"], capture_output=True, text=True, check=True).stdout
ok = "Answer: (0.7, 0.6, 0.2)" in printed and "[0.7, 0.6, 0.2]" in json.dumps(json.loads(run_json(exe, "--exercise", "5.6.2"))["answer"])
ec.report("5.6.2 printed in the notes' decimals", ok, printed.strip().splitlines()[-1])
a = answer("5.6.3")  # L = (1,1,-1)/sqrt(3): L . n = -0.57735 < 0, so no diffuse light
check("5.6.3 L.n", a["L_dot_n"], -0.5773503, 1e-6)
check("5.6.3 diffuse term", a["diffuse_term"], [0, 0, 0])
check("5.6.4 attenuation", answer("5.6.4"), 1.0)
ec.finish()
