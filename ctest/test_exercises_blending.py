#!/usr/bin/env python3
"""`blending --exercise 6.4.1 --json` against the value worked by hand.

  green over (0, 0, 0, 1): 0.5 (0, 1, 0) + 0.5 (0, 0, 0) = (0, 0.5, 0), alpha 0.25 + 0.5 = 0.75
  red over that:           0.5 (1, 0, 0) + 0.5 (0, 0.5, 0) = (0.5, 0.25, 0), alpha 0.25 + 0.375 = 0.625
  8 bits: 127.5 -> 128, then 0.5 * 128 = 64: (128, 64, 0)
"""
import json
import subprocess
import sys

out = subprocess.run([sys.argv[1], "--exercise", "6.4.1", "--json"], capture_output=True, text=True, check=True).stdout
j = json.loads(out)
a = j["answer"]
ok = (j["id"] == "6.4.1" and j["steps"] and all(abs(x - y) < 1e-6 for x, y in zip(a["rgb"], [0.5, 0.25, 0]))
      and abs(a["alpha"] - 0.625) < 1e-6 and a["stored"] == [128, 64, 0])
print(("ok   " if ok else "FAIL ") + f"6.4.1: {a!r}")
sys.exit(0 if ok else 1)
