# common/ by concern, one target each; a target links only what its concern needs.
#
#   math/   lab::math     the course's GL-free mathematics (2.1 geometry, 2.2 rasterization,
#                         primitive assembly, GLU's quadrics, formula 5.1, texture rules,
#                         Bézier evaluation, chapter 3's projective space, matrices and
#                         quaternions, chapter 4's viewing and projections, chapter 6's
#                         blending and fog): GLM and lab::i18n only
#   image/  lab::compare  image files, the comparator, JSON (nlohmann), texture files: the grader's core, no GL
#   ff/     lab::model    the fixed-function model, its walk, the builder and the printer: GL-free
#           lab::ff       its two GL emitters: the modern renderer (core profile) and the legacy twin
#   gl/     lab::gl       contexts (window, OSMesa, EGL, the twin's compatibility context), glad,
#                         programs, buffers, framebuffers
#   app/    lab::common   scenes, parameters, keys, the command line, the window loop, screenshots
#   kit/    lab::kit      the base every scene is written on (KitScene: the frame in the course's
#                         calls, labels and views in design units, the orbit camera, probes) and
#                         the 3D chapters' pieces (camera, axes, cube, markers, grid): GL-free

add_library(lab_math STATIC
  math/geometry.cpp math/raster.cpp math/assembly.cpp math/quadric.cpp math/lighting.cpp math/evaluator.cpp
  math/texture.cpp math/projective.cpp math/quaternion.cpp math/viewing.cpp math/blend.cpp math/conic.cpp)
add_library(lab::math ALIAS lab_math)
target_include_directories(lab_math PUBLIC "${CMAKE_SOURCE_DIR}")
target_compile_options(lab_math PRIVATE -Wall -Wextra)
target_link_libraries(lab_math PUBLIC glm::glm lab::i18n)

add_library(lab_compare STATIC image/compare.cpp image/image.cpp image/files.cpp image/texture_file.cpp)
add_library(lab::compare ALIAS lab_compare)
target_include_directories(lab_compare PUBLIC "${CMAKE_SOURCE_DIR}")
target_compile_options(lab_compare PRIVATE -Wall -Wextra)
target_link_libraries(lab_compare PUBLIC lab::math lab::i18n Threads::Threads nlohmann_json::nlohmann_json PRIVATE PNG::PNG JPEG::JPEG)

add_library(lab_model STATIC ff/model.cpp ff/builder.cpp ff/walk.cpp ff/print.cpp ff/evaluate.cpp ff/procedures.cpp)
add_library(lab::model ALIAS lab_model)
target_compile_options(lab_model PRIVATE -Wall -Wextra)
target_link_libraries(lab_model PUBLIC lab::math)

# Headless contexts: EGL and OSMesa on Linux; a hidden GLFW window on Windows (context_hidden.cpp);
# a WebGL 2 context on the page's canvas in a browser (context_web.cpp).
if(EMSCRIPTEN)
  add_library(lab_gl STATIC gl/gpu.cpp gl/context_web.cpp gl/context_window.cpp)
elseif(WIN32)
  add_library(lab_gl STATIC gl/gpu.cpp gl/context_hidden.cpp gl/context_window.cpp gl/twin_framebuffer.cpp)
else()
  add_library(lab_gl STATIC gl/gpu.cpp gl/context_headless.cpp gl/context_window.cpp gl/twin_framebuffer.cpp)
endif()
if(LAB_EMBED_SHADERS)
  file(GLOB_RECURSE _shaders CONFIGURE_DEPENDS "${LAB_SHADER_ROOT}/*")
  set(_embedded "${CMAKE_BINARY_DIR}/generated/shaders_embedded.cpp")
  add_custom_command(OUTPUT "${_embedded}"
    COMMAND "${CMAKE_COMMAND}" -DROOT=${LAB_SHADER_ROOT} -DOUT=${_embedded} -P "${CMAKE_SOURCE_DIR}/cmake/EmbedShaders.cmake"
    DEPENDS ${_shaders} "${CMAKE_SOURCE_DIR}/cmake/EmbedShaders.cmake"
    COMMENT "Compiling shaders/ into the programs" VERBATIM)
  target_sources(lab_gl PRIVATE "${_embedded}")
  target_compile_definitions(lab_gl PRIVATE LAB_EMBED_SHADERS=1)
endif()
add_library(lab::gl ALIAS lab_gl)
target_include_directories(lab_gl PUBLIC "${CMAKE_SOURCE_DIR}")
target_compile_definitions(lab_gl PRIVATE LAB_SHADER_ROOT_DEFAULT="${LAB_SHADER_ROOT}")
target_compile_options(lab_gl PRIVATE -Wall -Wextra)
# lab::compare: u8path (image/files.hpp) for the shader files' names.
target_link_libraries(lab_gl PUBLIC glm::glm PRIVATE lab::compare glfw PkgConfig::EGL PkgConfig::IMGUI ${CMAKE_DL_LIBS})
if(NOT EMSCRIPTEN)  # the GL loader; WebGL 2's calls are Emscripten's own
  target_link_libraries(lab_gl PUBLIC glad)
endif()
if(LAB_HAVE_OSMESA)
  # Its header only: context_headless.cpp opens libOSMesa with dlopen when an OSMesa context is
  # asked for (linked, its LLVM cost every process 60 ms at start).
  target_compile_definitions(lab_gl PRIVATE LAB_HAVE_OSMESA=1)
  target_include_directories(lab_gl SYSTEM PRIVATE $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_INCLUDE_DIRECTORIES>)
endif()
# Debian's libimgui puts the GLFW / OpenGL 3 backend headers in imgui/backends/.
target_include_directories(lab_gl SYSTEM PRIVATE "${IMGUI_INCLUDEDIR}/backends")

# A browser has no fixed-function GL: there the twin is legacy_web.cpp, which says so.
if(EMSCRIPTEN)
  add_library(lab_ff STATIC ff/modern.cpp ff/modern_programs.cpp ff/modern_assembly.cpp ff/legacy_web.cpp)
else()
  add_library(lab_ff STATIC ff/modern.cpp ff/modern_programs.cpp ff/modern_assembly.cpp ff/legacy.cpp)
endif()
add_library(lab::ff ALIAS lab_ff)
# The legacy twin's emitter is fixed-function code: <GL/gl.h> and <GL/glu.h>, never glad.
set_source_files_properties(ff/legacy.cpp PROPERTIES COMPILE_DEFINITIONS LAB_LEGACY_TU=1)
target_compile_options(lab_ff PRIVATE -Wall -Wextra)
# The twin's gl* calls, and GLU's: GLVND's libOpenGL, which dispatches to the current context
# (the twin's EGL compatibility context, or a window's).
target_link_libraries(lab_ff PUBLIC lab::model lab::gl PkgConfig::OPENGL PkgConfig::GLU)

# The students' language (issue 32): po/ro.po compiled by msgfmt (checked: a malformed entry
# fails the build) into a .mo that is built into every program as bytes.
find_program(LAB_MSGFMT msgfmt)
if(NOT LAB_MSGFMT)
  message(FATAL_ERROR "msgfmt not found: install Debian's gettext package (scripts/install-deps.sh does)")
endif()
set(_mo "${CMAKE_BINARY_DIR}/po/ro.mo")
set(_catalogue "${CMAKE_BINARY_DIR}/generated/ro_catalogue.cpp")
add_custom_command(OUTPUT "${_mo}"
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${CMAKE_BINARY_DIR}/po"
  COMMAND "${LAB_MSGFMT}" --check -o "${_mo}" "${CMAKE_SOURCE_DIR}/po/ro.po"
  DEPENDS "${CMAKE_SOURCE_DIR}/po/ro.po" COMMENT "msgfmt po/ro.po")
add_custom_command(OUTPUT "${_catalogue}"
  COMMAND "${CMAKE_COMMAND}" -DIN=${_mo} -DNAME=kRomanianMo -DWHAT=po/ro.po -DOUT=${_catalogue} -P "${CMAKE_SOURCE_DIR}/cmake/EmbedBytes.cmake"
  DEPENDS "${_mo}" "${CMAKE_SOURCE_DIR}/cmake/EmbedBytes.cmake" COMMENT "the Romanian catalogue, built in")
add_library(lab_i18n STATIC i18n/i18n.cpp "${_catalogue}")
add_library(lab::i18n ALIAS lab_i18n)
target_compile_options(lab_i18n PRIVATE -Wall -Wextra)
target_include_directories(lab_i18n PUBLIC "${CMAKE_SOURCE_DIR}")

# The labels' and the panel's fonts in Romanian (issue 32): ImGui's built-in ProggyClean has no
# ă â î ș ț; DejaVu Sans (Debian fonts-dejavu-core, its licence allows embedding; the Windows zip carries it)
# has them all, and is built into every program, the Windows build's too; and its monospace sibling,
# DejaVu Sans Mono, for the lines whose columns must line up (a code listing, a matrix's rows, the
# panel's code view): ProggyClean, the English font, is monospace; DejaVu Sans is not.
# lab_embed_font(OUT FILE NAME): FILE from fonts-dejavu-core as the C++ array lab::NAME, in OUT.
function(lab_embed_font out file name)
  find_file(_path_${name} ${file} PATHS /usr/share/fonts/truetype/dejavu NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
  if(NOT _path_${name})
    message(FATAL_ERROR "${file} not found in /usr/share/fonts/truetype/dejavu: install Debian's fonts-dejavu-core package (scripts/install-deps.sh does)")
  endif()
  add_custom_command(OUTPUT "${out}"
    COMMAND "${CMAKE_COMMAND}" -DIN=${_path_${name}} -DNAME=${name} -DWHAT=${file} -DOUT=${out} -P "${CMAKE_SOURCE_DIR}/cmake/EmbedBytes.cmake"
    DEPENDS "${_path_${name}}" "${CMAKE_SOURCE_DIR}/cmake/EmbedBytes.cmake" COMMENT "${file}, built in")
endfunction()
set(_font "${CMAKE_BINARY_DIR}/generated/unicode_font.cpp")
set(_mono "${CMAKE_BINARY_DIR}/generated/unicode_mono_font.cpp")
lab_embed_font("${_font}" DejaVuSans.ttf kUnicodeFont)
lab_embed_font("${_mono}" DejaVuSansMono.ttf kUnicodeMonoFont)

add_library(lab_common STATIC app/app.cpp app/cli.cpp app/window_loop.cpp app/params.cpp app/text.cpp app/platform.cpp app/glossary.cpp "${_font}" "${_mono}")
add_library(lab::common ALIAS lab_common)
target_compile_definitions(lab_common PRIVATE LAB_PROJECT_VERSION="${PROJECT_VERSION}")
target_compile_options(lab_common PRIVATE -Wall -Wextra)
target_link_libraries(lab_common
  PUBLIC lab::ff lab::compare lab::i18n Threads::Threads
  PRIVATE glfw PkgConfig::IMGUI CLI11::CLI11)
target_include_directories(lab_common SYSTEM PRIVATE "${IMGUI_INCLUDEDIR}/backends")
if(WIN32)
  target_link_libraries(lab_common PRIVATE shell32)  # CommandLineToArgvW (app/platform.cpp)
endif()

add_library(lab_kit STATIC kit/kit.cpp)
add_library(lab::kit ALIAS lab_kit)
target_compile_options(lab_kit PRIVATE -Wall -Wextra)
target_link_libraries(lab_kit PUBLIC lab::common)

if(NOT WIN32 AND NOT EMSCRIPTEN)  # labgrade is a Linux program
  # labgrade's GLUT (glut/labglut.c): what a student's freeglut program is linked with when
  # `labgrade run` grades it, over an EGL context with no display. A static library in build/lib/,
  # where labgrade finds it (bin/../lib); compiled against freeglut's header for the real signatures.
  # GLUT's bitmap fonts, read from the X11 fonts at build time (cmake/Deps.cmake finds them).
  set(_fonts_files "")
  foreach(_spec IN LISTS LAB_GLUT_FONTS)
    string(REGEX REPLACE "^[^=]+=" "" _paths "${_spec}")
    string(REPLACE "," ";" _paths "${_paths}")
    list(APPEND _fonts_files ${_paths})
  endforeach()
  add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/glut/labglut_fonts.h"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/glut"
    COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/glut/labglut_fonts.py"
            "${CMAKE_CURRENT_BINARY_DIR}/glut/labglut_fonts.h" ${LAB_GLUT_FONTS}
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/glut/labglut_fonts.py" ${_fonts_files}
    COMMENT "labglut: GLUT's bitmap fonts from the X11 fonts" VERBATIM)
  # GLUT's stroke fonts, read at build time from this machine's freeglut library (glut/labglut_strokes.c).
  add_executable(labglut_strokes glut/labglut_strokes.c)
  set_target_properties(labglut_strokes PROPERTIES C_STANDARD 99 RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/glut")
  target_link_libraries(labglut_strokes PRIVATE ${CMAKE_DL_LIBS})
  add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/glut/labglut_strokes.h"
    COMMAND labglut_strokes "${CMAKE_CURRENT_BINARY_DIR}/glut/labglut_strokes.h"
    DEPENDS labglut_strokes COMMENT "labglut: GLUT's stroke fonts from freeglut's library" VERBATIM)
  add_library(labglut STATIC glut/labglut.c glut/labglut_shapes.c glut/labglut_teapot.c glut/labglut_fonts.c
                             "${CMAKE_CURRENT_BINARY_DIR}/glut/labglut_fonts.h" "${CMAKE_CURRENT_BINARY_DIR}/glut/labglut_strokes.h")
  target_include_directories(labglut PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/glut")
  set_target_properties(labglut PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON
    ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
  # Never instrumented (a sanitizer build's flags): students' programs link it without a sanitizer.
  target_compile_options(labglut PRIVATE -Wall -Wextra -Werror -fno-sanitize=all)
endif()
