#!/usr/bin/env python3
"""scripts/new-scene.sh, run as a contributor runs it, in a scratch copy of the sources: the scene
it makes is listed everywhere a scene is listed, has the chapter's names and none of the
template's, and compiles with its chapter's own flags (build/compile_commands.json, a sibling
scene's command); the po template then holds its description and ro.po waits for its Romanian.
Bad arguments: one line, exit 2, nothing written.

  new_scene.py SOURCE_DIR BUILD_DIR WORK_DIR
"""
import json
import os
import re
import shlex
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "grading"))
from gradecheck import check, finish  # noqa: E402

src, build, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
copy = os.path.join(work, "src")
for d in ["common", "labs", "tools", "po", "scripts"]:
    shutil.copytree(os.path.join(src, d), os.path.join(copy, d))
shutil.copytree(os.path.join(src, "ctest", "probes"), os.path.join(copy, "ctest", "probes"))
shutil.copy(os.path.join(src, "README.md"), copy)
script = os.path.join(copy, "scripts", "new-scene.sh")


def read(rel):
    return open(os.path.join(copy, rel), encoding="utf-8").read()


def tree():
    """Every file of the copy with its bytes: what a refused call must leave as it was."""
    out = {}
    for root, _, files in os.walk(copy):
        for f in files:
            out[os.path.relpath(os.path.join(root, f), copy)] = open(os.path.join(root, f), "rb").read()
    return out


# Bad arguments first: each one line naming the value, exit 2, the copy unchanged.
before = tree()
for args, word in [(["nochapter", "x", "6.3"], "'nochapter'"), (["fog", "Bad-Name", "6.3"], "'Bad-Name'"),
                   (["fog", "layers", "six"], "'six'"), (["fog", "modes", "6.3"], "modes"), (["fog"], "usage")]:
    p = subprocess.run(["sh", script] + args, capture_output=True, text=True)
    lines = p.stderr.strip().splitlines()
    check(p.returncode == 2 and len(lines) == 1 and word in lines[0] and not p.stdout,
          f"new-scene.sh {' '.join(args)}: one line naming {word}, exit 2 ({p.returncode}, {p.stderr.strip()!r})")
check(tree() == before, "the refused calls wrote nothing")

p = subprocess.run(["sh", script, "fog", "layered_quads", "6.3", "Fog over layered quads"], capture_output=True, text=True)
check(p.returncode == 0, f"new-scene.sh fog layered_quads 6.3: exit 0 ({p.returncode}, {p.stderr.strip()[-300:]!r})")
check("update-references" in p.stdout and "po/ro.po" in p.stdout, "it prints what is left (the translation, the reference)")
scene = read("labs/fog/layered_quads.cpp")
for word in ['#include "labs/fog/fog.hpp"', "namespace fogscenes {", "class LayeredQuadsScene : public KitScene",
             'LAB_SCENE(LayeredQuadsScene, "layered_quads", "6.3", "Fog over layered quads", 640, 360);',
             "// layered_quads — course section 6.3: Fog over layered quads.", "b.comment(lab::tr(", "label(f, "]:
    check(word in scene, f"the scene has {word!r}")
for word in ["TemplateScene", "scene_template", "A new scene starts as a copy", '"template"', "common/kit/kit.hpp"]:
    check(word not in scene, f"nothing of the template's own names: {word!r}")
check(re.search(r"SOURCES [^)]*lit_textured\.cpp layered_quads\.cpp\)", read("labs/fog/CMakeLists.txt")) is not None,
      "labs/fog/CMakeLists.txt lists it last in SOURCES")
readme = read("README.md")
check("| fog | `layered_quads` | 6.3 | Fog over layered quads | |\n" in readme, "README.md has its row")
gallery = next(l for l in readme.splitlines() if 'alt="fog modes"' in l)
shown = re.findall(r'title="fog (\w+)"', gallery)
check(shown == ["layered_quads", "lit_textured", "modes"], f"README.md's gallery shows its picture, in name order: {shown}")
check("EXPECT_EQ(scenes, 3);" in read("ctest/probes/fog.cpp"), "ctest/probes/fog.cpp counts one scene more")
check('msgid "Fog over layered quads"' in read("po/gl-course-labs.pot"), "the po template holds its description")
check(re.search(r'msgid "Fog over layered quads"\nmsgstr ""\n', read("po/ro.po")) is not None,
      "ro.po waits for its Romanian (an empty msgstr)")
check("1 message(s) waiting for Romanian" in p.stdout, f"it says how many messages wait: {p.stdout.splitlines()[1:2]}")
p = subprocess.run(["sh", script, "fog", "layered_quads", "6.3"], capture_output=True, text=True)
check(p.returncode == 2 and "already exists" in p.stderr, f"the same name again: refused ({p.stderr.strip()!r})")

# It compiles as its chapter's scenes do: a sibling's command from compile_commands.json, the file swapped.
commands = json.load(open(os.path.join(build, "compile_commands.json")))
sibling = next(c for c in commands if c["file"].endswith("labs/fog/modes.cpp"))
args, skip = [], False
for a in shlex.split(sibling["command"]):  # the dependency-file flags left out (-MD, -MT X, -MF X)
    if skip or a == "-MD":
        skip = False
        continue
    skip = a in ("-MT", "-MF")
    if not skip:
        args.append(a)
i = args.index("-o")
args[i + 1] = os.path.join(work, "layered_quads.o")
args = [os.path.join(copy, "labs", "fog", "layered_quads.cpp") if a.endswith("labs/fog/modes.cpp") else a for a in args]
c = subprocess.run(args, cwd=sibling["directory"], capture_output=True, text=True)
check(c.returncode == 0, f"labs/fog/layered_quads.cpp compiles with fog's flags ({c.stderr.strip()[-400:]!r})")
finish()
