// The legacy twin's framebuffer object, shared by its two contexts (EGL on Linux, a hidden
// window on Windows): a colour and a 24-depth / 8-stencil renderbuffer of the twin's size, as
// OSMesa gave. Its few GL calls come through the context's own GetProcAddress, not glad: glad
// may hold no context, and the twin's gl* go through libOpenGL / opengl32 instead.
#pragma once
#include <string>
#include <vector>

#include "common/gl/gl.hpp"

namespace lab {

struct TwinFramebuffer {
  using GetProc = void* (*)(const char*);
  // Loads the calls and makes the framebuffer in the current context; both boxes (viewport and
  // scissor) cover it, as a fresh context of this size would have. Throws std::runtime_error.
  void create(GetProc getProc, int width, int height);
  void destroy();                       // in the same context, current
  std::vector<unsigned char> read();    // RGBA8, top row first, after glFinish
  bool made() const { return fbo != 0; }
  std::string rendererName() const;      // GL_RENDERER
  void finish() const { finish_(); }

private:
  int w = 0, h = 0;
  GLuint fbo = 0, color = 0, depth = 0;
  PFNGLGENFRAMEBUFFERSPROC genFramebuffers = nullptr;
  PFNGLBINDFRAMEBUFFERPROC bindFramebuffer = nullptr;
  PFNGLGENRENDERBUFFERSPROC genRenderbuffers = nullptr;
  PFNGLBINDRENDERBUFFERPROC bindRenderbuffer = nullptr;
  PFNGLRENDERBUFFERSTORAGEPROC renderbufferStorage = nullptr;
  PFNGLFRAMEBUFFERRENDERBUFFERPROC framebufferRenderbuffer = nullptr;
  PFNGLCHECKFRAMEBUFFERSTATUSPROC checkFramebufferStatus = nullptr;
  PFNGLDELETEFRAMEBUFFERSPROC deleteFramebuffers = nullptr;
  PFNGLDELETERENDERBUFFERSPROC deleteRenderbuffers = nullptr;
  PFNGLVIEWPORTPROC viewport = nullptr;
  PFNGLSCISSORPROC scissor = nullptr;
  PFNGLPIXELSTOREIPROC pixelStorei = nullptr;
  PFNGLREADPIXELSPROC readPixels = nullptr;
  PFNGLFINISHPROC finish_ = nullptr;
  PFNGLGETSTRINGPROC getString = nullptr;
};

}  // namespace lab
