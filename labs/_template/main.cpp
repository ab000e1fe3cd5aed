// scene_template — the template scene (labs/_template/scene.cpp) as a program of its own: CI
// builds and checks it as it checks a chapter's scene (ctest: template.*), so the file that
// scripts/new-scene.sh copies always compiles, draws, agrees with its twin and exports. Not a
// chapter: not installed, not in the release.
#include "common/app/scene.hpp"

LAB_MAIN("scene_template: the shape every scene keeps (labs/_template/scene.cpp)")
