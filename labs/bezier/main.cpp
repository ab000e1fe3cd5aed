// bezier — course chapter 8.2-8.3: Bernstein polynomials, Bézier curves and de Casteljau's
// algorithm, tensor-product surfaces, and GL's evaluators (labs/bezier/bezier.hpp).
#include "common/app/scene.hpp"

LAB_MAIN("bezier: course chapter 8.2 - Bernstein polynomials, Bezier curves, de Casteljau, surfaces, glMap1 / glMap2 evaluators")
