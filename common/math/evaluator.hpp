// Bézier evaluation as GL's evaluators do it (course 8.2.2; OpenGL 2.1, 5.1), GL-free: the curve
// of glMap1 by Horner's scheme in Bernstein form, the tensor-product surface of glMap2 row by
// row, and the surface's partial derivatives (de Casteljau) for GL_AUTO_NORMAL. Single precision,
// in the order Mesa evaluates, so the modern renderer meets the legacy twin's vertices.
#pragma once

#include <glm/glm.hpp>

namespace lab::eval {

// cp: `order` points of `dim` floats each; t in [0, 1] (already mapped from [u1, u2]).
void curve(const float* cp, int dim, int order, float t, float* out);
// cp: uorder x vorder points (u-major: point (i, j) at (i vorder + j) dim).
void surface(const float* cp, int dim, int uorder, int vorder, float u, float v, float* out);
// The point and its partial derivatives with respect to u and v (normalised parameters).
void surfaceDerivatives(const float* cp, int dim, int uorder, int vorder, float u, float v, float* point, float* du,
                        float* dv);

}  // namespace lab::eval
