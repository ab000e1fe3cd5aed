#!/usr/bin/env python3
"""bench_class.py BUILD_DIR [STUDENTS] [TASKS]: times `labgrade batch --assignment` on a generated
class (default 300 students x 30 tasks = 9,000 screenshots) with a cold reference cache, so the
time includes rendering every distinct variant's reference on the fly. Not a test: read the
numbers (README, "Measured speed").

The class: 30 tasks over the chapters' scenes, every third one with a `vary` list of three
values; each student's variants are drawn as labgrade draws them (FNV-1a of seed, student, task
and parameter), and each student's file for a task is the render of their variant (rendered once
per distinct variant while the class is made, then copied: a deterministic renderer gives every
student of a variant the same picture), with one student in ten failing one task (another
variant's picture) and one in twenty missing one. With a roster (issue 28): students.csv lists
every student with a name, one in fifteen hands in a folder named by their name ("Student 007")
rather than their id, and five more on the roster hand in nothing.
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

build = os.path.abspath(sys.argv[1])
students = int(sys.argv[2]) if len(sys.argv) > 2 else 300
ntasks = int(sys.argv[3]) if len(sys.argv) > 3 else 30
bindir = os.path.join(build, "bin")
SCENES = [("primitives", "intro", None), ("primitives", "points", ("point_size", ["4", "8", "12"])), ("primitives", "lines", None),
          ("primitives", "stipple", ("width", ["1", "2", "3"])), ("primitives", "shading", None), ("primitives", "polygons", None),
          ("primitives", "faces", None), ("transforms", "matrices", ("yaw", ["10", "30", "50"])), ("transforms", "composition", None),
          ("transforms", "hierarchy", None), ("viewing", "look_at", ("yaw", ["10", "30", "50"])), ("viewing", "ortho", None),
          ("viewing", "perspective", None), ("blending", "factors", None), ("blending", "exercise", ("alpha", ["0.25", "0.5", "0.75"])),
          ("blending", "transparency", None), ("fog", "modes", ("density", ["0.08", "0.12", "0.16"])), ("fog", "lit_textured", None),
          ("lighting", "defaults", None), ("lighting", "spot", ("cutoff", ["25", "35", "45"])), ("lighting", "materials", None),
          ("textures", "texture1d", None), ("textures", "wrap", None), ("textures", "affine", None),
          ("quadrics", "conics", ("a22", ["8", "10", "12"])), ("quadrics", "objects", None), ("quadrics", "draw_styles", None),
          ("bezier", "curve", ("x1", ["2", "3", "4"])), ("bezier", "bernstein", None), ("bezier", "evaluators", None)]
tasks = SCENES[:ntasks]


def fnv(s):
    h = 1469598103934665603
    for c in s.encode():
        h = ((h ^ c) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


work = os.environ.get("BENCH_CLASS_KEEP") or tempfile.mkdtemp(prefix="bench-class-")
os.makedirs(work, exist_ok=True)
try:
    toml = ['[assignment]\nname = "bench"\nseed = "bench"\n']
    for k, (ch, sc, vary) in enumerate(tasks):
        toml.append(f'[[task]]\nname = "t{k:02d}-{sc}"\npoints = 1\nchapter = "{ch}"\nscene = "{sc}"\n')
        if vary:
            toml.append(f'vary = {{ {vary[0]} = [{", ".join(chr(34) + v + chr(34) for v in vary[1])}] }}\n')
    asg = os.path.join(work, "bench.toml")
    open(asg, "w").write("\n".join(toml))
    renders = os.path.join(work, "renders")
    os.makedirs(renders)
    t0 = time.time()
    variants = {}
    for k, (ch, sc, vary) in enumerate(tasks):
        for v in (vary[1] if vary else [None]):
            path = os.path.join(renders, f"t{k:02d}-{v}.png")
            cmd = [os.path.join(bindir, ch), "--headless", "--scene", sc, "--screenshot", path]
            if v is not None:
                cmd[-2:-2] = ["--set", f"{vary[0]}={v}"]
            subprocess.run(cmd, check=True, capture_output=True)
            variants[(k, v)] = path
    subs = os.path.join(work, "class")
    roster = os.path.join(work, "students.csv")
    with open(roster, "w") as f:
        f.write("student,name\n" + "".join(f"student{s:03d},Student {s:03d}\n" for s in range(students + 5)))
    for s in range(students):
        name = f"student{s:03d}"
        d = os.path.join(subs, name if s % 15 != 4 else f"Student {s:03d}")
        os.makedirs(d)
        for k, (ch, sc, vary) in enumerate(tasks):
            if s % 20 == 7 and k == s % ntasks:
                continue  # one in twenty misses a task
            v = None
            if vary:
                v = vary[1][fnv("bench\0" + name + "\0" + f"t{k:02d}-{sc}" + "\0" + vary[0]) % 3]
                if s % 10 == 3 and k == (s // 10) % ntasks:
                    v = vary[1][(vary[1].index(v) + 1) % 3]  # one in ten: another variant's picture
            os.link(variants[(k, v)], os.path.join(d, f"t{k:02d}-{sc}.png"))
    print(f"bench_class: made {students} students x {len(tasks)} tasks ({sum(len(f) for _, _, f in os.walk(subs))} files) in {time.time() - t0:.1f} s")
    cache = os.path.join(work, "cache")
    t0 = time.time()
    p = subprocess.run([os.path.join(bindir, "labgrade"), "batch", "--assignment", asg, "--roster", roster, "--submissions", subs,
                        "--out", os.path.join(work, "out"), "--cache", cache, "--quiet"], capture_output=True, text=True)
    cold = time.time() - t0
    print(p.stdout.strip())
    t0 = time.time()
    subprocess.run([os.path.join(bindir, "labgrade"), "batch", "--assignment", asg, "--roster", roster, "--submissions", subs,
                    "--out", os.path.join(work, "out2"), "--cache", cache, "--quiet"], capture_output=True, text=True)
    warm = time.time() - t0
    n = students * len(tasks)
    size = os.path.getsize(os.path.join(work, "out", "report.html"))
    print(f"bench_class: report.html {size / 1e6:.1f} MB")
    print(f"bench_class: {n} screenshots graded in {cold:.1f} s with a cold reference cache ({1000 * cold / n:.1f} ms each), "
          f"{warm:.1f} s warm ({1000 * warm / n:.1f} ms each), {os.cpu_count()} cores")
finally:
    if not os.environ.get("BENCH_CLASS_KEEP"):
        shutil.rmtree(work, ignore_errors=True)
