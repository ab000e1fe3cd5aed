add_lab(textures
  SOURCES main.cpp textures.cpp exercises.cpp texture1d.cpp texture2d.cpp sphere.cpp objects.cpp
          subimage.cpp wrap.cpp filters.cpp worked_example.cpp affine.cpp)
