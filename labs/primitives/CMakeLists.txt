add_lab(primitives
  SOURCES main.cpp intro.cpp
  LEGACY_SOURCES legacy.cpp)
