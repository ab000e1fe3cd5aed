#!/usr/bin/env python3
"""`fog --exercise 6.4.2 --json` against the value worked by hand: the defaults are GL_EXP with
density 1, so f(3) = e^(-1 * 3) = e^-3 = 0.0497871."""
import json
import math
import subprocess
import sys

out = subprocess.run([sys.argv[1], "--exercise", "6.4.2", "--json"], capture_output=True, text=True, check=True).stdout
j = json.loads(out)
ok = j["id"] == "6.4.2" and j["steps"] and abs(j["answer"] - math.exp(-3)) < 1e-9
print(("ok   " if ok else "FAIL ") + f"6.4.2: {j['answer']!r} (e^-3 = {math.exp(-3)!r})")
sys.exit(0 if ok else 1)
