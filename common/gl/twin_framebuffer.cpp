#include "common/gl/twin_framebuffer.hpp"

#include <cstring>
#include <stdexcept>

namespace lab {

template <class F>
static void load(TwinFramebuffer::GetProc getProc, F& f, const char* name) {
  f = reinterpret_cast<F>(getProc(name));
  if (!f) throw std::runtime_error(std::string("the driver has no ") + name + " for the legacy twin's framebuffer");
}

void TwinFramebuffer::create(GetProc getProc, int width, int height) {
  w = width;
  h = height;
  load(getProc, genFramebuffers, "glGenFramebuffers");
  load(getProc, bindFramebuffer, "glBindFramebuffer");
  load(getProc, genRenderbuffers, "glGenRenderbuffers");
  load(getProc, bindRenderbuffer, "glBindRenderbuffer");
  load(getProc, renderbufferStorage, "glRenderbufferStorage");
  load(getProc, framebufferRenderbuffer, "glFramebufferRenderbuffer");
  load(getProc, checkFramebufferStatus, "glCheckFramebufferStatus");
  load(getProc, deleteFramebuffers, "glDeleteFramebuffers");
  load(getProc, deleteRenderbuffers, "glDeleteRenderbuffers");
  load(getProc, viewport, "glViewport");
  load(getProc, scissor, "glScissor");
  load(getProc, pixelStorei, "glPixelStorei");
  load(getProc, readPixels, "glReadPixels");
  load(getProc, finish_, "glFinish");
  load(getProc, getString, "glGetString");
  genFramebuffers(1, &fbo);
  bindFramebuffer(GL_FRAMEBUFFER, fbo);
  genRenderbuffers(1, &color);
  bindRenderbuffer(GL_RENDERBUFFER, color);
  renderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  framebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  genRenderbuffers(1, &depth);
  bindRenderbuffer(GL_RENDERBUFFER, depth);
  renderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
  framebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
  bindRenderbuffer(GL_RENDERBUFFER, 0);
  if (checkFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("the legacy twin's framebuffer is incomplete at " + std::to_string(w) + "x" +
                             std::to_string(h));
  // A surfaceless context starts with a 0x0 viewport; OSMesa's first MakeCurrent sets both boxes
  // to the buffer.
  viewport(0, 0, w, h);
  scissor(0, 0, w, h);
}

void TwinFramebuffer::destroy() {
  if (!fbo) return;
  deleteFramebuffers(1, &fbo);
  deleteRenderbuffers(1, &color);
  deleteRenderbuffers(1, &depth);
  fbo = color = depth = 0;
}

std::string TwinFramebuffer::rendererName() const {
  return reinterpret_cast<const char*>(getString(GL_RENDERER));
}

std::vector<unsigned char> TwinFramebuffer::read() {
  finish_();
  // glReadPixels gives the bottom row first; flip to top-first.
  std::vector<unsigned char> rows(size_t(w) * size_t(h) * 4), out(rows.size());
  pixelStorei(GL_PACK_ALIGNMENT, 4);
  readPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const size_t row = size_t(w) * 4;
  for (int y = 0; y < h; ++y) std::memcpy(&out[size_t(y) * row], &rows[size_t(h - 1 - y) * row], row);
  return out;
}

}  // namespace lab
