# The template scene as the program scene_template (labs/_template/main.cpp): built with the
# tests, checked by ctest's template.* (its twin, its export, the new-scene script), never
# installed or packaged. A chapter's scenes are listed in add_lab's SOURCES instead.
add_executable(scene_template main.cpp scene.cpp)
target_link_libraries(scene_template PRIVATE lab::kit lab::common)
target_compile_options(scene_template PRIVATE -Wall -Wextra)
target_compile_definitions(scene_template PRIVATE LAB_CHAPTER_NAME="scene_template")
