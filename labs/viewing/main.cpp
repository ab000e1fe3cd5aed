// viewing — course chapter 4: gluLookAt and the viewing frame, glOrtho and its normalisation,
// oblique parallel projections, glFrustum and gluPerspective, each seen from outside in a split
// window (labs/viewing/viewing.hpp); the framework draws the scenes modern and as the twin.
#include "common/app/scene.hpp"

LAB_MAIN("viewing: course chapter 4 - gluLookAt, glOrtho, oblique projections, glFrustum, gluPerspective")
