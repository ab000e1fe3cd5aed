add_lab(bezier
  SOURCES main.cpp bezier.cpp exercises.cpp bernstein.cpp curve.cpp properties.cpp surface.cpp evaluators.cpp)
