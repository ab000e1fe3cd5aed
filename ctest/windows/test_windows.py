#!/usr/bin/env python3
"""The Windows build under Wine (ctest label `windows`): test_windows.py CASE [CHAPTER].

Cases:
  setup            an Xvfb screen and a Wine prefix for every other case (fixture), kept running
  cleanup          stops them
  scenes CH        every scene of CH.exe, headless, against its reference (labgrade compare)
  legacy CH        one scene's legacy twin under Wine against the Linux build's twin
  exercises CH     `--exercise all --json` from CH.exe equals the Linux build's output
  bad_input        bad options under Wine: one line, exit 2, no file written
  export CH        one scene exported by CH.exe, compiled with MinGW-w64 against the release's
                   freeglut, run under Wine in a window, read back from the screen, compared
                   with the scene's --no-labels render
  zip              the release zip unpacked into an empty folder named with diacritics, far from
                   any checkout: a chapter runs there and an export compiles against its freeglut

Skips (77) with one line where wine, MinGW-w64 or the Windows build is absent.
Environment (set by ctest/CMakeLists.txt): LAB_WIN_BIN (build-windows/bin), LAB_WIN_ZIP,
LAB_LINUX_BIN (build/bin), LAB_REFS, LAB_SOURCE_DIR, LAB_WIN_OUT (where this writes).
"""
import fcntl
import hashlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import zipfile

WIN_BIN = os.environ["LAB_WIN_BIN"]
WIN_ZIP = os.environ["LAB_WIN_ZIP"]
LINUX_BIN = os.environ["LAB_LINUX_BIN"]
REFS = os.environ["LAB_REFS"]
SRC = os.environ["LAB_SOURCE_DIR"]
OUT = os.environ["LAB_WIN_OUT"]
LABGRADE = os.path.join(LINUX_BIN, "labgrade")
SESSION = os.path.join(OUT, "session.json")
PREFIX = os.path.join(OUT, "wineprefix")
MINGW = "x86_64-w64-mingw32-gcc-posix"
# One scene per chapter for the twin and the export (each chapter's most telling one).
ONE = {"primitives": "intro", "transforms": "hierarchy", "viewing": "look_at", "lighting": "spot",
       "blending": "equations", "fog": "modes", "textures": "sphere", "quadrics": "objects",
       "bezier": "curve"}


def skip(why):
    print("skipped: " + why)
    sys.exit(77)


def fail(why):
    print("FAIL: " + why)
    sys.exit(1)


def wine_env():
    if not os.path.exists(SESSION):
        fail("no Wine session (%s): the windows.setup test makes it" % SESSION)
    with open(SESSION) as f:
        s = json.load(f)
    env = dict(os.environ)
    env.update({"WINEPREFIX": PREFIX, "WINEDEBUG": "-all", "DISPLAY": s["display"],
                # winedbg off: a fault ends the program at once with Wine's one-line report,
                # instead of a crash dialog on the Xvfb screen that waits out the timeout
                "WINEDLLOVERRIDES": "mscoree,mshtml=d;winedbg.exe=d"})
    for k in ("GALLIUM_DRIVER", "WAYLAND_DISPLAY", "LAB_SHADER_DIR"):
        env.pop(k, None)
    return env


def wine_once(args, cwd, timeout):
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        r = subprocess.run(["wine"] + args, cwd=cwd, env=wine_env(), stdin=subprocess.DEVNULL, stdout=out, stderr=err,
                           timeout=timeout)
        out.seek(0)
        err.seek(0)
        return subprocess.CompletedProcess(r.args, r.returncode, out.read(), err.read())


# Wine's own report of a fault it could not hand to the program ("wine: Unhandled page fault on
# execute access to ... (thread 0164), starting debugger..."), printed by Wine, never by ours.
WINE_CRASH = re.compile(rb"^wine: Unhandled [^\n]*", re.M)


def wine(args, cwd=None, timeout=240):
    """Runs a Windows program; its output is read from files, never pipes: a Wine helper the
    program starts (explorer.exe, the desktop, on the first window) outlives it and would hold a
    pipe open, and reading the pipe to its end would wait for that helper, not the program.

    Wine 8.0 on llvmpipe faulted once in a CI run, under load, in viewing.exe --legacy (a jump
    into non-executable memory, then the screenshot's write failing with EIO); 135 runs of the
    same case here, loaded or not, never repeated it. Such a run is tried once more, saying so:
    a program that faults every time still fails, with Wine's report of each try."""
    r = wine_once(args, cwd, timeout)
    crash = WINE_CRASH.search(r.stderr)
    if r.returncode != 0 and crash:
        print("note: Wine faulted on the first try (%s); trying once more" % crash.group(0).decode(errors="replace"))
        again = wine_once(args, cwd, timeout)
        if again.returncode != 0:
            again.stderr = b"first try: " + crash.group(0) + b"\nsecond try: " + again.stderr
        r = again
    return r


def exe(ch):
    return os.path.join(WIN_BIN, ch + ".exe")


def need(ch=None):
    if not shutil.which("wine"):
        skip("wine is not installed (scripts/windows-deps.sh installs wine64)")
    if ch and not os.path.exists(exe(ch)):
        skip("no Windows build at %s: run scripts/package-windows.sh" % exe(ch))


def fresh(name):
    d = os.path.join(OUT, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    return d


def compare(ref, actual, diff=None):
    cmd = [LABGRADE, "compare", ref, actual] + (["--diff", diff] if diff else [])
    r = subprocess.run(cmd, capture_output=True, text=True)
    return r.returncode, (r.stdout + r.stderr).strip()


def scene_names(ch, legacy=False):
    r = subprocess.run([os.path.join(LINUX_BIN, ch), "--list-scenes"] + (["--legacy"] if legacy else []),
                       capture_output=True, text=True, check=True)
    return [l.split()[0] for l in r.stdout.splitlines() if l.strip()]


# ---- the session ------------------------------------------------------------------------------
def setup():
    if not shutil.which("wine") or not shutil.which("Xvfb"):
        print("skipped: wine or Xvfb is not installed; the windows tests will skip")
        return 0
    os.makedirs(OUT, exist_ok=True)
    cleanup()
    r, w = os.pipe()
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "1600x1200x24", "-nolisten", "tcp"],
                            pass_fds=(w,), stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    os.close(w)
    number = b""
    while not number.endswith(b"\n"):
        chunk = os.read(r, 16)
        if not chunk:
            fail("Xvfb did not start")
        number += chunk
    os.close(r)
    with open(SESSION, "w") as f:
        json.dump({"display": ":" + number.decode().strip(), "xvfb": xvfb.pid}, f)
    env = wine_env()
    t0 = time.time()
    # A persistent wineserver: every case's wine starts in a second, not ten.
    subprocess.Popen(["wineserver", "-p"], env=env, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                     stderr=subprocess.DEVNULL, start_new_session=True).wait()
    # wineboot starts Wine's services and desktop, which outlive it: they get no pipe of ours
    # (a pipe they held open would keep this test, or a later one, waiting for its end).
    with open(os.path.join(OUT, "wineboot.log"), "wb") as log:
        b = subprocess.run(["wineboot", "-i"], env=env, stdin=subprocess.DEVNULL, stdout=log, stderr=log, timeout=300)
        # The desktop (explorer.exe) starts with the first window: here, with no pipe of a test's.
        first = os.path.join(WIN_BIN, "primitives.exe")
        if os.path.exists(first):
            subprocess.run(["wine", first, "--headless", "--scene", "intro", "--screenshot", os.path.join(OUT, "first.png")],
                           env=env, stdin=subprocess.DEVNULL, stdout=log, stderr=log, timeout=300)
    print("Xvfb %s, Wine prefix %s ready in %.1f s (wineboot exit %d)" % (env["DISPLAY"], PREFIX, time.time() - t0, b.returncode))
    return 0


def cleanup():
    if os.path.exists(SESSION):
        with open(SESSION) as f:
            s = json.load(f)
        if shutil.which("wineserver"):
            subprocess.run(["wineserver", "-k"], env=dict(os.environ, WINEPREFIX=PREFIX), capture_output=True)
        try:
            os.kill(s["xvfb"], signal.SIGTERM)
        except ProcessLookupError:
            pass
        os.remove(SESSION)
    return 0


# ---- the cases --------------------------------------------------------------------------------
def scenes(ch):
    need(ch)
    out = fresh("scenes-" + ch)
    t0 = time.time()
    r = wine([exe(ch), "--headless", "--scene", "all", "--screenshot", out + "/"])
    if r.returncode != 0:
        fail("%s.exe --headless --scene all exited %d: %s" % (ch, r.returncode, r.stderr.decode(errors="replace")))
    names = scene_names(ch)
    listed = wine([exe(ch), "--list-scenes"])
    got = listed.stdout.decode(errors="replace").replace("\r\n", "\n")
    want = subprocess.run([os.path.join(LINUX_BIN, ch), "--list-scenes"], capture_output=True, text=True).stdout
    if got != want:
        fail("%s.exe --list-scenes differs from Linux's (order or text):\n%s\n--- Linux:\n%s" % (ch, got, want))
    bad = []
    for s in names:
        png = os.path.join(out, s + ".png")
        if not os.path.exists(png):
            bad.append(s + ": no screenshot")
            continue
        rc, text = compare(os.path.join(REFS, ch, s + ".png"), png, os.path.join(out, s + ".diff.png"))
        print("%-16s %s" % (s, text.splitlines()[0] if text else rc))
        if rc != 0:
            bad.append("%s: %s (diff %s)" % (s, text, os.path.join(out, s + ".diff.png")))
    if bad:
        fail("; ".join(bad))
    print("ok: %d scenes of %s.exe under Wine match their references (%.1f s)" % (len(names), ch, time.time() - t0))


def legacy(ch):
    need(ch)
    s = ONE[ch]
    if s not in scene_names(ch, legacy=True):
        fail("%s has no legacy twin for %s" % (ch, s))
    out = fresh("legacy-" + ch)
    win_png, linux_png = os.path.join(out, "wine.png"), os.path.join(out, "linux.png")
    r = wine([exe(ch), "--legacy", "--scene", s, "--screenshot", win_png])
    if r.returncode != 0:
        fail("%s.exe --legacy exited %d: %s" % (ch, r.returncode, r.stderr.decode(errors="replace")))
    subprocess.run([os.path.join(LINUX_BIN, ch), "--legacy", "--scene", s, "--screenshot", linux_png],
                   check=True, capture_output=True)
    rc, text = compare(linux_png, win_png, os.path.join(out, "diff.png"))
    print(text)
    if rc != 0:
        fail("the twin of %s %s under Wine differs from Linux's: %s" % (ch, s, text))
    print("ok: %s --legacy --scene %s under Wine equals the Linux twin" % (ch, s))


def masked(out):
    if not out.strip():
        return out
    answers = json.loads(out)
    for a in answers:
        if isinstance(a.get("answer"), dict) and "ms" in a["answer"]:
            a["answer"]["ms"] = "(measured)"
            a["steps"] = [re.sub(r"[0-9.]+ ms|= [0-9.]+|= -|\[[0-9.]+-[0-9.]+\]", "(measured)", l) for l in a["steps"]]
    return answers


def exercises(ch):
    need(ch)
    linux = subprocess.run([os.path.join(LINUX_BIN, ch), "--exercise", "all", "--json"], capture_output=True)
    r = wine([exe(ch), "--exercise", "all", "--json"])
    if linux.returncode != 0 and b"no exercise" in linux.stderr:
        print("(%s has no exercises: both must say so)" % ch)
    if r.returncode != linux.returncode:
        fail("exit %d under Wine, %d on Linux: %s" % (r.returncode, linux.returncode, r.stderr.decode(errors="replace")))
    # The console's text mode writes CRLF on Windows: the same lines otherwise. Timings (2.4.14
    # measures the three line algorithms) are this run's own: masked on both sides.
    got = r.stdout.replace(b"\r\n", b"\n")
    if masked(got) != masked(linux.stdout):
        with open(os.path.join(fresh("exercises-" + ch), "wine.json"), "wb") as f:
            f.write(got)
        fail("--exercise all --json differs from Linux's (saved under %s)" % os.path.join(OUT, "exercises-" + ch))
    try:
        n = len(json.loads(got)) if got.strip() else 0
    except ValueError:
        n = 0
    print("ok: %s --exercise all --json under Wine equals Linux's (%d answers, %d bytes)" % (ch, n, len(got)))


def lang():
    """Issue 32: every chapter's --lang ro --list-scenes under Wine equals Linux's, byte for byte
    in UTF-8, and its --help is the Romanian one (the built-in catalogue; no locale on Windows)."""
    for ch in ONE:
        need(ch)
        args = ["--lang", "ro", "--list-scenes"]
        linux = subprocess.run([os.path.join(LINUX_BIN, ch)] + args, capture_output=True)
        r = wine([exe(ch)] + args)
        got = r.stdout.replace(b"\r\n", b"\n")
        if r.returncode != 0 or got != linux.stdout:
            fail("%s %s under Wine differs from Linux's: %r" % (ch, " ".join(args), got[:200]))
        # --help differs by the build's backends (window, hidden): Romanian, in UTF-8, is the test.
        r = wine([exe(ch), "--lang", "ro", "--help"])
        text = r.stdout.decode("utf-8")
        if r.returncode != 0 or "Utilizare: " not in text or "Taste în fereastră" not in text or "ascunsă" not in text:
            fail("%s --lang ro --help under Wine is not the Romanian help: %r" % (ch, text[:200]))
        print("ok: %s --lang ro --list-scenes under Wine equals Linux's; --help is Romanian" % ch)


def bad_input():
    need("primitives")
    out = fresh("bad-input")
    cases = [
        (["--headless", "--scene", "nosuch", "--screenshot", "x.png"], "nosuch"),
        (["--headless", "--scene", "lines", "--set", "width=99", "--screenshot", "x.png"], "width"),
        (["--headless", "--size", "0x0", "--screenshot", "x.png"], "0x0"),
        (["--headless", "--backend", "egl", "--screenshot", "x.png"], "egl"),
        (["--headless", "--backend", "osmesa", "--screenshot", "x.png"], "osmesa"),
        (["--headless", "--scene", "intro", "--screenshot", "nosuch\\x.png"], "nosuch"),
        (["--scene", "intro", "--export-glut", "out.txt"], "out.txt"),
    ]
    for args, word in cases:
        r = wine([exe("primitives")] + args, cwd=out)
        lines = [l for l in r.stderr.decode(errors="replace").replace("\r", "").splitlines() if l.strip()]
        shown = " ".join(args)
        if r.returncode != 2:
            fail("%s: exit %d (2 expected): %s" % (shown, r.returncode, lines))
        if len(lines) != 1 or word not in lines[0]:
            fail("%s: %d lines, expected one naming %r: %s" % (shown, len(lines), word, lines))
        if os.listdir(out):
            fail("%s left files behind: %s" % (shown, os.listdir(out)))
        print("ok: %-60s -> %s" % (shown, lines[0]))


def freeglut_dir():
    """The release's freeglut: from the zip, unpacked once per test run into OUT/freeglut."""
    if not os.path.exists(WIN_ZIP):
        skip("no release zip at %s: run scripts/package-windows.sh" % WIN_ZIP)
    d = os.path.join(OUT, "zip-freeglut")
    with open(os.path.join(OUT, "zip.lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        stamp = os.path.join(d, ".from")
        key = str(os.path.getmtime(WIN_ZIP))
        if not (os.path.exists(stamp) and open(stamp).read() == key):
            shutil.rmtree(d, ignore_errors=True)
            with zipfile.ZipFile(WIN_ZIP) as z:
                z.extractall(d)
            with open(stamp, "w") as f:
                f.write(key)
    return os.path.join(d, "gl-course-labs-win64", "freeglut")


_precompiled = {}  # compiler argv -> its argv with the PCH folder: each made (or found) once a process


def precompiled(compiler, fg):
    """`compiler` (its argv, flags included) with an include folder first that holds GL/freeglut.h
    precompiled by it: every export's `#include <GL/freeglut.h>` (its first line of
    code) reads it instead of parsing <windows.h> again, 0.35 s of each MinGW C compile and 0.9 s of
    each C++ one. gcc uses it only where the flags match (-Winvalid-pch with -Werror: an unusable one
    fails the compile); it is made again when the compiler, its flags or any header it read changed
    (the key hashes each one's path, size and time), once per key for every case of a test run."""
    if tuple(compiler) in _precompiled:
        return _precompiled[tuple(compiler)]
    lang = "c++-header" if "c++" in " ".join(compiler) else "c-header"
    header = os.path.join(fg, "include", "GL", "freeglut.h") if "mingw" in compiler[0] else "/usr/include/GL/freeglut.h"
    bare = [a for i, a in enumerate(compiler) if a != "-x" and (i == 0 or compiler[i - 1] != "-x")]  # one -x: the header's
    deps = subprocess.run(bare + ["-x", lang, "-M", header], capture_output=True, text=True)
    if deps.returncode != 0:
        fail("%s -M %s: %s" % (" ".join(compiler), header, deps.stderr))
    key = hashlib.sha256(repr(compiler).encode())
    for f in sorted(set(deps.stdout.replace("\\\n", " ").split()[1:]) | {shutil.which(compiler[0])}):
        st = os.stat(f)
        key.update(("%s %d %d\n" % (f, st.st_size, st.st_mtime_ns)).encode())
    d = os.path.join(OUT, "pch", key.hexdigest()[:16])
    gch = os.path.join(d, "GL", "freeglut.h.gch")
    os.makedirs(os.path.dirname(gch), exist_ok=True)
    with open(os.path.join(d, "lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not os.path.exists(gch):
            r = subprocess.run(bare + ["-Wall", "-Werror", "-x", lang, header, "-o", gch + ".part"], capture_output=True,
                               text=True)
            if r.returncode != 0:
                fail("GL/freeglut.h does not compile with %s: %s" % (" ".join(compiler), r.stderr))
            os.replace(gch + ".part", gch)
    _precompiled[tuple(compiler)] = [compiler[0], "-I" + d, "-Winvalid-pch"] + compiler[1:]  # its folder first
    return _precompiled[tuple(compiler)]


def build_export(src, target, fg, lang="c"):
    cmd = ([MINGW, "-std=c99", "-pedantic"] if lang == "c" else ["x86_64-w64-mingw32-g++-posix", "-x", "c++"])
    cmd += ["-I" + os.path.join(fg, "include")]
    cmd = precompiled(cmd, fg) + ["-Wall", "-Werror", src, "-o", target, "-L" + os.path.join(fg, "lib"),
                                   "-lfreeglut", "-lopengl32", "-lglu32"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        fail("the exported program does not build with MinGW-w64 (%s): %s" % (" ".join(cmd), r.stderr))


def export(ch):
    need(ch)
    if not shutil.which(MINGW):
        skip("MinGW-w64 is not installed (scripts/windows-deps.sh installs it)")
    fg = freeglut_dir()
    s = ONE[ch]
    out = fresh("export-" + ch)
    r = wine([exe(ch), "--scene", s, "--export-glut", "prog.c"], cwd=out)
    if r.returncode != 0:
        fail("--export-glut exited %d: %s" % (r.returncode, r.stderr.decode(errors="replace")))
    build_export(os.path.join(out, "prog.c"), os.path.join(out, "prog.exe"), fg)
    build_export(os.path.join(out, "prog.c"), os.path.join(out, "prog-cpp.exe"), fg, lang="c++")
    # Every scene's export compiles unchanged: MinGW-w64 against the release's freeglut, and the
    # host's gcc / g++ against freeglut3-dev, each as C99 and as C++.
    every = os.path.join(out, "every")
    os.makedirs(every)
    r = wine([exe(ch), "--scene", "all", "--export-glut", "every/"], cwd=out)
    if r.returncode != 0:
        fail("--scene all --export-glut every/ exited %d: %s" % (r.returncode, r.stderr.decode(errors="replace")))
    inc = "-I" + os.path.join(fg, "include")
    compilers = [[MINGW, "-std=c99", "-pedantic", inc], ["x86_64-w64-mingw32-g++-posix", "-x", "c++", inc]]
    if os.path.exists("/usr/include/GL/freeglut.h"):
        compilers += [["cc", "-std=c99", "-pedantic"], ["c++", "-x", "c++"]]
    files = sorted(os.listdir(every))
    headers = [precompiled(c, fg) for c in compilers]
    for f in files:
        for c in headers:
            cr = subprocess.run(c + ["-Wall", "-Werror", "-fsyntax-only", os.path.join(every, f)], capture_output=True,
                                text=True)
            if cr.returncode != 0:
                fail("%s does not compile with %s: %s" % (f, " ".join(c), cr.stderr))
    print("ok: all %d exports of %s compile with %s" % (len(files), ch, ", ".join(c[0] + (" (C++)" if "c++" in c else "") for c in compilers)))
    shutil.copy(os.path.join(fg, "bin", "libfreeglut.dll"), out)
    r = wine([exe(ch), "--headless", "--scene", s, "--no-labels", "--screenshot", "expected.png"], cwd=out)
    if r.returncode != 0:
        fail("the --no-labels render failed: %s" % r.stderr.decode(errors="replace"))
    xcap = os.path.join(out, "xcapture")
    subprocess.run(["cc", os.path.join(SRC, "ctest", "export", "xcapture.c"), "-o", xcap, "-lX11", "-lpng"], check=True)
    prog = subprocess.Popen(["wine", "prog.exe"], cwd=out, env=wine_env(), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    text, rc = "", 1
    try:
        for _ in range(60):
            time.sleep(0.5)
            c = subprocess.run([xcap, "--find", "100", "100", os.path.join(out, "expected.png"),
                                os.path.join(out, "window.png")], env=wine_env(), capture_output=True, text=True)
            if c.returncode != 0:
                continue
            rc, text = compare(os.path.join(out, "expected.png"), os.path.join(out, "window.png"),
                               os.path.join(out, "diff.png"))
            if rc == 0:
                break
    finally:
        os.killpg(prog.pid, signal.SIGKILL)
        prog.wait()
    if rc != 0:
        fail("the freeglut window of %s %s under Wine does not show the scene: %s (%s)" % (ch, s, text, out))
    print("ok: %s --scene %s exported, built with MinGW-w64 (C99 and C++), its window under Wine: %s" % (ch, s, text))


def zip_case():
    need()
    if not os.path.exists(WIN_ZIP):
        skip("no release zip at %s: run scripts/package-windows.sh" % WIN_ZIP)
    top = tempfile.mkdtemp(prefix="lab-zip-")
    try:
        home = os.path.join(top, "Ioana \u0218tef\u0103nescu", "Desktop")
        os.makedirs(home)
        with zipfile.ZipFile(WIN_ZIP) as z:
            z.extractall(home)
        d = os.path.join(home, "gl-course-labs-win64")
        names = sorted(os.listdir(d))
        want = sorted([c + ".exe" for c in ONE] + ["README-windows.txt", "DejaVu-font-licence.txt", "freeglut"])
        if names != want:
            fail("the zip holds %s, expected %s" % (names, want))
        os.makedirs(os.path.join(d, "poze"))
        # From its own folder, a Windows path with diacritics, and a relative screenshot path.
        r = wine([os.path.join(d, "primitives.exe"), "--headless", "--scene", "intro", "--screenshot", "poze\\intro.png"], cwd=d)
        if r.returncode != 0:
            fail("primitives.exe from the unpacked zip exited %d: %s" % (r.returncode, r.stderr.decode(errors="replace")))
        rc, text = compare(os.path.join(REFS, "primitives", "intro.png"), os.path.join(d, "poze", "intro.png"))
        if rc != 0:
            fail("the unpacked zip's render differs from the reference: " + text)
        print("ok: primitives.exe unpacked under %r renders intro: %s" % (home, text))
        # An absolute Windows path with diacritics, given on the command line as UTF-16 by Wine.
        winpath = "Z:" + os.path.join(d, "poze", "toate").replace("/", "\\") + "\\"
        os.makedirs(os.path.join(d, "poze", "toate"))
        r = wine([os.path.join(d, "fog.exe"), "--headless", "--scene", "all", "--screenshot", winpath], cwd=top)
        got = sorted(os.listdir(os.path.join(d, "poze", "toate")))
        if r.returncode != 0 or got != ["lit_textured.png", "modes.png"]:
            fail("fog.exe --screenshot %s: exit %d, files %s: %s" % (winpath, r.returncode, got, r.stderr.decode(errors="replace")))
        print("ok: fog.exe --screenshot %s wrote %s" % (winpath, got))
        # The README's build line against the zip's own freeglut, in the zip's folder.
        r = wine([os.path.join(d, "lighting.exe"), "--scene", "spot", "--export-glut", "spot.c"], cwd=d)
        if r.returncode != 0:
            fail("lighting.exe --export-glut: " + r.stderr.decode(errors="replace"))
        if shutil.which(MINGW):
            c = subprocess.run([MINGW, "spot.c", "-o", "spot.exe", "-Ifreeglut/include", "-Lfreeglut/lib", "-lfreeglut",
                                "-lopengl32", "-lglu32"], cwd=d, capture_output=True, text=True)
            if c.returncode != 0:
                fail("README-windows.txt's build line fails: " + c.stderr)
            print("ok: gcc spot.c -o spot.exe -Ifreeglut/include -Lfreeglut/lib -lfreeglut -lopengl32 -lglu32")
    finally:
        shutil.rmtree(top, ignore_errors=True)


def main():
    case = sys.argv[1]
    ch = sys.argv[2] if len(sys.argv) > 2 else None
    os.makedirs(OUT, exist_ok=True)
    if case == "setup":
        return setup()
    if case == "cleanup":
        return cleanup()
    {"scenes": scenes, "legacy": legacy, "exercises": exercises, "export": export}.get(case, lambda c: None)(ch) \
        if ch else {"bad_input": bad_input, "zip": zip_case, "lang": lang}[case]()
    return 0


if __name__ == "__main__":
    sys.exit(main())
