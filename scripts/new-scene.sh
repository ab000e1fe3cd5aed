#!/bin/sh
# new-scene.sh CHAPTER NAME SECTION [DESCRIPTION]: a new scene, labs/CHAPTER/NAME.cpp, made from
# the template (labs/_template/scene.cpp) and listed everywhere a scene is listed:
#   - the file itself: the chapter's header and namespace, the class NameScene, LAB_SCENE with
#     NAME, SECTION and DESCRIPTION (the template's other words stay, already translated);
#   - labs/CHAPTER/CMakeLists.txt: NAME.cpp last in add_lab's SOURCES (the position is the order
#     of --list-scenes among scenes of one section);
#   - README.md: the scene's row in the chapter's table, its picture in the gallery;
#   - ctest/probes/CHAPTER.cpp: the number of scenes the probes visit, one more;
#   - po/gl-course-labs.pot and po/ro.po: refreshed (the new messages wait in ro.po, empty).
# Then it prints what is left: the drawing, the build, a look, the Romanian words, the reference.
# Exit 0 done, 2 bad arguments (one line, nothing written). CONVENTIONS.md, "Adding a scene".
set -eu
here="$(cd "$(dirname "$0")/.." && pwd)"
usage="usage: scripts/new-scene.sh CHAPTER NAME SECTION [DESCRIPTION]   (e.g. fog layers 6.3 \"Fog over layered quads\")"
[ $# -ge 3 ] && [ $# -le 4 ] || { echo "new-scene.sh: $usage" >&2; exit 2; }
chapter="$1"; name="$2"; section="$3"; description="${4:-TODO: what the scene shows, in one line}"
cd "$here"
[ -f "labs/$chapter/CMakeLists.txt" ] && [ -f "labs/$chapter/$chapter.hpp" ] || {
  echo "new-scene.sh: no chapter '$chapter' (allowed: $(ls labs | grep -v '^_' | tr '\n' ' '| sed 's/ $//'))" >&2; exit 2; }
echo "$name" | grep -Eqx '[a-z][a-z0-9_]{0,39}' || {
  echo "new-scene.sh: invalid scene name '$name' (allowed: a lower-case letter, then letters, digits and '_', at most 40)" >&2; exit 2; }
echo "$section" | grep -Eqx '[1-9][0-9]*(\.[0-9]+){0,3}' || {
  echo "new-scene.sh: invalid section '$section' (allowed: the course's numbering, as 2.3.4)" >&2; exit 2; }
[ ! -e "labs/$chapter/$name.cpp" ] || { echo "new-scene.sh: labs/$chapter/$name.cpp already exists" >&2; exit 2; }
if grep -q "LAB_SCENE([A-Za-z_]*, \"$name\"" "labs/$chapter"/*.cpp; then
  echo "new-scene.sh: $chapter already has a scene '$name'" >&2; exit 2
fi
case "$description" in *'"'*|*'\'*) echo "new-scene.sh: the description may not hold '\"' or '\\' (it is a C++ string)" >&2; exit 2 ;; esac

python3 - "$chapter" "$name" "$section" "$description" <<'EOF'
import re
import sys

chapter, name, section, description = sys.argv[1:5]
klass = "".join(w.capitalize() for w in name.split("_")) + "Scene"
header = open(f"labs/{chapter}/{chapter}.hpp", encoding="utf-8").read()
ns = re.search(r"^namespace (\w+) \{", header, re.M).group(1)

# The file: the template with the chapter's names; its "how to copy me" paragraph left behind.
src = open("labs/_template/scene.cpp", encoding="utf-8").read()
first, rest = src.split("\n", 1)
src = f"// {name} — course section {section}: {description}.\n" + rest
src = re.sub(r"//\n// A new scene starts as a copy of this file:.*?\n(?=#include)", "", src, flags=re.S)
src = src.replace('#include "common/kit/kit.hpp"', f'#include "labs/{chapter}/{chapter}.hpp"')
src = src.replace("namespace scene_template", f"namespace {ns}").replace("TemplateScene", klass)
src = re.sub(r'LAB_SCENE\((\w+), "template", "[^"]*", "[^"]*"', f'LAB_SCENE(\\1, "{name}", "{section}", "{description}"', src)
open(f"labs/{chapter}/{name}.cpp", "w", encoding="utf-8").write(src)

# add_lab's SOURCES: the new file last.
cm = open(f"labs/{chapter}/CMakeLists.txt", encoding="utf-8").read()
cm = re.sub(r"(SOURCES[^)]*?)\s*\)", lambda m: m.group(1) + f" {name}.cpp)", cm, count=1)
open(f"labs/{chapter}/CMakeLists.txt", "w", encoding="utf-8").write(cm)

# README: the row after the chapter's last row, the picture in the gallery (in name order).
readme = open("README.md", encoding="utf-8").read().split("\n")
rows = [i for i, l in enumerate(readme) if l.startswith(f"| {chapter} | `")]
if rows:
    readme.insert(rows[-1] + 1, f"| {chapter} | `{name}` | {section} | {description} | |")
gallery = [i for i, l in enumerate(readme) if l == f"**{chapter}**<br>"]
if gallery:
    i = gallery[0] + 1
    pic = f"reference_images/{chapter}/{name}.png"
    link = f'<a href="{pic}"><img src="{pic}" width="150" alt="{chapter} {name}" title="{chapter} {name}"></a>'
    links = re.findall(r"<a href=.*?</a>", readme[i]) + [link]
    readme[i] = " ".join(sorted(links, key=lambda l: re.search(r'title="[^"]* ([^"]*)"', l).group(1)))
open("README.md", "w", encoding="utf-8").write("\n".join(readme))

# The probes visit every scene with a reference: one more.
try:
    probes = open(f"ctest/probes/{chapter}.cpp", encoding="utf-8").read()
    probes = re.sub(r"EXPECT_EQ\(scenes, (\d+)\)", lambda m: f"EXPECT_EQ(scenes, {int(m.group(1)) + 1})", probes, count=1)
    open(f"ctest/probes/{chapter}.cpp", "w", encoding="utf-8").write(probes)
except FileNotFoundError:
    pass
print(f"made labs/{chapter}/{name}.cpp (class {klass}, namespace {ns}); listed in labs/{chapter}/CMakeLists.txt, "
      f"README.md (row and gallery), ctest/probes/{chapter}.cpp")
EOF
sh po/extract.sh po/gl-course-labs.pot
python3 po/refresh.py . >/dev/null
empty=$(python3 -c '
import re, sys
text = open("po/ro.po", encoding="utf-8").read()
print(len(re.findall(r"\nmsgstr \"\"\n\n", text + "\n")))')
cat <<EOF
po/gl-course-labs.pot refreshed; po/ro.po has $empty message(s) waiting for Romanian.
What is left:
  1. Write the scene in labs/$chapter/$name.cpp: its header comment (concept, controls), its
     parameters, its drawing and labels (CONVENTIONS.md, "A scene"); its row's words in README.md.
  2. Build and look:   cmake --build build && build/bin/$chapter --scene $name
                       build/bin/$chapter --headless --scene $name --screenshot /tmp/$name.png
  3. Translate:        the empty msgstr in po/ro.po (after sh po/extract.sh po/gl-course-labs.pot;
                       python3 po/refresh.py . when the words change), then python3 ctest/i18n_catalogue.py .
  4. The reference:    cmake --build build --target update-references  (written where the twin agrees;
                       look at reference_images/$chapter/$name.png before committing it), then ctest.
EOF
