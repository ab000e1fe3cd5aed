#!/usr/bin/env bash
# Builds what the Windows release links, for x86_64 Windows with MinGW-w64, from Debian's own
# source packages (apt-get source: Debian's patches applied), into one prefix:
#   GLFW 3.3.8 (static), libpng 1.6 (static, on libz-mingw-w64-dev's zlib), libjpeg-turbo 2.1
#   (static, without its assembly: no nasm needed), freeglut 3.4
#   (a DLL and its import library: what a student's exported program links), and Dear ImGui's
#   sources (compiled by the lab build itself). The header-only GLM, CLI11 and nlohmann-json are copied from
#   their -dev packages. Nothing is downloaded from anywhere but Debian's archive.
#
#   scripts/windows-deps.sh [PREFIX-DIR]      (default build-windows-deps/ in the checkout)
#
# Idempotent: a library already built into the prefix is skipped (delete the folder to rebuild).
# Needs root (or sudo) the first time: it installs mingw-w64, wine (/usr/bin/wine) with wine64 and libz-mingw-w64-dev, and
# adds a deb-src entry for bookworm main (/etc/apt/sources.list.d/lab-deb-src.sources) if none.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
deps="${1:-$root/build-windows-deps}"
mkdir -p "$deps"
deps="$(cd "$deps" && pwd)"
prefix="$deps/prefix"
src="$deps/src"
toolchain="$root/cmake/toolchain-mingw64.cmake"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
say() { echo "windows-deps: $*"; }

# ---- the cross compiler, Wine (the tests), and the dpkg tools that unpack source packages ----
PACKAGES=(mingw-w64 libz-mingw-w64-dev wine wine64 dpkg-dev xvfb xauth libglm-dev libcli11-dev nlohmann-json3-dev python3-glad)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing ${missing[*]}"
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# ---- Debian's source packages ---------------------------------------------------------------
# (package, folder): the folder is the unpacked source, patches applied.
SOURCES=(glfw3:glfw libpng1.6:libpng libjpeg-turbo:libjpeg freeglut:freeglut imgui:imgui)
need_source=0
for s in "${SOURCES[@]}"; do [ -d "$src/${s#*:}" ] || need_source=1; done
if [ $need_source = 1 ]; then
  if ! grep -rqsE '^(Types:.*deb-src|deb-src .*debian)' /etc/apt/sources.list /etc/apt/sources.list.d/; then
    say "adding a deb-src entry for bookworm main (/etc/apt/sources.list.d/lab-deb-src.sources)"
    printf '%s\n' 'Types: deb-src' 'URIs: http://deb.debian.org/debian' 'Suites: bookworm' \
      'Components: main' 'Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg' |
      $SUDO tee /etc/apt/sources.list.d/lab-deb-src.sources >/dev/null
    $SUDO apt-get update -qq
  fi
  mkdir -p "$src/download"
  for s in "${SOURCES[@]}"; do
    pkg="${s%%:*}" dir="${s#*:}"
    [ -d "$src/$dir" ] && continue
    say "fetching Debian's source of $pkg"
    (cd "$src/download" && apt-get source --download-only -qq "$pkg" >/dev/null 2>&1) ||
      { echo "windows-deps: apt-get source $pkg failed (is a deb-src entry for bookworm main reachable?)" >&2; exit 1; }
    dsc="$(ls "$src/download/${pkg}"_*.dsc | tail -1)"
    rm -rf "$src/$dir.tmp"
    dpkg-source --no-check -x "$dsc" "$src/$dir.tmp" >/dev/null
    mv "$src/$dir.tmp" "$src/$dir"
  done
fi

# ---- cross builds ---------------------------------------------------------------------------
jobs="$(nproc)"
cmake_build() {  # name source-dir marker-file cmake-args...
  local name="$1" dir="$2" marker="$3"; shift 3
  if [ -e "$prefix/$marker" ]; then say "$name: already built"; return; fi
  say "building $name"
  rm -rf "$deps/build/$name"
  cmake -S "$dir" -B "$deps/build/$name" -G "Unix Makefiles" -DCMAKE_TOOLCHAIN_FILE="$toolchain" \
    -DLAB_WINDOWS_PREFIX="$prefix" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
    -DCMAKE_PREFIX_PATH="$prefix" "$@" >"$deps/build-$name.log" 2>&1 ||
    { echo "windows-deps: configuring $name failed: see $deps/build-$name.log" >&2; exit 1; }
  cmake --build "$deps/build/$name" -j"$jobs" >>"$deps/build-$name.log" 2>&1 &&
    cmake --install "$deps/build/$name" >>"$deps/build-$name.log" 2>&1 ||
    { echo "windows-deps: building $name failed: see $deps/build-$name.log" >&2; exit 1; }
}
cmake_build glfw "$src/glfw" lib/libglfw3.a -DBUILD_SHARED_LIBS=OFF -DGLFW_BUILD_EXAMPLES=OFF \
  -DGLFW_BUILD_TESTS=OFF -DGLFW_BUILD_DOCS=OFF
cmake_build libpng "$src/libpng" lib/libpng16.a -DPNG_SHARED=OFF -DPNG_STATIC=ON -DPNG_TESTS=OFF \
  -DPNG_EXECUTABLES=OFF -Dld-version-script=OFF
cmake_build libjpeg "$src/libjpeg" lib/libjpeg.a -DENABLE_SHARED=OFF -DENABLE_STATIC=ON -DWITH_SIMD=OFF \
  -DWITH_TURBOJPEG=OFF
# freeglut as a DLL: its header declares the functions dllimport unless FREEGLUT_STATIC is
# defined, and the course's build line (`-lfreeglut -lopengl32 -lglu32`) defines nothing.
cmake_build freeglut "$src/freeglut" lib/libfreeglut.dll.a -DFREEGLUT_BUILD_SHARED_LIBS=ON \
  -DFREEGLUT_BUILD_STATIC_LIBS=OFF -DFREEGLUT_BUILD_DEMOS=OFF -DINSTALL_PDB=OFF

# ---- sources and headers the lab build compiles itself ---------------------------------------
if [ ! -e "$prefix/src/imgui/imgui.cpp" ]; then
  mkdir -p "$prefix/src/imgui/backends"
  cp "$src/imgui"/*.cpp "$src/imgui"/*.h "$prefix/src/imgui/"
  cp "$src/imgui/backends"/imgui_impl_glfw.* "$src/imgui/backends"/imgui_impl_opengl3*.h \
     "$src/imgui/backends"/imgui_impl_opengl3.cpp "$prefix/src/imgui/backends/"
fi
mkdir -p "$prefix/include"
for h in glm CLI nlohmann; do
  [ -d "$prefix/include/$h" ] || cp -r "/usr/include/$h" "$prefix/include/$h"
done
say "done: $prefix"
