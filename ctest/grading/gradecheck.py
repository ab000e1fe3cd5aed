"""What the grading test scripts share: a check that prints ok / FAIL and remembers failures, and
the exit status at the end."""
import sys

failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)
    return cond


def finish():
    sys.exit(1 if failures else 0)
