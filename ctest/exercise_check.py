"""What every exercise test shares: a chapter's worked answers, asked through exercise_cache
(`CHAPTER --exercise all --json` once per chapter), each checked for its form, and the
test's count of failed checks.

    import exercise_check as ec      # the chapter program is sys.argv[1]
    a = ec.answer("exercise", "2.4.1")
    ec.report("2.4.1 relation", a["relation"] == "skew", a)
    ec.finish()
"""
import json
import sys

from exercise_cache import run_json

exe = sys.argv[1]
failures = 0


def worked(kind, ident):
    """The whole worked answer {id, question, answer, steps} of --exercise / --example IDENT."""
    option = kind if kind.startswith("--") else "--" + kind
    j = json.loads(run_json(exe, option, ident))
    assert j["id"] == ident and j["question"] and isinstance(j["steps"], list) and j["steps"], j
    return j


def answer(kind, ident):
    return worked(kind, ident)["answer"]


def close(a, b, tol=1e-6):
    """Numbers, or lists of numbers of the same length, within tol."""
    if isinstance(a, list) or isinstance(b, list):
        return isinstance(a, list) and isinstance(b, list) and len(a) == len(b) and all(close(x, y, tol) for x, y in zip(a, b))
    return abs(a - b) <= tol


def report(name, ok, detail):
    """One check's line ("ok   NAME: ..." or "FAIL NAME: ..."), counted when it fails."""
    global failures
    print(("ok   " if ok else "FAIL ") + f"{name}: {detail if isinstance(detail, str) else repr(detail)}")
    failures += not ok


def check_equal(name, got, want):
    report(name, got == want, f"got {got!r}" if got == want else f"got {got!r}, want {want!r}")


def check_close(name, got, want, tol=1e-6):
    report(name, close(got, want, tol), f"got {got!r}, want {want!r}")


def finish():
    sys.exit(1 if failures else 0)
