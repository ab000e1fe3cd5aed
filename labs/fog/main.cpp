// fog — course chapter 6.3: formula 6.2 with GL_LINEAR, GL_EXP and GL_EXP2, fog after texturing
// and lighting, and the defaults (labs/fog/fog.hpp).
#include "common/app/scene.hpp"

LAB_MAIN("fog: course chapter 6.3 - formula 6.2, GL_LINEAR / GL_EXP / GL_EXP2, fog after lighting and textures")
