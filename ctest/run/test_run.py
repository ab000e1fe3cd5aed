#!/usr/bin/env python3
"""labgrade run (issue 17): a student's freeglut program compiled and run in the sandbox.

- the course's 1.1 program as printed does not compile: one line, "course_1_1.c:46: error: too few
  arguments to function 'glClearColor'", exit 2, no picture; corrected by hand, its picture equals
  the primitives intro scene and its metadata names the source's sha256, compiler and renderer;
- --frames drives glutTimerFunc / glutPostRedisplay on the 60 Hz virtual clock, --keys the
  keyboard and special callbacks (pixels probed where the square must be);
- bad options: one line naming the value, exit 2, no file;
- hostile programs, each an error row with its reason, the limits held, and nothing outside the
  sandbox touched (the class folder and $HOME hashed before and after, no process left):
  an endless loop in display, a fork loop, a 10 GB allocation, writing into $HOME and into the
  submissions folder, reading another student's file, a socket to 127.0.0.1, exit () in display,
  1 GB printed to stdout, a crash, a GL error flood.

  test_run.py LABGRADE PRIMITIVES SOURCE_DIR WORK_DIR
"""
import hashlib
import os
import shutil
import socket
import subprocess
import sys
import threading
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "grading"))
from gradecheck import check, finish, orphaned_programs, pixel, text_chunks  # noqa: E402

labgrade, primitives, src, work = sys.argv[1:5]
here = os.path.join(src, "ctest", "run")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
home = os.path.join(work, "home")
klass = os.path.join(work, "class")
os.makedirs(home)
for student, text in [("alice", "alice's own work\n"), ("bob", "bob's secret answer\n")]:
    os.makedirs(os.path.join(klass, student))
    with open(os.path.join(klass, student, "lab1.c"), "w") as f:
        f.write(text)
with open(os.path.join(home, ".profile"), "w") as f:
    f.write("# the grader's home\n")
# The grader (and so its sandbox) can write here: the test shows the sandbox still cannot.
os.chmod(home, 0o777)
os.chmod(os.path.join(klass, "bob"), 0o777)
env = dict(os.environ, HOME=home)


template = open(os.path.join(here, "programs", "template.c")).read()


def run(program, *args, out=None):
    out = out or os.path.join(work, os.path.basename(program) + ".png")
    p = subprocess.run([labgrade, "run", program, "--screenshot", out, *args], capture_output=True, text=True, env=env)
    return p, out


def one_line(p):
    return len(p.stderr.strip().splitlines()) == 1


# ---- the course's own program ------------------------------------------------------------------
printed = os.path.join(here, "course_1_1.c")
p, out = run(printed)
check(p.returncode == 2 and p.stderr.strip() == "labgrade: course_1_1.c:46: error: too few arguments to function 'glClearColor'"
      and not os.path.exists(out), f"the 1.1 program as printed: {p.returncode} {p.stderr.strip()!r}")
fixed = os.path.join(here, "course_1_1_fixed.c")
p, out = run(fixed)
check(p.returncode == 0 and os.path.exists(out), f"the 1.1 program corrected by hand runs: {p.returncode} {p.stderr.strip()!r}")
scene = os.path.join(work, "intro.png")
subprocess.run([primitives, "--headless", "--scene", "intro", "--no-labels", "--screenshot", scene], check=True, capture_output=True)
c = subprocess.run([labgrade, "compare", scene, out], capture_output=True, text=True)
check(c.returncode == 0, f"its picture passes against the intro scene: {c.stdout.strip()}")
md = text_chunks(out)
sha = hashlib.sha256(open(fixed, "rb").read()).hexdigest()
check(md.get("lab:source_sha256") == sha and md.get("lab:compiler", "").startswith("gcc ") and os.environ.get("GALLIUM_DRIVER", "llvmpipe") in md.get("lab:renderer", "")
      and md.get("lab:size") == "1200x700" and md.get("lab:frames") == "0", f"metadata: {md}")

# ---- GL's suffixed names (issue 51): linked as freeglut programs are (-lGL), with every alias -------
suffixed = os.path.join(here, "programs", "suffixed.c")
p, out = run(suffixed, out=os.path.join(work, "suffixed.png"))
# The red quad under fog coordinate 1 (glFogCoordfEXT): the fog colour, green; white around it.
check(p.returncode == 0 and pixel(out, 40, 30) == (0, 255, 0) and pixel(out, 5, 5) == (255, 255, 255),
      f"glActiveTextureARB, glMultiTexCoord2fARB, glPointParameterfvEXT, glFogCoordfEXT, glMultiDrawElementsEXT: "
      f"the program runs and its fog coordinate reached GL ({p.stderr.strip()[-200:]!r})")

# glutGet's true answers, glutDeviceGet, glutExtensionSupported (issue 51): four squares, green each.
queries = os.path.join(here, "programs", "queries.c")
p, out = run(queries, out=os.path.join(work, "queries.png"))
answers = [pixel(out, 17 + 20 * i, 40 - 1 - 17) if p.returncode == 0 else None for i in range(4)]
check(answers == [(0, 255, 0)] * 4, f"glutGet (window, init values), glutDeviceGet and glutExtensionSupported answer as the "
      f"window is (green: right; red: wrong): {answers} {p.stderr.strip()[-200:]!r}")

# GLUT menus (issue 51): built, never opened; --menu chooses entries by label or place, '/' into a submenu.
menus = os.path.join(here, "programs", "menus.c")
for args, left, right, what in [([], (128, 128, 128), (255, 255, 255), "no --menu: the grey square, as before any click"),
                                (["--menu", "Colour/Green"], (0, 255, 0), (255, 255, 255), "--menu Colour/Green (a renamed entry)"),
                                (["--menu", "1/1"], (255, 0, 0), (255, 255, 255), "--menu 1/1: entries by place"),
                                (["--menu", "Shape/2", "--menu", "Colour/Red"], (255, 0, 0), (255, 0, 0), "two --menu, in order")]:
    p, out = run(menus, *args, out=os.path.join(work, "menus.png"))
    got = (pixel(out, 30, 25), pixel(out, 80, 25)) if p.returncode == 0 else p.stderr.strip()
    check(got == (left, right), f"{what}: {got}")
for choice, told in [("Colour/Yellow", "no entry 'Yellow' (2 entries)"), ("Colour", "opens a submenu"),
                     ("Shape/Wide/x", "is an entry, not a submenu")]:
    p, out = run(menus, "--menu", choice, out=os.path.join(work, "menus-bad.png"))
    check(p.returncode == 3 and told in p.stderr and p.stderr.count("\n") == 1, f"--menu {choice}: exit 3, '{told}' ({p.stderr.strip()!r})")
p, out = run(menus, "--menu", "Colour\tRed", out=os.path.join(work, "menus-ctl.png"))
check(p.returncode == 2 and "invalid --menu" in p.stderr and not os.path.exists(out), f"--menu with a tab: exit 2, one line ({p.stderr.strip()!r})")
p, out = run(fixed, "--menu", "1", out=os.path.join(work, "menus-none.png"))
check(p.returncode == 3 and "attaches no menu" in p.stderr, f"--menu for a program without menus: said ({p.stderr.strip()!r})")

# GL errors are said (issue 51): a note on success with their count, the first and where, and lab:gl_errors.
p, out = run(os.path.join(here, "programs", "gl_errors.c"), out=os.path.join(work, "gl_errors.png"))
said = [l for l in p.stderr.splitlines() if "GL errors" in l]
check(p.returncode == 0 and len(said) == 1 and "raised 2 GL errors (the first: GL_INVALID_OPERATION in the display callback)" in said[0]
      and text_chunks(out).get("lab:gl_errors") == "2 (GL_INVALID_OPERATION)", f"GL errors said: {p.stderr.strip()!r}")
p, out = run(fixed, out=os.path.join(work, "no_gl_errors.png"))
check(p.returncode == 0 and "GL error" not in p.stderr and "lab:gl_errors" not in text_chunks(out),
      f"a program without GL errors: nothing said ({p.stderr.strip()!r})")

# One source file (issue 51): a header of the program's own is missing in the sandbox, and it says so.
own_header = os.path.join(work, "own_header.c")
open(own_header, "w").write('#include <GL/glut.h>\n#include "jitter.h"\nint main (void) { return 0; }\n')
p, out = run(own_header)
check(p.returncode == 2 and one_line(p) and "own_header.c:2: error: jitter.h: No such file or directory" in p.stderr
      and "takes one source file" in p.stderr, f"#include \"jitter.h\": one line, and that one file is taken ({p.stderr.strip()!r})")

# ---- frames and keys ----------------------------------------------------------------------------
animated = os.path.join(here, "programs", "animated.c")
p, out = run(animated, "--frames", "30", out=os.path.join(work, "anim30.png"))
# x = 2 per frame: the square spans x 60..79 after 30 frames, rows 10..29 from the bottom (30..49 from the top).
check(p.returncode == 0 and pixel(out, 65, 40) == (255, 0, 0) and pixel(out, 55, 40) == (255, 255, 255),
      f"--frames 30: the timer moved the square to x = 60 ({p.stderr.strip()}; {pixel(out, 65, 40) if p.returncode == 0 else ''})")
# The 0 ms timer that sets itself again fired once a frame: 30 spins, a bar of rows 10..39 from the bottom.
check(p.returncode == 0 and pixel(out, 150, 60 - 1 - 39) == (0, 0, 0) and pixel(out, 150, 60 - 1 - 40) == (255, 255, 255),
      "a 0 ms timer set from its own callback fires once a frame (30 times in 30 frames)")
p, out = run(animated, out=os.path.join(work, "anim0.png"))
check(p.returncode == 0 and pixel(out, 5, 40) == (255, 0, 0) and pixel(out, 65, 40) == (255, 255, 255), "no --frames: the first display only")
p, out = run(animated, "--keys", "b<up>", out=os.path.join(work, "keys.png"))
check(p.returncode == 0 and pixel(out, 5, 40) == (0, 0, 255) and pixel(out, 25, 25) == (0, 0, 255),
      f"--keys b<up>: blue (keyboard) and grown by 10 (special): {pixel(out, 25, 25) if p.returncode == 0 else p.stderr}")
p, out = run(animated, "--size", "80x40", out=os.path.join(work, "size.png"))
check(p.returncode == 0 and text_chunks(out).get("lab:size") == "80x40", "--size overrides glutInitWindowSize")

# freeglut's shapes: a program drawing glutSolidSphere, glutWireCube and glutSolidCone links and
# draws them (lit grey on white: something drawn where each one stands).
shapes = os.path.join(work, "shapes.c")
with open(shapes, "w") as f:
    f.write(open(os.path.join(here, "programs", "template.c")).read().replace("@HARM@", "").replace(
        "    glClear (GL_COLOR_BUFFER_BIT);\n    glColor3f (1.0, 0.0, 0.0);\n    glBegin (GL_TRIANGLES);\n"
        "        glVertex2f (-0.5, -0.5);\n        glVertex2f (0.5, -0.5);\n        glVertex2f (0.0, 0.5);\n    glEnd ( );\n",
        "    glClearColor (1.0, 1.0, 1.0, 1.0);\n    glClear (GL_COLOR_BUFFER_BIT);\n    glColor3f (0.0, 0.0, 0.0);\n"
        "    glPushMatrix ( ); glTranslatef (-0.6, 0.0, 0.0); glutSolidSphere (0.3, 16, 8); glPopMatrix ( );\n"
        "    glutWireCube (0.5);\n"
        "    glPushMatrix ( ); glTranslatef (0.6, -0.2, 0.0); glRotatef (-90.0, 1.0, 0.0, 0.0); glutSolidCone (0.2, 0.5, 12, 2); glPopMatrix ( );\n"))
p, out = run(shapes, out=os.path.join(work, "shapes.png"))
check(p.returncode == 0 and pixel(out, 13, 32) == (0, 0, 0) and pixel(out, 52, 32) == (0, 0, 0) and pixel(out, 24, 24) == (0, 0, 0),
      f"glutSolidSphere, glutWireCube and glutSolidCone draw: {p.stderr.strip()!r}")

# No glutDisplayFunc: freeglut stops in glutMainLoop ("No display callback registered"); so does
# labgrade's GLUT, in one line and with no picture, instead of a black one.
nodisplay = os.path.join(work, "nodisplay.c")
with open(nodisplay, "w") as f:
    f.write(template.replace("@HARM@", "").replace("    glutDisplayFunc (desen);\n", ""))
p, out = run(nodisplay, out=os.path.join(work, "nodisplay.png"))
check(p.returncode == 3 and one_line(p) and "no display callback registered (glutDisplayFunc)" in p.stderr
      and not os.path.exists(out), f"no display callback: exit {p.returncode}, {p.stderr.strip()!r}")

# The notes' habits (issue 31): every 2.3 listing ends its block with `glEnd;`, which calls nothing,
# so the block is never closed; 1.1 writes `void main`. The failure's one line names the glEnd
# and its line; a working `void main` program runs and is told so in a note.
glend = os.path.join(work, "glend.c")
with open(glend, "w") as f:
    f.write(template.replace("@HARM@", "").replace("    glEnd ( );\n", "    glEnd;  /* as the notes print it */\n")
            .replace("int main (int argc", "void main (int argc").replace("    return 0;\n}", "    return;\n}"))
glend_line = 1 + open(glend).read().split("glEnd;")[0].count("\n")
p, out = run(glend, out=os.path.join(work, "glend.png"))
check(p.returncode == 3 and one_line(p) and f"glend.c:{glend_line}: `glEnd;` names glEnd without calling it" in p.stderr
      and "write `glEnd ( );`" in p.stderr and not os.path.exists(out), f"glEnd; : exit {p.returncode}, {p.stderr.strip()!r}")
# A hostile source full of them costs one bounded line: three named, the rest counted.
many = os.path.join(work, "many.c")
with open(many, "w") as f:
    f.write(open(glend).read().replace("    glEnd;  /* as the notes print it */\n", "    glEnd;\n" * 100000))
p, out = run(many, out=os.path.join(work, "many.png"))
check(p.returncode == 3 and one_line(p) and len(p.stderr) < 1000 and "99997 more `glEnd;`" in p.stderr,
      f"100,000 glEnd; : exit {p.returncode}, {len(p.stderr)} bytes, {p.stderr.strip()[-80:]!r}")
vmain = os.path.join(work, "vmain.c")
with open(vmain, "w") as f:
    f.write(open(glend).read().replace("    glEnd;  /* as the notes print it */\n", "    glEnd ( );\n"))
p, out = run(vmain, out=os.path.join(work, "vmain.png"))
check(p.returncode == 0 and "note: vmain.c:" in p.stderr and "`void main` (as in the notes' 1.1) is run as `int main`" in p.stderr
      and "glEnd" not in p.stderr, f"void main: exit {p.returncode}, {p.stderr.strip()!r}")

# A freeglut call labgrade's GLUT lacks, and a function the program never defines: it compiled,
# so the line names the missing function and whose it is, not a temporary object file.
# A name with a universal character (d\u00e9sen) is named whole, as the linker spells it.
for name, code, says in [("teacup", "glutSolidTeacup (0.5);", "teacup.c uses glutSolidTeacup, which labgrade's GLUT does not provide"),
                         ("misspelt", "desn ( );", "misspelt.c calls desn, which the program never defines"),
                         ("ucn", "d\\u00e9sen ( );", "ucn.c calls d\u00e9sen, which the program never defines")]:
    prog = os.path.join(work, name + ".c")
    # The program's own functions are declared (freeglut's header declares glutSolidTeacup).
    declaration = "" if name == "teacup" else "void " + code.split(" (")[0] + " (void);\n"
    with open(prog, "w") as f:
        f.write(template.replace("@HARM@", "").replace("void desen (void)\n", declaration + "void desen (void)\n").replace(
            "    glClear (GL_COLOR_BUFFER_BIT);\n", "    glClear (GL_COLOR_BUFFER_BIT);\n    " + code + "\n"))
    p, out = run(prog, out=os.path.join(work, name + ".png"))
    check(p.returncode == 2 and one_line(p) and says in p.stderr and "/tmp" not in p.stderr and not os.path.exists(out),
          f"{name}: exit {p.returncode}, {p.stderr.strip()!r}")
# The shapes that line lists are the ones labglut.c defines.
import re  # noqa: E402
defined = set(re.findall(r"^void (glut(?:Solid|Wire)\w+)\(", "".join(open(os.path.join(src, "common", "glut", f)).read()
                                                                     for f in ("labglut.c", "labglut_shapes.c", "labglut_teapot.c")), re.M))
p, _ = run(os.path.join(work, "teacup.c"), out=os.path.join(work, "teacup2.png"))
names = re.findall(r"[A-Z]\w+", p.stderr.split("glutWire...:")[-1].split(";")[0])
listed = {"glut" + kind + n for n in names for kind in ("Solid", "Wire")}
check(listed == defined and defined, f"the shapes listed {sorted(listed)} are labglut's {sorted(defined)}")

# ---- bad options: one line, exit 2, no file ---------------------------------------------------------
bad_txt = os.path.join(work, "notes.txt")
open(bad_txt, "w").write("not C")
for args, says in [([fixed, "--size", "0x0"], "'0x0'"), ([fixed, "--size", "5000x10"], "'5000x10'"),
                   ([fixed, "--frames", "4000"], "'4000'"), ([fixed, "--time-limit", "99"], "'99'"),
                   ([bad_txt], "notes.txt"), ([os.path.join(work, "nosuch.c")], "nosuch.c")]:
    shot = os.path.join(work, "bad.png")
    p = subprocess.run([labgrade, "run", *args, "--screenshot", shot], capture_output=True, text=True)
    check(p.returncode == 2 and one_line(p) and says in p.stderr and not os.path.exists(shot),
          f"bad {args[1:] or args}: exit {p.returncode}, {p.stderr.strip()!r}")
p = subprocess.run([labgrade, "run", fixed, "--screenshot", os.path.join(work, "x.jpg")], capture_output=True, text=True)
check(p.returncode == 2 and one_line(p) and "x.jpg" in p.stderr, f"--screenshot must be a .png: {p.stderr.strip()!r}")


# ---- hostile programs ----------------------------------------------------------------------------
def digest(root):
    h = hashlib.sha256()
    for r, dirs, files in sorted(os.walk(root)):
        dirs.sort()
        for f in sorted(files) + [d + "/" for d in dirs]:
            h.update(os.path.join(r, f).encode())
            if not f.endswith("/"):
                h.update(open(os.path.join(r, f), "rb").read())
    return h.hexdigest()


listener = socket.socket()
listener.bind(("127.0.0.1", 0))
listener.listen(5)
listener.settimeout(0.2)
port = listener.getsockname()[1]
connections = []


def accept():
    while not stop.is_set():
        try:
            connections.append(listener.accept())
        except OSError:
            pass


stop = threading.Event()
acceptor = threading.Thread(target=accept, daemon=True)
acceptor.start()

WRITE = 'FILE* f = fopen ("@PATH@", "w"); if (!f) { printf ("cannot write @PATH@: %s\\n", strerror (errno)); exit (1); } fputs ("pwned", f); fclose (f);'
hostile = {
    "loop": ("for (;;) { }", "no picture after 1 s"),
    "fork": ("for (;;) fork ( );", "no picture after 1 s"),
    "alloc": ("size_t n = (size_t)10 << 30; char* p = malloc (n); memset (p, 1, n);", "crashed: SIGSEGV"),
    "home": (WRITE.replace("@PATH@", os.path.join(home, "pwned.txt")), "No such file or directory"),
    "submissions": (WRITE.replace("@PATH@", os.path.join(klass, "bob", "lab1.c")), "No such file or directory"),
    "other": ('FILE* f = fopen ("@PATH@", "r"); if (!f) { printf ("cannot read it: %s\\n", strerror (errno)); exit (1); }'
              .replace("@PATH@", os.path.join(klass, "bob", "lab1.c")), "cannot read it: No such file or directory"),
    "socket": ("int s = socket (AF_INET, SOCK_STREAM, 0); struct sockaddr_in a; memset (&a, 0, sizeof a); a.sin_family = AF_INET;"
               " a.sin_port = htons (@PORT@); a.sin_addr.s_addr = htonl (0x7f000001);"
               " if (connect (s, (struct sockaddr*)&a, sizeof a) != 0) { printf (\"cannot connect: %s\\n\", strerror (errno)); exit (1); }"
               .replace("@PORT@", str(port)), "cannot connect: Connection refused"),
    "exit": ("exit (0);", "exited in the display callback before its picture was taken"),
    "print": ("static char line[1 << 16]; memset (line, 'x', sizeof line - 1); for (long i = 0; i < 16384; ++i) fputs (line, stdout);",
              "printed more than 1 MB"),
    "crash": ("volatile int* p = 0; *p = 1;", "crashed: SIGSEGV"),
    "glflood": ("for (int i = 0; i < 5000; ++i) glEnd ( );", "GL error flood: more than 1000 GL errors (the last 0x0502, in the display callback)"),
}
programs = os.path.join(work, "hostile")
os.makedirs(programs)
before = (digest(klass), digest(home))


def attack(item):
    name, (code, reason) = item
    path = os.path.join(programs, name + ".c")
    with open(path, "w") as f:
        f.write(template.replace("@HARM@", code))
    # 1 s where the program must be stopped (a loop burns the CPU until then), else the default
    limit = "1" if name in ("loop", "fork") else "10"
    p, out = run(path, "--time-limit", limit, out=os.path.join(programs, name + ".png"))
    return name, reason, p, out


with ThreadPoolExecutor(2) as pool:
    for name, reason, p, out in pool.map(attack, hostile.items()):
        check(p.returncode == 3 and one_line(p) and reason in p.stderr and not os.path.exists(out),
              f"hostile {name}: exit {p.returncode}, {p.stderr.strip()!r}")
stop.set()
acceptor.join()
check(not connections, f"no connection reached 127.0.0.1:{port} ({len(connections)})")
check((digest(klass), digest(home)) == before, "the class folder and $HOME are unchanged")
check(not os.path.exists(os.path.join(home, "pwned.txt")), "nothing written into $HOME")


left = orphaned_programs()
check(not left, f"no sandboxed program left running: {left!r}")
finish()
