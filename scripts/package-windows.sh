#!/usr/bin/env bash
# The Windows release, from a fresh clone: the dependencies (scripts/windows-deps.sh), the cross
# build (cmake --preset windows), and dist/gl-course-labs-win64.zip with
#   gl-course-labs-win64/*.exe                    the nine chapters, static, stripped
#   gl-course-labs-win64/README-windows.txt       (docs/README-windows.txt)
#   gl-course-labs-win64/freeglut/{include/GL,lib,bin}   freeglut 3.4 for MinGW: what an
#                                                 exported program compiles and runs against
# The zip is written whole or not at all (a temporary file renamed over it).
#   scripts/package-windows.sh [OUT.zip]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/dist/gl-course-labs-win64.zip}"
cd "$root"
start=$(date +%s)
say() { echo "package-windows: $*"; }

scripts/windows-deps.sh
say "cross-building the nine chapters (build-windows/)"
cmake --preset windows >/dev/null
cmake --build --preset windows -j"$(nproc)"

prefix="$root/build-windows-deps/prefix"
stage="$(mktemp -d)"
trap 'rm -rf "$stage"' EXIT
dir="$stage/gl-course-labs-win64"
mkdir -p "$dir/freeglut/include/GL" "$dir/freeglut/lib" "$dir/freeglut/bin"
for ch in primitives transforms viewing lighting blending fog textures quadrics bezier; do
  x86_64-w64-mingw32-strip -o "$dir/$ch.exe" "build-windows/bin/$ch.exe"
done
# CRLF: Notepad on older Windows shows a LF-only file as one line.
sed 's/$/\r/' docs/README-windows.txt >"$dir/README-windows.txt"
cp "$prefix"/include/GL/freeglut*.h "$dir/freeglut/include/GL/"
cp "$prefix/lib/libfreeglut.dll.a" "$dir/freeglut/lib/"
x86_64-w64-mingw32-strip --strip-unneeded -o "$dir/freeglut/bin/libfreeglut.dll" "$prefix/bin/libfreeglut.dll"
cp "$prefix/share/doc/freeglut/COPYING" "$dir/freeglut/COPYING.txt"
# The programs carry DejaVu Sans and DejaVu Sans Mono (the Romanian labels and panel): their licence
# (one for both: fonts-dejavu-core's copyright) goes with them.
sed 's/$/\r/' /usr/share/doc/fonts-dejavu-core/copyright >"$dir/DejaVu-font-licence.txt"

mkdir -p "$(dirname "$out")"
# Python's zipfile (no zip package needed), entries sorted and dated 2000-01-01: the zip adds no
# date of its own (the linker still stamps each .exe and the DLL with its build time).
python3 - "$stage" "$out.tmp" <<'EOF'
import os, sys, zipfile
stage, target = sys.argv[1], sys.argv[2]
with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED, compresslevel=9) as z:
    for base, dirs, files in os.walk(stage):
        dirs.sort()
        for name in sorted(files):
            path = os.path.join(base, name)
            info = zipfile.ZipInfo(os.path.relpath(path, stage), (2000, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            with open(path, "rb") as f:
                z.writestr(info, f.read(), compresslevel=9)
EOF
mv "$out.tmp" "$out"
say "wrote $out ($(du -h "$out" | cut -f1), $(( $(date +%s) - start )) s)"
