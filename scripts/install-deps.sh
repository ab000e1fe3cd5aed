#!/usr/bin/env bash
# Installs every Debian 12 package the lab suite needs to build, test and grade.
# Idempotent: packages already present are skipped, so running it twice is cheap.
# Usage: scripts/install-deps.sh            (as root, or with sudo available)
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config python3
  ccache lld              # faster builds: every build compiles through ccache, links with lld (issue 45)
  libglfw3-dev            # window backend
  libosmesa6-dev          # headless backend (core 3.3); optional (LAB_WITH_OSMESA)
  libegl-dev libegl-mesa0 libgl1-mesa-dri   # headless EGL (surfaceless / device)
  libopengl-dev           # GLVND's libOpenGL: the twin's and GLU's calls, labgrade's GLUT
  libglu1-mesa-dev        # GLU: the legacy twin's quadrics and gluOrtho2D
  libglm-dev              # vector / matrix maths
  libjpeg62-turbo-dev libpng-dev            # PNG (with text metadata) and JPEG files
  openimageio-tools       # oiiotool / idiff: the tests' odd image files, the benchmark
  libimgui-dev            # Dear ImGui with the GLFW + OpenGL 3 backends
  libcli11-dev            # command line
  libtomlplusplus-dev     # labgrade: the instructor's assignment files (TOML)
  nlohmann-json3-dev      # JSON: --json answers, labgrade's reports
  nettle-dev              # labgrade: SHA-256 of the source a picture came from
  python3-glad            # glad 2: generates the GL 3.3 core loader at build time
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth              # real windows for window-mode tests
  chromium                # headless screenshot of the grading report (browser test)
  freeglut3-dev           # the headers exported and students' freeglut programs compile against
  bubblewrap              # labgrade run: the sandbox students' programs are built and run in
  libx11-dev              # ctest/export/xcapture.c reads a freeglut window back from Xvfb
  xfonts-base xfonts-75dpi   # the X11 fonts labgrade's GLUT draws GLUT's bitmap fonts from
  gettext                 # msgfmt compiles po/ro.po into the programs; xgettext checks the template
  fonts-dejavu-core       # DejaVu Sans, built into the programs: labels and panel in Romanian (ă â î ș ț)
  clang libclang-rt-14-dev   # bench/fuzz.sh: libFuzzer targets (fuzz/)
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
