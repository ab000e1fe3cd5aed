#!/bin/sh
# export_matches.sh EXE LABGRADE OUTDIR SOURCE_DIR: every scene with a legacy twin is exported
# (--export-glut), compiled as C99 with the GLUT stand-in (ctest/export/glut_standin.c: an EGL
# compatibility context, so no OSMesa), run, and its picture must pass the comparator against the
# scene's --no-labels render.
exe="$1"; grade="$2"; out="$3"; src="$4"
[ -f /usr/include/GL/freeglut.h ] || { echo "freeglut3-dev is not installed"; exit 77; }
rm -rf "$out" && mkdir -p "$out/render" || exit 1
# The stand-in is compiled once; the chapter renders every scene in one process.
cc -std=c99 -O0 -Wall -Werror -c "$src/ctest/export/glut_standin.c" -o "$out/glut_standin.o" \
  || { echo "the GLUT stand-in does not compile"; exit 1; }
"$exe" --headless --scene all --no-labels --screenshot "$out/render/" 2>/dev/null || { echo "render failed"; exit 1; }
# Every scene with a twin exported by one process (a folder receives <scene>.c).
"$exe" --scene all --legacy --export-glut "$out/" 2>/dev/null || { echo "export failed"; exit 1; }
fail=0; n=0
for scene in $("$exe" --list-scenes --legacy | cut -d' ' -f1); do
  n=$((n + 1))
  [ -f "$out/$scene.c" ] || { echo "$scene: not exported"; fail=1; continue; }
  cc -std=c99 -O0 -w "$out/$scene.c" "$out/glut_standin.o" -o "$out/$scene" -lEGL -lOpenGL -lGLU -lpng -lm \
    || { echo "$scene: does not compile"; fail=1; continue; }
  GLUT_STANDIN_OUT="$out/$scene.exported.png" "$out/$scene" || { echo "$scene: the program failed"; fail=1; continue; }
  if r=$("$grade" compare "$out/render/$scene.png" "$out/$scene.exported.png" --diff "$out/$scene.diff.png"); then
    echo "$scene: $(echo "$r" | head -1)"
  else
    echo "$scene: the exported program draws something else:"; echo "$r"; fail=1
  fi
done
[ "$n" -gt 0 ] || { echo "no scene with a twin"; exit 1; }
exit $fail
