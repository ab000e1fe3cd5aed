#!/usr/bin/env bash
# cmake --install into a temporary prefix, then the installed programs run from another folder:
#   test_install.sh BUILD_DIR REFERENCE_DIR OUT_DIR
# They must find their data beside themselves (PREFIX/share/gl-course-labs/shaders), never in the
# working directory; and they must really read it: a broken installed shader must break the render.
set -euo pipefail
build="$1" refs="$2" out="$3"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$out"
mkdir -p "$out/elsewhere"
prefix="$out/prefix"
cmake --install "$build" --prefix "$prefix" >"$out/install.log" || fail "cmake --install failed (see $out/install.log)"
for p in primitives transforms viewing lighting blending fog textures quadrics bezier labgrade lab-jail; do
  [ -x "$prefix/bin/$p" ] || fail "$prefix/bin/$p was not installed"
done
[ -f "$prefix/lib/liblabglut.a" ] || fail "labgrade's GLUT ($prefix/lib/liblabglut.a) was not installed"
[ -f "$prefix/share/gl-course-labs/shaders/common/ff.vert" ] || fail "the shaders were not installed"
cd "$out/elsewhere"
unset LAB_SHADER_DIR
v="$("$prefix/bin/primitives" --version)"
echo "$v"
grep -qx "shaders: $prefix/share/gl-course-labs/shaders" <<<"$v" || fail "the installed primitives does not read the installed shaders"
"$prefix/bin/lighting" --headless --scene spot --screenshot spot.png 2>/dev/null
"$prefix/bin/labgrade" compare "$refs/lighting/spot.png" spot.png || fail "the installed lighting's spot differs from its reference"
# labgrade run from the prefix: lab-jail beside it, labglut in PREFIX/lib (where it has bubblewrap).
src="$(cd "$(dirname "$0")/.." && pwd)/run/course_1_1_fixed.c"
if command -v bwrap >/dev/null; then
  "$prefix/bin/labgrade" run "$src" --screenshot run.png || fail "the installed labgrade run failed on $src"
  [ -s run.png ] || fail "the installed labgrade run wrote no picture"
else
  echo "note: no bubblewrap here, so the installed labgrade run is not tried"
fi
# The deliberate mistake: an installed shader broken on purpose is what the installed program reports.
echo "#version 330 core
void main() { gl_Position = vec4(not_declared); }" >"$prefix/share/gl-course-labs/shaders/common/ff.vert"
if "$prefix/bin/primitives" --headless --scene intro --screenshot broken.png 2>err.txt; then
  fail "a broken installed shader did not stop the installed program"
fi
grep -q "$prefix/share/gl-course-labs/shaders/common/ff.vert" err.txt || fail "the error does not name the installed shader: $(cat err.txt)"
[ ! -e broken.png ] || fail "a failed render left broken.png"
echo "ok: installed into $prefix; the chapters and labgrade run from $out/elsewhere with the installed shaders"
