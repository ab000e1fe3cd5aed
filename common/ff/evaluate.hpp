// A glEvalCoord or glEvalMesh draw evaluated on the CPU as GL's evaluators do (course 8.2.2;
// OpenGL 2.1, 5.1), GL-free: the maps' values at each (u, v) by common/math/evaluator, in
// single precision and Mesa's order; GL_AUTO_NORMAL's normal from the surface's partials (the
// rational form for 4-component vertices); glMapGrid's parameters stepped as GL steps them; and
// the blocks glEvalMesh makes (GL_POINT: points; GL_LINE: the rows, then the columns, as line
// strips; GL_FILL: a triangle strip per row). The modern renderer assembles these blocks.
#pragma once
#include <vector>

#include "common/ff/model.hpp"

namespace lab::ff {

struct Evaluated {
  struct Block {
    unsigned mode;  // GL_POINTS, GL_LINE_STRIP, GL_TRIANGLE_STRIP, or the glBegin mode of glEvalCoord
    std::vector<Vertex> vertices;
  };
  std::vector<Block> blocks;
  bool color = false, normal = false, tex = false;  // which attributes the maps give
};
// No vertex map: nothing (glEvalCoord draws nothing without one).
Evaluated evaluate(const Evaluator& ev);

}  // namespace lab::ff
