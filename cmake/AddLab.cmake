# add_lab(<chapter> SOURCES ...)
#
# Creates the chapter's executable in <build>/bin/<chapter> and registers its tests:
# every scene rendered headless (osmesa where built, egl, softpipe, legacy twin, a window under Xvfb) and
# compared with reference_images/<chapter>/<scene>.png. The per-scene tests are discovered when
# ctest runs, from `<chapter> --list-scenes`, so adding a scene needs no CMake change.
set(LAB_CHAPTERS "" CACHE INTERNAL "chapters built")

function(add_lab chapter)
  cmake_parse_arguments(LAB "" "" "SOURCES" ${ARGN})
  # Everything but main.cpp goes into <chapter>_scenes, which the tests link too (the CPU
  # probes build a scene's description without running the program).
  set(_scene_sources ${LAB_SOURCES})
  list(REMOVE_ITEM _scene_sources main.cpp)
  # Scenes and exercises register themselves from static constructors, and same-section scenes
  # keep the order they registered in. GCC on Linux runs constructors in link order; MinGW runs
  # them in reverse: the Windows build links the files in reverse, so both list the same order
  # (the windows tests compare --list-scenes and --exercise all with the Linux build's).
  if(WIN32)
    list(REVERSE _scene_sources)
  endif()
  add_library(${chapter}_scenes OBJECT ${_scene_sources})
  target_link_libraries(${chapter}_scenes PUBLIC lab::kit)
  target_compile_options(${chapter}_scenes PRIVATE -Wall -Wextra)
  add_executable(${chapter} main.cpp)
  target_link_libraries(${chapter} PRIVATE ${chapter}_scenes lab::common)
  target_compile_definitions(${chapter} PRIVATE LAB_CHAPTER_NAME="${chapter}")
  set(LAB_CHAPTERS ${LAB_CHAPTERS} ${chapter} CACHE INTERNAL "chapters built")
  install(TARGETS ${chapter} RUNTIME DESTINATION bin)  # cmake --install build --prefix DIR

  if(LAB_BUILD_TESTS)
    set(script "${CMAKE_CURRENT_BINARY_DIR}/${chapter}_image_tests.cmake")
    file(WRITE "${script}"
      "set(LAB_CHAPTER ${chapter})\n"
      "set(LAB_EXE \"$<TARGET_FILE:${chapter}>\")\n")
    file(GENERATE OUTPUT "${script}.gen" INPUT "${script}")
    file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/${chapter}_include.cmake"
      "cmake_policy(VERSION 3.20)\n"
      "include(\"${script}.gen\")\n"
      "set(LAB_GRADE \"${CMAKE_BINARY_DIR}/bin/labgrade\")\n"
      "set(LAB_REFS \"${LAB_REFERENCE_ROOT}\")\n"
      "set(LAB_OUT \"${CMAKE_BINARY_DIR}/test-output\")\n"
      "set(LAB_SOURCE_DIR \"${CMAKE_SOURCE_DIR}\")\n"
      "set(LAB_CMAKE \"${CMAKE_COMMAND}\")\n"
      "set(LAB_HAVE_OSMESA ${LAB_HAVE_OSMESA})\n"
      "include(\"${CMAKE_SOURCE_DIR}/cmake/LabImageTests.cmake\")\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
      "${CMAKE_CURRENT_BINARY_DIR}/${chapter}_include.cmake")
  endif()
endfunction()
