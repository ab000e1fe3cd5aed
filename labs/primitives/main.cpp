// primitives — course chapters 1 and 2: the first OpenGL program, points, lines and polygons,
// their geometry (2.1) and their rasterization (2.2). The framework owns main; each scene is a
// file of its own, whose frame the framework draws modern and as the course's legacy twin.
#include "common/app/scene.hpp"

LAB_MAIN("primitives: course 1.1 and 2.1-2.4 - the first program, points, lines, polygons, "
         "their geometry and rasterization")
