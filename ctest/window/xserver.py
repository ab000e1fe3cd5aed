"""An X server of a test's own: Xvfb started with -displayfd, which picks a free display number
and says which, so that two tests started at once never share one (two `xvfb-run -a` started
together can pick the same number: the second server fails, and its clients then meet the first
test's server, or none once it ends), and -noreset.

    with own_display("1600x1000x24"):   # DISPLAY is set inside
        ...
"""
import contextlib
import os
import shutil
import subprocess
import sys


def available():
    return shutil.which("Xvfb") is not None


@contextlib.contextmanager
def own_display(screen="1600x1000x24"):
    r, w = os.pipe()
    # -noreset: by default the server resets when its last client leaves (one chapter's window
    # closed, the next not yet open), and a connection made during the reset fails.
    server = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", screen, "-nolisten", "tcp", "-noreset"],
                              pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    number = b""
    with os.fdopen(r, "rb") as f:
        while not number.endswith(b"\n"):
            c = f.read(1)
            if not c:
                break
            number += c
    old = os.environ.get("DISPLAY")
    try:
        if not number.strip():
            raise RuntimeError("Xvfb did not start")
        os.environ["DISPLAY"] = ":" + number.decode().strip()
        yield os.environ["DISPLAY"]
    finally:
        if old is None:
            os.environ.pop("DISPLAY", None)
        else:
            os.environ["DISPLAY"] = old
        server.terminate()
        try:
            server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait()


def window_test(argv):
    """The window tests' common start: SOURCE_DIR OUT_DIR CHAPTER_EXE... from argv, skip (77)
    without Xvfb, OUT_DIR made empty, ctest/window/xkey.c built into OUT_DIR/tools/xkey.
    Returns (source dir, out dir, chapter programs, xkey)."""
    src, out, exes = argv[1], argv[2], [os.path.abspath(e) for e in argv[3:]]
    if not available():
        print("Xvfb is not installed")
        sys.exit(77)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(os.path.join(out, "tools"))
    xkey = os.path.join(out, "tools", "xkey")
    subprocess.run(["cc", os.path.join(src, "ctest", "window", "xkey.c"), "-o", xkey, "-lX11"], check=True)
    return src, out, exes, xkey
