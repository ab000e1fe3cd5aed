# The Windows build's dependencies (cmake --preset windows): what scripts/windows-deps.sh built
# from Debian's source packages into LAB_WINDOWS_PREFIX, under the target names cmake/Deps.cmake
# gives the Linux build, so common/ and labs/ link the same names on both.
if(NOT LAB_WINDOWS_PREFIX AND DEFINED VCPKG_TOOLCHAIN)
  # Visual Studio with vcpkg (vcpkg.json): untested here (README, Windows).
  find_package(glfw3 CONFIG REQUIRED)
  find_package(glm CONFIG REQUIRED)
  find_package(CLI11 CONFIG REQUIRED)
  find_package(nlohmann_json CONFIG REQUIRED)
  find_package(imgui CONFIG REQUIRED)
  find_package(PNG REQUIRED)
  find_package(JPEG REQUIRED)
  find_package(Threads REQUIRED)
  find_package(OpenGL REQUIRED)
  set(LAB_HAVE_OSMESA OFF)
  add_library(PkgConfig::OPENGL INTERFACE IMPORTED)
  set_target_properties(PkgConfig::OPENGL PROPERTIES INTERFACE_LINK_LIBRARIES OpenGL::GL)
  add_library(PkgConfig::GLU INTERFACE IMPORTED)
  set_target_properties(PkgConfig::GLU PROPERTIES INTERFACE_LINK_LIBRARIES "OpenGL::GLU;OpenGL::GL")
  add_library(PkgConfig::EGL INTERFACE IMPORTED)
  add_library(PkgConfig::IMGUI ALIAS imgui::imgui)
  find_program(GLAD_EXECUTABLE glad REQUIRED)
  return()
endif()
if(NOT LAB_WINDOWS_PREFIX OR NOT EXISTS "${LAB_WINDOWS_PREFIX}/lib/libglfw3.a")
  message(FATAL_ERROR "the Windows dependencies are not built: run scripts/windows-deps.sh "
                      "(LAB_WINDOWS_PREFIX='${LAB_WINDOWS_PREFIX}')")
endif()
set(_p "${LAB_WINDOWS_PREFIX}")
set(LAB_HAVE_OSMESA OFF)

find_package(glfw3 3.3 REQUIRED CONFIG)  # target glfw (static)

# Windows' own OpenGL 1.1 and GLU 1.2 (MinGW import libraries); no EGL on Windows.
add_library(PkgConfig::OPENGL INTERFACE IMPORTED)
set_target_properties(PkgConfig::OPENGL PROPERTIES INTERFACE_LINK_LIBRARIES opengl32)
add_library(PkgConfig::GLU INTERFACE IMPORTED)
set_target_properties(PkgConfig::GLU PROPERTIES INTERFACE_LINK_LIBRARIES "glu32;opengl32")
add_library(PkgConfig::EGL INTERFACE IMPORTED)

# Header-only libraries, copied from their Debian -dev packages.
add_library(glm::glm INTERFACE IMPORTED)
set_target_properties(glm::glm PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_p}/include")
add_library(CLI11::CLI11 INTERFACE IMPORTED)
set_target_properties(CLI11::CLI11 PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_p}/include")
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
set_target_properties(nlohmann_json::nlohmann_json PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_p}/include")

# zlib from libz-mingw-w64-dev, static (the .dll.a would need zlib1.dll beside every .exe).
set(ZLIB_LIBRARY "/usr/${LAB_MINGW}/lib/libz.a" CACHE FILEPATH "static MinGW zlib")
set(ZLIB_INCLUDE_DIR "/usr/${LAB_MINGW}/include" CACHE PATH "MinGW zlib headers")
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)

# Dear ImGui 1.86 (Debian's source) with its GLFW and OpenGL 3 backends, compiled here.
include("${CMAKE_CURRENT_LIST_DIR}/ImGuiFromSource.cmake")
lab_imgui_from_source("${_p}" opengl32)

find_package(Threads REQUIRED)
find_program(GLAD_EXECUTABLE glad)
if(NOT GLAD_EXECUTABLE)
  message(FATAL_ERROR "glad 2 (the GL loader generator) not found: install the Debian package 'python3-glad'")
endif()
