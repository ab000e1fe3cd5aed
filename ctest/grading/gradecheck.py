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


def rows(png):
    """(width, height, channels, rows of bytes, top row first) of an 8-bit RGB(A) PNG without
    interlacing (what labgrade and xcapture write)."""
    import struct
    import zlib
    d = open(png, "rb").read()
    i, idat, w, h, ch = 8, b"", 0, 0, 0
    while i < len(d):
        n = struct.unpack(">I", d[i:i + 4])[0]
        t = d[i + 4:i + 8]
        if t == b"IHDR":
            w, h, _, ct = struct.unpack(">IIBB", d[i + 8:i + 18])
            ch = 4 if ct == 6 else 3
        elif t == b"IDAT":
            idat += d[i + 8:i + 8 + n]
        i += 12 + n
    raw = zlib.decompress(idat)
    stride = w * ch
    prev = bytearray(stride)
    out = []
    for row in range(h):
        f = raw[row * (stride + 1)]
        line = bytearray(raw[row * (stride + 1) + 1:(row + 1) * (stride + 1)])
        if f == 0:  # unfiltered (xcapture's rows): nothing to undo, the fast path
            out.append(line)
            prev = line
            continue
        for k in range(stride):
            a = line[k - ch] if k >= ch else 0
            b = prev[k]
            c = prev[k - ch] if k >= ch else 0
            if f == 1: line[k] = (line[k] + a) & 255
            elif f == 2: line[k] = (line[k] + b) & 255
            elif f == 3: line[k] = (line[k] + (a + b) // 2) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[k] = (line[k] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out.append(line)
        prev = line
    return w, h, ch, out


def pixel(png, x, y):
    """RGB of (x, y), y from the top, of an 8-bit RGB(A) PNG without interlacing (what labgrade writes)."""
    w, h, ch, r = rows(png)
    return tuple(r[y][x * ch:x * ch + 3]) if 0 <= y < h else None


def text_chunks(png):
    import struct
    d = open(png, "rb").read()
    i, out = 8, {}
    while i < len(d):
        n = struct.unpack(">I", d[i:i + 4])[0]
        if d[i + 4:i + 8] == b"tEXt":
            k, v = d[i + 8:i + 8 + n].split(b"\0", 1)
            out[k.decode()] = v.decode()
        i += 12 + n
    return out
