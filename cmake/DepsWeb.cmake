# The web build's dependencies (cmake --preset web, Emscripten): what `scripts/deps.sh web` built
# from Debian's source packages into LAB_WEB_PREFIX, under the target names cmake/Deps.cmake gives
# the Linux build, so common/ and labs/ link the same names on every platform.
if(NOT LAB_WEB_PREFIX OR NOT EXISTS "${LAB_WEB_PREFIX}/lib/libpng16.a")
  message(FATAL_ERROR "the web dependencies are not built: run scripts/deps.sh web "
                      "(LAB_WEB_PREFIX='${LAB_WEB_PREFIX}')")
endif()
set(_p "${LAB_WEB_PREFIX}")
set(LAB_HAVE_OSMESA OFF)

# GLFW 3 is Emscripten's own (library_glfw.js, over the page's canvas); WebGL 2 is the GL.
add_library(glfw INTERFACE IMPORTED)
set_target_properties(glfw PROPERTIES INTERFACE_LINK_OPTIONS "-sUSE_GLFW=3")
# No fixed-function GL, GLU or EGL in a browser: the legacy twin is not built (common/ff/legacy_web.cpp).
add_library(PkgConfig::OPENGL INTERFACE IMPORTED)
add_library(PkgConfig::GLU INTERFACE IMPORTED)
add_library(PkgConfig::EGL INTERFACE IMPORTED)
# No threads: the chapters never start one (labgrade's parallel loops are not built for the web).
add_library(Threads::Threads INTERFACE IMPORTED)

# Header-only libraries, copied from their Debian -dev packages.
foreach(_t glm::glm CLI11::CLI11 nlohmann_json::nlohmann_json)
  add_library(${_t} INTERFACE IMPORTED)
  set_target_properties(${_t} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_p}/include")
endforeach()

# zlib, libpng and libjpeg-turbo, static, built from Debian's sources with Emscripten.
add_library(ZLIB::ZLIB STATIC IMPORTED)
set_target_properties(ZLIB::ZLIB PROPERTIES IMPORTED_LOCATION "${_p}/lib/libz.a" INTERFACE_INCLUDE_DIRECTORIES "${_p}/include")
add_library(PNG::PNG STATIC IMPORTED)
set_target_properties(PNG::PNG PROPERTIES IMPORTED_LOCATION "${_p}/lib/libpng16.a"
  INTERFACE_INCLUDE_DIRECTORIES "${_p}/include" INTERFACE_LINK_LIBRARIES ZLIB::ZLIB)
add_library(JPEG::JPEG STATIC IMPORTED)
set_target_properties(JPEG::JPEG PROPERTIES IMPORTED_LOCATION "${_p}/lib/libjpeg.a" INTERFACE_INCLUDE_DIRECTORIES "${_p}/include")

# Dear ImGui 1.86 (Debian's source) with its GLFW and OpenGL 3 backends, compiled here.
include("${CMAKE_CURRENT_LIST_DIR}/ImGuiFromSource.cmake")
lab_imgui_from_source("${_p}")

# Every program: C++ exceptions caught (Emscripten's default aborts at the first throw, and a bad
# value's one-line error is an exception); WebGL 2 only; memory that grows with the scene; main run
# by the page (common/web/chapter.html) with the query as its command line, the screenshot read
# back from Emscripten's in-memory file system; Node too (scripts/package-web.sh lists the scenes
# for the index with it). The objects are compiled at -O3; the link at -O1 (wasm-opt's -O3 took
# 14 s a chapter for a wasm 5 % smaller; -O1: 1.5 s).
add_compile_options(-fexceptions)
add_link_options(-O1 -fexceptions -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1
  -sINVOKE_RUN=0 -sEXIT_RUNTIME=0 "-sEXPORTED_RUNTIME_METHODS=['callMain','FS']" -sENVIRONMENT=web,node)
