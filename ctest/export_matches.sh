#!/bin/sh
# export_matches.sh EXE LABGRADE OUTDIR SOURCE_DIR: every scene with a legacy twin is exported
# (--export-glut), compiled as C99 against freeglut's header, run over labgrade's GLUT
# (common/glut/labglut.c: an EGL compatibility context, no display, no OSMesa), and its picture
# must pass the comparator against the scene's --no-labels render. The programs are compiled as
# shared objects and run by labglut's runner (no sandbox: these programs are our own), one process
# for the chapter: Mesa's driver is loaded once, and each program's main runs in a fresh context
# of its own. (`labgrade run`, the sandboxed way for students' programs, has its own test.)
exe="$1"; grade="$2"; out="$3"; src="$4"
[ -f /usr/include/GL/freeglut.h ] || { echo "freeglut3-dev is not installed"; exit 77; }
rm -rf "$out" && mkdir -p "$out/render" || exit 1
cc -std=c99 -O0 -Wall -Werror -DLABGLUT_RUNNER "$src/common/glut/labglut.c" -o "$out/runner" -rdynamic -ldl -Wl,--no-as-needed \
  -lEGL -lOpenGL -lGLU -lpng -lm || { echo "labglut's runner does not compile"; exit 1; }
# The chapter renders every scene in one process, and exports every scene with a twin in another.
"$exe" --headless --scene all --no-labels --screenshot "$out/render/" 2>/dev/null || { echo "render failed"; exit 1; }
"$exe" --scene all --legacy --export-glut "$out/" 2>/dev/null || { echo "export failed"; exit 1; }
fail=0; n=0; runs=""
scenes=$("$exe" --list-scenes --legacy | cut -d' ' -f1)
for scene in $scenes; do
  n=$((n + 1))
  [ -f "$out/$scene.c" ] || { echo "$scene: not exported"; fail=1; continue; }
  cc -std=c99 -O0 -w -shared -fPIC "$out/$scene.c" -o "$out/$scene.so" || { echo "$scene: does not compile"; fail=1; continue; }
  runs="$runs $out/$scene.so $out/$scene.exported.png"
done
[ "$n" -gt 0 ] || { echo "no scene with a twin"; exit 1; }
# shellcheck disable=SC2086
[ -n "$runs" ] && { "$out/runner" $runs || echo "the runner reports a program that failed (above)"; }
for scene in $scenes; do
  [ -f "$out/$scene.so" ] || continue
  [ -f "$out/$scene.exported.png" ] || { echo "$scene: the program drew nothing"; fail=1; continue; }
  if r=$("$grade" compare "$out/render/$scene.png" "$out/$scene.exported.png" --diff "$out/$scene.diff.png"); then
    echo "$scene: $(echo "$r" | head -1)"
  else
    echo "$scene: the exported program draws something else:"; echo "$r"; fail=1
  fi
done
exit $fail
