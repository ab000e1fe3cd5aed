#!/usr/bin/env python3
"""Each chapter's window under Xvfb, as a student meets it (issue 30): its first scene in a
1280x720 window and in the smallest (--window-size 800x560), F12 pressed (ctest/window/xkey.c, until the picture is saved), then the whole
window read back from the X screen (ctest/export/xcapture.c) and kept in OUT_DIR/<chapter>-WxH.png for
a person to look at; the 1280x720 window once more in Romanian (--lang ro: OUT_DIR/<chapter>-ro.png, issue 32). The checks:
  - F12 saved exactly screenshots/<chapter>-<scene>-001.png, a PNG, in the working folder;
  - the panel (its left 330 pixels) shows the "saved ..." message without scrolling: amber text
    (window_loop.cpp's kMessageColour) on the screen;
  - a scene with keys of its own shows them too: green text (kSceneKeyColour);
  - in Romanian, F12's picture records lab:lang = ro and the panel is not the English one (its pixels
    differ; its words are checked by eye in the kept pictures, its letters by Labels.* unit tests);
    both panels draw the language switch's "Română" alike (DejaVu Sans in both: ProggyClean has no ă);
  - the panel's colours read as the code writes them (0..1): `--list-params` of a scene with a
    colour gives 0..1 numbers, and the capture holds the panel (no colour widget as 0..255 is
    checked by eye in the kept pictures).
One Xvfb of its own for all (ctest/window/xserver.py); F12 and the capture are polled, not waited for.
Skips (77) without Xvfb.

  panel_shots.py SOURCE_DIR OUT_DIR CHAPTER_EXE...
"""
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "grading"))
import xserver  # noqa: E402
from gradecheck import check, finish, rows as png_rows, text_chunks  # noqa: E402

src, out, exes, xkey = xserver.window_test(sys.argv)
xcapture = os.path.join(out, "tools", "xcapture")
subprocess.run(["cc", os.path.join(src, "ctest", "export", "xcapture.c"), "-o", xcapture, "-lX11", "-lpng"], check=True)


def count(rows, ch, x1, pred):
    """Pixels left of x1 whose (r, g, b) satisfy pred, which needs a channel over 220 (amber's red,
    green's green): rows with none are skipped whole (max in C, not a pixel loop in Python)."""
    return sum(1 for row in rows if any(max(row[c:ch * x1:ch]) > 220 for c in range(3))
               for x in range(0, x1) if pred(row[ch * x], row[ch * x + 1], row[ch * x + 2]))


amber = lambda r, g, b: r > 220 and 180 < g < 235 and 30 < b < 110   # kMessageColour (1, 0.85, 0.3)
green = lambda r, g, b: 110 < r < 160 and g > 220 and 110 < b < 160  # kSceneKeyColour (0.55, 0.95, 0.55)


def last_word(rows, ch, y0, y1):
    """The rightmost word of text (light pixels, gaps under 6 columns) left of x = 330 in rows
    y0..y1: its rows of bytes, or None."""
    lit = [any(max(rows[y][ch * x:ch * x + 3]) > 150 for y in range(y0, y1)) for x in range(330)]
    xs = [x for x in range(330) if lit[x]]
    if not xs:
        return None
    end = start = xs[-1]
    while start > 0 and any(lit[max(0, start - 6):start]):
        start -= 1
    return [rows[y][ch * start:ch * (end + 1)] for y in range(y0, y1)]


def find_block(rows, ch, y0, block):
    """Whether block (rows of bytes, same channels) appears in rows from y0 on, at any x < 330."""
    width = len(block[0]) // ch
    return any(all(rows[y0 + i][ch * x:ch * (x + width)] == b for i, b in enumerate(block)) for x in range(0, 330 - width))


def shoot(exe, lang, size, work, shot):
    """The window, F12 pressed (again each second) until the picture is saved (a loaded machine opens windows
    slowly; 40 s at most), then the screen read back until the panel shows the message (5 s at most):
    polling, not fixed waits. The last capture stays in SHOT."""
    log = open(os.path.join(work, "log.txt"), "w")
    p = subprocess.Popen([exe, "--lang", lang, "--window-size", size, "--frames", "10000"], cwd=work,
                         stdout=log, stderr=subprocess.STDOUT)
    try:
        shots = os.path.join(work, "screenshots")
        saved = lambda: os.path.isdir(shots) and os.listdir(shots)
        deadline = time.monotonic() + 40
        while time.monotonic() < deadline and not saved() and p.poll() is None:
            time.sleep(0.2)
            if subprocess.run([xkey, "F12"], stderr=subprocess.DEVNULL).returncode == 0:
                for _ in range(10):  # a press reached the window: a second for its picture
                    if saved():
                        break
                    time.sleep(0.1)
        deadline = time.monotonic() + 5
        while p.poll() is None:
            time.sleep(0.3)
            subprocess.run([xcapture, "0", "0", "1600", "1000", shot])
            if not os.path.exists(shot) or time.monotonic() > deadline:
                break
            w, h, ch, rows = png_rows(shot)
            if count(rows, ch, 330, amber) > 40:
                break
    finally:
        p.kill()
        p.wait()
        log.close()


# One X server of its own for all 27 windows (issue 45: an xvfb-run per window and fixed waits took
# 147 s; ctest/window/xserver.py).
with xserver.own_display():
    for exe, (size, lang) in [(e, s) for e in exes for s in (("1280x720", "en"), ("800x560", "en"), ("1280x720", "ro"))]:
        chapter = os.path.basename(exe)
        name = f"{chapter}-{size}" if lang == "en" else f"{chapter}-{lang}"
        scene = subprocess.run([exe, "--list-scenes"], capture_output=True, text=True, check=True).stdout.split()[0]
        params = subprocess.run([exe, "--scene", scene, "--list-params"], capture_output=True, text=True, check=True).stdout
        has_keys = any(line.startswith("  key ") or "-drag: " in line for line in params.splitlines())
        work = os.path.join(out, name)
        os.makedirs(work)
        shot = os.path.join(out, f"{name}.png")
        shoot(exe, lang, size, work, shot)
        saved = sorted(os.listdir(os.path.join(work, "screenshots"))) if os.path.isdir(os.path.join(work, "screenshots")) else []
        want = f"{chapter}-{scene}-001.png"
        english = os.path.join(out, f"{chapter}-{size}.png")
        chapter = f"{chapter} at {size}" + ("" if lang == "en" else f" in {lang}")
        check(saved[:1] == [want], f"{chapter}: F12 saved screenshots/{want}: {saved}")
        if saved[:1] == [want]:
            check(open(os.path.join(work, "screenshots", want), "rb").read(8) == b"\x89PNG\r\n\x1a\n", f"{chapter}: {want} is a PNG")
            lab_lang = text_chunks(os.path.join(work, "screenshots", want)).get("lab:lang")
            check(lab_lang == lang, f"{chapter}: the picture records lab:lang = {lang}: {lab_lang}")
        if not os.path.exists(shot):
            check(False, f"{chapter}: the window was captured")
            continue
        w, h, ch, rows = png_rows(shot)
        a = count(rows, ch, 330, amber)
        check(a > 40, f"{chapter}: the panel shows F12's message without scrolling ({a} amber pixels)")
        if lang != "en" and os.path.exists(english):
            _, _, ech, erows = png_rows(english)
            same = sum(1 for y in range(min(len(rows), len(erows))) if rows[y][:ch * 330] == erows[y][:ech * 330])
            check(same < len(rows) * 0.95, f"{chapter}: the panel is not the English one ({same} of {len(rows)} rows the same)")
            # The language switch's last word, "Română", is the same in both panels: the same pixels
            # (at another x) when both are DejaVu Sans (issue 46: the English panel was ProggyClean,
            # which has no ă, and showed "Român?").
            block = last_word(rows, ch, 24, 48)
            found = block is not None and find_block(erows, ech, 24, block)
            check(found, f"{chapter}: the English panel's language switch draws 'Română' as the Romanian panel does")
        if has_keys:
            g = count(rows, ch, 330, green)
            check(g > 40, f"{chapter}: the panel shows {scene}'s own keys ({g} green pixels)")

# Colours as the code writes them: a colour parameter's value and range in 0..1.
lit = next((e for e in exes if os.path.basename(e) == "lighting"), None)
if lit:
    p = subprocess.run([lit, "--scene", "defaults", "--list-params"], capture_output=True, text=True).stdout
    line = next((l for l in p.splitlines() if l.startswith("  light0.diffuse ")), "")
    check(" 1,1,1,1 " in line and "0..1" in line, f"light0.diffuse reads as the code's 0..1: {line.strip()}")
print("pictures: " + out)
finish()
