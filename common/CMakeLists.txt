# The comparator alone (labgrade and tests link it without the GL framework).
add_library(lab_compare STATIC compare.cpp image.cpp json.cpp)
add_library(lab::compare ALIAS lab_compare)
target_include_directories(lab_compare PUBLIC "${CMAKE_SOURCE_DIR}")
target_compile_options(lab_compare PRIVATE -Wall -Wextra)
target_link_libraries(lab_compare PUBLIC OpenImageIO::OpenImageIO Threads::Threads)

# The course's algorithms, GL-free: geometry (2.1), rasterization (2.2), primitive assembly.
add_library(lab_algorithms STATIC geometry.cpp raster.cpp assembly.cpp quadric.cpp lighting.cpp evaluator.cpp)

# Texture rules and images (uses the image reader).
add_library(lab_texture STATIC texture.cpp)
add_library(lab::texture ALIAS lab_texture)
target_link_libraries(lab_texture PUBLIC lab::compare glm::glm)
target_compile_options(lab_texture PRIVATE -Wall -Wextra)
add_library(lab::algorithms ALIAS lab_algorithms)
target_include_directories(lab_algorithms PUBLIC "${CMAKE_SOURCE_DIR}")
target_compile_options(lab_algorithms PRIVATE -Wall -Wextra)
target_link_libraries(lab_algorithms PUBLIC glm::glm)

# lab::common — the framework: contexts, scenes, CLI, screenshots, the fixed-function model.
add_library(lab_common STATIC
  app.cpp window_loop.cpp params.cpp text.cpp gpu.cpp
  context_headless.cpp context_window.cpp
  ff/model.cpp ff/builder.cpp ff/walk.cpp ff/print.cpp ff/modern.cpp ff/scene.cpp ff/legacy.cpp)
# The legacy twin's emitter is fixed-function code: <GL/gl.h> and <GL/glu.h>, never glad.
set_source_files_properties(ff/legacy.cpp PROPERTIES COMPILE_DEFINITIONS LAB_LEGACY_TU=1)
add_library(lab::common ALIAS lab_common)
target_include_directories(lab_common PUBLIC "${CMAKE_SOURCE_DIR}")
target_compile_definitions(lab_common PRIVATE
  LAB_SHADER_ROOT_DEFAULT="${LAB_SHADER_ROOT}"
  LAB_PROJECT_VERSION="${PROJECT_VERSION}")
target_compile_options(lab_common PRIVATE -Wall -Wextra)
target_link_libraries(lab_common
  PUBLIC lab::compare lab::algorithms lab::texture glad glm::glm Threads::Threads
  # OSMesa ahead of GLU, so that GLU's gl* calls resolve to OSMesa too (the legacy twin).
  PkgConfig::OSMESA PkgConfig::GLU
  PRIVATE glfw PkgConfig::EGL PkgConfig::IMGUI OpenImageIO::OpenImageIO CLI11::CLI11 ${CMAKE_DL_LIBS})

# Debian's libimgui puts the GLFW / OpenGL 3 backend headers in imgui/backends/.
target_include_directories(lab_common SYSTEM PRIVATE "${IMGUI_INCLUDEDIR}/backends")
