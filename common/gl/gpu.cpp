#include "common/gl/gpu.hpp"

#include "common/image/files.hpp"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

namespace lab {

#if LAB_EMBED_SHADERS
// shaders/ compiled into the program (the Windows build: it runs from a zip, far from any
// source tree); generated at build time by cmake/EmbedShaders.cmake.
const char* embeddedShader(const std::string& name);
#endif

std::string shaderRoot() {
  if (const char* env = std::getenv("LAB_SHADER_DIR"); env && *env) return env;
#if LAB_EMBED_SHADERS
  return "";  // the copy compiled in
#else
  // An installed program (cmake --install) reads the copy installed beside it, in
  // PREFIX/share/gl-course-labs/shaders for PREFIX/bin/<chapter>, wherever it is run from; a
  // program in the build tree reads the source tree's.
  static const std::string root = [] {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
      const fs::path installed = self.parent_path().parent_path() / "share" / "gl-course-labs" / "shaders";
      if (fs::is_regular_file(installed / "common" / "ff.vert", ec)) return installed.string();
    }
    return std::string(LAB_SHADER_ROOT_DEFAULT);
  }();
  return root;
#endif
}

static const char* glErrorName(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error";
  }
}

static std::string& debugLog() {
  static std::string log;
  return log;
}

#ifdef LAB_WEBGL
// WebGL 2 has no debug output (KHR_debug): glGetError alone names a failing call's kind.
void installDebugOutput() {}
#else
static void GLAD_API_PTR onDebug(GLenum, GLenum type, GLuint, GLenum severity, GLsizei, const GLchar* msg,
                                 const void*) {
  if (type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH) {
    debugLog() += std::string(debugLog().empty() ? "" : "; ") + msg;
  }
}

void installDebugOutput() {
  if (GLAD_GL_KHR_debug && glDebugMessageCallback) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(onDebug, nullptr);
  }
}
#endif

std::string takeDebugErrors() {
  std::string s;
  std::swap(s, debugLog());
  return s;
}

void checkGl(const char* where) {
  std::string errors;
  for (int i = 0; i < 16; ++i) {
    GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    errors += std::string(errors.empty() ? "" : ", ") + glErrorName(e);
  }
  std::string debug = takeDebugErrors();
  if (!errors.empty()) {
    throw GlFailure(std::string("OpenGL error during ") + where + ": " + errors +
                    (debug.empty() ? "" : " (" + debug + ")"));
  }
}

// A shader by its name under shaders/ ("common/ff.frag"): the file, or the copy compiled in.
static std::string readShader(const std::string& name, std::string& path) {
  const std::string root = shaderRoot();
#if LAB_EMBED_SHADERS
  if (root.empty()) {
    path = "shaders/" + name;
    if (const char* text = embeddedShader(name)) return text;
    throw GlFailure("no shader '" + name + "' is compiled into this program");
  }
#endif
  path = root + "/" + name;
  std::ifstream f(lab::u8path(path), std::ios::binary);
  if (!f) throw GlFailure("cannot read shader '" + path + "' (set LAB_SHADER_DIR to the shaders/ folder?)");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// GLSL has no #include; ours expands `#include "file"` (relative to the shader root) in place,
// with #line directives so that compile errors still name the right line: source string 0 is
// the file itself, string N the N-th included file.
static std::string expandIncludes(const std::string& src, const std::string& path, int depth = 0) {
  if (depth > 4) throw GlFailure("shader " + path + ": #include nested too deeply");
  std::stringstream in(src);
  std::string line, out;
  int lineNo = 0, included = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    static const std::regex inc(R"(^\s*#include\s+"([^"]+)\"\s*$)");
    std::smatch m;
    if (std::regex_match(line, m, inc)) {
      std::string file;
      const std::string text = readShader(m[1], file);
      out += "#line 1 " + std::to_string(++included) + "\n";
      out += expandIncludes(text, file, depth + 1);
      out += "\n#line " + std::to_string(lineNo + 1) + " 0\n";
    } else {
      out += line + "\n";
    }
  }
  return out;
}

// Driver logs say "0:12(5): error: ..." (Mesa), "0(12) : error" (NVIDIA) or "ERROR: 0:12: ..."
// (ANGLE, in a browser): pull out the line.
static std::string firstLine(const std::string& log) {
  std::smatch m;
  static const std::regex mesa(R"(\d+:(\d+)\(\d+\))"), nv(R"(\d+\((\d+)\))"), angle(R"(ERROR: \d+:(\d+):)");
  if (std::regex_search(log, m, mesa) || std::regex_search(log, m, nv) || std::regex_search(log, m, angle)) return m[1];
  return "?";
}

static GLuint compile(GLenum type, const std::string& file, const std::string& defines) {
  std::string path;
  const std::string text = readShader(file, path);
  std::string src = expandIncludes(text, path);
  // Specialisation: the defines go right after #version; #line keeps error lines right.
  const size_t eol = src.find('\n');
#ifdef LAB_WEBGL
  // One source for both: GLSL 3.30 core's files, read as GLSL ES 3.00 with its precisions stated
  // (the files keep to what both languages share; LAB_WEBGL marks what WebGL 2 lacks).
  if (eol != std::string::npos && src.compare(0, 9, "#version ") == 0)
    src = "#version 300 es\nprecision highp float;\nprecision highp int;\nprecision highp sampler2D;\n"
          "#define LAB_WEBGL 1\n" + defines + "#line 2 0\n" + src.substr(eol + 1);
#else
  if (!defines.empty() && eol != std::string::npos) src.insert(eol + 1, defines + "#line 2 0\n");
#endif
  GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint n = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &n);
    std::string log(size_t(std::max(n, 1)), '\0');
    glGetShaderInfoLog(s, n, nullptr, log.data());
    glDeleteShader(s);
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    throw GlFailure("shader " + path + ":" + firstLine(log) + ": compile error: " + log);
  }
  return s;
}

GLuint buildProgram(const std::string& vertexFile, const std::string& fragmentFile, const std::string& defines) {
  GLuint vs = compile(GL_VERTEX_SHADER, vertexFile, defines);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragmentFile, defines);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  GLuint prog = glCreateProgram();
  glAttachShader(prog, vs);
  glAttachShader(prog, fs);
  glLinkProgram(prog);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint n = 0;
    glGetProgramiv(prog, GL_INFO_LOG_LENGTH, &n);
    std::string log(size_t(std::max(n, 1)), '\0');
    glGetProgramInfoLog(prog, n, nullptr, log.data());
    glDeleteProgram(prog);
    throw GlFailure("shader program " + vertexFile + " + " + fragmentFile + ": link error: " + log);
  }
  return prog;
}

std::vector<Program*>& Program::live() {
  static std::vector<Program*> all;
  return all;
}

Program::Program(const std::string& vertexFile, const std::string& fragmentFile, const std::string& defines)
    : vs_(vertexFile), fs_(fragmentFile), defines_(defines) {
  id_ = buildProgram(vs_, fs_, defines_);
  live().push_back(this);
}

// A program deleted while it is current lives on until another is used, and its name is then
// gone: ImGui's backend, which saves the current program and restores it after drawing the panel,
// restored a dead name (issue 46: L, then Right, deleted the scene's program while the twin was
// shown; GL_INVALID_VALUE in glUseProgram). So one that is current is unbound first.
static void deleteProgram(GLuint id) {
  if (!id) return;
  GLint current = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &current);
  if (GLuint(current) == id) glUseProgram(0);
  glDeleteProgram(id);
}

Program& Program::operator=(Program&& o) noexcept {
  if (this == &o) return *this;
  deleteProgram(id_);
  auto& l = live();
  l.erase(std::remove(l.begin(), l.end(), &o), l.end());
  l.erase(std::remove(l.begin(), l.end(), this), l.end());
  id_ = std::exchange(o.id_, 0);
  vs_ = std::move(o.vs_);
  fs_ = std::move(o.fs_);
  defines_ = std::move(o.defines_);
  locations_ = std::move(o.locations_);
  if (id_) l.push_back(this);
  return *this;
}

Program::~Program() {
  auto& l = live();
  l.erase(std::remove(l.begin(), l.end(), this), l.end());
  deleteProgram(id_);
}

std::string Program::reload() {
  try {
    GLuint fresh = buildProgram(vs_, fs_, defines_);
    deleteProgram(id_);
    id_ = fresh;
    locations_.clear();
    return "";
  } catch (const GlFailure& e) {
    return e.what();
  }
}

void Program::use() const { glUseProgram(id_); }

GLint Program::uniform(const char* name) const {
  auto it = locations_.find(name);
  if (it != locations_.end()) return it->second;
  GLint loc = glGetUniformLocation(id_, name);
  const_cast<Program*>(this)->locations_.emplace(name, loc);
  return loc;
}

Framebuffer::Framebuffer(int w, int h) : w_(w), h_(h) {
  glGenFramebuffers(1, &fbo_);
  glGenRenderbuffers(1, &color_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw GlFailure("offscreen framebuffer " + std::to_string(w) + "x" + std::to_string(h) + " is incomplete");
  checkGl("creating the offscreen framebuffer");
}

Framebuffer::~Framebuffer() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (color_) glDeleteRenderbuffers(1, &color_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, w_, h_);
}

std::vector<unsigned char> Framebuffer::read() const {
  std::vector<unsigned char> px(size_t(w_) * size_t(h_) * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w_, h_, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  const size_t row = size_t(w_) * 4;
  std::vector<unsigned char> flipped(px.size());
  for (int y = 0; y < h_; ++y) std::memcpy(&flipped[size_t(y) * row], &px[size_t(h_ - 1 - y) * row], row);
  return flipped;
}

}  // namespace lab
