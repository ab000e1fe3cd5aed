# Finds every packaged dependency the CMake way. A missing one stops configure with a message
# that names the Debian 12 package to install (scripts/install-deps.sh installs them all).

function(lab_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "${what} not found: install the Debian package '${package}' "
                        "(or run scripts/install-deps.sh, which installs every dependency)")
  endif()
endfunction()

find_package(PkgConfig QUIET)
lab_require(PKG_CONFIG_FOUND "pkg-config" "pkg-config")

find_package(glfw3 3.3 QUIET)
lab_require(glfw3_FOUND "GLFW 3" "libglfw3-dev")

# OSMesa is optional (LAB_HAVE_OSMESA): without it, EGL carries the headless renders and the
# legacy twins, whose fixed-function calls then go through GLVND's libOpenGL to the EGL context.
set(LAB_HAVE_OSMESA OFF)
if(LAB_WITH_OSMESA)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
  if(OSMESA_FOUND)
    set(LAB_HAVE_OSMESA ON)
  else()
    message(STATUS "OSMesa not found (Debian package libosmesa6-dev; Mesa 25.1 and later have none): "
                   "building without it, EGL carries the headless renders and the legacy twins")
  endif()
else()
  message(STATUS "LAB_WITH_OSMESA=OFF: EGL carries the headless renders and the legacy twins")
endif()
pkg_check_modules(OPENGL QUIET IMPORTED_TARGET opengl)
lab_require(OPENGL_FOUND "libOpenGL (GLVND)" "libopengl-dev")

pkg_check_modules(EGL QUIET IMPORTED_TARGET egl)
lab_require(EGL_FOUND "EGL" "libegl-dev")

pkg_check_modules(GLU QUIET IMPORTED_TARGET glu)
lab_require(GLU_FOUND "GLU" "libglu1-mesa-dev")

find_package(glm QUIET CONFIG)
lab_require(glm_FOUND "GLM" "libglm-dev")

# Image files through libpng and libjpeg directly: linking OpenImageIO brought ~250 shared
# libraries into every program (0.4 s of dynamic loading per start, measured; README). Its
# command-line tools (openimageio-tools) still make the tests' odd files.
find_package(PNG QUIET)
lab_require(PNG_FOUND "libpng" "libpng-dev")
find_package(JPEG QUIET)
lab_require(JPEG_FOUND "libjpeg" "libjpeg62-turbo-dev")

pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
lab_require(IMGUI_FOUND "Dear ImGui" "libimgui-dev")

find_package(CLI11 QUIET CONFIG)
lab_require(CLI11_FOUND "CLI11" "libcli11-dev")

find_package(tomlplusplus QUIET CONFIG)
lab_require(tomlplusplus_FOUND "toml++ (labgrade's assignment files)" "libtomlplusplus-dev")
find_package(nlohmann_json QUIET CONFIG)
lab_require(nlohmann_json_FOUND "nlohmann-json (the JSON of answers and reports)" "nlohmann-json3-dev")

pkg_check_modules(NETTLE QUIET IMPORTED_TARGET nettle)
lab_require(NETTLE_FOUND "nettle (labgrade's SHA-256 of a source)" "nettle-dev")

find_package(Threads REQUIRED)

find_program(GLAD_EXECUTABLE glad)
lab_require(GLAD_EXECUTABLE "glad 2 (the GL loader generator)" "python3-glad")

if(LAB_BUILD_TESTS)
  find_package(GTest QUIET)
  lab_require(GTest_FOUND "GoogleTest" "libgtest-dev")
endif()
if(LAB_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  lab_require(benchmark_FOUND "Google Benchmark" "libbenchmark-dev")
endif()

# labgrade's GLUT draws GLUT's bitmap fonts from the X11 fonts GLUT's were made from
# (common/glut/labglut_fonts.py): misc-fixed 8x13 and 9x15, Adobe Helvetica and Times at 75 dpi.
if(NOT WIN32)
  # Debian's python3 (install-deps.sh) where it is there: the build and the tests use its standard
  # library only, and it starts in 20 ms where a version manager's shim found first on PATH (pyenv's)
  # takes 250 ms, paid by about 150 tests and the Python scripts they start.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the build and the tests run (Debian's by default)")
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(LAB_GLUT_FONTS "")
  foreach(_font "fixed_8x13=misc/8x13" "fixed_9x15=misc/9x15" "helvetica_10=75dpi/helvR10" "helvetica_12=75dpi/helvR12"
                "helvetica_18=75dpi/helvR18" "times_roman_10=75dpi/timR10" "times_roman_24=75dpi/timR24")
    string(REGEX REPLACE "^([^=]+)=(.*)$" "\\1;\\2" _parts "${_font}")
    list(GET _parts 0 _name)
    list(GET _parts 1 _file)
    if(_file MATCHES "^misc/")
      set(_package "xfonts-base")
    else()
      set(_package "xfonts-75dpi")
    endif()
    get_filename_component(_base "${_file}" NAME)
    get_filename_component(_dir "${_file}" DIRECTORY)
    find_file(LAB_FONT_${_name} "${_base}-ISO8859-1.pcf.gz" PATHS "/usr/share/fonts/X11/${_dir}" NO_DEFAULT_PATH)
    lab_require(LAB_FONT_${_name} "The X11 font ${_base} (GLUT's bitmap font ${_name})" "${_package}")
    set(_spec "${_name}=${LAB_FONT_${_name}}")
    if(_package STREQUAL "xfonts-75dpi")  # the ISO 10646 edition: the quotes and minus GLUT's fonts draw
      find_file(LAB_FONT_${_name}_UNICODE "${_base}.pcf.gz" PATHS "/usr/share/fonts/X11/${_dir}" NO_DEFAULT_PATH)
      lab_require(LAB_FONT_${_name}_UNICODE "The X11 font ${_base} (ISO 10646)" "${_package}")
      string(APPEND _spec ",${LAB_FONT_${_name}_UNICODE}")
    endif()
    list(APPEND LAB_GLUT_FONTS "${_spec}")
  endforeach()
endif()
