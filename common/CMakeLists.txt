# The comparator alone (labgrade and tests link it without the GL framework).
add_library(lab_compare STATIC compare.cpp image.cpp json.cpp)
add_library(lab::compare ALIAS lab_compare)
target_include_directories(lab_compare PUBLIC "${CMAKE_SOURCE_DIR}")
target_compile_options(lab_compare PRIVATE -Wall -Wextra)
target_link_libraries(lab_compare PUBLIC OpenImageIO::OpenImageIO Threads::Threads)

# lab::common — the framework (contexts, scenes, CLI, screenshots), the comparator, and the
# course's algorithms as plain functions (geometry, rasterization).
add_library(lab_common STATIC
  app.cpp window_loop.cpp params.cpp text.cpp gpu.cpp
  context_headless.cpp context_window.cpp
  draw2d.cpp geometry.cpp raster.cpp)
add_library(lab::common ALIAS lab_common)
target_include_directories(lab_common PUBLIC "${CMAKE_SOURCE_DIR}")
target_compile_definitions(lab_common PRIVATE
  LAB_SHADER_ROOT_DEFAULT="${LAB_SHADER_ROOT}"
  LAB_PROJECT_VERSION="${PROJECT_VERSION}")
target_compile_options(lab_common PRIVATE -Wall -Wextra)
target_link_libraries(lab_common
  PUBLIC lab::compare glad glm::glm Threads::Threads
  PRIVATE glfw PkgConfig::OSMESA PkgConfig::EGL PkgConfig::IMGUI OpenImageIO::OpenImageIO CLI11::CLI11 ${CMAKE_DL_LIBS})

# Debian's libimgui puts the GLFW / OpenGL 3 backend headers in imgui/backends/.
target_include_directories(lab_common SYSTEM PRIVATE "${IMGUI_INCLUDEDIR}/backends")
