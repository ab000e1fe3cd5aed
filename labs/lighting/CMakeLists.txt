add_lab(lighting
  SOURCES main.cpp lighting.cpp exercises.cpp
          defaults.cpp positional.cpp attenuation.cpp spot.cpp materials.cpp local_viewer.cpp
          two_sided.cpp separate_specular.cpp emission.cpp coloured_lights.cpp gouraud_phong.cpp shadows.cpp)
