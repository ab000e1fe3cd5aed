add_lab(transforms
  SOURCES main.cpp exercises.cpp homogeneous.cpp matrices.cpp composition.cpp projective.cpp hierarchy.cpp quaternions.cpp)
