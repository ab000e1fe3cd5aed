// quadrics — course chapter 8.1: conics and quadrics classified by their matrices and drawn,
// and GLU's quadric objects (labs/quadrics/quadrics.hpp).
#include "common/app/scene.hpp"

LAB_MAIN("quadrics: course chapter 8.1 - conics and quadrics (a, A, delta, Delta, r, R, centres, types), GLU quadric objects")
