add_lab(primitives
  SOURCES main.cpp primitives.cpp intro.cpp points.cpp lines.cpp stipple.cpp shading.cpp polygons.cpp
          faces.cpp polygon_stipple.cpp geometry.cpp nonconvex.cpp vertex_forms.cpp orientation.cpp raster.cpp exercises.cpp exercises_more.cpp)
