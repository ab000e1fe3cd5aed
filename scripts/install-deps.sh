#!/usr/bin/env bash
# Installs the Debian 12 packages the lab suite needs. Idempotent: packages already present are
# skipped, so running it twice is cheap.
#   scripts/install-deps.sh          everything: build, test and grade (what CI and scripts/test.sh use)
#   scripts/install-deps.sh --run    what building and running a chapter needs (scripts/demo.sh): no
#                                    test tools, no browser, no clang, no Xvfb (issue 46)
#   scripts/install-deps.sh --grade  that and what grading needs: the sandbox (scripts/build-grader.sh)
# (as root, or with sudo available)
set -euo pipefail

# Building and running the chapters (and configuring the build: labgrade's libraries and GLUT's X11
# fonts are found at configure time).
RUN_PACKAGES=(
  build-essential cmake pkg-config python3
  libglfw3-dev            # window backend
  libosmesa6-dev          # headless backend (core 3.3); optional (LAB_WITH_OSMESA)
  libegl-dev libegl-mesa0 libgl1-mesa-dri   # headless EGL (surfaceless / device)
  libopengl-dev           # GLVND's libOpenGL: the twin's and GLU's calls, labgrade's GLUT
  libglu1-mesa-dev        # GLU: the legacy twin's quadrics and gluOrtho2D
  libglm-dev              # vector / matrix maths
  libjpeg62-turbo-dev libpng-dev            # PNG (with text metadata) and JPEG files
  libimgui-dev            # Dear ImGui with the GLFW + OpenGL 3 backends
  libcli11-dev            # command line
  libtomlplusplus-dev     # labgrade: the instructor's assignment files (TOML)
  nlohmann-json3-dev      # JSON: --json answers, labgrade's reports
  nettle-dev              # labgrade: SHA-256 of the source a picture came from
  python3-glad            # glad 2: generates the GL 3.3 core loader at build time
  freeglut3-dev           # the headers exported and students' freeglut programs compile against
  xfonts-base xfonts-75dpi   # the X11 fonts labgrade's GLUT draws GLUT's bitmap fonts from
  gettext                 # msgfmt compiles po/ro.po into the programs; xgettext checks the template
  fonts-dejavu-core       # DejaVu Sans, built into the programs: labels and panel in Romanian (ă â î ș ț)
)
# Building faster, testing and grading (CI, scripts/test.sh).
TEST_PACKAGES=(
  ccache lld              # faster builds: every build compiles through ccache, links with lld (issue 45)
  openimageio-tools       # oiiotool / idiff: the tests' odd image files, the benchmark
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth              # real windows for window-mode tests
  chromium                # headless screenshot of the grading report (browser test)
  bubblewrap              # labgrade run: the sandbox students' programs are built and run in
  libx11-dev              # ctest/export/xcapture.c reads a freeglut window back from Xvfb
  clang libclang-rt-14-dev   # bench/fuzz.sh: libFuzzer targets (fuzz/)
)
# Grading a class (labgrade, scripts/build-grader.sh): the chapters and the sandbox.
GRADE_PACKAGES=(bubblewrap ccache lld)
case "${1:-}" in
  --run) PACKAGES=("${RUN_PACKAGES[@]}") ;;
  --grade) PACKAGES=("${RUN_PACKAGES[@]}" "${GRADE_PACKAGES[@]}") ;;
  "") PACKAGES=("${RUN_PACKAGES[@]}" "${TEST_PACKAGES[@]}") ;;
  *) echo "install-deps: unknown option '$1' (allowed: --run, --grade, or nothing for everything)" >&2; exit 2 ;;
esac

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
