cmake_minimum_required(VERSION 3.20)
project(gl_course_labs VERSION 0.1.0 LANGUAGES C CXX)

# A course lab suite: one executable per chapter of the course, all built on common/.
option(LAB_BUILD_TESTS "Build unit tests and register the CTest suite" ON)
option(LAB_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Mesa 25.1 removed OSMesa. OFF (or OSMesa not found) builds the same suite on EGL alone: EGL is
# the headless backend and the legacy twins draw in an EGL compatibility-profile context.
option(LAB_WITH_OSMESA "Use OSMesa for headless renders and the legacy twins (where Mesa still has it)" ON)
# The Windows build (cmake --preset windows, MinGW-w64): the nine chapters alone, with their
# shaders compiled in; labgrade, the tests and the benchmarks are Linux programs (README).
# The web build (cmake --preset web, Emscripten) likewise: the chapters, as WebAssembly.
if(WIN32 OR EMSCRIPTEN)
  set(LAB_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(LAB_BUILD_BENCHMARKS OFF CACHE BOOL "" FORCE)
  set(LAB_WITH_OSMESA OFF CACHE BOOL "" FORCE)
endif()
if(WIN32)
  add_compile_definitions(_USE_MATH_DEFINES)  # M_PI in MinGW's <cmath> (strict C++17)
endif()
if(WIN32 OR EMSCRIPTEN)
  set(_embed ON)
else()
  set(_embed OFF)
endif()
option(LAB_EMBED_SHADERS "Compile shaders/ into the programs (else they read the source tree's)" ${_embed})

set(CMAKE_CXX_STANDARD 17)
# build/compile_commands.json: for editors (clangd), and for template.new_scene, which compiles a
# scene made by scripts/new-scene.sh with its chapter's own flags.
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

# Faster rebuilds (CI's fresh clones above all): ccache where it is installed (scripts/install-deps.sh
# installs it), for every build, the MinGW one included; the same sources in build/ and
# build-no-osmesa/ compile once (cmake/ccache-launcher.sh). -DLAB_CCACHE=OFF turns it off.
find_program(LAB_CCACHE_PROGRAM ccache)
option(LAB_CCACHE "Compile through ccache when it is installed" ON)
if(LAB_CCACHE AND LAB_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER "${CMAKE_SOURCE_DIR}/cmake/ccache-launcher.sh")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CMAKE_SOURCE_DIR}/cmake/ccache-launcher.sh")
endif()
# LLVM's lld links the Linux programs where it is installed (a test binary links in about a third of
# GNU ld's time); -DLAB_LLD=OFF keeps the default linker.
find_program(LAB_LLD_PROGRAM ld.lld)
option(LAB_LLD "Link with lld when it is installed" ON)
if(LAB_LLD AND LAB_LLD_PROGRAM AND NOT WIN32 AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_link_options(-fuse-ld=lld)
endif()

if(EMSCRIPTEN)
  include(cmake/DepsWeb.cmake)
elseif(WIN32)
  include(cmake/DepsWindows.cmake)
else()
  include(cmake/Deps.cmake)
endif()
if(NOT EMSCRIPTEN)  # WebGL 2's calls are Emscripten's own (<GLES3/gl3.h>), not loaded
  include(cmake/Glad.cmake)
endif()
include(cmake/AddLab.cmake)

# Where the programs find their shaders: configured at build time, overridable at run time by
# LAB_SHADER_DIR. Never relative to the working directory.
set(LAB_SHADER_ROOT "${CMAKE_SOURCE_DIR}/shaders")
set(LAB_REFERENCE_ROOT "${CMAKE_SOURCE_DIR}/reference_images")

add_subdirectory(common)
# `cmake --install build --prefix DIR`: DIR/bin/<chapter> and DIR/bin/labgrade run from anywhere;
# the chapters read DIR/share/gl-course-labs/shaders (found beside the program, common/gl/gpu.cpp).
if(NOT LAB_EMBED_SHADERS)
  install(DIRECTORY "${LAB_SHADER_ROOT}/" DESTINATION share/gl-course-labs/shaders)
endif()
if(NOT WIN32 AND NOT EMSCRIPTEN)
  add_subdirectory(tools)
endif()

if(LAB_BUILD_TESTS)
  enable_testing()
endif()

# The chapters. Each is one add_lab() call in labs/<chapter>/CMakeLists.txt.
add_subdirectory(labs/primitives)
add_subdirectory(labs/transforms)
add_subdirectory(labs/viewing)
add_subdirectory(labs/blending)
add_subdirectory(labs/fog)
add_subdirectory(labs/lighting)
add_subdirectory(labs/textures)
add_subdirectory(labs/quadrics)
add_subdirectory(labs/bezier)

if(LAB_BUILD_TESTS)
  # The template a new scene starts from (scripts/new-scene.sh), built so that it always compiles.
  add_subdirectory(labs/_template)
  add_subdirectory(ctest)
  add_subdirectory(fuzz)
endif()
if(LAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Every scene rendered into one gallery page: build/gallery/gallery.html (scripts/gallery.sh).
add_custom_target(gallery
  COMMAND "${CMAKE_SOURCE_DIR}/scripts/gallery.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_BINARY_DIR}/gallery"
  DEPENDS ${LAB_CHAPTERS}
  USES_TERMINAL
  COMMENT "Rendering every scene into build/gallery/gallery.html")

# Regenerates reference images on purpose (never done by a test run); see README.
add_custom_target(update-references
  COMMAND "${CMAKE_SOURCE_DIR}/tools/update-references.sh" "${CMAKE_BINARY_DIR}" ${LAB_CHAPTERS}
  USES_TERMINAL
  COMMENT "Regenerating reference images (proven against the legacy twins)")
