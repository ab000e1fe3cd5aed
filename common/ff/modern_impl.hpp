// The modern renderer's insides (internal to common/ff: modern.cpp, modern_programs.cpp and
// modern_assembly.cpp): the GL objects it keeps, and ModernRenderer::Impl, the emitter that
// mirrors the walk's state into uniforms, specialises a program per state, and draws each
// block on the GPU or, where GL's primitive assembly must be reproduced, assembles it on the CPU.
//   modern.cpp           the state mirrored from the walk, textures, geometry, the frame
//   modern_programs.cpp  program specialisation and its uniforms
//   modern_assembly.cpp  primitive assembly on the CPU (GL 2.1, 2.6, 3.3-3.6) and its caches
#pragma once
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "common/ff/emitter.hpp"
#include "common/ff/evaluate.hpp"
#include "common/ff/modern.hpp"
#include "common/ff/walk.hpp"
#include "common/gl/gpu.hpp"
#include "common/math/assembly.hpp"
#include "common/math/hash.hpp"

namespace lab::ff {

// What one CPU-assembled vertex carries to ff.vert (CPU_INPUT).
struct GpuVertex {
  float clip[4];
  float eye[3];
  float normal[3];
  float color[4];
  float tex[4];
  float dist;
};
static_assert(sizeof(GpuVertex) == 19 * sizeof(float));

// A vertex after the modelview and projection, before assembly.
struct XVertex {
  glm::vec4 clip;
  glm::vec3 eye, normal;
  glm::vec4 color, tex;
  glm::vec2 win;  // window coordinates
};

// What a texture holds and how it is sampled: a texture object is filled again only when this changes.
uint64_t fingerprint(const Texture& t);

// kWideLines: a wide line's parallelograms, drawn as triangles but stippled as a line.
enum Kind { kPoints, kLines, kTriangles, kWideLines };

// A cached quadric: GLU's vertices once each, and the triangles of its fans and strips as
// indices, so that each vertex is lit once (as GL lights each vertex of a strip once).
struct IndexedMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;
  QuadricVertex last;  // GLU's last vertex: the current normal and texture coordinate after the call
  explicit IndexedMesh(const QuadricMesh& mesh) {
    std::vector<float> data;
    for (const auto& p : mesh)
      for (const auto& v : p.vertices)
        data.insert(data.end(), {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z,
                                 v.texcoord.x, v.texcoord.y});
    const std::vector<unsigned> idx = triangleIndices(mesh);
    if (!mesh.empty() && !mesh.back().vertices.empty()) last = mesh.back().vertices.back();
    count = GLsizei(idx.size());
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glGenBuffers(1, &ebo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * sizeof(GLuint)), idx.data(), GL_STATIC_DRAW);
    const GLsizei stride = 8 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(4);
    glVertexAttribPointer(4, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
    glBindVertexArray(0);
  }
  IndexedMesh(const IndexedMesh&) = delete;
  IndexedMesh& operator=(const IndexedMesh&) = delete;
  ~IndexedMesh() {
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(1, &vbo);
    glDeleteBuffers(1, &ebo);
  }
  void draw() const {
    glBindVertexArray(vao);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
  }
};

struct ProgramEntry {
  Program program;
  GLint modelView = -1, projection = -1, normalMatrix = -1, pointSize = -1;
  GLint stippleFactor = -1, stipplePattern = -1, polygonRows = -1, texture = -1, envColor = -1, borderColor = -1;
  GLint dest = -1, srcFactor = -1;  // WebGL 2: the logic op's destination, the source's constant blend factor
  GLint fogColor = -1, fogDensity = -1, fogStart = -1, fogEnd = -1, alphaRef = -1;
  struct FaceLoc { GLint scene, alpha, shininess; } front{}, back{};
  struct LightLoc {
    GLint position, direction, halfVector, spotDirection, spotExponent, spotCosCutoff, attenuation;
    GLint products[2][3];  // front / back: ambient, diffuse, specular
  };
  std::vector<LightLoc> lights;
  std::vector<int> lightIndex;  // slot -> GL light number
  // The version of each group of uniforms this program last received.
  uint64_t matrices = ~0ull, lighting = ~0ull, material = ~0ull, misc = ~0ull;
};

// The CPU-assembled vertices of a block and the indices of its primitives: a filled polygon's
// vertices are stored (and lit) once, however many triangles share them.
struct Stream {
  GLuint vao = 0, vbo = 0, ebo = 0;
  Stream() {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glGenBuffers(1, &ebo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    const std::pair<int, int> layout[] = {{0, 4}, {1, 3}, {2, 3}, {3, 4}, {4, 4}, {5, 1}};
    size_t offset = 0;
    for (auto [loc, n] : layout) {
      glEnableVertexAttribArray(GLuint(loc));
      glVertexAttribPointer(GLuint(loc), n, GL_FLOAT, GL_FALSE, sizeof(GpuVertex), reinterpret_cast<void*>(offset));
      offset += size_t(n) * sizeof(float);
    }
    glBindVertexArray(0);
  }
  ~Stream() {
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(1, &vbo);
    glDeleteBuffers(1, &ebo);
  }
  Stream(const Stream&) = delete;
  Stream& operator=(const Stream&) = delete;
};

struct ModernRenderer::Impl : Emitter {
  // ---- GL state as the walk left it ----
  State s;
  unsigned matrixMode_ = gl::Modelview;
  std::vector<glm::dmat4> modelview_{glm::dmat4(1.0)}, projection_{glm::dmat4(1.0)};
  std::array<Light, lab::light::kMaxLights> lights_ = lab::light::Lighting::defaultLights();  // eye coordinates
  LightModel model_;
  int vx_ = 0, vy_ = 0, vw_ = 1, vh_ = 1;
  int frameW_ = 1, frameH_ = 1;
  bool phong_ = false;
  // Versions of the uniform groups: bumped when what they hold changes.
  uint64_t vMatrices_ = 0, vLighting_ = 0, vMaterial_ = 0, vMisc_ = 0;

  // ---- caches ----
  std::map<std::array<uint64_t, 2>, ProgramEntry> programs_;  // by the state that shapes the code (program())
  std::map<std::tuple<int, double, double, double, double, double, double, int, int, int, int, int, bool>, std::unique_ptr<IndexedMesh>> meshes_;
  // The CPU-assembled vertices of one block and the indices of its primitives: a filled
  // polygon's vertices are stored (and lit) once, however many triangles share them.
  struct Batch { Kind kind; bool stipple; size_t first, count; };  // a run of indices drawn with one program
  Stream stream_;
  std::vector<GpuVertex> data_;
  std::vector<GLuint> indices_;
  // Large blocks (a tessellated floor) are assembled once and kept while nothing they depend on
  // changes: their vertices, the matrices, the viewport and the state that assembly reads.
  struct CachedBlock {
    std::unique_ptr<Stream> buffers;
    std::vector<Batch> batches;
    glm::vec3 lastNormal{0, 0, 1};  // a cached quadric: the current normal and texture
    glm::vec4 lastTex{0, 0, 0, 1};  // coordinate GLU leaves behind
  };
  std::map<uint64_t, CachedBlock> blocks_;
  uint64_t caching_ = 0;  // the key of the block being assembled into the cache (0: none)
  std::vector<GLint> slot_;  // block vertex -> its index in data_ (-1: not stored yet)
  const XVertex* blockBase_ = nullptr;
  std::vector<Batch> batches_;
  // Texture objects by index, with the fingerprint of what they hold.
  struct Tex { GLuint id = 0; uint64_t key = 0; unsigned target = 0; };
  std::vector<Tex> textures_;
  // The init section's texture calls, replayed only when they changed.
  struct TexCall { int index; const Texture* t; };
  std::vector<TexCall> texCalls_;
  uint64_t texCallsKey_ = 0;
  bool inInit_ = false;

  ~Impl() override;

  const glm::dmat4& mv() const { return modelview_.back(); }
  const glm::dmat4& proj() const { return projection_.back(); }

  // ---- Emitter ----
  void beginFrame(int w, int h) override;
  // GL's initial state for what the renderer sets directly: at the start, and after every frame.
  void resetGl();
  void endFrame() override;
  void section(const std::string& name) override;
  void viewport(int x, int y, int w, int h) override;
  void scissor(int x, int y, int w, int h) override { glScissor(x, y, w, h); }
  void clearColor(const glm::vec4& c) override { glClearColor(c.r, c.g, c.b, c.a); }
  void clearDepth(double d) override { glClearDepth(d); }
  void clear(unsigned mask) override { glClear(mask); }
  void enable(unsigned cap, bool on) override;
  void matrixMode(unsigned m) override { matrixMode_ = m; }
  void matrix(const MatrixOp& o) override;
  void light(int i, unsigned pname, const float* v, int n) override;
  void lightModel(unsigned pname, const float* v, int) override;
  void material(unsigned face, unsigned pname, const float* v, int) override;
  void color(const glm::vec4& c) override { s.color = c; }
  void shadeModel(unsigned m) override { s.shadeModel = m; }
  void polygonMode(unsigned face, unsigned m) override;
  void frontFace(unsigned m) override { s.frontFace = m; glFrontFace(m); }
  void cullFace(unsigned m) override { s.cullFace = m; }
  void pointSize(float v) override { s.pointSize = v; ++vMisc_; }
  void lineWidth(float w) override { s.lineWidth = w; }
  void lineStipple(int factor, uint16_t pattern) override;
  void polygonStipple(const std::array<uint8_t, 128>& m) override { s.polygonPattern = m; ++vMisc_; }
  void texEnv(unsigned pname, const float* v, int) override;
  void fog(unsigned pname, const float* v, int) override;
#ifdef LAB_WEBGL  // applied at each draw (webglBlend): WebGL 2 refuses some pairs of factors
  void blendFunc(unsigned a, unsigned b, unsigned c, unsigned d) override {
    s.blendSrcRGB = a; s.blendDstRGB = b; s.blendSrcAlpha = c; s.blendDstAlpha = d;
  }
  void blendEquation(unsigned e) override { s.blendEquation = e; glBlendEquation(e); }
  void blendColor(const glm::vec4& c) override { s.blendColor = c; glBlendColor(c.r, c.g, c.b, c.a); }
  // What WebGL 2 lacks of the blend stage, done at each draw: the logic op (ff.frag, LOGIC_OP, on a
  // copy of the destination so far) and a constant colour factor beside a constant alpha one.
  bool movesSourceFactor() const;
  void webglBlend(ProgramEntry& p);
  GLuint destTex_ = 0;
  int destW_ = 0, destH_ = 0;
#else
  void blendFunc(unsigned a, unsigned b, unsigned c, unsigned d) override { glBlendFuncSeparate(a, b, c, d); }
  void blendEquation(unsigned e) override { glBlendEquation(e); }
  void blendColor(const glm::vec4& c) override { glBlendColor(c.r, c.g, c.b, c.a); }
#endif
  void logicOp(unsigned op) override;
  void depthFunc(unsigned f) override { glDepthFunc(f); }
  void polygonOffset(float factor, float units) override { glPolygonOffset(factor, units); }
  void depthMask(bool on) override { s.depthMask = on; glDepthMask(on ? GL_TRUE : GL_FALSE); }
  void depthRange(double n, double f) override { glDepthRange(n, f); }
  void alphaFunc(unsigned f, float ref) override { s.alphaFunc = f; s.alphaRef = ref; ++vMisc_; }
  void colorMask(const std::array<bool, 4>& m) override { glColorMask(m[0], m[1], m[2], m[3]); }

  // Textures: made again only when the init section's calls changed (7.3.1: names freed by
  // glDeleteTextures come back from glGenTextures, so the whole sequence is replayed).
  // Textures are made once and kept while the init section asks for the same ones.
  void genTexture(int index, const Texture& t) override { texCalls_.push_back({index, &t}); }
  void deleteTexture(int index) override { texCalls_.push_back({index, nullptr}); }
  void syncTextures();
  // The calls of one texture's creation (Emitter::genTexture), run for real during syncTextures.
  GLuint creating_ = 0;
  void newTexture(int, unsigned target) override;
  void pixelStore(unsigned pname, int value) override { glPixelStorei(pname, value); }
  void texImage(unsigned target, int level, const tex::Texels& t, const std::string&) override;
  void texSubImage(unsigned target, int x, int y, const tex::Texels& t, const std::string&) override;
  void texParameter(unsigned target, unsigned pname, const float* v, int n) override;
  void bindTexture(unsigned target, int index) override;

  // ---- geometry ----
  void immediate(const Immediate& b) override;
  void rect(const Rect& r) override;
  void quadric(const Quadric& q) override;

  // GL's evaluators on the CPU (course 8.2.2), in Mesa's order and arithmetic: each glEvalCoord
  // gives a vertex, with colour, normal and texture coordinate from their maps where enabled.
  void evaluator(const Evaluator& ev) override;

  glm::vec3 currentNormal_{0, 0, 1};
  glm::vec4 currentTex_{0, 0, 0, 1};
  bool texOn1D_ = false, texOn2D_ = false;
  GLuint bound1D_ = 0, bound2D_ = 0;
  // What a texture's sampler cannot say, by texture: GL_CLAMP on s, t (the shader clamps the
  // coordinate); and in WebGL 2, which has no border colour, where one shows (GL_CLAMP_TO_BORDER, or
  // GL_CLAMP with a linear filter) the wrap modes, filter and colour ff.frag reproduces it with.
  struct SamplerRules {
    bool clampS = false, clampT = false;
    bool borderS = false, borderT = false;
    int wrapS = 0, wrapT = 0;
    bool linear = false;
    glm::vec4 border{0};
  };
  std::map<GLuint, SamplerRules> wraps_;

  // ---- programs ----
  // Which texture unit target is in force: GL_TEXTURE_2D wins over GL_TEXTURE_1D.
  int textureTarget() const { return texOn2D_ && bound2D_ ? 2 : texOn1D_ && bound1D_ ? 1 : 0; }

  ProgramEntry& program(Kind kind, bool cpu, bool stipple);

  ProgramEntry compile(Kind kind, bool cpu, bool stipple, int target);

  // Uniforms: only the groups that changed since this program last saw them.
  void sync(ProgramEntry& p, bool cpu, int target);

  // ---- primitive assembly on the CPU (GL 2.1, 2.6 and 3.3-3.6) ----
  // The modelview, projection and normal matrices of the block being assembled.
  // In float, as Mesa keeps its matrices: the combined matrix P * MV takes vertices to clip space.
  glm::mat4 blockMv_{1.0f}, blockMvp_{1.0f};
  glm::mat3 blockNormal_{1.0f};
  // Attributes the block does not give take GL's current values.
  bool hasColor_ = false, hasNormal_ = false, hasTex_ = false;
  XVertex transform(const Vertex& v) const;
  glm::vec2 toWindow(const glm::vec4& c) const;
  static GpuVertex gpu(const XVertex& v, const glm::vec4& clip, const glm::vec4& color, float dist);
  void batch(Kind k, bool stipple, size_t count);
  // A filled triangle of the block's own vertices, by index.
  void pushShared(bool stipple, std::initializer_list<const XVertex*> vs);
  void push(Kind k, bool stipple, std::initializer_list<GpuVertex> vs);

  void emitPoint(const XVertex& v, const glm::vec4& color);

  void emitLine(const XVertex& a, const XVertex& b, float dist0, const glm::vec4* flat);

  // provoking: the index in `poly` of the legacy provoking vertex (flat shading).
  struct Poly {  // a polygon's vertices, by address (no allocation for triangles and quads)
    const XVertex* const* v;
    size_t n;
    size_t size() const { return n; }
    const XVertex* operator[](size_t i) const { return v[i]; }
    const XVertex* const* begin() const { return v; }
    const XVertex* const* end() const { return v + n; }
  };
  void emitPolygon(Poly poly, const glm::vec4* flat, bool quad, size_t provoking);

  // `last`: flush (upload and draw) after this block; a quadric's many small GLU blocks are
  // assembled into one upload and flushed once (one upload per block made GLU_LINE slow).
  void assemble(unsigned mode, const std::vector<Vertex>& in, bool color, bool normal, bool tex, bool last = true);

  // Everything assembly reads besides the geometry: the viewport, the state that changes how
  // primitives are assembled, the matrices and GL's current values. Shared by the block and the
  // quadric caches' keys.
  uint64_t assemblyStateHash(uint64_t h) const;
  uint64_t quadricKey(const Quadric& q);
  uint64_t blockKey(unsigned mode, const std::vector<Vertex>& in) const;
  void drawBatches(const Stream& buf, const std::vector<Batch>& batches);
  void flush();
};

}  // namespace lab::ff
