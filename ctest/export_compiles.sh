#!/bin/sh
# export_compiles.sh EXE OUTDIR SCENE: exports SCENE as a freeglut program and checks that it is
# the course's shape (init / desen / main, glutMainLoop) and compiles as C99 and as C++
# against freeglut's own headers (freeglut3-dev). Skips (77) where those headers are missing.
exe="$1"; out="$2"; scene="$3"
mkdir -p "$out" || exit 1
f="$out/$scene.c"
rm -f "$f"
"$exe" --scene "$scene" --export-glut "$f" || { echo "export failed"; exit 1; }
for word in "#include <GL/freeglut.h>" "void init (void)" "void desen (void)" "glutInitWindowSize" "glutDisplayFunc (desen);" "glutMainLoop ( );"; do
  grep -qF "$word" "$f" || { echo "$f lacks: $word"; exit 1; }
done
[ -f /usr/include/GL/freeglut.h ] || { echo "freeglut3-dev is not installed"; exit 77; }
cc -std=c99 -Wall -Werror -pedantic -fsyntax-only "$f" || { echo "not valid C99"; exit 1; }
c++ -x c++ -Wall -Werror -fsyntax-only "$f" || { echo "not valid C++"; exit 1; }
echo "ok: $f is C99 and C++"
