"""What the grading test scripts share: a check that prints ok / FAIL and remembers failures, and
the exit status at the end."""
import os
import sys

failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)
    return cond


def finish():
    sys.exit(1 if failures else 0)


def orphaned_programs():
    """Jailed programs ("program") with no labgrade among their ancestors: a labgrade that is still
    running (another test's, in a parallel ctest) owns its own; ours have all returned."""
    procs = {}
    for pid in os.listdir("/proc"):
        try:
            stat = open(f"/proc/{pid}/stat").read()
        except OSError:
            continue
        if not pid.isdigit():
            continue
        comm = stat[stat.index("(") + 1:stat.rindex(")")]
        procs[int(pid)] = (comm, int(stat[stat.rindex(")") + 2:].split()[1]))
    left = []
    for pid, (comm, ppid) in procs.items():
        if comm != "program":
            continue
        up, owned = ppid, False
        for _ in range(64):
            if up not in procs:
                break
            if procs[up][0] == "labgrade":
                owned = True
                break
            up = procs[up][1]
        if not owned:
            left.append(pid)
    return left
