add_lab(blending
  SOURCES main.cpp blending.cpp exercises.cpp factors.cpp equations.cpp transparency.cpp depth_test.cpp exercise.cpp)
