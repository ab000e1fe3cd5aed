#!/bin/sh
# glut_window.sh EXE LABGRADE OUTDIR SOURCE_DIR SCENE: exports SCENE, builds it exactly as the
# README says (cc prog.c -o prog -lglut -lGLU -lGL -lm), runs it in a real freeglut window under
# Xvfb, reads the window back from the X screen and compares it with the --no-labels render.
# Skips (77) without xvfb-run or freeglut3-dev.
exe="$1"; grade="$2"; out="$3"; src="$4"; scene="$5"
command -v xvfb-run >/dev/null || { echo "xvfb-run is not installed"; exit 77; }
[ -f /usr/include/GL/freeglut.h ] || { echo "freeglut3-dev is not installed"; exit 77; }
rm -rf "$out" && mkdir -p "$out" || exit 1
"$exe" --scene "$scene" --export-glut "$out/prog.c" 2>/dev/null || { echo "export failed"; exit 1; }
cc "$out/prog.c" -o "$out/prog" -lglut -lGLU -lGL -lm || { echo "the exported program does not build"; exit 1; }
cc "$src/ctest/export/xcapture.c" -o "$out/xcapture" -lX11 -lpng || { echo "xcapture does not build"; exit 1; }
size=$(sed -n 's/.*glutInitWindowSize (\([0-9]*\), \([0-9]*\));.*/\1 \2/p' "$out/prog.c")
"$exe" --headless --scene "$scene" --no-labels --screenshot "$out/expected.png" 2>/dev/null || { echo "render failed"; exit 1; }
# shellcheck disable=SC2086
xvfb-run -a -s "-screen 0 1600x1200x24" sh -c "
  '$out/prog' & pid=\$!
  ok=1
  i=0
  while [ \$i -lt 50 ]; do
    i=\$((i + 1))
    sleep 0.2
    '$out/xcapture' 100 100 $size '$out/window.png' && '$grade' compare '$out/expected.png' '$out/window.png' --diff '$out/diff.png' > '$out/result.txt' && { ok=0; break; }
  done
  kill \$pid 2>/dev/null
  exit \$ok" && { echo "ok: $(head -1 "$out/result.txt")"; exit 0; }
echo "the freeglut window does not show the scene:"; cat "$out/result.txt" 2>/dev/null
exit 1
