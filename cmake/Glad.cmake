# Generates the OpenGL 3.3 core loader with glad 2 at build time. --reproducible makes glad use
# its packaged copy of the Khronos XML: nothing is downloaded. The output is a build product
# (never committed). KHR_debug is the one extension we load: it names failing GL calls in tests.
set(GLAD_OUT "${CMAKE_BINARY_DIR}/glad")
add_custom_command(
  OUTPUT "${GLAD_OUT}/src/gl.c" "${GLAD_OUT}/include/glad/gl.h"
  COMMAND "${GLAD_EXECUTABLE}" --quiet --api gl:core=3.3 --extensions GL_KHR_debug
          --out-path "${GLAD_OUT}" --reproducible c
  COMMENT "glad: generating the OpenGL 3.3 core loader"
  VERBATIM)
add_library(glad STATIC "${GLAD_OUT}/src/gl.c")
target_include_directories(glad SYSTEM PUBLIC "${GLAD_OUT}/include")
set_target_properties(glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
