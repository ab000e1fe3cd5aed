#!/usr/bin/env python3
"""The web edition in headless Chromium (ctest label `web`): test_web.py CASE [CHAPTER].

Cases:
  scenes CH      every scene of CH's page, `?scene=all&screenshot` (WebGL 2 on SwiftShader), against
                 its reference (labgrade compare, the Wine tests' tolerance), each PNG carrying
                 lab:scene; the page's console shows no error and no WebGL warning
  exercises CH   `?exercise=all&json` equals the native program's `--exercise all --json`
  lang           `?lang=ro` draws the Romanian labels: the picture differs from the English one and
                 matches the native Romanian render
  bad_input      a bad `scene=` and a bad `set=` each give one line in <p id="error">
  window         the page as a student opens it (no `screenshot`): the window over the whole canvas
                 (the browser's size), its title the tab's, and the address rewritten from the scene
                 and the parameters changed (what copying the address gives)
  keys           a student's keys and mouse through the DevTools protocol (keys.js, under Node): Right
                 and Left walk the scenes, L then Right keeps the window going, a drag orbits a camera,
                 F12 downloads a PNG that carries lab:scene and passes labgrade compare

The site is dist/web/ (scripts/package-web.sh), served from 127.0.0.1 on a free port by a Python
http.server this test starts and stops (a page from file:// cannot fetch its .wasm).
Skips (77) with one line where Chromium or the site is absent.
Environment (set by ctest/CMakeLists.txt): LAB_WEB_SITE, LAB_LINUX_BIN (build/bin), LAB_REFS,
LAB_WEB_OUT (where this writes).
"""
import base64
import html
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time

SITE = os.environ["LAB_WEB_SITE"]
LINUX_BIN = os.environ["LAB_LINUX_BIN"]
REFS = os.environ["LAB_REFS"]
OUT = os.environ["LAB_WEB_OUT"]
LABGRADE = os.path.join(LINUX_BIN, "labgrade")
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


def skip(why):
    print("skipped: " + why)
    sys.exit(77)


def fail(why):
    print("FAIL: " + why)
    sys.exit(1)


def need(ch=None):
    if not CHROMIUM:
        skip("chromium is not installed (scripts/install-deps.sh installs it)")
    page = os.path.join(SITE, (ch or "primitives") + ".html")
    if not os.path.exists(page):
        skip("no web site at %s: run scripts/package-web.sh" % page)


def fresh(name):
    d = os.path.join(OUT, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    return d


class Server:
    """python3 -m http.server on a free port of 127.0.0.1, serving the site, for one test."""

    def __enter__(self):
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            self.port = s.getsockname()[1]
        self.proc = subprocess.Popen([sys.executable, "-m", "http.server", str(self.port), "--bind", "127.0.0.1",
                                      "--directory", SITE], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(100):  # until it answers
            try:
                socket.create_connection(("127.0.0.1", self.port), timeout=0.1).close()
                return self
            except OSError:
                time.sleep(0.05)
        fail("the site's server did not start on port %d" % self.port)

    def __exit__(self, *exc):
        self.proc.terminate()
        self.proc.wait(timeout=10)


# A console line from the page: [pid:tid:date:INFO:CONSOLE:N] "text", source: URL (N)
CONSOLE = re.compile(r'INFO:CONSOLE:\d+\] "(.*)", source: ')
# What must never appear there: WebGL's own warnings, an uncaught exception, an error.
TROUBLE = re.compile(r"^WebGL: |\[\.WebGL-|GL_INVALID|Uncaught|\berror\b", re.I)


def page(server, ch, query, budget_ms=60000, ready=True, size=None):
    """The page's DOM after it ran (until its title says ready, or for budget_ms of the page's
    time in window mode), and its console lines."""
    url = "http://127.0.0.1:%d/%s.html?%s" % (server.port, ch, query)
    with tempfile.TemporaryDirectory() as profile:  # its own profile: tests run side by side
        r = subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--use-angle=swiftshader",
                            "--enable-unsafe-swiftshader", "--user-data-dir=" + profile, "--enable-logging=stderr",
                            "--v=0", "--virtual-time-budget=%d" % budget_ms, "--dump-dom", url] +
                           (["--window-size=%d,%d" % size] if size else []),
                           capture_output=True, text=True, timeout=180)
    console = [m.group(1) for m in CONSOLE.finditer(r.stderr)]
    if ready and 'title>ready<' not in r.stdout.replace("<title>", "title>").replace("</title>", "<"):
        fail("%s did not finish (title is not 'ready'); console: %s" % (url, console[-5:]))
    return r.stdout, console


def element(dom, tag, ident):
    m = re.search(r'<%s id="%s"([^>]*)>(.*?)</%s>' % (tag, ident, tag), dom, re.S)
    if not m:
        return None
    return None if "hidden" in m.group(1) else html.unescape(m.group(2))


def screenshots(dom):
    """{file name: PNG bytes} of the page's <a class="screenshot"> links."""
    return {m.group(1): base64.b64decode(m.group(2))
            for m in re.finditer(r'<a [^>]*download="([^"]+)"[^>]*href="data:image/png;base64,([^"]+)"', dom)}


# Where SwiftShader draws differently from llvmpipe (the references' rasterizer) within what GL
# allows, a scene's thresholds are stated beside this script, each with its measured reason:
# tolerance/<chapter>/<scene>.tolerance. Every other scene takes the Wine tests' thresholds.
TOLERANCES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "tolerance")


def compare(ref, actual, diff=None, tolerance=None):
    r = subprocess.run([LABGRADE, "compare", ref, actual] + (["--diff", diff] if diff else []) +
                       (["--tolerance", tolerance] if tolerance else []), capture_output=True, text=True)
    return r.returncode, (r.stdout + r.stderr).strip()


def scene_names(ch):
    r = subprocess.run([os.path.join(LINUX_BIN, ch), "--list-scenes"], capture_output=True, text=True, check=True)
    return [l.split()[0] for l in r.stdout.splitlines() if l.strip()]


def png_text(data):
    """A PNG's tEXt / iTXt entries (the lab:* metadata)."""
    text, i = {}, 8
    while i + 8 <= len(data):
        n = int.from_bytes(data[i:i + 4], "big")
        kind, body = data[i + 4:i + 8], data[i + 8:i + 8 + n]
        if kind == b"tEXt":
            k, _, v = body.partition(b"\0")
            text[k.decode("latin-1")] = v.decode("latin-1")
        elif kind == b"iTXt":
            k, _, rest = body.partition(b"\0")
            v = rest[2:].split(b"\0", 2)[-1]
            text[k.decode("utf-8")] = v.decode("utf-8")
        i += 12 + n
    return text


# Chromium's performance notes are not complaints: a screenshot reads the pixels back, and when
# that waits for the GPU Chromium may say so once ("GPU stall due to ReadPixels"), by timing.
PERFORMANCE_NOTE = re.compile(r"GL Driver Message \(OpenGL, Performance,")


def clean_console(console, what):
    bad = [l for l in console if TROUBLE.search(l) and not PERFORMANCE_NOTE.search(l)]
    if bad:
        fail("%s: the console shows %s" % (what, bad[:5]))


# ---- cases ------------------------------------------------------------------------------------
def scenes(ch):
    need(ch)
    out = fresh("scenes-" + ch)
    t0 = time.time()
    with Server() as server:
        dom, console = page(server, ch, "scene=all&screenshot")
    error = element(dom, "p", "error")
    if error:
        fail("%s's page: %s" % (ch, error))
    clean_console(console, "%s ?scene=all&screenshot" % ch)
    shots = screenshots(dom)
    bad = []
    for s in scene_names(ch):
        data = shots.get(s + ".png")
        if data is None:
            bad.append(s + ": no screenshot")
            continue
        png = os.path.join(out, s + ".png")
        with open(png, "wb") as f:
            f.write(data)
        meta = png_text(data)
        if meta.get("lab:scene") != s or meta.get("lab:backend") != "webgl":
            bad.append("%s: metadata lab:scene=%r lab:backend=%r" % (s, meta.get("lab:scene"), meta.get("lab:backend")))
        tolerance = os.path.join(TOLERANCES, ch, s + ".tolerance")
        tolerance = tolerance if os.path.exists(tolerance) else None
        rc, text = compare(os.path.join(REFS, ch, s + ".png"), png, os.path.join(out, s + ".diff.png"), tolerance)
        print("%-16s %s%s" % (s, text.splitlines()[0] if text else rc, " (stated thresholds: %s)" % tolerance if tolerance else ""))
        if rc != 0:
            bad.append("%s: %s (diff %s)" % (s, text, os.path.join(out, s + ".diff.png")))
    if bad:
        fail("; ".join(bad))
    print("ok: %d scenes of %s in headless Chromium (WebGL 2) match their references (%.1f s)"
          % (len(shots), ch, time.time() - t0))


def exercises(ch):
    need(ch)
    native = subprocess.run([os.path.join(LINUX_BIN, ch), "--exercise", "all", "--json"], capture_output=True, text=True)
    with Server() as server:
        dom, console = page(server, ch, "exercise=all&json")
    error = element(dom, "p", "error")
    if native.returncode != 0:  # a chapter without exercises: both say so
        if not error or native.stderr.strip().splitlines()[-1] != error:
            fail("native says %r, the page %r" % (native.stderr.strip(), error))
        print("ok: %s has no exercises, and its page says so in one line: %s" % (ch, error))
        return
    if error:
        fail("%s ?exercise=all&json: %s" % (ch, error))
    clean_console(console, "%s ?exercise=all&json" % ch)
    got = element(dom, "pre", "exercises")
    if got is None:
        fail("%s ?exercise=all&json: no <pre id=\"exercises\">" % ch)

    def masked(text):  # timings (2.4.14 measures the line algorithms) are each run's own
        answers = json.loads(text)
        for a in answers:
            if isinstance(a.get("answer"), dict) and "ms" in a["answer"]:
                a["answer"]["ms"] = "(measured)"
                a["steps"] = [re.sub(r"[0-9.]+ ms|= [0-9.]+|= -|\[[0-9.]+-[0-9.]+\]", "(measured)", l) for l in a["steps"]]
        return answers
    if masked(got) != masked(native.stdout):
        with open(os.path.join(fresh("exercises-" + ch), "web.json"), "w") as f:
            f.write(got)
        fail("%s ?exercise=all&json differs from --exercise all --json (saved under %s)" % (ch, os.path.join(OUT, "exercises-" + ch)))
    print("ok: %s ?exercise=all&json equals the native --exercise all --json (%d answers)" % (ch, len(json.loads(got))))


def lang():
    need("lighting")
    out = fresh("lang")
    scene = "spot"
    with Server() as server:
        en = screenshots(page(server, "lighting", "scene=%s&screenshot" % scene)[0]).get(scene + ".png")
        dom, console = page(server, "lighting", "scene=%s&screenshot&lang=ro" % scene)
    ro = screenshots(dom).get(scene + ".png")
    if not en or not ro:
        fail("no screenshot from lighting ?scene=%s&screenshot (&lang=ro)" % scene)
    clean_console(console, "lighting ?lang=ro")
    paths = {}
    for name, data in (("en", en), ("ro", ro)):
        paths[name] = os.path.join(out, name + ".png")
        with open(paths[name], "wb") as f:
            f.write(data)
    native = os.path.join(out, "native-ro.png")
    subprocess.run([os.path.join(LINUX_BIN, "lighting"), "--headless", "--scene", scene, "--lang", "ro",
                    "--screenshot", native], check=True, capture_output=True)
    rc, text = compare(native, paths["ro"], os.path.join(out, "ro.diff.png"))
    if rc != 0:
        fail("?lang=ro differs from the native Romanian render: %s" % text)
    rc, text = compare(paths["en"], paths["ro"])
    if rc == 0:
        fail("?lang=ro draws the same picture as English: the labels were not translated")
    print("ok: lighting ?scene=%s&lang=ro matches the native Romanian render and differs from English" % scene)


def bad_input():
    need("lighting")
    cases = [("scene=nosuch&screenshot", "nosuch"), ("scene=spot&set=cutoff=200&screenshot", "cutoff")]
    with Server() as server:
        for query, word in cases:
            dom, _ = page(server, "lighting", query)
            error = element(dom, "p", "error")
            native = subprocess.run([os.path.join(LINUX_BIN, "lighting"), "--headless"] +
                                    [a for kv in query.split("&") if kv != "screenshot"
                                     for a in ("--" + kv.split("=", 1)[0], kv.split("=", 1)[1])] + ["--screenshot", os.devnull],
                                    capture_output=True, text=True)
            if not error or "\n" in error.strip() or word not in error:
                fail("?%s: <p id=\"error\"> is %r, expected one line naming %r" % (query, error, word))
            if screenshots(dom):
                fail("?%s: a screenshot was made all the same" % query)
            if native.stderr.strip() != error.strip():
                fail("?%s: the page says %r, the native program %r" % (query, error, native.stderr.strip()))
            print("ok: ?%-40s -> %s" % (query, error))


def window():
    need("lighting")
    with Server() as server:
        dom, console = page(server, "lighting", "scene=spot&set=cutoff=20&lang=ro", budget_ms=3000, ready=False,
                            size=(1400, 800))
    clean_console(console, "lighting ?scene=spot&set=cutoff=20&lang=ro (the window)")
    canvas = re.search(r"<canvas [^>]*>", dom)
    canvas = canvas.group(0) if canvas else ""
    attr = lambda name: html.unescape((re.search(r'%s="([^"]*)"' % name, canvas) or [None, ""])[1])
    title = re.search(r"<title>([^<]*)</title>", dom)
    if not title or title.group(1) != "lighting - spot (5.4)":
        fail("the tab's title is %r, not the window's 'lighting - spot (5.4)'" % (title and title.group(1)))
    if attr("width") != "1400":
        fail("the window is %s pixels wide in a 1400-pixel browser: it does not follow the page" % attr("width"))
    want = "scene=spot&set=cutoff%3D20&lang=ro"
    if attr("data-address") != want:
        fail("the address became %r, expected %r (the scene, the parameter changed, the language)"
             % (attr("data-address"), want))
    print("ok: the window fills the page (%s x %s), titled %r; the address is ?%s"
          % (attr("width"), attr("height"), title.group(1), want))


def keys():
    need("lighting")
    node = shutil.which("node")
    if not node:
        skip("node is not installed (scripts/deps.sh web installs Emscripten, which brings it)")
    downloads = fresh("keys-downloads")
    with Server() as server:
        r = subprocess.run([node, "--experimental-websocket", os.path.join(os.path.dirname(os.path.abspath(__file__)), "keys.js"),
                            "http://127.0.0.1:%d/" % server.port, downloads], capture_output=True, text=True, timeout=240)
    print(r.stdout.strip())
    if r.returncode != 0:
        fail("keys.js: %s" % (r.stdout.strip().splitlines()[-1:] or [r.stderr.strip()[-300:]])[0])
    # F12's download is a screenshot like the native window's: its metadata, and its picture graded.
    pngs = [f for f in os.listdir(downloads) if f.endswith(".png")]
    if len(pngs) != 1:
        fail("F12 gave %d PNGs: %s" % (len(pngs), pngs))
    png = os.path.join(downloads, pngs[0])
    with open(png, "rb") as f:
        meta = png_text(f.read())
    if meta.get("lab:scene") != "spot" or meta.get("lab:chapter", "lighting") != "lighting":
        fail("F12's %s says lab:scene=%r" % (pngs[0], meta.get("lab:scene")))
    rc, text = compare(os.path.join(REFS, "lighting", "spot.png"), png)
    if rc != 0:
        fail("F12's %s against lighting/spot's reference: %s" % (pngs[0], text))
    print("ok: F12's %s carries lab:scene=spot and passes labgrade compare: %s" % (pngs[0], text.splitlines()[0]))


def main():
    case = sys.argv[1]
    os.makedirs(OUT, exist_ok=True)
    if case in ("scenes", "exercises"):
        {"scenes": scenes, "exercises": exercises}[case](sys.argv[2])
    else:
        {"lang": lang, "bad_input": bad_input, "window": window, "keys": keys}[case]()
    return 0


if __name__ == "__main__":
    sys.exit(main())
