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
# Entries sorted and dated 2000-01-01: the zip adds no date of its own (the linker still stamps
# each .exe and the DLL with its build time).
python3 scripts/zipdir.py "$dir" "$out.tmp"
mv "$out.tmp" "$out"
say "wrote $out ($(du -h "$out" | cut -f1), $(( $(date +%s) - start )) s)"
