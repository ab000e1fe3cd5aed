# lab_imgui_from_source(PREFIX GL...): Dear ImGui 1.86 (Debian's source, copied into
# PREFIX/src/imgui by scripts/deps.sh) with its GLFW and OpenGL 3 backends, compiled here as
# lab_imgui (PkgConfig::IMGUI, the Linux build's name for Debian's libimgui), linked to glfw and
# GL... Under Emscripten the OpenGL 3 backend speaks WebGL 2 (GLSL ES 3.00). Sets IMGUI_INCLUDEDIR.
function(lab_imgui_from_source prefix)
  set(dir "${prefix}/src/imgui")
  add_library(lab_imgui STATIC
    ${dir}/imgui.cpp ${dir}/imgui_draw.cpp ${dir}/imgui_tables.cpp ${dir}/imgui_widgets.cpp ${dir}/imgui_demo.cpp
    ${dir}/backends/imgui_impl_glfw.cpp ${dir}/backends/imgui_impl_opengl3.cpp)
  target_include_directories(lab_imgui SYSTEM PUBLIC "${dir}" "${dir}/backends")
  target_link_libraries(lab_imgui PUBLIC glfw ${ARGN})
  add_library(PkgConfig::IMGUI ALIAS lab_imgui)
  set(IMGUI_INCLUDEDIR "${dir}" PARENT_SCOPE)
endfunction()
