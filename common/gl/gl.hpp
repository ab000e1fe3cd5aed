// The one way modern code reaches OpenGL: the glad 2 loader for OpenGL 3.3 core, generated at
// build time. (Legacy-twin files include <GL/gl.h> instead and never this header.)
#pragma once
#ifdef LAB_LEGACY_TU
#error "legacy-twin files draw with <GL/gl.h>; they must not include common/gl/gl.hpp"
#endif
#include <glad/gl.h>
