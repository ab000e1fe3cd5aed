// Small RAII wrappers over the GL objects every scene needs, so labs carry no GL boilerplate:
// shader programs loaded from shaders/ with named uniform setters, buffers, vertex arrays and
// the offscreen framebuffer the framework renders every scene into.
#pragma once
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "common/gl/gl.hpp"

namespace lab {

// The folder holding shaders/: $LAB_SHADER_DIR if set, else the path configured at build time.
std::string shaderRoot();

// A GL error or a shader failure: the framework turns it into exit status 3 with this message.
struct GlFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws GlFailure naming `where` and every pending glGetError code.
void checkGl(const char* where);
// Installs a KHR_debug callback (where the context has it) that records errors by name.
void installDebugOutput();
std::string takeDebugErrors();

// A linked GLSL program from files under shaders/ (paths relative to the shader root).
// Uniform locations are looked up once and kept.
class Program {
public:
  Program() = default;
  // `defines`: lines such as "#define LIGHTING 1\n" placed after #version (specialised programs).
  Program(const std::string& vertexFile, const std::string& fragmentFile, const std::string& defines = "");
  ~Program();
  Program(Program&& o) noexcept { *this = std::move(o); }
  Program& operator=(Program&& o) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  // Recompiles from the files. On failure keeps the old program and returns the error text.
  std::string reload();
  void use() const;
  GLuint id() const { return id_; }
  GLint uniform(const char* name) const;  // -1 when the shader has no such (active) uniform

  // All the programs alive, so the window's reload key can reach every one of them.
  static std::vector<Program*>& live();

private:
  GLuint id_ = 0;
  std::string vs_, fs_, defines_;
  std::unordered_map<std::string, GLint> locations_;
};

// Compiles and links; throws GlFailure with file, line and driver log on error.
GLuint buildProgram(const std::string& vertexFile, const std::string& fragmentFile, const std::string& defines = "");

// The offscreen target every scene renders into: RGBA8 colour + 24-bit depth (no stencil: nothing
// uses one, and a packed depth-stencil buffer costs llvmpipe about 15% of a lit full-screen frame).
class Framebuffer {
public:
  Framebuffer() = default;
  Framebuffer(int w, int h);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;
  void bind() const;
  GLuint id() const { return fbo_; }
  int width() const { return w_; }
  int height() const { return h_; }
  // RGBA8, top row first (GL returns the bottom row first; we flip).
  std::vector<unsigned char> read() const;

private:
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
  int w_ = 0, h_ = 0;
};

}  // namespace lab
