add_lab(textures
  SOURCES main.cpp setup.cpp exercises.cpp texture1d.cpp texture2d.cpp sphere.cpp objects.cpp
          subimage.cpp wrap.cpp filters.cpp worked_example.cpp affine.cpp)
# The images the scenes read are made by the build (tools/make-textures), never committed.
target_compile_definitions(textures_scenes PRIVATE LAB_TEXTURE_DIR_DEFAULT="${CMAKE_BINARY_DIR}/textures")
add_dependencies(textures_scenes texture_images)
