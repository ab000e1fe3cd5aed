#!/usr/bin/env bash
# Builds what the Windows release links, for x86_64 Windows with MinGW-w64, from Debian's own
# source packages (apt-get source: Debian's patches applied), into one prefix:
#   GLFW 3.3.8 (static), libpng 1.6 (static, on libz-mingw-w64-dev's zlib), libjpeg-turbo 2.1
#   (static, without its assembly: no nasm needed), freeglut 3.4
#   (a DLL and its import library: what a student's exported program links), and Dear ImGui's
#   sources (compiled by the lab build itself). The header-only GLM, CLI11 and nlohmann-json are copied from
#   their -dev packages. Nothing is downloaded from anywhere but Debian's archive.
#
#   scripts/windows-deps.sh               the machine's cache, linked as build-windows-deps/
#   scripts/windows-deps.sh PREFIX-DIR    build into that folder (no cache)
#
# The cache (issue 45): every clone on the machine shares one build of the libraries, in
#   ${XDG_CACHE_HOME:-$HOME/.cache}/gl-course-labs/windows-deps/KEY/
# where KEY is a checksum of this script, the MinGW toolchain file, the cross compiler's version and
# the installed versions of the Debian packages whose sources are built (libglfw3-dev, libpng-dev,
# ...: one source package each). An entry is used only when its MANIFEST (the SHA-256 of every file
# in it, written last) still matches; a changed, partial or tampered entry is built again, in a
# temporary folder renamed into place. A folder not owned by the user, or writable by others, is
# refused. build-windows-deps/ in the checkout is a link to the entry (what CMakePresets.json names).
# Needs root (or sudo) the first time: it installs mingw-w64, wine (/usr/bin/wine) with wine64 and libz-mingw-w64-dev, and
# adds a deb-src entry for bookworm main (/etc/apt/sources.list.d/lab-deb-src.sources) if none.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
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

# ---- where: the given folder, or the machine's cache entry for this key ----------------------
manifest() { (cd "$1" && find . -path ./MANIFEST -prune -o -type f -print0 | LC_ALL=C sort -z | xargs -0 sha256sum); }
cache_entry=""
if [ $# -ge 1 ]; then
  mkdir -p "$1"
  deps="$(cd "$1" && pwd)"
else
  key="$( { sha256sum "$root/scripts/windows-deps.sh" "$toolchain" | cut -d' ' -f1
            x86_64-w64-mingw32-gcc-posix -dumpfullversion
            dpkg-query -W -f='${Package} ${Version}\n' libglfw3-dev libpng-dev libjpeg62-turbo-dev \
              freeglut3-dev libimgui-dev libglm-dev libcli11-dev nlohmann-json3-dev libz-mingw-w64-dev
          } | sha256sum | cut -c1-16)"
  cache="${XDG_CACHE_HOME:-$HOME/.cache}/gl-course-labs/windows-deps"
  mkdir -p "$cache"
  for d in "$cache" "$cache/.."; do
    if [ "$(stat -c %u "$d")" != "$(id -u)" ] || [ -n "$(find "$d" -maxdepth 0 -perm -o+w)" ]; then
      echo "windows-deps: refusing the cache folder $d: not owned by $(id -un), or writable by others" >&2
      exit 1
    fi
  done
  cache_entry="$cache/$key"
  link="$root/build-windows-deps"
  # A checkout from before the cache has the folder itself: the link replaces it.
  if [ -d "$link" ] && [ ! -L "$link" ]; then rm -rf "$link"; fi
  # One clone builds an entry at a time; another waits, then finds it complete.
  exec 9>"$cache/$key.lock"
  flock 9
  if [ -e "$cache_entry/MANIFEST" ] && manifest "$cache_entry" 2>/dev/null | cmp -s - "$cache_entry/MANIFEST"; then
    say "cached build $key (checked against its MANIFEST): $cache_entry"
    ln -sfn "$cache_entry" "$link.tmp" && mv -T "$link.tmp" "$link"
    exit 0
  fi
  [ -e "$cache_entry" ] && say "cache entry $key is incomplete or changed: building it again"
  # Built in place (the libraries' CMake and pkg-config files name their prefix), MANIFEST last.
  rm -rf "$cache_entry"
  deps="$cache_entry"
  mkdir -p "$deps"
fi
prefix="$deps/prefix"
src="$deps/src"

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
# freeglut's licence goes into the zip (scripts/package-windows.sh)
mkdir -p "$prefix/share/doc/freeglut"
cp "$src/freeglut/COPYING" "$prefix/share/doc/freeglut/COPYING"
if [ -n "$cache_entry" ]; then
  # Only the prefix is kept: the sources and the build folders were only needed to make it.
  mv "$deps"/build-*.log "$prefix/" 2>/dev/null || true
  rm -rf "$deps/build" "$deps/src"
  manifest "$deps" >"$cache/$key.manifest.tmp" && mv "$cache/$key.manifest.tmp" "$deps/MANIFEST"
  ln -sfn "$cache_entry" "$link.tmp" && mv -T "$link.tmp" "$link"
fi
say "done: $prefix"
