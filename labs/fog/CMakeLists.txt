add_lab(fog
  SOURCES main.cpp fog.cpp exercises.cpp modes.cpp lit_textured.cpp)
