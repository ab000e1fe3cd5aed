#!/usr/bin/env python3
"""exercise_all.py EXE: --exercise all --json is one array with every exercise --list-exercises
names, in its order."""
import json
import subprocess
import sys

exe = sys.argv[1]
answers = json.loads(subprocess.run([exe, "--exercise", "all", "--json"], capture_output=True, text=True, check=True).stdout)
listed = [line.split()[1] for line in subprocess.run([exe, "--list-exercises"], capture_output=True, text=True, check=True).stdout.splitlines()
          if line.startswith("--exercise ")]
ids = [a["id"] for a in answers]
if ids != listed:
    sys.exit(f"--exercise all gives {ids}, --list-exercises lists {listed}")
print("same-ids")
