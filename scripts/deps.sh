#!/usr/bin/env bash
# Builds what a cross build links from Debian's own source packages (apt-get source: Debian's
# patches applied) into one prefix, for one target:
#   windows   x86_64 Windows with MinGW-w64 (the `windows` preset, scripts/package-windows.sh):
#             GLFW 3.3.8 (static), libpng 1.6 (static, on libz-mingw-w64-dev's zlib), libjpeg-turbo
#             2.1 (static, without its assembly: no nasm needed), freeglut 3.4 (a DLL and its
#             import library: what a student's exported program links)
#   web       WebAssembly with Debian's Emscripten (the `web` preset, scripts/package-web.sh):
#             zlib 1.2.13, libpng 1.6 and libjpeg-turbo 2.1, static (Emscripten's own ports download
#             from the internet; GLFW is built into emcc: -sUSE_GLFW=3)
# and, for both, Dear ImGui's sources (compiled by the lab build itself) and the header-only GLM,
# CLI11 and nlohmann-json copied from their -dev packages. Nothing is downloaded from anywhere but
# Debian's archive.
#
#   scripts/deps.sh TARGET               the machine's cache, linked as build-TARGET-deps/
#   scripts/deps.sh TARGET PREFIX-DIR    build into that folder (no cache)
#   (scripts/windows-deps.sh is `scripts/deps.sh windows`)
#
# The cache (issue 45): every clone on the machine shares one build of the libraries, in
#   ${XDG_CACHE_HOME:-$HOME/.cache}/gl-course-labs/TARGET-deps/KEY/
# where KEY is a checksum of this script, the target's toolchain file, the cross compiler's version
# and the installed versions of the Debian packages whose sources are built (libglfw3-dev,
# libpng-dev, ...: one source package each). An entry is used only when its MANIFEST (the SHA-256
# of every file in it, written last) still matches; a changed, partial or tampered entry is built
# again, in a temporary folder renamed into place. A folder not owned by the user, or writable by
# others, is refused. build-TARGET-deps/ in the checkout is a link to the entry (what
# CMakePresets.json names).
# Needs root (or sudo) the first time: it installs the target's compiler (mingw-w64 with wine,
# wine64 and libz-mingw-w64-dev; or emscripten), and adds a deb-src entry for bookworm main
# (/etc/apt/sources.list.d/lab-deb-src.sources) if none.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
target="${1:-}"
[ $# -ge 1 ] && shift
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
say() { echo "$target-deps: $*"; }
fail() { echo "$target-deps: $*" >&2; exit 1; }

# ---- the target: its compiler and tests' packages, its sources (package:folder), its key ------
# Both: the dpkg tools that unpack source packages, the header-only libraries, glad.
PACKAGES=(dpkg-dev libglm-dev libcli11-dev nlohmann-json3-dev python3-glad)
case "$target" in
  windows)
    toolchain="$root/cmake/toolchain-mingw64.cmake"
    # The cross compiler, and Wine in an X server (the tests)
    PACKAGES+=(mingw-w64 libz-mingw-w64-dev wine wine64 xvfb xauth)
    SOURCES=(glfw3:glfw libpng1.6:libpng libjpeg-turbo:libjpeg freeglut:freeglut imgui:imgui)
    compiler_version() { x86_64-w64-mingw32-gcc-posix -dumpfullversion; }
    KEY_PACKAGES=(libglfw3-dev libpng-dev libjpeg62-turbo-dev freeglut3-dev libimgui-dev libglm-dev
                  libcli11-dev nlohmann-json3-dev libz-mingw-w64-dev) ;;
  web)
    toolchain="/usr/share/emscripten/cmake/Modules/Platform/Emscripten.cmake"
    # Emscripten; its JS optimizer needs Debian's acorn (node-acorn, through NODE_PATH)
    PACKAGES+=(emscripten node-acorn)
    SOURCES=(zlib:zlib libpng1.6:libpng libjpeg-turbo:libjpeg imgui:imgui)
    compiler_version() { emcc --version | head -1; }
    KEY_PACKAGES=(emscripten zlib1g-dev libpng-dev libjpeg62-turbo-dev libimgui-dev libglm-dev
                  libcli11-dev nlohmann-json3-dev)
    export NODE_PATH=/usr/share/nodejs ;;
  *) echo "deps: unknown target '${target}' (allowed: windows, web)" >&2; exit 2 ;;
esac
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
  key="$( { sha256sum "$root/scripts/deps.sh" "$toolchain" | cut -d' ' -f1
            echo "$target"; compiler_version
            dpkg-query -W -f='${Package} ${Version}\n' "${KEY_PACKAGES[@]}"
          } | sha256sum | cut -c1-16)"
  cache="${XDG_CACHE_HOME:-$HOME/.cache}/gl-course-labs/$target-deps"
  mkdir -p "$cache"
  for d in "$cache" "$cache/.."; do
    if [ "$(stat -c %u "$d")" != "$(id -u)" ] || [ -n "$(find "$d" -maxdepth 0 -perm -o+w)" ]; then
      echo "$target-deps: refusing the cache folder $d: not owned by $(id -un), or writable by others" >&2
      exit 1
    fi
  done
  cache_entry="$cache/$key"
  link="$root/build-$target-deps"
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
# (package, folder) in SOURCES: the folder is the unpacked source, patches applied.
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
      { echo "$target-deps: apt-get source $pkg failed (is a deb-src entry for bookworm main reachable?)" >&2; exit 1; }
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
    { echo "$target-deps: configuring $name failed: see $deps/build-$name.log" >&2; exit 1; }
  cmake --build "$deps/build/$name" -j"$jobs" >>"$deps/build-$name.log" 2>&1 &&
    cmake --install "$deps/build/$name" >>"$deps/build-$name.log" 2>&1 ||
    { echo "$target-deps: building $name failed: see $deps/build-$name.log" >&2; exit 1; }
}
# libpng and libjpeg-turbo alike for both targets; GLFW and freeglut for Windows, zlib for the web
# (Windows links libz-mingw-w64-dev's).
if [ "$target" = web ]; then
  # Debian's zlib source (dfsg) lacks the win32/ files its CMakeLists.txt names: its library's
  # sources are compiled here, as its own Makefile does for a static libz.a.
  if [ -e "$prefix/lib/libz.a" ]; then say "zlib: already built"; else
    say "building zlib"
    mkdir -p "$deps/build/zlib" "$prefix/lib" "$prefix/include"
    for f in adler32 crc32 deflate infback inffast inflate inftrees trees zutil compress uncompr \
             gzclose gzlib gzread gzwrite; do
      emcc -O2 -DHAVE_UNISTD_H -DHAVE_STDARG_H -c "$src/zlib/$f.c" -o "$deps/build/zlib/$f.o" >>"$deps/build-zlib.log" 2>&1 ||
        fail "building zlib failed: see $deps/build-zlib.log"
    done
    emar rcs "$prefix/lib/libz.a" "$deps/build/zlib"/*.o
    cp "$src/zlib/zlib.h" "$src/zlib/zconf.h" "$prefix/include/"
  fi
  png_zlib=(-DZLIB_LIBRARY="$prefix/lib/libz.a" -DZLIB_INCLUDE_DIR="$prefix/include")
else
  cmake_build glfw "$src/glfw" lib/libglfw3.a -DBUILD_SHARED_LIBS=OFF -DGLFW_BUILD_EXAMPLES=OFF \
    -DGLFW_BUILD_TESTS=OFF -DGLFW_BUILD_DOCS=OFF
  png_zlib=()
fi
cmake_build libpng "$src/libpng" lib/libpng16.a -DPNG_SHARED=OFF -DPNG_STATIC=ON -DPNG_TESTS=OFF \
  -DPNG_EXECUTABLES=OFF -Dld-version-script=OFF "${png_zlib[@]}"
# Emscripten's CMake gets check_type_size wrong here (size_t "7" bytes, and jchuff.c stops): wasm32's
# sizes are given.
jpeg_sizes=()
[ "$target" = web ] && jpeg_sizes=(-DHAVE_SIZE_T=TRUE -DSIZE_T=4 -DHAVE_UNSIGNED_LONG=TRUE -DUNSIGNED_LONG=4)
cmake_build libjpeg "$src/libjpeg" lib/libjpeg.a -DENABLE_SHARED=OFF -DENABLE_STATIC=ON -DWITH_SIMD=OFF \
  -DWITH_TURBOJPEG=OFF "${jpeg_sizes[@]}"
if [ "$target" = windows ]; then
  # freeglut as a DLL: its header declares the functions dllimport unless FREEGLUT_STATIC is
  # defined, and the course's build line (`-lfreeglut -lopengl32 -lglu32`) defines nothing.
  cmake_build freeglut "$src/freeglut" lib/libfreeglut.dll.a -DFREEGLUT_BUILD_SHARED_LIBS=ON \
    -DFREEGLUT_BUILD_STATIC_LIBS=OFF -DFREEGLUT_BUILD_DEMOS=OFF -DINSTALL_PDB=OFF
fi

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
if [ "$target" = windows ]; then
  # freeglut's licence goes into the zip (scripts/package-windows.sh)
  mkdir -p "$prefix/share/doc/freeglut"
  cp "$src/freeglut/COPYING" "$prefix/share/doc/freeglut/COPYING"
fi
if [ -n "$cache_entry" ]; then
  # Only the prefix is kept: the sources and the build folders were only needed to make it.
  mv "$deps"/build-*.log "$prefix/" 2>/dev/null || true
  rm -rf "$deps/build" "$deps/src"
  manifest "$deps" >"$cache/$key.manifest.tmp" && mv "$cache/$key.manifest.tmp" "$deps/MANIFEST"
  ln -sfn "$cache_entry" "$link.tmp" && mv -T "$link.tmp" "$link"
fi
say "done: $prefix"
