// blending — course chapter 6.1, 6.2: formula 6.1 with its factors, equations and logic
// operations, transparency, and the depth test (labs/blending/blending.hpp).
#include "common/app/scene.hpp"

LAB_MAIN("blending: course chapter 6 - formula 6.1, blend factors and equations, logic ops, transparency, the depth test")
