#!/usr/bin/env python3
"""Every chapter's window driven through the keys a student presses (issue 46: L, then Right, killed
the window with GL_INVALID_VALUE in glUseProgram; L twice, then Right, with an empty shader
error): Right through every scene, L, Right, Left, L, L, Tab, R, F12, a resize, Esc; and the
same from `--legacy`. After each key the program must still run; L puts "[legacy]" in the title
and takes it away again; F12 saves a picture; Esc ends it with status 0 and nothing on stderr
says error. One Xvfb of its own for all (ctest/window/xserver.py). Skips (77) without Xvfb.

  key_sequence.py SOURCE_DIR OUT_DIR CHAPTER_EXE...
"""
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "grading"))
import xserver  # noqa: E402
from gradecheck import check, finish  # noqa: E402

src, out, exes, xkey = xserver.window_test(sys.argv)


def title():
    return subprocess.run([xkey, "--title"], capture_output=True, text=True).stdout.strip()


def wait_until(cond, seconds):
    """Polls cond every 50 ms for up to `seconds` (a loaded machine, or a sanitizer build, is slow)."""
    deadline = time.monotonic() + seconds
    while not cond() and time.monotonic() < deadline:
        time.sleep(0.05)
    return cond()


def drive(exe, extra, name):
    chapter = os.path.basename(exe)
    work = os.path.join(out, name)
    os.makedirs(work)
    scenes = len(subprocess.run([exe, "--list-scenes"], capture_output=True, text=True, check=True).stdout.splitlines())
    log = open(os.path.join(work, "log.txt"), "w+")
    # no --frames: a window given --frames renders just the chosen scene; this one walks them all
    p = subprocess.Popen([exe, *extra], cwd=work, stdout=log, stderr=subprocess.STDOUT)
    what = f"{name}"
    try:
        wait_until(lambda: p.poll() is not None or title(), 60)
        check(p.poll() is None and title(), f"{what}: the window opened ({title()!r})")
        # the window is made with the scene's name; the loop's first frame sets the full title
        wait_until(lambda: "(" in title() or p.poll() is not None, 15)
        legacy_start = wait_until(lambda: "[legacy]" in title(), 15) if "--legacy" in extra else "[legacy]" in title()

        def press(key, pause=0.15):  # several frames at 60 fps, so each key has its own
            if p.poll() is not None:
                return False
            subprocess.run([xkey, key], stderr=subprocess.DEVNULL)
            time.sleep(pause)
            return p.poll() is None

        def scene_title():
            return title().split(" (")[0]

        first = scene_title()
        seen = {first}
        alive = True
        for _ in range(scenes - 1):
            before = scene_title()
            alive = alive and press("Right", 0.05)
            wait_until(lambda: scene_title() != before or p.poll() is not None, 15)  # the next scene's title
            seen.add(scene_title())
        alive = alive and press("Right", 0.05)  # once more: back to the first scene
        wait_until(lambda: scene_title() == first or p.poll() is not None, 15)
        check(scene_title() == first, f"{what}: Right after the last scene shows the first again ({scene_title()!r})")
        check(alive, f"{what}: Right through its {scenes} scenes: still running")
        check(len(seen) == scenes, f"{what}: Right shows each of its {scenes} scenes ({len(seen)} titles seen)")
        if "--legacy" in extra:
            check(legacy_start, f"{what}: the title says [legacy] from the start")
        # the first scene again: it has a legacy twin in every chapter
        before = "[legacy]" in title()
        press("l", 0.05)
        after = wait_until(lambda: ("[legacy]" in title()) != before and p.poll() is None, 15)
        check(after, f"{what}: L switches the twin and the title says so ({title()!r})")
        for key in ["Right", "Left", "l", "l", "Right", "Left", "Tab", "r", "F12"]:
            check(press(key), f"{what}: {key} (after L): still running")
        subprocess.run([xkey, "--resize", "900", "640"])
        time.sleep(0.4)
        check(p.poll() is None, f"{what}: a resize: still running")
        check(press("Tab"), f"{what}: Tab: still running")
        shots_dir = os.path.join(work, "screenshots")
        wait_until(lambda: os.path.isdir(shots_dir) and os.listdir(shots_dir), 15)  # F12's picture, written
        subprocess.run([xkey, "Escape"], stderr=subprocess.DEVNULL)
        try:
            rc = p.wait(timeout=30)
        except subprocess.TimeoutExpired:
            rc = "still running 30 s after Esc"
        check(rc == 0, f"{what}: Esc ends it with status 0 ({rc})")
        shots = os.listdir(os.path.join(work, "screenshots")) if os.path.isdir(os.path.join(work, "screenshots")) else []
        check(len(shots) == 1, f"{what}: F12 saved one picture ({shots})")
        log.seek(0)
        text = log.read()
        bad = [l for l in text.splitlines() if "error" in l.lower()]
        check(not bad, f"{what}: no error on its output ({bad[:2]})")
    finally:
        if p.poll() is None:
            p.kill()
        p.wait()
        log.close()


with xserver.own_display():
    for exe in exes:
        drive(exe, [], os.path.basename(exe))
    # From --legacy: the twin first, every scene still reachable (it showed "scene 1/1").
    drive(exes[0], ["--legacy", "--backend", "window"], os.path.basename(exes[0]) + "-legacy")
finish()
