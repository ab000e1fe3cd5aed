add_lab(quadrics
  SOURCES main.cpp quadrics.cpp exercises.cpp conics.cpp canonical.cpp surfaces.cpp glu_objects.cpp surface_export.cpp)
