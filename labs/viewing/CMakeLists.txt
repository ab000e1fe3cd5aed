add_lab(viewing
  SOURCES main.cpp viewing.cpp exercises.cpp look_at.cpp ortho.cpp oblique.cpp perspective.cpp depth.cpp)
