// The one way modern code reaches OpenGL: the glad 2 loader for OpenGL 3.3 core, generated at
// build time; in a browser, WebGL 2 through Emscripten's OpenGL ES 3.0 header (what it lacks of
// 3.3 core is emulated where it is used, under LAB_WEBGL: docs/contributors.md, "The web").
// (Legacy-twin files include <GL/gl.h> instead and never this header.)
#pragma once
#ifdef LAB_LEGACY_TU
#error "legacy-twin files draw with <GL/gl.h>; they must not include common/gl/gl.hpp"
#endif
#ifdef __EMSCRIPTEN__
#define LAB_WEBGL 1
#include <GLES3/gl3.h>
#else
#include <glad/gl.h>
#endif

#ifdef LAB_WEBGL
// What the modern renderer calls by OpenGL 3.3's names, in WebGL 2's terms. The rest of what
// WebGL 2 lacks (logic ops, GL_CLAMP_TO_BORDER, noperspective) is emulated where it is used.
inline void glClearDepth(double d) { glClearDepthf(float(d)); }                  // same [0, 1] clamp
inline void glDepthRange(double n, double f) { glDepthRangef(float(n), float(f)); }
// A 1D texture is an N x 1 2D texture (ff.frag samples its middle row: t = 0.5).
#define GL_TEXTURE_1D GL_TEXTURE_2D
inline void glTexImage1D(GLenum, GLint level, GLint internal, GLsizei w, GLint border, GLenum format, GLenum type,
                         const void* pixels) {
  glTexImage2D(GL_TEXTURE_2D, level, internal, w, 1, border, format, type, pixels);
}
#endif
