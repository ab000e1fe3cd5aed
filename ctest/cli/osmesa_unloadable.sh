#!/bin/sh
# osmesa_unloadable.sh EXE LABGRADE REFERENCE OUT_DIR: a build made with OSMesa on a machine whose
# Mesa has none (25.1 and later), made so here by LAB_OSMESA_LIBRARY naming a library that does not
# exist. `--headless` (auto) then renders on EGL, the reference's pixels, and says so in lab:backend;
# `--backend osmesa`, asked for by name, is refused in one line that says why (exit 2 or 3).
exe="$1"; grade="$2"; ref="$3"; out="$4"
mkdir -p "$out" || exit 1
rm -f "$out/auto.png" "$out/osmesa.png"
export LAB_OSMESA_LIBRARY=/nonexistent/libOSMesa.so.8
"$exe" --headless --scene intro --screenshot "$out/auto.png" || { echo "auto did not fall back to EGL"; exit 1; }
oiiotool --info -v "$out/auto.png" | grep -q 'lab:backend: "egl"' || { echo "lab:backend is not egl:"; oiiotool --info -v "$out/auto.png" | grep backend; exit 1; }
"$grade" compare "$ref" "$out/auto.png" || exit 1
"$exe" --headless --backend osmesa --scene intro --screenshot "$out/osmesa.png" 2>"$out/osmesa.err"
rc=$?
[ $rc -ne 0 ] && [ ! -e "$out/osmesa.png" ] || { echo "--backend osmesa without OSMesa: exit $rc"; exit 1; }
grep -q "cannot load OSMesa" "$out/osmesa.err" && [ "$(wc -l <"$out/osmesa.err")" -eq 1 ] || { echo "not one line that says why:"; cat "$out/osmesa.err"; exit 1; }
echo "ok: auto fell back to EGL; --backend osmesa refused: $(cat "$out/osmesa.err")"
