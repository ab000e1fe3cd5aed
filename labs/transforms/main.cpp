// transforms — course chapter 3: homogeneous coordinates and the real projective space, 4x4
// matrices, the order of composition, projective maps, the matrix stack, quaternions. Each
// scene writes the course's calls (labs/transforms/transforms.hpp); the framework draws them.
#include "common/app/scene.hpp"

LAB_MAIN("transforms: course chapter 3 - homogeneous coordinates, 4x4 matrices, composition, the matrix stack, quaternions")
