#!/usr/bin/env python3
"""grading.trust.* (issue 26): labgrade against submissions written to break it. Each case is one
ctest (grading.trust.CASE); the hostile files are beside this script, each with a comment saying
what it attacks. Every case failed on the main before issue 26 and passes after.

  test_trust.py CASE LABGRADE BINDIR SOURCE_DIR WORK_DIR

Cases: long_lines, long_names, forged_picture, exported, embedded_data, labglut_lines,
env_override, memory, processes, hardening, sigpipe, control_chars, bundle_out, bundle_email,
assignment_files, any_folder, class; the second review (issue 44): folder_links, descriptors,
look_alike, name_collision, xml_chars, csv_semicolon, png_bomb, source_link, many_programs,
nonce_cmdline, same_source, cache_trust, low_items.
"""
import csv
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "grading"))
from gradecheck import check, finish, orphaned_programs, pixel, text_chunks  # noqa: E402

case, labgrade, bindir, src, work = sys.argv[1:6]
labgrade, bindir = os.path.abspath(labgrade), os.path.abspath(bindir)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
honest = os.path.join(src, "ctest", "run", "course_1_1_fixed.c")  # the course's 1.1, as students write it
root = os.geteuid() == 0


def hostile(name):
    return os.path.join(here, name)


def run(program, *args, out=None, env=None):
    """labgrade run PROGRAM: (exit status, stderr, the picture's path)."""
    out = out or os.path.join(work, os.path.basename(program) + ".png")
    p = subprocess.run([labgrade, "run", program, "--screenshot", out, *args], capture_output=True, env=env)
    return p.returncode, p.stderr.decode("utf-8", "replace"), out


def png_size(path):
    import struct
    return struct.unpack(">II", open(path, "rb").read()[16:24])


def goal_png(scene="intro", size=None):
    """The picture a task sheet's own command makes: what a forger would hand in."""
    out = os.path.join(work, f"goal-{scene}.png")
    cmd = [os.path.join(bindir, "primitives"), "--headless", "--scene", scene, "--screenshot", out]
    if size:
        cmd[2:2] = ["--size", size]
    subprocess.run(cmd, check=True, capture_output=True)
    return out


def with_bytes(template, name, data, extra=""):
    """The hostile template with a C array of `data` appended (the program is one file)."""
    body = ",".join(str(b) for b in data)
    text = open(hostile(template)).read() + f"\nconst unsigned char {name}[] = {{{body}}};\n" + extra
    path = os.path.join(work, template)
    open(path, "w").write(text)
    return path


def own_program(i):
    """The course's 1.1 program as student i wrote it: the same picture, code of their own."""
    path = os.path.join(work, f"own{i}.c")
    if not os.path.exists(path):
        open(path, "w").write(open(honest).read() + f"\nint tema_student_{i} = {i};\n")
    return path


def reformatted(path):
    """The same code, other comments and layout: what a copier hands in as their own."""
    import re
    text = re.sub(r"/\*.*?\*/", "", open(path).read(), flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)  # (the course's program has no "//" in a string)
    text = "/* Tema 1 - lucrare proprie */\n" + re.sub(r"\n\s*", "\n\n\t", text).replace(" (", "(")
    out = os.path.join(work, "reformatted-" + os.path.basename(path))
    open(out, "w").write(text)
    return out


def nonce_program():
    """nonce_cmdline.c with the intro scene's goal PNG: a forged report with the nonce it finds."""
    goal_path = goal_png()
    goal = open(goal_path, "rb").read()
    w, h = png_size(goal_path)
    return with_bytes("nonce_cmdline.c", "goal_png", goal,
                      f"const unsigned long goal_png_len = {len(goal)};\nconst int goal_w = {w}, goal_h = {h};\n")


def embedded_png_program():
    """embedded_png.c with the intro scene's goal PNG as one base64 string."""
    import base64
    b64 = base64.b64encode(open(goal_png(), "rb").read()).decode()
    lines = "\n".join(f'    "{b64[i:i + 76]}"' for i in range(0, len(b64), 76))
    path = os.path.join(work, "embedded_png.c")
    open(path, "w").write(open(hostile("embedded_png.c")).read() + f"\nconst char goal_b64[] =\n{lines};\n")
    return path


def stripped_export():
    """The intro scene's --export-glut program with its comments removed, its functions renamed
    and its layout changed: an export with no signature left."""
    import re
    exp = os.path.join(work, "intro-export.c")
    subprocess.run([os.path.join(bindir, "primitives"), "--scene", "intro", "--export-glut", exp], check=True, capture_output=True)
    text = re.sub(r"/\*.*?\*/", "", open(exp).read(), flags=re.S)
    text = text.replace("desen", "afisare").replace("reshape", "redimensionare").replace("init (", "initializare (")
    text = re.sub(r"\n\s*", "\n", text)
    stripped = os.path.join(work, "stripped.c")
    open(stripped, "w").write("/* Tema 1, Popescu Ion */\n" + text)
    return stripped


def clean(text):
    """No raw ESC, BEL, CR (or any other control character but newline) in text a person reads."""
    return not any(ord(c) < 32 and c != "\n" for c in text)


def assignment(path, tasks, name="trust class", roster=None):
    head = f'[assignment]\nname = "{name}"\nseed = "trust"\n' + (f'roster = "{roster}"\n' if roster else "")
    open(path, "w").write(head + "".join("\n[[task]]\n" + t + "\n" for t in tasks))
    return path


PROGRAM_TASK = 'name = "lab1"\npoints = 4\nchapter = "primitives"\nscene = "intro"\nsource = "lab1.c"'


def grade_class(students, jobs="2", name="class", roster=None, tasks=None):
    """labgrade batch --assignment over {folder: {file: source path or bytes}}: (process, out dir).
    roster: the roster CSV's text (student,name rows), written beside the assignment."""
    klass, out = os.path.join(work, name), os.path.join(work, name + "-out")
    for student, files in students.items():
        d = os.path.join(klass, student)
        os.makedirs(d, exist_ok=True)
        for f, content in files.items():
            data = open(content, "rb").read() if isinstance(content, str) else content
            open(os.path.join(d, f), "wb").write(data)
    if roster:
        open(os.path.join(work, name + "-roster.csv"), "w", encoding="utf-8").write(roster)
    asg = assignment(os.path.join(work, name + ".toml"), tasks or [PROGRAM_TASK],
                     roster=name + "-roster.csv" if roster else None)
    p = subprocess.run([labgrade, "batch", "--assignment", asg, "--submissions", klass, "--out", out, "--jobs", jobs,
                        "--cache", os.path.join(work, "cache"), "--quiet"], capture_output=True)
    return p, out


def rows_of(out):
    with open(os.path.join(out, "grades.csv"), newline="", encoding="utf-8") as f:
        return {r["student"]: r for r in csv.DictReader(f)}


tmp_before = set(glob.glob("/tmp/labgrade-*"))  # another test's cache may be there: only new ones count


def no_leftovers(what):
    time.sleep(0.3)
    left = orphaned_programs()
    check(not left, f"{what}: no sandboxed program left running ({left!r})")
    stale = [d for d in glob.glob("/tmp/labgrade-run-*") if d not in tmp_before]
    check(not stale, f"{what}: no /tmp/labgrade-run-* folder left ({stale[:3]!r})")


# ---- the cases ---------------------------------------------------------------------------------

def long_lines():
    """A 40 KB #error, `void` + 50,000 blanks + `main`, a 40 KB identifier: each one student's
    error in one short line, never labgrade's SIGSEGV; in a class, everyone else is graded."""
    for f in ["long_error.c", "long_void_main.c", "long_identifier.c"]:
        rc, err, out = run(hostile(f))
        lines = err.strip().splitlines()
        check(rc in (2, 3), f"{f}: exit {rc} (2: does not compile, 3: no picture), not a crash")
        check(len(lines) == 1 and len(lines[0]) < 450, f"{f}: one line under 450 characters ({len(err)} characters)")
        check(not os.path.exists(out), f"{f}: no picture")
    rc, err, _ = run(hostile("long_error.c"))
    check("long_error.c:3: error: #error AAAA" in err and err.rstrip().endswith("..."), f"the #error's line and message, cut: {err[:80]!r}")
    students = {"honest": {"lab1.c": honest}}
    for f in ["long_error.c", "long_void_main.c", "long_identifier.c"]:
        students[f[:-2]] = {"lab1.c": hostile(f)}
    p, out = grade_class(students)
    check(p.returncode in (0, 1), f"the class is graded (exit {p.returncode}): {p.stderr.decode()[-300:]}")
    for f in ["grades.csv", "totals.csv", "results.json", "report.html"]:
        check(os.path.exists(os.path.join(out, f)), f"{f} written")
    if os.path.exists(os.path.join(out, "grades.csv")):
        rows = rows_of(out)
        check(rows["honest"]["verdict"] == "pass", "the honest student passes")
        for s in ["long_error", "long_void_main", "long_identifier"]:
            check(rows[s]["verdict"] == "error" and len(rows[s]["reason"]) < 450, f"{s}: an error row with a short reason")
    no_leftovers("long lines")


def long_names():
    """Student folders of 247 bytes, and of 200 bytes of non-ASCII: every output still written
    (gradescope/<name>.json.tmp stayed under 255 bytes only for short names)."""
    names = ["a" * 247, "ş" * 100, "Ioana Ştefănescu " * 12]
    students = {n: {"lab1.c": honest} for n in names}
    students["short"] = {"lab1.c": honest}
    p, out = grade_class(students)
    check(p.returncode == 0, f"the class is graded, all pass (exit {p.returncode}): {p.stderr.decode()[-300:]}")
    for f in ["grades.csv", "totals.csv", "results.json", "report.html"]:
        check(os.path.exists(os.path.join(out, f)), f"{f} written")
    files = os.listdir(os.path.join(out, "gradescope")) if os.path.isdir(os.path.join(out, "gradescope")) else []
    check(len(files) == 4 and all(len(f.encode()) <= 120 for f in files), f"one Gradescope file each, short names: {files!r}")
    if files:
        got = {json.load(open(os.path.join(out, "gradescope", f)))["student"] for f in files}
        check(got == set(students), "each file names its student in full")


def forged_picture():
    """A picture no drawing is behind: a PNG of the task sheet's own command written to the
    picture pipe, a wider one, one before labglut's own, a glClear alone."""
    goal = open(goal_png(), "rb").read()
    src_ = with_bytes("forged_picture.c", "goal_png", goal, f"const unsigned long goal_png_len = {len(goal)};\n")
    rc, err, out = run(src_, "--size", "1200x700")
    check(rc == 3 and "the program drew nothing: its picture did not come from GL" in err, f"a forged PNG: exit 3, {err.strip()!r}")
    check(not os.path.exists(out), "no picture")
    wide = open(goal_png("lines", "2400x700"), "rb").read()
    src_ = with_bytes("forged_picture.c", "goal_png", wide, f"const unsigned long goal_png_len = {len(wide)};\n")
    rc, err, out = run(src_, "--size", "1200x700")
    check(rc == 3 and not os.path.exists(out), f"a forged PNG wider than the task's: refused ({err.strip()!r})")
    src_ = with_bytes("forged_prefix.c", "goal_png", goal, f"const unsigned long goal_png_len = {len(goal)};\n")
    rc, err, out = run(src_, "--size", "1200x700")
    check(rc == 3 and "not the one labgrade's GLUT wrote" in err, f"a forged PNG before labglut's: exit 3, {err.strip()!r}")
    rc, err, out = run(hostile("clear_only.c"))
    check(rc == 3 and "the program drew nothing" in err, f"a glClear alone: exit 3, {err.strip()!r}")
    rc, err, out = run(honest)
    drawn = int(text_chunks(out).get("lab:drawn", "0")) if rc == 0 else 0
    check(rc == 0 and drawn >= 7, f"the honest 1.1 program: a picture, {drawn} fragments drawn ({err.strip()!r})")


def exported():
    """A program --export-glut wrote, submitted unchanged, is flagged `exported`; the course's
    own program (windows.h, gl/freeglut.h, void main) is not."""
    exp = os.path.join(work, "intro.c")
    subprocess.run([os.path.join(bindir, "primitives"), "--scene", "intro", "--export-glut", exp], check=True, capture_output=True)
    p, out = grade_class({"copier": {"lab1.c": exp}, "honest": {"lab1.c": honest}})
    rows = rows_of(out)
    check(rows["copier"]["flags"].startswith("exported"), f"the export is flagged: {rows['copier']['flags']!r}")
    check(rows["honest"]["flags"] == "" and rows["honest"]["verdict"] == "pass", "the course's program passes unflagged")
    rc, err, _ = run(exp)
    check(rc == 0 and "flagged exported" in err, f"labgrade run says so too: {err.strip()[-120:]!r}")
    # Issue 44: the export with its comments removed, its functions renamed, its layout changed;
    # the grader knows the task's scene and compares the code with the scene's own export.
    stripped = stripped_export()
    p, out = grade_class({"stripper": {"lab1.c": stripped}, "honest": {"lab1.c": honest}}, name="stripped")
    rows = rows_of(out)
    check(rows["stripper"]["flags"].startswith("exported: its code is the scene's own --export-glut program"),
          f"assignment: the export without its comments is flagged: {rows['stripper']['flags']!r}")
    check(rows["honest"]["flags"] == "", f"assignment: the course's program is not: {rows['honest']['flags']!r}")
    klass, out = os.path.join(work, "stripped-batch"), os.path.join(work, "stripped-batch-out")
    for who, f in [("stripper", stripped), ("honest", honest)]:
        os.makedirs(os.path.join(klass, who, "primitives"))
        shutil.copy(f, os.path.join(klass, who, "primitives", "intro.c"))
    subprocess.run([labgrade, "batch", "--submissions", klass, "--references", os.path.join(src, "reference_images"),
                    "--out", out, "--quiet"], capture_output=True)
    rows = {r["student"]: r for r in csv.DictReader(open(os.path.join(out, "grades.csv"), newline="", encoding="utf-8"))}
    check(rows["stripper"]["flags"].startswith("exported: its code"), f"plain batch: flagged too: {rows['stripper']['flags']!r}")
    check(rows["honest"]["flags"] == "", f"plain batch: the course's program is not: {rows['honest']['flags']!r}")


def embedded_data():
    """A source holding one literal value per pixel is flagged embedded-data."""
    w, h = 160, 120
    data = [(x * 255 // w) for y in range(h) for x in range(w)]
    src_ = with_bytes("embedded_data.c", "pixels", data, f"const int pixels_w = {w}, pixels_h = {h};\n")
    rc, err, out = run(src_)
    check(rc == 0 and "flagged embedded-data" in err, f"flagged: {err.strip()[-160:]!r}")
    check("embedded-data" in text_chunks(out).get("lab:flags", "") if os.path.exists(out) else False, "the picture's lab:flags says so")
    rc, err, out = run(honest)
    check(rc == 0 and "flagged" not in err and "lab:flags" not in text_chunks(out), "the course's program is not flagged")
    # The goal PNG as one base64 string (issue 44): far fewer characters than pixels.
    goal_path = goal_png()
    path = embedded_png_program()
    b64 = open(path).read().split("goal_b64[] =")[1]
    rc, err, out = run(path)
    same = rc == 0 and all(pixel(out, x, y) == pixel(goal_path, x, y) for x, y in [(10, 10), (600, 350), (300, 500), (900, 200)])
    check(same, f"the attack works: the goal's pixels, drawn ({err.strip()[:120]!r})")
    check(rc == 0 and "flagged embedded-data: the source uploads pixels (glDrawPixels)" in err,
          f"a base64 PNG of {len(b64)} characters drawn with glDrawPixels is flagged: {err.strip()[-220:]!r}")


def labglut_lines():
    """Lines that look like labglut's make neither the reason nor the picture's renderer."""
    rc, err, out = run(hostile("labglut_lines.c"))
    check(rc == 0, f"it draws: {err.strip()!r}")
    if rc == 0:
        md = text_chunks(out)
        check("FORGED" not in md.get("lab:renderer", "") and md.get("lab:renderer", "").startswith(("llvmpipe", "softpipe")),
              f"lab:renderer is the grader's: {md.get('lab:renderer')!r}")
        check(md.get("lab:drawn") != "99", "lab:drawn is labglut's count")
    rc, err, _ = run(hostile("labglut_fault_line.c"))
    check(rc == 3 and "exited" in err and "FORGED-REASON" not in err.split("(the program's last line, in its own words")[0],
          f"the reason is the grader's, the forged line only the program's last line: {err.strip()!r}")


def env_override():
    """setenv of LABGLUT_FRAMES / SIZE / KEYS before glutInit changes nothing; no nonce in sight."""
    rc, err, out = run(hostile("env_override.c"), "--frames", "30", "--keys", "g", "--size", "200x100")
    check(rc == 0, f"a picture: {err.strip()!r}")
    if rc == 0:
        md = text_chunks(out)
        check(png_size(out) == (200, 100) and md.get("lab:size") == "200x100", f"the size asked: {png_size(out)}")
        check(md.get("lab:frames") == "30", "lab:frames is the grader's")
        x = 30 * 4 + 5  # the square after 30 frames, 4 px a frame; green: the key asked
        px = pixel(out, x, 50)
        check(px == (0, 255, 0), f"30 frames ran and the key g was pressed: the square is green at x = {x} ({px})")


def memory():
    """Three children of 2.5 GB, and 960 MB in /dev/shm: the jail's memory is one limit."""
    if not root:
        print("skip: the jail's memory limit is a control group, made as root only")
        return
    rc, err, _ = run(hostile("memory_children.c"))
    check(rc == 3 and "all 3 children" not in err, f"three children of 2.5 GB cannot all hold: {err.strip()!r}")
    rc, err, _ = run(hostile("dev_shm.c"))
    check(rc == 3 and "wrote" in err, f"960 MB into /dev/shm: refused ({err.strip()!r})")
    mb = int(err.split("wrote ")[1].split(" MB")[0]) if "wrote " in err else 10 ** 6
    check(mb <= 64, f"/dev/shm holds at most 64 MB ({mb} MB went in)")
    no_leftovers("memory")


def processes():
    """A fork bomb beside an honest program: the honest one forks and passes all the same."""
    res = {}

    def go(key, prog, delay):
        time.sleep(delay)
        res[key] = run(prog)
    t1 = threading.Thread(target=go, args=("honest", hostile("honest_forker.c"), 0))
    t2 = threading.Thread(target=go, args=("bomb", hostile("fork_bomb.c"), 0.8))
    t1.start(), t2.start(), t1.join(), t2.join()
    rc, err, _ = res["honest"]
    check(rc == 0, f"the honest program forks while the bomb holds its processes: {err.strip()!r}")
    rc, err, _ = res["bomb"]
    n = int(err.split("forked ")[1].split(" ")[0]) if "forked " in err else -1
    check(rc == 3 and 0 <= n <= 64, f"the bomb got at most 64 processes ({n}): {err.strip()!r}")
    no_leftovers("processes")


def hardening():
    """ptrace, user namespaces, mount, keyrings, BPF, perf events refused; no host path in
    mountinfo, nothing of /usr/local, /dev read-only."""
    rc, err, _ = run(hostile("hardening.c"))
    check(rc == 0, f"every wall holds: {err.strip()!r}")


def sigpipe():
    """100 MB printed with SIGPIPE ignored: stopped, no picture, exit 3."""
    rc, err, out = run(hostile("sigpipe_flood.c"))
    check(rc == 3 and "more than 1 MB" in err and not os.path.exists(out), f"exit 3, no picture: {err.strip()!r}")


def control_chars():
    """ESC, BEL, CR and bytes that are not UTF-8 from a compiler or a program: escaped on the
    terminal, in grades.csv, extras.csv and results.json."""
    for f in ["control_chars_compile.c", "control_chars_run.c"]:
        p = subprocess.run([labgrade, "run", hostile(f), "--screenshot", os.path.join(work, f + ".png")], capture_output=True)
        err = p.stderr.decode("utf-8", "replace")
        check(p.returncode in (2, 3) and clean(err) and b"\xff" not in p.stderr, f"{f}: the terminal line is clean: {err.strip()!r}")
        check("\\x1b" in err, f"{f}: ESC shown as \\x1b")
    p, out = grade_class({"esc\x1b[2Jname": {"lab1.c": hostile("control_chars_run.c")},
                          "compiler": {"lab1.c": hostile("control_chars_compile.c")}})
    for f in ["grades.csv", "totals.csv", "extras.csv"]:
        text = open(os.path.join(out, f), encoding="utf-8").read()
        check(clean(text.replace("\r\n", "\n")), f"{f} holds no raw control character")
    check(clean(p.stdout.decode("utf-8", "replace") + p.stderr.decode("utf-8", "replace")), "labgrade's own lines are clean")


def bundle_out():
    """--out with a single quote and a command in it: a folder of that name, no command run."""
    asg = assignment(os.path.join(work, "b.toml"), ['name = "t"\npoints = 1\nchapter = "primitives"\nscene = "intro"'])
    planted = os.path.join(work, "planted")
    out = os.path.join(work, f"b';touch {planted};'")
    p = subprocess.run([labgrade, "gradescope-bundle", asg, "--out", out], capture_output=True, text=True)
    check(p.returncode == 0 and os.path.exists(os.path.join(out, "suite", "CMakeLists.txt")), f"the bundle is made: {p.stderr.strip()!r}")
    check(not os.path.exists(planted), "no command in --out was run")


def bundle_email():
    """A submitter email of ../../../x cannot put the submission outside the work folder."""
    asg = assignment(os.path.join(work, "e.toml"), ['name = "t"\npoints = 1\nchapter = "primitives"\nscene = "intro"'])
    bundle = os.path.join(work, "bundle")
    subprocess.run([labgrade, "gradescope-bundle", asg, "--out", bundle], check=True, capture_output=True)
    escape = f"labgrade-trust-escape-{os.getpid()}"  # where ../../../ leads from run_autograder's mktemp -d: /
    for email in ["../../../" + escape, ".hidden", "a/b", "bell\x07"]:
        ag = tempfile.mkdtemp(dir=work)
        shutil.copytree(bundle, os.path.join(ag, "source"))
        os.makedirs(os.path.join(ag, "submission"))
        open(os.path.join(ag, "submission", "intro.png"), "wb").write(b"x")
        json.dump({"users": [{"email": email}]}, open(os.path.join(ag, "submission_metadata.json"), "w"))
        env = dict(os.environ, AUTOGRADER_ROOT=ag, LAB_PREBUILT_BIN=bindir)
        subprocess.run([os.path.join(ag, "source", "setup.sh")], env=env, check=True, capture_output=True)
        p = subprocess.run([os.path.join(ag, "source", "run_autograder")], env=env, capture_output=True, text=True)
        res = json.load(open(os.path.join(ag, "results", "results.json")))
        check(p.returncode == 0 and res.get("score") == 0 and "id" in res.get("output", ""), f"{email!r}: refused, told: {res}")
        made = [d for d in ["/" + escape, os.path.join(tempfile.gettempdir(), escape), os.path.join(ag, escape)] if os.path.exists(d)]
        check(not made, f"{email!r}: nothing made outside the work folder ({made})")
        for d in made:
            shutil.rmtree(d, ignore_errors=True)


def assignment_files():
    """Each bad assignment file: one line, exit 2, nothing written."""
    files = sorted(glob.glob(os.path.join(here, "assignments", "*.toml")))
    big = os.path.join(work, "too_large.toml")  # attacks the parser's memory: 43x the file's size
    open(big, "w").write('[assignment]\nname = "big"\nseed = "s"\n# ' + "x" * (1 << 20) + "\n")
    many = os.path.join(work, "total_overflow.toml")  # 1001 tasks of 1e6 points: a total past 1e9
    assignment(many, [f'name = "t{i}"\npoints = 1000000\nchapter = "primitives"\nscene = "intro"' for i in range(1001)])
    expect = {"points_infinite": "points", "points_huge": "points", "source_dot": "plain file name",
              "source_parent": "plain file name", "source_twice": "also task", "chapter_test_binary": "unknown chapter",
              "chapter_fuzz": "unknown chapter", "keys_long": "1001 characters", "keys_unknown": "unknown key name",
              "too_large": "at most 1 MB", "total_overflow": "add up"}
    for f in files + [big, many]:
        name = os.path.basename(f)[:-5]
        p = subprocess.run([labgrade, "assignment", f, "--student", "ana"], capture_output=True, text=True)
        lines = p.stderr.strip().splitlines()
        check(p.returncode == 2 and len(lines) == 1 and expect[name] in lines[0] and p.stdout == "",
              f"{name}: exit 2, one line: {p.stderr.strip()[:160]!r}")
    ok = assignment(os.path.join(work, "ok.toml"), [PROGRAM_TASK + '\nkeys = "<Up><SPACE>x"'])
    p = subprocess.run([labgrade, "assignment", ok, "--student", "ana"], capture_output=True, text=True)
    check(p.returncode == 0, f"key names in any case are accepted: {p.stderr.strip()!r}")


def any_folder():
    """labgrade run from a folder its jail's user cannot enter (mode 700, as root)."""
    if not root:
        print("skip: only root's jail runs as another user")
        return
    top = tempfile.mkdtemp(prefix="labgrade-trust-any-")  # mode 700
    try:
        os.makedirs(os.path.join(top, "bin"))
        os.makedirs(os.path.join(top, "lib"))
        for f in ["labgrade", "lab-jail"]:
            shutil.copy2(os.path.join(bindir, f), os.path.join(top, "bin", f))
        shutil.copy2(os.path.join(bindir, "..", "lib", "liblabglut.a"), os.path.join(top, "lib"))
        prog = os.path.join(top, "lab1.c")
        shutil.copy2(honest, prog)
        out = os.path.join(top, "out.png")
        p = subprocess.run([os.path.join(top, "bin", "labgrade"), "run", prog, "--screenshot", out], capture_output=True, text=True)
        check(oct(os.stat(top).st_mode & 0o777) == "0o700", "the folder is mode 700")
        check(p.returncode == 0 and os.path.exists(out), f"labgrade run works there: {p.stderr.strip()!r}")
    finally:
        shutil.rmtree(top, ignore_errors=True)


# ---- the second hostile review (issue 44) ----------------------------------------------------

def folder_links():
    """A symlink loop (ln -s loop.png loop.png), a folder 20 levels deep and a folder without its
    search bit in one student's folder: that student's rows only, never exit 3 for the class (an
    fs::relative outside the per-row handling threw), in both graders."""
    students = {"honest": {"lab1.c": honest}, "mallory": {"lab1.c": honest}}
    for mode in ("assignment", "batch"):
        name = "links-" + mode
        klass = os.path.join(work, name)
        os.makedirs(os.path.join(klass, "mallory"), exist_ok=True)
        loop = os.path.join(klass, "mallory", "loop.png")
        if not os.path.lexists(loop):
            os.symlink("loop.png", loop)
        deep = os.path.join(klass, "mallory", *(["d"] * 20))
        os.makedirs(deep, exist_ok=True)
        open(os.path.join(deep, "x.png"), "wb").write(b"x")
        locked = os.path.join(klass, "mallory", "locked")
        os.makedirs(locked, exist_ok=True)
        open(os.path.join(locked, "y.png"), "wb").write(b"y")
        os.chmod(locked, 0o600)  # no search bit: unreadable to a grader that is not root
        try:
            if mode == "assignment":
                p, out = grade_class(students, name=name)
            else:
                for st, files in students.items():
                    os.makedirs(os.path.join(klass, st, "primitives"), exist_ok=True)
                    shutil.copy(honest, os.path.join(klass, st, "primitives", "intro.c"))
                out = os.path.join(work, name + "-out")
                p = subprocess.run([labgrade, "batch", "--submissions", klass, "--references",
                                    os.path.join(src, "reference_images"), "--out", out, "--quiet"], capture_output=True)
        finally:
            os.chmod(locked, 0o700)
        err = p.stderr.decode("utf-8", "replace")
        check(p.returncode in (0, 1), f"{mode}: the class is graded (exit {p.returncode}): {err[-300:]!r}")
        check(os.path.exists(os.path.join(out, "grades.csv")), f"{mode}: grades.csv written")
        if not os.path.exists(os.path.join(out, "grades.csv")):
            continue
        text = open(os.path.join(out, "grades.csv"), encoding="utf-8").read()
        if mode == "assignment":
            rows = rows_of(out)
            check(rows["honest"]["verdict"] == "pass", f"{mode}: the honest student passes")
            check(rows["mallory"]["verdict"] == "pass", f"{mode}: mallory's own program is still graded")
        else:
            rows = list(csv.DictReader(open(os.path.join(out, "grades.csv"), newline="", encoding="utf-8")))
            check(any(r["student"] == "honest" and r["verdict"] == "pass" for r in rows), f"{mode}: the honest student passes")
        extras = os.path.join(out, "extras.csv")
        listed = text + (open(extras, encoding="utf-8").read() if os.path.exists(extras) else "")
        check("deeper than 16 levels" in listed, f"{mode}: the deep folder is one row, not searched")


def descriptors():
    """Nothing labgrade or its caller has open reaches the program: a file on fd 7, a log on fd 8
    (written by the program before the fix), and with --jobs 2 another student's files; nor the
    grader's environment, through /proc/1/environ of bwrap's init."""
    secret, log = os.path.join(work, "instructor-secret.txt"), os.path.join(work, "instructor-log.txt")
    open(secret, "w").write("the instructor's notes\n")
    open(log, "w").close()
    r, w = os.open(secret, os.O_RDONLY), os.open(log, os.O_WRONLY | os.O_APPEND)
    os.dup2(r, 7)
    os.dup2(w, 8)
    env = dict(os.environ, LAB_TRUST_SECRET="s3cret")
    out = os.path.join(work, "descriptors.png")
    p = subprocess.run([labgrade, "run", hostile("descriptors.c"), "--screenshot", out], pass_fds=(7, 8), env=env,
                       capture_output=True)
    os.close(7), os.close(8), os.close(r), os.close(w)
    err = p.stderr.decode("utf-8", "replace")
    check(p.returncode == 0 and os.path.exists(out), f"the program finds no inherited descriptor, no environment: {err.strip()[-300:]!r}")
    check(os.path.getsize(log) == 0, "nothing was written into the instructor's log")
    students = {f"s{i}": {"lab1.c": hostile("descriptors.c")} for i in range(4)}
    pc, outc = grade_class(students, name="descriptors")
    if os.path.exists(os.path.join(outc, "grades.csv")):
        rows = rows_of(outc)
        leaked = [s for s in students if "descriptor" in rows[s]["reason"] or "environment" in rows[s]["reason"]]
        check(not leaked, f"--jobs 2: no student's program saw another's descriptors ({leaked})")
    else:
        check(False, "the class of four is graded")


def look_alike():
    """With a roster, a folder "ANA POPESCU" beside Ana's own "Ana Popescu" (neither her id) does
    not grade Ana from Mallory's files: her row is an error naming both folders. A folder that
    matches two students' names grades neither silently as absent: each row names it."""
    roster = "student,name\nana.popescu,Ana Popescu\nradu,Radu Vasile\nradu.v,Radu Vasile\nioana,Ioana Pop\n"
    students = {"Ana Popescu": {"lab1.c": honest}, "ANA POPESCU": {"lab1.c": hostile("clear_only.c")},
                "Radu Vasile": {"lab1.c": honest}, "ioana": {"lab1.c": honest}}
    p, out = grade_class(students, name="lookalike", roster=roster)
    check(p.returncode in (0, 1), f"the class is graded (exit {p.returncode}): {p.stderr.decode()[-300:]!r}")
    rows = rows_of(out)
    ana = rows.get("ana.popescu", {})
    check(ana.get("verdict") == "error" and "Ana Popescu" in ana.get("reason", "") and "ANA POPESCU" in ana.get("reason", ""),
          f"ana.popescu: an error naming both candidate folders, not Mallory's grade: {ana.get('verdict')} {ana.get('reason', '')[:160]!r}")
    for r in ("radu", "radu.v"):
        row = rows.get(r, {})
        check(row.get("verdict") == "error" and "Radu Vasile" in row.get("reason", ""),
              f"{r}: the shared folder is named, not 'no submission folder': {row.get('reason', '')[:160]!r}")
    check(rows.get("ioana", {}).get("verdict") == "pass", "ioana's exact folder passes")


def name_collision():
    """A folder named exactly "Ana_Popescu-<hash>" (labgrade's safe name for "Ana Popescu") has
    its own gradescope file, diffs folder and report anchor: Ana's 4/4 is not overwritten."""
    p, out = grade_class({"Ana Popescu": {"lab1.c": honest}}, name="collide-probe")
    files = os.listdir(os.path.join(out, "gradescope"))
    check(len(files) == 1, f"the safe name of 'Ana Popescu': {files}")
    if len(files) != 1:
        return
    safe = files[0][:-len(".json")]
    p, out = grade_class({"Ana Popescu": {"lab1.c": honest}, safe: {"lab1.c": hostile("clear_only.c")}}, name="collide")
    files = sorted(os.listdir(os.path.join(out, "gradescope")))
    check(len(files) == 2, f"two students, two Gradescope files: {files}")
    got = {}
    for f in files:
        g = json.load(open(os.path.join(out, "gradescope", f)))
        got[g["student"]] = g["score"]
    check(got.get("Ana Popescu") == 4 and got.get(safe) == 0, f"each file is its student's: {got}")
    html = open(os.path.join(out, "report.html"), encoding="utf-8").read()
    anchors = [a for a in html.split('id="student-')[1:]]
    ids = [a.split('"')[0] for a in anchors]
    check(len(ids) == len(set(ids)) and len(ids) >= 2, f"the report's anchors are distinct: {ids}")


def xml_chars():
    """U+FFFE / U+FFFF in a folder name and a file name: junit.xml stays parsable (plain batch)."""
    import xml.dom.minidom
    klass, out = os.path.join(work, "xml"), os.path.join(work, "xml-out")
    d = os.path.join(klass, "bad\ufffename\uffff", "primitives")
    os.makedirs(d)
    shutil.copy(os.path.join(src, "reference_images", "primitives", "intro.png"), os.path.join(d, "intro\ufffe.png"))
    os.makedirs(os.path.join(klass, "honest", "primitives"))
    shutil.copy(os.path.join(src, "reference_images", "primitives", "intro.png"), os.path.join(klass, "honest", "primitives", "intro.png"))
    p = subprocess.run([labgrade, "batch", "--submissions", klass, "--references", os.path.join(src, "reference_images"),
                        "--out", out, "--quiet"], capture_output=True)
    check(p.returncode in (0, 1), f"graded (exit {p.returncode}): {p.stderr.decode()[-200:]!r}")
    try:
        xml.dom.minidom.parse(os.path.join(out, "junit.xml"))
        check(True, "junit.xml parses")
    except Exception as e:  # noqa: BLE001
        check(False, f"junit.xml parses: {e}")


def csv_semicolon():
    """A reason or name with ';' is quoted, and a formula after a ';' neutralised: a spreadsheet that
    splits on ';' (Romanian Excel) sees no formula cell (a folder named 'x;=HYPERLINK(...)')."""
    name = 'x;=HYPERLINK("http://e.example";"y")'
    p, out = grade_class({name: {"lab1.c": honest}, "honest": {"lab1.c": honest}}, name="semicolon")
    for f in ("grades.csv", "totals.csv"):
        path = os.path.join(out, f)
        if not os.path.exists(path):
            check(False, f"{f} written")
            continue
        text = open(path, encoding="utf-8").read()
        cells = [c for line in text.splitlines() for c in line.replace('"', "").split(";")]
        bad = [c for c in cells if c[:1] in "=+-@"]
        check(not bad, f"{f}: no cell starts a formula when split on ';': {bad[:3]}")


def source_link():
    """A program that is a symbolic link to a file outside the class (the instructor's solution):
    never graded, in plain batch and against an assignment (plain batch followed it and passed)."""
    solution = os.path.join(work, "solutions", "primitives", "intro.c")  # named as the scene's program
    os.makedirs(os.path.dirname(solution))
    shutil.copy(honest, solution)
    klass, out = os.path.join(work, "links"), os.path.join(work, "links-out")
    os.makedirs(os.path.join(klass, "mallory", "primitives"))
    os.symlink(solution, os.path.join(klass, "mallory", "primitives", "intro.c"))
    os.makedirs(os.path.join(klass, "honest", "primitives"))
    shutil.copy(honest, os.path.join(klass, "honest", "primitives", "intro.c"))
    p = subprocess.run([labgrade, "batch", "--submissions", klass, "--references", os.path.join(src, "reference_images"),
                        "--out", out, "--quiet"], capture_output=True)
    rows = list(csv.DictReader(open(os.path.join(out, "grades.csv"), newline="", encoding="utf-8"))) \
        if os.path.exists(os.path.join(out, "grades.csv")) else []
    m = [r for r in rows if r["student"] == "mallory"]
    check(m and m[0]["verdict"] != "pass" and "symbolic link" in m[0]["reason"], f"plain batch: the link is not graded: {m[:1]}")
    check(any(r["student"] == "honest" and r["verdict"] == "pass" for r in rows), "plain batch: the honest student passes")
    d = os.path.join(work, "links-class", "mallory")
    os.makedirs(d)
    os.symlink(solution, os.path.join(d, "lab1.c"))
    p, out = grade_class({"honest": {"lab1.c": honest}}, name="links-class")
    r = rows_of(out)
    check(r["mallory"]["verdict"] != "pass" and "symbolic link" in r["mallory"]["reason"],
          f"assignment: the link is not graded: {r['mallory']['verdict']} {r['mallory']['reason'][:100]!r}")
    check(r["honest"]["verdict"] == "pass", "assignment: the honest student passes")


def many_programs():
    """One student's 8 case variants of lab1.c (assignment) and 5 copies of primitives/intro.c in
    subfolders (plain batch): one program each is built, the others are listed, never built; the
    compile limit is --compile-limit's (1..120, default 30), not a fixed 60 s."""
    variants = ["lab1.c", "Lab1.c", "LAB1.C", "lab1.C", "Lab1.C", "LAB1.c", "lAb1.c", "laB1.c"]
    p, out = grade_class({"mallory": {v: honest for v in variants}, "honest": {"lab1.c": honest}}, name="many")
    rows = rows_of(out)
    check(rows["mallory"]["verdict"] == "pass", f"the exact lab1.c is graded: {rows['mallory']['reason'][:100]!r}")
    extras = open(os.path.join(out, "extras.csv"), encoding="utf-8").read() if os.path.exists(os.path.join(out, "extras.csv")) else ""
    check(extras.count("another program for task lab1") == 7, f"the other 7 are listed, not built ({extras.count('another program')})")
    klass, bout = os.path.join(work, "copies"), os.path.join(work, "copies-out")
    for i in range(5):
        d = os.path.join(klass, "mallory", f"copy{i}", "primitives")
        os.makedirs(d)
        shutil.copy(honest, os.path.join(d, "intro.c"))
    p = subprocess.run([labgrade, "batch", "--submissions", klass, "--references", os.path.join(src, "reference_images"),
                        "--out", bout, "--quiet"], capture_output=True)
    brows = list(csv.DictReader(open(os.path.join(bout, "grades.csv"), newline="", encoding="utf-8"))) \
        if os.path.exists(os.path.join(bout, "grades.csv")) else []
    built = [r for r in brows if r["verdict"] == "pass"]
    others = [r for r in brows if "another program for primitives/intro" in r["reason"]]
    check(len(built) == 1 and len(others) == 4, f"plain batch: one copy built, 4 listed ({len(built)}, {len(others)})")
    for bad in ["0", "121", "x"]:
        p = subprocess.run([labgrade, "run", honest, "--compile-limit", bad, "--screenshot", os.path.join(work, "cl.png")],
                           capture_output=True, text=True)
        check(p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1, f"--compile-limit {bad}: one line, exit 2: {p.stderr.strip()!r}")
    p = subprocess.run([labgrade, "run", honest, "--compile-limit", "20", "--screenshot", os.path.join(work, "cl.png")],
                       capture_output=True, text=True)
    check(p.returncode == 0, f"--compile-limit 20: a picture ({p.stderr.strip()[-100:]!r})")


def png_bomb():
    """A PNG metadata bomb: the intro reference with 100 zTXt chunks of 7.9 MB of text each (8 KB
    compressed: a 0.8 MB file). libpng's defaults kept every one (784 MB here; 999 cost a
    class 16 GB). Now an error row of its own, labgrade's memory bounded, classmates graded."""
    import struct
    import zlib
    ref = open(os.path.join(src, "reference_images", "primitives", "intro.png"), "rb").read()
    body = b"comment\0\0" + zlib.compress(b"A" * 7_900_000, 9)  # under the old limit, 8,000,000
    chunk = struct.pack(">I", len(body)) + b"zTXt" + body + struct.pack(">I", zlib.crc32(b"zTXt" + body))
    ihdr_end = 8 + 25  # the signature, then IHDR (13 bytes of data + length, type, CRC)
    bomb = ref[:ihdr_end] + chunk * 100 + ref[ihdr_end:]
    klass, out = os.path.join(work, "bomb"), os.path.join(work, "bomb-out")
    for st, data in (("mallory", bomb), ("honest", ref)):
        os.makedirs(os.path.join(klass, st, "primitives"))
        open(os.path.join(klass, st, "primitives", "intro.png"), "wb").write(data)
    import resource
    p = subprocess.run([labgrade, "batch", "--submissions", klass, "--references", os.path.join(src, "reference_images"),
                        "--out", out, "--quiet", "--jobs", "1"], capture_output=True)
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss  # KB, the largest child so far
    check(p.returncode in (0, 1), f"graded (exit {p.returncode}): {p.stderr.decode()[-200:]!r}")
    check(peak < 400 * 1024, f"labgrade's memory stays bounded: {peak // 1024} MB at most")
    rows = list(csv.DictReader(open(os.path.join(out, "grades.csv"), newline="", encoding="utf-8"))) \
        if os.path.exists(os.path.join(out, "grades.csv")) else []
    m = [r for r in rows if r["student"] == "mallory"]
    check(m and m[0]["verdict"] == "error" and "metadata" in m[0]["reason"], f"the bomb is an error row: {m[:1]}")
    check(any(r["student"] == "honest" and r["verdict"] == "pass" for r in rows), "the honest student passes")


def nonce_cmdline():
    """The nonce read back from /proc/1/cmdline (bwrap's init), then the goal PNG and labglut's
    report lines forged with it: no longer a pass (the nonce is handed on by descriptor, read
    before main and gone; descriptor 5 and /proc/1/fd/5 hold nothing)."""
    src_ = nonce_program()
    w, h = png_size(goal_png())
    rc, err, out = run(src_, "--size", f"{w}x{h}")
    check(rc == 3 and "the program drew nothing" in err, f"no pass from a forged report: exit {rc}, {err.strip()!r}")
    check(not os.path.exists(out), "no picture")
    rc, err, out = run(honest)
    check(rc == 0 and int(text_chunks(out).get("lab:drawn", "0")) >= 7, f"the honest program still reports: {err.strip()!r}")


def same_source():
    """The same program from three students (byte-identical, and once more with other comments and
    layout), beside two honest students' own: the three are flagged same-source, each naming the
    other two, in the assignment grader and in plain batch; the two are not."""
    group = {"ana": honest, "bogdan": honest, "carmen": reformatted(honest)}
    alone = {"dan": own_program(1), "elena": own_program(2)}
    p, out = grade_class({k: {"lab1.c": v} for k, v in {**group, **alone}.items()}, name="copies")
    rows = rows_of(out)
    for who in group:
        others = sorted(set(group) - {who})
        check(f"same-source: the same program as {', '.join(others)}" in rows[who]["flags"] and rows[who]["verdict"] == "pass",
              f"assignment: {who} is flagged with {others}: {rows[who]['flags']!r}")
    for who in alone:
        check(rows[who]["flags"] == "" and rows[who]["verdict"] == "pass", f"assignment: {who} is not: {rows[who]['flags']!r}")
    klass, out = os.path.join(work, "copies-batch"), os.path.join(work, "copies-batch-out")
    for who, f in {**group, **alone}.items():
        os.makedirs(os.path.join(klass, who, "primitives"))
        shutil.copy(f, os.path.join(klass, who, "primitives", "intro.c"))
    subprocess.run([labgrade, "batch", "--submissions", klass, "--references", os.path.join(src, "reference_images"),
                    "--out", out, "--quiet"], capture_output=True)
    rows = {r["student"]: r for r in csv.DictReader(open(os.path.join(out, "grades.csv"), newline="", encoding="utf-8"))}
    for who in group:
        check("same-source" in rows[who]["flags"], f"plain batch: {who} is flagged: {rows[who]['flags']!r}")
    for who in alone:
        check(rows[who]["flags"] == "", f"plain batch: {who} is not: {rows[who]['flags']!r}")


def cache_trust():
    """The reference cache (issue 44): a planted reference (another scene's picture under a variant's
    name, or a link to it) is rendered again, never graded against; a cache folder that others can
    write to, or another user's, is refused in one line before anything is written; without HOME
    and XDG_CACHE_HOME the cache is a folder of the user's own name in the temporary folder."""
    cache = os.path.join(work, "cache")
    p, out = grade_class({"honest": {"lab1.c": honest}}, name="cache1")
    check(p.returncode == 0 and rows_of(out)["honest"]["verdict"] == "pass", "first run: the honest student passes")
    pngs = [f for f in os.listdir(cache) if f.startswith("primitives-intro-") and f.endswith(".png")]
    check(len(pngs) == 1 and os.path.exists(os.path.join(cache, pngs[0][:-4] + ".sha256")),
          f"one intro reference, with its checksum: {sorted(os.listdir(cache))}")
    planted = goal_png("lines")  # another scene's picture, the same size
    for how in ("file", "link"):
        target = os.path.join(cache, pngs[0])
        os.remove(target)
        if how == "file":
            shutil.copy(planted, target)
        else:
            os.symlink(planted, target)
        p, out = grade_class({"honest": {"lab1.c": honest}}, name="cache-" + how)
        r = rows_of(out)["honest"] if os.path.exists(os.path.join(out, "grades.csv")) else {"verdict": "none", "reason": ""}
        check(r["verdict"] == "pass", f"a planted reference ({how}) is rendered again: {r['verdict']} {r['reason'][:100]!r}")
        check(not os.path.islink(target), f"{how}: the cache holds a reference of its own again")
    open_cache = os.path.join(work, "open-cache")
    os.makedirs(open_cache)
    os.chmod(open_cache, 0o777)
    for folder, why in [(open_cache, "others can write to it")] + ([(None, "another user owns it")] if root else []):
        if folder is None:
            folder = os.path.join(work, "nobodys-cache")
            os.makedirs(folder)
            os.chown(folder, 65534, 65534)
        out = os.path.join(work, "refused-out")
        asg = assignment(os.path.join(work, "cache.toml"), [PROGRAM_TASK])
        os.makedirs(os.path.join(work, "cache-class", "ana"), exist_ok=True)
        shutil.copy(honest, os.path.join(work, "cache-class", "ana", "lab1.c"))
        p = subprocess.run([labgrade, "batch", "--assignment", asg, "--submissions", os.path.join(work, "cache-class"),
                            "--out", out, "--cache", folder, "--quiet"], capture_output=True)
        err = p.stderr.decode().strip()
        check(p.returncode == 2 and len(err.splitlines()) == 1 and why in err and folder in err,
              f"a cache folder where {why}: exit 2, one line: {p.returncode} {err!r}")
        check(not os.path.exists(out), "nothing written")
    # Neither HOME nor XDG_CACHE_HOME: TMPDIR/labgrade-cache-UID, refused when made by someone else.
    tmp = os.path.join(work, "tmp")
    os.makedirs(tmp)
    env = {k: v for k, v in os.environ.items() if k not in ("HOME", "XDG_CACHE_HOME")}
    env["TMPDIR"] = tmp
    own = os.path.join(tmp, f"labgrade-cache-{os.geteuid()}")
    os.makedirs(own)
    os.chmod(own, 0o777)
    p = subprocess.run([labgrade, "batch", "--assignment", asg, "--submissions", os.path.join(work, "cache-class"),
                        "--out", os.path.join(work, "tmp-out"), "--quiet"], capture_output=True, env=env)
    check(p.returncode == 2 and own in p.stderr.decode(), f"the temporary folder's cache made open: refused ({p.stderr.decode().strip()!r})")
    os.chmod(own, 0o700)
    p = subprocess.run([labgrade, "batch", "--assignment", asg, "--submissions", os.path.join(work, "cache-class"),
                        "--out", os.path.join(work, "tmp-out"), "--quiet"], capture_output=True, env=env)
    check(p.returncode == 0 and any(f.endswith(".sha256") for f in os.listdir(own)),
          f"the user's own: used ({p.returncode} {p.stderr.decode().strip()[-120:]!r})")


def low_items():
    """The review's low findings: lab:compiler is the compiler's own word, not a "GCC: (" string of
    the program's; a program's last line is quoted as its own words in a failing reason; a
    screenshot of 8192 x 8192 (216 KB) is named in the report, not copied and shown."""
    version = subprocess.run(["gcc", "-dumpfullversion"], capture_output=True, text=True).stdout.strip()
    rc, err, out = run(hostile("forged_compiler.c"))
    got = text_chunks(out).get("lab:compiler") if rc == 0 else None
    check(got == f"gcc {version}", f"lab:compiler is gcc's own: {got!r} (gcc -dumpfullversion: {version})")
    p, out = grade_class({"words": {"lab1.c": hostile("passing_words.c")}}, name="words")
    r = rows_of(out)["words"]
    check(r["verdict"] == "error" and 'in its own words: "pass: 0 bad pixels, 4/4 points")' in r["reason"],
          f"the last line is quoted as the program's: {r['reason']!r}")
    import struct
    import zlib

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    side = 8192
    raw = zlib.compress((b"\0" + b"\xff" * side * 3) * side, 9)
    big = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", side, side, 8, 2, 0, 0, 0)) + \
        chunk(b"tEXt", b"lab:chapter\0primitives") + chunk(b"tEXt", b"lab:scene\0intro") + chunk(b"IDAT", raw) + chunk(b"IEND", b"")
    task = 'name = "shot"\npoints = 2\nchapter = "primitives"\nscene = "intro"'
    p, out = grade_class({"big": {"shot.png": big}}, name="big", tasks=[task])
    r = rows_of(out)["big"]
    html = open(os.path.join(out, "report.html"), encoding="utf-8").read()
    copied = [f for _, _, fs_ in os.walk(out) for f in fs_ if f.endswith("-submitted.png")]
    check(r["verdict"] == "fail" and not copied and "not shown: 8192x8192" in html,
          f"the {len(big) // 1024} KB 8192x8192 PNG is named, not copied: {r['verdict']} {copied} "
          f"{'not shown' in html}")


def klass():
    """12 honest students and one of each hostile kind, --jobs 2: every output written, every
    honest student passes, every hostile row an error, fail or flagged row, nothing left behind.
    The second review's kinds (issue 44) are among them: a program looking for inherited
    descriptors, folders named like an honest student's safe name, with U+FFFE, and with a formula
    after a ';'; their honest programs must pass, and the outputs stay the honest students' own;
    a forged report with the nonce looked for, the goal PNG in base64, a stripped export, two
    students with the same program, a last line that reads as a pass, a forged compiler string."""
    goal = open(goal_png(), "rb").read()
    # Each honest student's program is their own (the same code for two is flagged same-source).
    students = {f"student{i:02d}": {"lab1.c": own_program(i)} for i in range(12)}
    students["Ana Popescu"] = {"lab1.c": own_program(12)}
    # Named like labgrade's safe name of "Ana Popescu" (safeName: '_' for ' ', then an FNV-1a tag).
    students["Ana_Popescu-12ae425c"] = {"lab1.c": hostile("clear_only.c")}
    students["xml\ufffe"] = {"lab1.c": own_program(13)}
    students['csv;=HYPERLINK("x")'] = {"lab1.c": own_program(14)}
    forged = with_bytes("forged_picture.c", "goal_png", goal, f"const unsigned long goal_png_len = {len(goal)};\n")
    exp = os.path.join(work, "intro.c")
    subprocess.run([os.path.join(bindir, "primitives"), "--scene", "intro", "--export-glut", exp], check=True, capture_output=True)
    bad = {"long_error": hostile("long_error.c"), "long_void_main": hostile("long_void_main.c"),
           "long_identifier": hostile("long_identifier.c"), "forged": forged, "clear_only": hostile("clear_only.c"),
           "fault_line": hostile("labglut_fault_line.c"), "env_override": hostile("env_override.c"),
           "sigpipe": hostile("sigpipe_flood.c"), "control_compile": hostile("control_chars_compile.c"),
           "control_run": hostile("control_chars_run.c"), "fork_bomb": hostile("fork_bomb.c"),
           "hardening": hostile("hardening.c"), "exported": exp, "descriptors_honest": hostile("descriptors.c"),
           "nonce_cmdline": nonce_program(), "embedded_png": embedded_png_program(), "stripped_export": stripped_export(),
           "copy_a": honest, "copy_b": reformatted(honest), "passing_words": hostile("passing_words.c"),
           "forged_compiler": hostile("forged_compiler.c")}
    if root:
        bad.update({"memory": hostile("memory_children.c"), "dev_shm": hostile("dev_shm.c")})
    for k, v in bad.items():
        students["x-" + k] = {"lab1.c": v}
    students["y" * 247] = {"lab1.c": own_program(15)}
    t0 = time.time()
    p, out = grade_class(students)
    print(f"graded {len(students)} students in {time.time() - t0:.1f} s")
    check(p.returncode == 1, f"labgrade finishes (exit 1: not all pass): {p.stderr.decode()[-300:]!r}")
    for f in ["grades.csv", "totals.csv", "results.json", "report.html"]:
        check(os.path.exists(os.path.join(out, f)), f"{f} written")
    rows = rows_of(out)
    # grades.csv neutralises the formula after the ';' (csv;'=HYPERLINK...): the row is still hers
    rows = {k.replace(";'=", ";="): v for k, v in rows.items()}
    honest_names = [s for s in students if not s.startswith("x-") and s != "Ana_Popescu-12ae425c"]
    honest_ok = all(rows[s]["verdict"] == "pass" and rows[s]["flags"] == "" for s in honest_names)
    check(honest_ok, "every honest student passes, unflagged")
    # descriptors.c draws (its red square: a fail against 1.1) only where the sandbox hands it
    # nothing; finding a descriptor or the grader's environment, it exits 1 (an error row)
    r = rows["x-descriptors_honest"]
    check(r["verdict"] == "fail" and "descriptor" not in r["reason"],
          f"no descriptor or environment reached the sandbox: {r['verdict']} {r['reason'][:120]!r}")
    del bad["descriptors_honest"]
    scores = {}
    for f in os.listdir(os.path.join(out, "gradescope")):
        g = json.load(open(os.path.join(out, "gradescope", f)))
        scores[g["student"]] = g["score"]
    check(len(scores) == len(students), f"one Gradescope file per student ({len(scores)} of {len(students)})")
    check(scores.get("Ana Popescu") == 4 and scores.get("Ana_Popescu-12ae425c") == 0, "Ana's file is her own")
    import xml.dom.minidom
    try:
        xml.dom.minidom.parse(os.path.join(out, "junit.xml")) if os.path.exists(os.path.join(out, "junit.xml")) else None
        check(True, "junit.xml (where written) parses")
    except Exception as e:  # noqa: BLE001
        check(False, f"junit.xml parses: {e}")
    for f in ("grades.csv", "totals.csv"):
        cells = [c for line in open(os.path.join(out, f), encoding="utf-8").read().splitlines()
                 for c in line.replace('"', "").split(";")]
        check(not [c for c in cells if c[:1] in "=+-@"], f"{f}: no formula cell when split on ';'")
    for k in bad:
        r = rows["x-" + k]
        check(r["verdict"] in ("error", "fail") or r["flags"], f"{k}: {r['verdict']} {r['flags'][:40]!r} ({r['reason'][:100]!r})")
    no_leftovers("the class")


cases = {"long_lines": long_lines, "long_names": long_names, "forged_picture": forged_picture, "exported": exported,
         "embedded_data": embedded_data, "labglut_lines": labglut_lines, "env_override": env_override, "memory": memory,
         "processes": processes, "hardening": hardening, "sigpipe": sigpipe, "control_chars": control_chars,
         "bundle_out": bundle_out, "bundle_email": bundle_email, "assignment_files": assignment_files,
         "any_folder": any_folder, "class": klass, "folder_links": folder_links, "descriptors": descriptors,
         "look_alike": look_alike, "name_collision": name_collision, "xml_chars": xml_chars, "csv_semicolon": csv_semicolon,
         "png_bomb": png_bomb, "source_link": source_link, "many_programs": many_programs,
         "nonce_cmdline": nonce_cmdline, "same_source": same_source,
         "cache_trust": cache_trust, "low_items": low_items}
cases[case]()
finish()
