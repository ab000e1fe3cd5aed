#!/bin/sh
# freeglut_shapes.sh LABGRADE OUTDIR SOURCE_DIR: ctest/run/programs/shapes.c (freeglut's solids,
# lit), teapot.c (its teapot) and their wire twins (Wire for Solid), fonts.c (its seven bitmap
# fonts), strokes.c (its two stroke fonts), suffixed.c (GL's ARB / EXT names), menus.c (GLUT menus,
# closed), each built against real freeglut and shown in a window
# under Xvfb, read back from the screen, and run by `labgrade run`: the two pictures must agree
# within the comparator's tolerance; and a program with no display callback, which both must
# stop. Skips (77) without xvfb-run, freeglut3-dev or bubblewrap.
grade="$1"; out="$2"; src="$3"
command -v xvfb-run >/dev/null || { echo "xvfb-run is not installed"; exit 77; }
command -v bwrap >/dev/null || { echo "bubblewrap is not installed (labgrade run needs it)"; exit 77; }
[ -f /usr/include/GL/freeglut.h ] || { echo "freeglut3-dev is not installed"; exit 77; }
rm -rf "$out" && mkdir -p "$out" || exit 1
cc "$src/ctest/export/xcapture.c" -o "$out/xcapture" -lX11 -lpng || { echo "xcapture does not build"; exit 1; }
for p in shapes teapot; do
  cp "$src/ctest/run/programs/$p.c" "$out/$p-solid.c"
  # The wire twin without the depth test: where two faces draw one edge the last one drawn shows
  # (with it, equal depths decide, and softpipe's line depths tie differently from llvmpipe's).
  sed -e 's/glutSolid/glutWire/g' -e 's/glEnable (GL_DEPTH_TEST)/glDisable (GL_DEPTH_TEST)/' "$src/ctest/run/programs/$p.c" >"$out/$p-wire.c"
done
status=0
for p in fonts strokes suffixed menus; do cp "$src/ctest/run/programs/$p.c" "$out/$p.c"; done
# Each program with its window's size (all at 100, 100): suffixed.c calls GL's ARB / EXT names,
# menus.c builds GLUT menus that stay closed (issue 51).
for entry in shapes-solid:640x480 shapes-wire:640x480 teapot-solid:640x480 teapot-wire:640x480 fonts:640x480 strokes:640x480 \
             suffixed:80x60 menus:120x50; do
  kind="${entry%%:*}"
  size="${entry#*:}"
  cc "$out/$kind.c" -o "$out/$kind" -lglut -lGLU -lGL -lm || { echo "$kind.c does not build against freeglut"; exit 1; }
  "$grade" run "$out/$kind.c" --screenshot "$out/$kind-labgrade.png" 2>"$out/$kind-run.txt" ||
    { echo "labgrade run $kind.c failed: $(cat "$out/$kind-run.txt")"; exit 1; }
  xvfb-run -a -s "-screen 0 1024x768x24" sh -c "
    '$out/$kind' & pid=\$!
    ok=1
    i=0
    while [ \$i -lt 50 ]; do
      i=\$((i + 1))
      sleep 0.2
      '$out/xcapture' 100 100 ${size%x*} ${size#*x} '$out/$kind-freeglut.png' &&
        '$grade' compare '$out/$kind-freeglut.png' '$out/$kind-labgrade.png' --diff '$out/$kind-diff.png' >'$out/$kind.txt' && { ok=0; break; }
    done
    kill \$pid 2>/dev/null
    exit \$ok"
  if [ $? -eq 0 ]; then
    echo "ok: $kind: labgrade run draws what freeglut draws: $(head -1 "$out/$kind.txt")"
  else
    echo "FAIL: $kind: labgrade run differs from freeglut's window: $(cat "$out/$kind.txt" 2>/dev/null) (diff $out/$kind-diff.png)"
    status=1
  fi
done
# mistake NAME PROGRAM SED WHAT TOLD: PROGRAM (built above) changed by SED into NAME.c must not
# pass for PROGRAM's freeglut picture; WHAT says what passed if it does, TOLD what was told apart.
mistake() {
  sed "$3" "$out/$2.c" >"$out/$1.c"
  "$grade" run "$out/$1.c" --screenshot "$out/$1-labgrade.png" 2>/dev/null || { echo "labgrade run $1.c failed"; exit 1; }
  if "$grade" compare "$out/$2-freeglut.png" "$out/$1-labgrade.png" >"$out/$1.txt"; then
    echo "FAIL: $4: $(head -1 "$out/$1.txt")"
    status=1
  else
    echo "ok: $5 is told apart: $(head -1 "$out/$1.txt")"
  fi
}
# The deliberate mistake: the first torus with its sides and rings swapped must not pass for
# freeglut's picture (the comparison sees a tessellation, not just a silhouette).
mistake swapped shapes-solid 's/glutSolidTorus (0.25, 0.6, 12, 24)/glutSolidTorus (0.25, 0.6, 24, 12)/' \
  "a torus of 24 sides and 12 rings passed for freeglut's 12 and 24" "the swapped torus"
# No display callback: freeglut stops in glutMainLoop with an error and exit 1, no window drawn;
# labgrade run stops too, with its one line, exit 3 and no picture.
sed '/glutDisplayFunc (desen);/d' "$src/ctest/run/programs/teapot.c" >"$out/nodisplay.c"
cc "$out/nodisplay.c" -o "$out/nodisplay" -lglut -lGLU -lGL -lm || { echo "nodisplay.c does not build against freeglut"; exit 1; }
xvfb-run -a -s "-screen 0 1024x768x24" "$out/nodisplay" >"$out/nodisplay-freeglut.txt" 2>&1
freeglut_status=$?
"$grade" run "$out/nodisplay.c" --screenshot "$out/nodisplay-labgrade.png" >"$out/nodisplay-labgrade.txt" 2>&1
labgrade_status=$?
if [ $freeglut_status -ne 0 ] && grep -q "No display callback registered" "$out/nodisplay-freeglut.txt" &&
   [ $labgrade_status -eq 3 ] && [ ! -e "$out/nodisplay-labgrade.png" ] &&
   [ "$(wc -l <"$out/nodisplay-labgrade.txt")" -eq 1 ] && grep -q "no display callback registered" "$out/nodisplay-labgrade.txt"; then
  echo "ok: no display callback: freeglut exits $freeglut_status ($(tr -s ' ' <"$out/nodisplay-freeglut.txt" | head -1)), labgrade run exits 3: $(cat "$out/nodisplay-labgrade.txt")"
else
  echo "FAIL: no display callback: freeglut exit $freeglut_status: $(cat "$out/nodisplay-freeglut.txt"); labgrade run exit $labgrade_status: $(cat "$out/nodisplay-labgrade.txt")"
  status=1
fi
# And text in the wrong font: the 8 by 13 lines in 9 by 15 must not pass for freeglut's.
mistake wrong-font fonts '0,/GLUT_BITMAP_8_BY_13/s//GLUT_BITMAP_9_BY_15/' "text in 9 by 15 passed for freeglut's 8 by 13" \
  "the wrong font"
# And a title in the monospaced stroke font where freeglut drew the proportional one.
mistake wrong-stroke strokes 's/glutStrokeCharacter (GLUT_STROKE_ROMAN, titlu/glutStrokeCharacter (GLUT_STROKE_MONO_ROMAN, titlu/' \
  "a title in GLUT_STROKE_MONO_ROMAN passed for freeglut's GLUT_STROKE_ROMAN" "the wrong stroke font"
exit $status
