#include "common/ff/modern.hpp"

#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <tuple>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "common/math/assembly.hpp"
#include "common/math/evaluator.hpp"
#include "common/ff/emitter.hpp"
#include "common/ff/walk.hpp"
#include "common/gl/gpu.hpp"

namespace lab::ff {

namespace {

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

uint64_t fnv(uint64_t h, const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}
uint64_t fingerprint(const Texture& t) {
  uint64_t h = 1469598103934665603ull;
  const int rules[6] = {t.dim, t.wrapS, t.wrapT, t.magFilter, t.minFilter, int(t.mipmaps)};
  h = fnv(h, rules, sizeof rules);
  h = fnv(h, &t.border[0], sizeof(float) * 4);
  auto texels = [&](const tex::Texels& x) {
    h = fnv(h, &x.width, sizeof x.width);
    h = fnv(h, &x.height, sizeof x.height);
    h = fnv(h, x.rgba.data(), x.rgba.size());
  };
  texels(t.image);
  for (const SubImage& s : t.subImages) {
    h = fnv(h, &s.x, sizeof s.x);
    h = fnv(h, &s.y, sizeof s.y);
    texels(s.texels);
  }
  return h;
}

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
  GLint stippleFactor = -1, stipplePattern = -1, polygonRows = -1, texture = -1, envColor = -1;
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

// A word-at-a-time hash of raw bytes (the keys of cached blocks).
uint64_t hashBytes(uint64_t h, const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    uint64_t w;
    std::memcpy(&w, p + i, 8);
    h = (h ^ w) * 0x100000001b3ull;
    h ^= h >> 29;
  }
  for (; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

}  // namespace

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
  std::map<uint64_t, ProgramEntry> programs_;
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

  ~Impl() override {
    for (Tex& t : textures_)
      if (t.id) glDeleteTextures(1, &t.id);
  }

  const glm::dmat4& mv() const { return modelview_.back(); }
  const glm::dmat4& proj() const { return projection_.back(); }

  // ---- Emitter ----
  void beginFrame(int w, int h) override {
    s = State();
    frameW_ = w;
    frameH_ = h;
    vx_ = vy_ = 0;
    vw_ = w;
    vh_ = h;
    glViewport(0, 0, w, h);
    matrixMode_ = gl::Modelview;
    modelview_.assign(1, glm::dmat4(1.0));
    projection_.assign(1, glm::dmat4(1.0));
    lights_ = lab::light::Lighting::defaultLights();
    model_ = LightModel();
    // Everything else the twin's glPopAttrib restores: texturing, the current normal and
    // texture coordinate.
    texOn1D_ = texOn2D_ = false;
    bound1D_ = bound2D_ = 0;
    currentNormal_ = {0, 0, 1};
    currentTex_ = {0, 0, 0, 1};
    ++vMatrices_; ++vLighting_; ++vMaterial_; ++vMisc_;
  }
  // GL's initial state for what the renderer sets directly: at the start, and after every frame.
  void resetGl() {
    glClearColor(0, 0, 0, 0);
    glClearDepth(1);
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glBlendEquation(GL_FUNC_ADD);
    glBlendColor(0, 0, 0, 0);
    glDisable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_COPY);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDepthRange(0, 1);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0, 0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glEnable(GL_PROGRAM_POINT_SIZE);
  }
  void endFrame() override {
    resetGl();
    glViewport(0, 0, frameW_, frameH_);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_1D, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  void section(const std::string& name) override {
    if (name == "init") {
      inInit_ = true;
      texCalls_.clear();
      return;
    }
    if (inInit_) syncTextures();
    inInit_ = false;
  }
  void viewport(int x, int y, int w, int h) override {
    vx_ = x; vy_ = y; vw_ = w; vh_ = h;
    glViewport(x, y, w, h);
  }
  void scissor(int x, int y, int w, int h) override { glScissor(x, y, w, h); }
  void clearColor(const glm::vec4& c) override { glClearColor(c.r, c.g, c.b, c.a); }
  void clearDepth(double d) override { glClearDepth(d); }
  void clear(unsigned mask) override { glClear(mask); }
  void enable(unsigned cap, bool on) override {
    auto gl = [&](GLenum c) { on ? glEnable(c) : glDisable(c); };
    switch (cap) {
      case gl::Lighting: s.lighting = on; break;
      case gl::Normalize: s.normalize = on; break;
      case gl::CullFace: s.cull = on; break;
      case gl::LineStippleCap: s.lineStipple = on; break;
      case gl::PolygonStippleCap: s.polygonStipple = on; break;
      case gl::FogCap: s.fog = on; break;
      case gl::BlendCap: s.blend = on; gl(GL_BLEND); break;
      case gl::ColorLogicOp: s.logicOp = on; gl(GL_COLOR_LOGIC_OP); break;
      case gl::DepthTest: s.depthTest = on; gl(GL_DEPTH_TEST); break;
      case gl::AlphaTest: s.alphaTest = on; break;
      case gl::ScissorTest: gl(GL_SCISSOR_TEST); break;
      case gl::PolygonOffsetFill: gl(GL_POLYGON_OFFSET_FILL); break;
      case gl::Texture1D: texOn1D_ = on; break;
      case gl::Texture2D: texOn2D_ = on; break;
      default:
        if (cap >= gl::Light0 && cap < gl::Light0 + 8) { lights_[cap - gl::Light0].enabled = on; ++vLighting_; }
    }
  }
  void matrixMode(unsigned m) override { matrixMode_ = m; }
  void matrix(const MatrixOp& o) override {
    auto& st = matrixMode_ == gl::Projection ? projection_ : modelview_;
    if (o.kind == MatrixOp::Push) st.push_back(st.back());
    else if (o.kind == MatrixOp::Pop) { if (st.size() > 1) st.pop_back(); }
    else if (o.kind == MatrixOp::Identity) st.back() = glm::dmat4(1.0);
    else if (o.kind == MatrixOp::Load) st.back() = matrixOf(o);
    else st.back() = st.back() * matrixOf(o);
    ++vMatrices_;
  }
  void light(int i, unsigned pname, const float* v, int n) override {
    Light& L = lights_[size_t(i)];
    const glm::mat4 m = glm::mat4(mv());
    switch (pname) {
      case gl::Ambient: L.ambient = glm::make_vec4(v); break;
      case gl::Diffuse: L.diffuse = glm::make_vec4(v); break;
      case gl::Specular: L.specular = glm::make_vec4(v); break;
      case gl::Position: L.position = m * glm::make_vec4(v); break;  // into eye coordinates, as glLight does
      case gl::SpotDirection: L.spotDirection = glm::mat3(m) * glm::make_vec3(v); break;
      case gl::SpotExponent: L.spotExponent = v[0]; break;
      case gl::SpotCutoff: L.spotCutoff = v[0]; break;
      case gl::ConstantAttenuation: L.constantAttenuation = v[0]; break;
      case gl::LinearAttenuation: L.linearAttenuation = v[0]; break;
      case gl::QuadraticAttenuation: L.quadraticAttenuation = v[0]; break;
    }
    (void)n;
    ++vLighting_;
  }
  void lightModel(unsigned pname, const float* v, int) override {
    switch (pname) {
      case gl::LightModelAmbient: model_.ambient = glm::make_vec4(v); break;
      case gl::LightModelLocalViewer: model_.localViewer = v[0] != 0; break;
      case gl::LightModelTwoSide: model_.twoSide = v[0] != 0; break;
      case gl::LightModelColorControl: model_.separateSpecular = unsigned(v[0]) == gl::SeparateSpecularColor; break;
    }
    ++vLighting_;
  }
  void material(unsigned face, unsigned pname, const float* v, int) override {
    for (Material* m : {&s.front, &s.back}) {
      if ((m == &s.front && face == gl::Back) || (m == &s.back && face == gl::Front)) continue;
      switch (pname) {
        case gl::Ambient: m->ambient = glm::make_vec4(v); break;
        case gl::Diffuse: m->diffuse = glm::make_vec4(v); break;
        case gl::Specular: m->specular = glm::make_vec4(v); break;
        case gl::Emission: m->emission = glm::make_vec4(v); break;
        case gl::Shininess: m->shininess = v[0]; break;
      }
    }
    ++vMaterial_;
  }
  void color(const glm::vec4& c) override { s.color = c; }
  void shadeModel(unsigned m) override { s.shadeModel = m; }
  void polygonMode(unsigned face, unsigned m) override {
    if (face != gl::Back) s.polygonFront = m;
    if (face != gl::Front) s.polygonBack = m;
  }
  void frontFace(unsigned m) override { s.frontFace = m; glFrontFace(m); }
  void cullFace(unsigned m) override { s.cullFace = m; }
  void pointSize(float v) override { s.pointSize = v; ++vMisc_; }
  void lineWidth(float w) override { s.lineWidth = w; }
  void lineStipple(int factor, uint16_t pattern) override {
    s.stippleFactor = factor;
    s.stipplePattern = pattern;
    ++vMisc_;
  }
  void polygonStipple(const std::array<uint8_t, 128>& m) override { s.polygonPattern = m; ++vMisc_; }
  void texEnv(unsigned pname, const float* v, int) override {
    if (pname == gl::TextureEnvMode) s.texEnv = unsigned(v[0]);
    else { s.texEnvColor = glm::make_vec4(v); ++vMisc_; }
  }
  void fog(unsigned pname, const float* v, int) override {
    switch (pname) {
      case gl::FogMode: s.fogParams.mode = unsigned(v[0]); break;
      case gl::FogDensity: s.fogParams.density = v[0]; break;
      case gl::FogStart: s.fogParams.start = v[0]; break;
      case gl::FogEnd: s.fogParams.end = v[0]; break;
      case gl::FogColor: s.fogParams.color = glm::make_vec4(v); break;
    }
    ++vMisc_;
  }
  void blendFunc(unsigned a, unsigned b, unsigned c, unsigned d) override { glBlendFuncSeparate(a, b, c, d); }
  void blendEquation(unsigned e) override { glBlendEquation(e); }
  void blendColor(const glm::vec4& c) override { glBlendColor(c.r, c.g, c.b, c.a); }
  void logicOp(unsigned op) override { glLogicOp(op); }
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
  void syncTextures() {
    uint64_t key = 1469598103934665603ull;
    for (const TexCall& c : texCalls_) {
      const uint64_t k = c.t ? fingerprint(*c.t) : 0;
      key = fnv(key, &c.index, sizeof c.index);
      key = fnv(key, &k, sizeof k);
    }
    if (key == texCallsKey_ && !textures_.empty()) return;
    if (key == texCallsKey_ && texCalls_.empty()) return;
    for (Tex& t : textures_)
      if (t.id) glDeleteTextures(1, &t.id);
    textures_.clear();
    for (const TexCall& c : texCalls_) {
      if (textures_.size() <= size_t(c.index)) textures_.resize(size_t(c.index) + 1);
      Tex& t = textures_[size_t(c.index)];
      if (!c.t) {
        glDeleteTextures(1, &t.id);
        t = Tex();
        continue;
      }
      Emitter::genTexture(c.index, *c.t);
      t.id = creating_;
      t.target = c.t->dim == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
      // GL_CLAMP: the shader clamps the coordinate, the sampler then takes the border (linear
      // filters: half the border colour blends in at the edge, as GL_CLAMP did) or the edge texel.
      const GLint clamp = c.t->magFilter == tex::Nearest ? GL_CLAMP_TO_EDGE : GL_CLAMP_TO_BORDER;
      if (c.t->wrapS == tex::Clamp) glTexParameteri(t.target, GL_TEXTURE_WRAP_S, clamp);
      if (c.t->dim == 2 && c.t->wrapT == tex::Clamp) glTexParameteri(t.target, GL_TEXTURE_WRAP_T, clamp);
      wraps_[t.id] = {c.t->wrapS == tex::Clamp, c.t->dim == 2 && c.t->wrapT == tex::Clamp};
    }
    texCallsKey_ = key;
  }
  // The calls of one texture's creation (Emitter::genTexture), run for real during syncTextures.
  GLuint creating_ = 0;
  void newTexture(int, unsigned target) override {
    glGenTextures(1, &creating_);
    glBindTexture(target, creating_);
  }
  void pixelStore(unsigned pname, int value) override { glPixelStorei(pname, value); }
  void texImage(unsigned target, int level, const tex::Texels& t, const std::string&) override {
    if (target == gl::Texture1D) glTexImage1D(target, level, GL_RGBA8, t.width, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
    else glTexImage2D(target, level, GL_RGBA8, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
  }
  void texSubImage(unsigned target, int x, int y, const tex::Texels& t, const std::string&) override {
    glTexSubImage2D(target, 0, x, y, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
  }
  void texParameter(unsigned target, unsigned pname, const float* v, int n) override {
    if (n == 4) return glTexParameterfv(target, pname, v);
    // GL_CLAMP is not a core wrap mode: syncTextures sets its stand-in once the filters are known.
    if ((pname == gl::TextureWrapS || pname == gl::TextureWrapT) && int(v[0]) == tex::Clamp) return;
    glTexParameteri(target, pname, GLint(v[0]));
  }
  void bindTexture(unsigned target, int index) override {
    const GLuint id = size_t(index) < textures_.size() ? textures_[size_t(index)].id : 0;
    if (target == gl::Texture1D) bound1D_ = id;
    else bound2D_ = id;
  }

  // ---- geometry ----
  void immediate(const Immediate& b) override {
    // What the block does not give per vertex comes from GL's current values; what it gives
    // becomes current (the colour through the walk's glColor tracking).
    const bool color = b.attribs & Immediate::Color, normal = b.attribs & (Immediate::Normal | Immediate::BlockNormal),
               tex = b.attribs & (Immediate::TexCoord1 | Immediate::TexCoord2);
    if (b.attribs & Immediate::BlockNormal) currentNormal_ = b.normal;
    assemble(b.mode, b.vertices, color, normal && !(b.attribs & Immediate::BlockNormal), tex);
    if (!b.vertices.empty()) {
      if (color) s.color = b.vertices.back().color;
      if (b.attribs & Immediate::Normal) currentNormal_ = b.vertices.back().normal;
      if (tex) currentTex_ = b.vertices.back().texcoord;
    }
  }
  void rect(const Rect& r) override {
    // glRect: a GL_POLYGON (x1, y1), (x2, y1), (x2, y2), (x1, y2), normal (0, 0, 1) current.
    std::vector<Vertex> v(4);
    const float xs[4] = {r.x1, r.x2, r.x2, r.x1}, ys[4] = {r.y1, r.y1, r.y2, r.y2};
    for (int i = 0; i < 4; ++i) v[size_t(i)].position = {xs[i], ys[i], 0, 1};
    assemble(gl::Polygon, v, false, false, false);
  }
  void quadric(const Quadric& q) override {
    const bool gpuPath = q.style.drawStyle == glu::Fill && s.polygonFront == gl::Fill && s.polygonBack == gl::Fill &&
                         s.shadeModel == gl::Smooth && !s.polygonStipple;
    if (!gpuPath) {
      // Points, lines, silhouettes, polygon modes, flat shading: GLU's own blocks, assembled as GL would.
      const bool normals = q.style.normals != glu::None;
      // The whole quadric's assembly is kept like a large block's, keyed by its GLU parameters
      // and everything assembly reads, so a wireframe sphere is not rebuilt every frame.
      const uint64_t key = quadricKey(q);
      if (auto hit = blocks_.find(key); hit != blocks_.end()) {
        drawBatches(*hit->second.buffers, hit->second.batches);
        if (normals) currentNormal_ = hit->second.lastNormal;
        if (q.style.texture) currentTex_ = hit->second.lastTex;
        return;
      }
      if (blocks_.size() >= 64) blocks_.clear();
      const QuadricMesh m = mesh(q);
      for (size_t k = 0; k < m.size(); ++k) {
        const QuadricPrimitive& p = m[k];
        std::vector<Vertex> v(p.vertices.size());
        for (size_t i = 0; i < v.size(); ++i) {
          v[i].position = glm::vec4(p.vertices[i].position, 1);
          v[i].normal = p.vertices[i].normal;
          v[i].texcoord = glm::vec4(p.vertices[i].texcoord, 0, 1);
        }
        assemble(p.mode, v, false, normals, q.style.texture, false);
        if (!v.empty()) {
          if (normals) currentNormal_ = v.back().normal;
          if (q.style.texture) currentTex_ = v.back().texcoord;
        }
      }
      if (!data_.empty()) {
        caching_ = key;
        CachedBlock& c = blocks_[key];
        c.lastNormal = currentNormal_;
        c.lastTex = currentTex_;
      }
      flush();
      return;
    }
    auto key = std::make_tuple(int(q.kind), q.radius, q.topRadius, q.height, q.innerRadius, q.startAngle, q.sweepAngle,
                               q.slices, q.stacks, q.style.normals, q.style.orientation, q.style.drawStyle, q.style.texture);
    auto it = meshes_.find(key);
    if (it == meshes_.end()) {
      if (meshes_.size() >= 64) meshes_.clear();  // parameters dragged in the panel make new shapes
      it = meshes_.emplace(key, std::make_unique<IndexedMesh>(mesh(q))).first;
    }
    program(kTriangles, false, false);
    glVertexAttrib4f(3, s.color.r, s.color.g, s.color.b, s.color.a);
    if (!q.style.texture) glVertexAttrib4f(4, currentTex_.s, currentTex_.t, currentTex_.p, currentTex_.q);
    glVertexAttrib1f(5, 0);
    if (s.cull) {
      glEnable(GL_CULL_FACE);
      glCullFace(s.cullFace);
    }
    it->second->draw();
    if (s.cull) glDisable(GL_CULL_FACE);
    if (q.style.normals != glu::None) currentNormal_ = it->second->last.normal;
    if (q.style.texture) currentTex_ = glm::vec4(it->second->last.texcoord, 0, 1);
  }

  // GL's evaluators on the CPU (course 8.2.2), in Mesa's order and arithmetic: each glEvalCoord
  // gives a vertex, with colour, normal and texture coordinate from their maps where enabled.
  void evaluator(const Evaluator& ev) override {
    const bool two = ev.surface();
    const Map *vertex = nullptr, *color = nullptr, *normal = nullptr, *tex = nullptr;
    for (const Map& m : ev.maps) {
      const unsigned t = m.target;
      if (t == gl::Map1Vertex4 || t == gl::Map2Vertex4 || ((t == gl::Map1Vertex3 || t == gl::Map2Vertex3) && !vertex))
        vertex = &m;
      else if (t == gl::Map1Color4 || t == gl::Map2Color4) color = &m;
      else if (t == gl::Map1Normal || t == gl::Map2Normal) normal = &m;
      else if (t == gl::Map1TexCoord2 || t == gl::Map2TexCoord2 || ((t == gl::Map1TexCoord1 || t == gl::Map2TexCoord1) && !tex))
        tex = &m;
    }
    if (!vertex) return;  // glEvalCoord draws nothing without a vertex map
    const bool autoNormal = two && ev.autoNormal;
    auto at = [&](float u, float v) {
      auto value = [&](const Map& m, glm::vec4& out) {
        const float uu = (u - m.u1) * (1.0f / (m.u2 - m.u1));
        const float vv = two ? (v - m.v1) * (1.0f / (m.v2 - m.v1)) : 0.0f;
        float d[4] = {0, 0, 0, 1};
        if (two) eval::surface(m.points.data(), mapSize(m.target), m.uorder, m.vorder, uu, vv, d);
        else eval::curve(m.points.data(), mapSize(m.target), m.uorder, uu, d);
        out = {d[0], d[1], d[2], d[3]};
      };
      Vertex x;
      if (color) value(*color, x.color);
      if (tex) value(*tex, x.texcoord);
      if (normal) {
        glm::vec4 n;
        value(*normal, n);
        x.normal = glm::vec3(n);
      }
      const int size = mapSize(vertex->target);
      if (autoNormal) {
        // GL_AUTO_NORMAL: n = (dp/du x dp/dv) / |...|, with the rational form for 4 components.
        const float uu = (u - vertex->u1) * (1.0f / (vertex->u2 - vertex->u1));
        const float vv = (v - vertex->v1) * (1.0f / (vertex->v2 - vertex->v1));
        float p[4] = {0, 0, 0, 1}, du[4] = {0, 0, 0, 0}, dv[4] = {0, 0, 0, 0};
        eval::surfaceDerivatives(vertex->points.data(), size, vertex->uorder, vertex->vorder, uu, vv, p, du, dv);
        if (size == 4)
          for (int k = 0; k < 3; ++k) {
            du[k] = du[k] * p[3] - du[3] * p[k];
            dv[k] = dv[k] * p[3] - dv[3] * p[k];
          }
        const glm::vec3 n = glm::cross(glm::vec3(du[0], du[1], du[2]), glm::vec3(dv[0], dv[1], dv[2]));
        const float len = glm::length(n);
        x.normal = len > 0 ? n / len : n;
        x.position = {p[0], p[1], p[2], size == 4 ? p[3] : 1.0f};
      } else {
        value(*vertex, x.position);
        if (size == 3) x.position.w = 1;
      }
      return x;
    };
    const bool hasNormal = normal || autoNormal;
    auto block = [&](unsigned mode, const std::vector<Vertex>& v) {
      assemble(mode, v, color != nullptr, hasNormal, tex != nullptr);
      if (v.empty()) return;
      if (color) s.color = v.back().color;
      if (hasNormal) currentNormal_ = v.back().normal;
      if (tex) currentTex_ = v.back().texcoord;
    };
    std::vector<Vertex> v;
    if (!ev.grid) {
      for (const glm::vec2& c : ev.coords) v.push_back(at(c.x, c.y));
      return block(ev.mode, v);
    }
    const int i2 = ev.i2 < 0 ? ev.nu : ev.i2, j2 = ev.j2 < 0 ? ev.nv : ev.j2;
    const float du = (ev.gu2 - ev.gu1) / float(ev.nu), u1 = ev.gu1 + float(ev.i1) * du;
    if (!two) {  // glEvalMesh1: one strip (GL_LINE) or points, u stepped by du
      float u = u1;
      for (int i = ev.i1; i <= i2; ++i, u += du) v.push_back(at(u, 0));
      return block(ev.meshMode == gl::Point ? gl::Points : gl::LineStrip, v);
    }
    const float dv = (ev.gv2 - ev.gv1) / float(ev.nv), v1 = ev.gv1 + float(ev.j1) * dv;
    float uf, vf;
    int i, j;
    if (ev.meshMode == gl::Point) {
      for (vf = v1, j = ev.j1; j <= j2; ++j, vf += dv)
        for (uf = u1, i = ev.i1; i <= i2; ++i, uf += du) v.push_back(at(uf, vf));
      block(gl::Points, v);
    } else if (ev.meshMode == gl::Line) {  // the rows, then the columns, each a line strip
      for (vf = v1, j = ev.j1; j <= j2; ++j, vf += dv) {
        v.clear();
        for (uf = u1, i = ev.i1; i <= i2; ++i, uf += du) v.push_back(at(uf, vf));
        block(gl::LineStrip, v);
      }
      for (uf = u1, i = ev.i1; i <= i2; ++i, uf += du) {
        v.clear();
        for (vf = v1, j = ev.j1; j <= j2; ++j, vf += dv) v.push_back(at(uf, vf));
        block(gl::LineStrip, v);
      }
    } else {  // GL_FILL: a triangle strip per row, (u, v) and (u, v + dv) in turn
      for (vf = v1, j = ev.j1; j < j2; ++j, vf += dv) {
        v.clear();
        for (uf = u1, i = ev.i1; i <= i2; ++i, uf += du) {
          v.push_back(at(uf, vf));
          v.push_back(at(uf, vf + dv));
        }
        block(gl::TriangleStrip, v);
      }
    }
  }

  glm::vec3 currentNormal_{0, 0, 1};
  glm::vec4 currentTex_{0, 0, 0, 1};
  bool texOn1D_ = false, texOn2D_ = false;
  GLuint bound1D_ = 0, bound2D_ = 0;
  std::map<GLuint, std::pair<bool, bool>> wraps_;  // texture -> GL_CLAMP on s, t

  // ---- programs ----
  // Which texture unit target is in force: GL_TEXTURE_2D wins over GL_TEXTURE_1D.
  int textureTarget() const { return texOn2D_ && bound2D_ ? 2 : texOn1D_ && bound1D_ ? 1 : 0; }

  ProgramEntry& program(Kind kind, bool cpu, bool stipple) {
    // The key: everything that changes the code.
    uint64_t k = 0;
    int bit = 0;
    auto put = [&](uint64_t v, int bits) { k |= v << bit; bit += bits; };
    put(cpu, 1);
    const bool lit = s.lighting;
    put(lit, 1);
    if (lit) {
      put(model_.twoSide, 1);
      put(model_.localViewer, 1);
      put(model_.separateSpecular, 1);
      put(phong_, 1);
      put(s.normalize, 1);
      for (const Light& L : lights_) {
        put(L.enabled, 1);
        if (!L.enabled) { bit += 3; continue; }
        put(L.position.w != 0, 1);
        put(L.spotCutoff != 180, 1);
        put(L.position.w != 0 && (L.constantAttenuation != 1 || L.linearAttenuation != 0 || L.quadraticAttenuation != 0), 1);
      }
    } else {
      bit += 5 + 32;
    }
    put(s.shadeModel == gl::Flat && lit, 1);
    const int target = textureTarget();
    put(unsigned(target), 2);
    if (target) {
      const unsigned env = s.texEnv;
      put(env == gl::Modulate ? 0 : env == gl::Replace ? 1 : env == gl::Decal ? 2 : env == gl::Blend ? 3 : 4, 3);
      const auto w = wraps_[target == 1 ? bound1D_ : bound2D_];
      put(w.first, 1);
      put(w.second && target == 2, 1);
    } else {
      bit += 5;
    }
    put(s.fog ? (s.fogParams.mode == gl::Linear ? 1 : s.fogParams.mode == gl::Exp ? 2 : 3) : 0, 2);
    put(s.alphaTest && s.alphaFunc != gl::Always ? (s.alphaFunc - gl::Never + 1) : 0, 4);
    put((kind == kLines || kind == kWideLines) && stipple, 1);
    put(kind == kTriangles && stipple, 1);
    auto it = programs_.find(k);
    if (it == programs_.end()) it = programs_.emplace(k, compile(kind, cpu, stipple, target)).first;
    ProgramEntry& p = it->second;
    p.program.use();
    sync(p, cpu, target);
    return p;
  }

  ProgramEntry compile(Kind kind, bool cpu, bool stipple, int target) {
    std::string d;
    auto def = [&](const std::string& name, const std::string& value = "1") { d += "#define " + name + " " + value + "\n"; };
    if (cpu) def("CPU_INPUT");
    std::vector<int> slots;
    if (s.lighting) {
      def("LIGHTING");
      if (model_.twoSide) def("TWO_SIDE");
      if (model_.localViewer) def("LOCAL_VIEWER");
      if (model_.separateSpecular) def("SEPARATE_SPECULAR");
      if (phong_) def("PER_FRAGMENT");
      if (s.normalize) def("NORMALIZE");
      if (s.shadeModel == gl::Flat) def("FLAT");
      std::string calls;
      for (int i = 0; i < lab::light::kMaxLights; ++i) {
        const Light& L = lights_[size_t(i)];
        if (!L.enabled) continue;
        const bool positional = L.position.w != 0;
        const bool attenuated =
            positional && (L.constantAttenuation != 1 || L.linearAttenuation != 0 || L.quadraticAttenuation != 0);
        calls += "light(" + std::to_string(slots.size()) + ", " + (positional ? "true" : "false") + ", " +
                 (L.spotCutoff != 180 ? "true" : "false") + ", " + (attenuated ? "true" : "false") +
                 ", back, V, n, sum, spec); ";
        slots.push_back(i);
      }
      def("NUM_LIGHTS", std::to_string(slots.size()));
      def("LIGHTS", calls);
    } else {
      def("NUM_LIGHTS", "0");
      def("LIGHTS", "");
    }
    if (target) {
      def("TEXTURE", std::to_string(target));
      char env[16];
      std::snprintf(env, sizeof env, "0x%04X", s.texEnv);
      def("ENV", env);
      const auto w = wraps_[target == 1 ? bound1D_ : bound2D_];
      if (w.first) def("CLAMP_S");
      if (w.second && target == 2) def("CLAMP_T");
    }
    if (s.fog) {
      char m[16];
      std::snprintf(m, sizeof m, "0x%04X", s.fogParams.mode);
      def("FOG", m);
    }
    if (s.alphaTest && s.alphaFunc != gl::Always) {
      char m[16];
      std::snprintf(m, sizeof m, "0x%04X", s.alphaFunc);
      def("ALPHA_FUNC", m);
    }
    if ((kind == kLines || kind == kWideLines) && stipple) def("LINE_STIPPLE");
    if (kind == kTriangles && stipple) def("POLYGON_STIPPLE");
    ProgramEntry p;
    p.program = Program("common/ff.vert", "common/ff.frag", d);
    const GLuint id = p.program.id();
    auto loc = [&](const std::string& n) { return glGetUniformLocation(id, n.c_str()); };
    p.modelView = loc("uModelView");
    p.projection = loc("uProjection");
    p.normalMatrix = loc("uNormalMatrix");
    p.pointSize = loc("uPointSize");
    p.stippleFactor = loc("uStippleFactor");
    p.stipplePattern = loc("uStipplePattern");
    p.polygonRows = loc("uPolygonRows[0]");
    p.texture = loc("uTexture");
    p.envColor = loc("uEnvColor");
    p.fogColor = loc("uFogColor");
    p.fogDensity = loc("uFogDensity");
    p.fogStart = loc("uFogStart");
    p.fogEnd = loc("uFogEnd");
    p.alphaRef = loc("uAlphaRef");
    for (auto [name, f] : {std::make_pair("uFrontFace.", &p.front), std::make_pair("uBackFace.", &p.back)}) {
      const std::string n = name;
      *f = {loc(n + "scene"), loc(n + "alpha"), loc(n + "shininess")};
    }
    for (size_t k = 0; k < slots.size(); ++k) {
      const std::string n = "uLight[" + std::to_string(k) + "].", idx = "[" + std::to_string(k) + "].";
      ProgramEntry::LightLoc l{loc(n + "position"), loc(n + "direction"), loc(n + "halfVector"), loc(n + "spotDirection"),
                               loc(n + "spotExponent"), loc(n + "spotCosCutoff"), loc(n + "attenuation"), {}};
      for (int face = 0; face < 2; ++face) {
        const std::string pre = (face ? "uBackProducts" : "uFrontProducts") + idx;
        l.products[face][0] = loc(pre + "ambient");
        l.products[face][1] = loc(pre + "diffuse");
        l.products[face][2] = loc(pre + "specular");
      }
      p.lights.push_back(l);
    }
    p.lightIndex = slots;
    p.program.use();
    if (p.texture >= 0) glUniform1i(p.texture, 0);
    return p;
  }

  // Uniforms: only the groups that changed since this program last saw them.
  void sync(ProgramEntry& p, bool cpu, int target) {
    if (!cpu && p.matrices != vMatrices_) {
      const glm::mat4 m = glm::mat4(mv());
      glUniformMatrix4fv(p.modelView, 1, GL_FALSE, glm::value_ptr(m));
      glUniformMatrix4fv(p.projection, 1, GL_FALSE, glm::value_ptr(glm::mat4(proj())));
      const glm::mat3 n = glm::inverseTranspose(glm::mat3(m));
      glUniformMatrix3fv(p.normalMatrix, 1, GL_FALSE, glm::value_ptr(n));
      p.matrices = vMatrices_;
    }
    if (s.lighting && p.lighting != vLighting_) {
      // What a light contributes that no vertex changes (Mesa precomputes the same).
      for (size_t k = 0; k < p.lights.size(); ++k) {
        const Light& L = lights_[size_t(p.lightIndex[k])];
        const auto& l = p.lights[k];
        glUniform4fv(l.position, 1, glm::value_ptr(L.position));
        const glm::vec3 dir = glm::normalize(glm::vec3(L.position));
        glUniform3fv(l.direction, 1, glm::value_ptr(dir));
        const glm::vec3 half = glm::normalize(dir + glm::vec3(0, 0, 1));
        glUniform3fv(l.halfVector, 1, glm::value_ptr(half));
        const glm::vec3 spot = glm::normalize(L.spotDirection);
        glUniform3fv(l.spotDirection, 1, glm::value_ptr(spot));
        glUniform1f(l.spotExponent, L.spotExponent);
        glUniform1f(l.spotCosCutoff, float(std::cos(double(L.spotCutoff) * M_PI / 180.0)));
        glUniform3f(l.attenuation, L.constantAttenuation, L.linearAttenuation, L.quadraticAttenuation);
      }
      p.lighting = vLighting_;
      p.material = ~0ull;  // the products depend on the lights' colours too
    }
    if (s.lighting && p.material != vMaterial_) {
      int face = 0;
      for (auto [m, f] : {std::make_pair(&s.front, &p.front), std::make_pair(&s.back, &p.back)}) {
        const glm::vec3 scene = glm::vec3(m->emission) + glm::vec3(model_.ambient) * glm::vec3(m->ambient);
        glUniform3fv(f->scene, 1, glm::value_ptr(scene));
        glUniform1f(f->alpha, m->diffuse.a);
        glUniform1f(f->shininess, m->shininess);
        for (size_t k = 0; k < p.lights.size(); ++k) {
          const Light& L = lights_[size_t(p.lightIndex[k])];
          const glm::vec3 a = glm::vec3(L.ambient) * glm::vec3(m->ambient), d = glm::vec3(L.diffuse) * glm::vec3(m->diffuse),
                          sp = glm::vec3(L.specular) * glm::vec3(m->specular);
          glUniform3fv(p.lights[k].products[face][0], 1, glm::value_ptr(a));
          glUniform3fv(p.lights[k].products[face][1], 1, glm::value_ptr(d));
          glUniform3fv(p.lights[k].products[face][2], 1, glm::value_ptr(sp));
        }
        ++face;
      }
      p.material = vMaterial_;
    }
    if (p.misc != vMisc_) {
      glUniform1f(p.pointSize, std::max(1.0f, std::round(s.pointSize)));
      glUniform1i(p.stippleFactor, std::max(1, s.stippleFactor));
      glUniform1i(p.stipplePattern, int(s.stipplePattern));
      if (p.polygonRows >= 0) {
        int rows[32];
        for (int r = 0; r < 32; ++r) {
          unsigned word = 0;
          for (int byte = 0; byte < 4; ++byte) {
            const uint8_t b = s.polygonPattern[size_t(r * 4 + byte)];
            for (int bit = 0; bit < 8; ++bit)  // most significant bit first: x = 8 * byte + bit
              if (b & (0x80 >> bit)) word |= 1u << (8 * byte + bit);
          }
          rows[r] = int(word);
        }
        glUniform1iv(p.polygonRows, 32, rows);
      }
      glUniform4fv(p.envColor, 1, glm::value_ptr(s.texEnvColor));
      glUniform4fv(p.fogColor, 1, glm::value_ptr(s.fogParams.color));
      glUniform1f(p.fogDensity, s.fogParams.density);
      glUniform1f(p.fogStart, s.fogParams.start);
      glUniform1f(p.fogEnd, s.fogParams.end);
      glUniform1f(p.alphaRef, s.alphaRef);
      p.misc = vMisc_;
    }
    if (target) {
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(target == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D, target == 1 ? bound1D_ : bound2D_);
    }
  }

  // ---- primitive assembly on the CPU (GL 2.1, 2.6 and 3.3-3.6) ----
  // The modelview, projection and normal matrices of the block being assembled.
  // In float, as Mesa keeps its matrices: the combined matrix P * MV takes vertices to clip space.
  glm::mat4 blockMv_{1.0f}, blockMvp_{1.0f};
  glm::mat3 blockNormal_{1.0f};
  // Attributes the block does not give take GL's current values.
  bool hasColor_ = false, hasNormal_ = false, hasTex_ = false;
  XVertex transform(const Vertex& v) const {
    XVertex x;
    const glm::vec4 e = blockMv_ * v.position;
    x.clip = blockMvp_ * v.position;
    x.eye = glm::vec3(e) / (e.w != 0 ? e.w : 1.0f);
    x.normal = blockNormal_ * (hasNormal_ ? v.normal : currentNormal_);
    x.color = hasColor_ ? v.color : s.color;
    x.tex = hasTex_ ? v.texcoord : currentTex_;
    x.win = toWindow(x.clip);
    return x;
  }
  glm::vec2 toWindow(const glm::vec4& c) const {
    return {(c.x / c.w * 0.5f + 0.5f) * float(vw_) + float(vx_), (c.y / c.w * 0.5f + 0.5f) * float(vh_) + float(vy_)};
  }
  static GpuVertex gpu(const XVertex& v, const glm::vec4& clip, const glm::vec4& color, float dist) {
    return {{clip.x, clip.y, clip.z, clip.w}, {v.eye.x, v.eye.y, v.eye.z}, {v.normal.x, v.normal.y, v.normal.z},
            {color.r, color.g, color.b, color.a}, {v.tex.x, v.tex.y, v.tex.z, v.tex.w}, dist};
  }
  void batch(Kind k, bool stipple, size_t count) {
    if (batches_.empty() || batches_.back().kind != k || batches_.back().stipple != stipple)
      batches_.push_back({k, stipple, indices_.size(), 0});
    batches_.back().count += count;
  }
  // A filled triangle of the block's own vertices, by index.
  void pushShared(bool stipple, std::initializer_list<const XVertex*> vs) {
    batch(kTriangles, stipple, vs.size());
    for (const XVertex* x : vs) {
      GLint& i = slot_[size_t(x - blockBase_)];
      if (i < 0) {
        i = GLint(data_.size());
        data_.push_back(gpu(*x, x->clip, x->color, 0));
      }
      indices_.push_back(GLuint(i));
    }
  }
  void push(Kind k, bool stipple, std::initializer_list<GpuVertex> vs) {
    batch(k, stipple, vs.size());
    for (const auto& v : vs) {
      indices_.push_back(GLuint(data_.size()));
      data_.push_back(v);
    }
  }

  void emitPoint(const XVertex& v, const glm::vec4& color) {
    // A non-antialiased point (GL 2.1, 3.3) is a square of side w = round(size) centred at
    // (floor(x) + 1/2, floor(y) + 1/2) when w is odd and at (floor(x + 1/2), floor(y + 1/2)) when w
    // is even. Core-profile points are centred at the vertex itself, so the vertex moves there.
    const float w = std::max(1.0f, std::round(s.pointSize));
    glm::vec4 clip = v.clip;
    // Rasterizers snap window coordinates to a sub-pixel grid (1/256 px in llvmpipe) first;
    // doing so here keeps 99.99999 (float round-off of 100) from becoming 99.
    const glm::vec2 win = glm::round(v.win * 256.0f) / 256.0f;
    const bool odd = int(w) % 2 == 1;
    const glm::vec2 centre = odd ? glm::floor(win) + 0.5f : glm::floor(win + 0.5f);
    clip.x = ((centre.x - float(vx_)) / float(vw_) * 2.0f - 1.0f) * clip.w;
    clip.y = ((centre.y - float(vy_)) / float(vh_) * 2.0f - 1.0f) * clip.w;
    push(kPoints, false, {gpu(v, clip, color, 0)});
  }

  void emitLine(const XVertex& a, const XVertex& b, float dist0, const glm::vec4* flat) {
    const glm::vec2 d = b.win - a.win;
    const bool xMajor = std::fabs(d.x) >= std::fabs(d.y);
    // The stipple counter advances one per fragment along the major axis (GL 2.1, 3.4.2).
    const float len = xMajor ? std::fabs(d.x) : std::fabs(d.y);
    const glm::vec4 ca = flat ? *flat : a.color, cb = flat ? *flat : b.color;
    if (s.lineWidth <= 1.0f) {
      push(kLines, s.lineStipple, {gpu(a, a.clip, ca, dist0), gpu(b, b.clip, cb, dist0 + len)});
      return;
    }
    // A non-antialiased wide line (GL 2.1, 3.4.2): an x-major line covers a column of `width`
    // pixels at each x, i.e. the parallelogram offset by +-width/2 vertically (horizontally for a
    // y-major line). Offsets are made in window pixels and mapped back to clip space.
    const float hw = std::round(s.lineWidth) * 0.5f;
    const glm::vec2 off = xMajor ? glm::vec2(0, hw) : glm::vec2(hw, 0);
    auto shift = [&](const glm::vec4& clip, glm::vec2 px) {
      glm::vec4 c = clip;
      c.x += px.x * 2.0f / float(vw_) * clip.w;
      c.y += px.y * 2.0f / float(vh_) * clip.w;
      return c;
    };
    const auto v0 = gpu(a, shift(a.clip, -off), ca, dist0), v1 = gpu(b, shift(b.clip, -off), cb, dist0 + len);
    const auto v2 = gpu(b, shift(b.clip, off), cb, dist0 + len), v3 = gpu(a, shift(a.clip, off), ca, dist0);
    push(kWideLines, s.lineStipple, {v0, v1, v2, v0, v2, v3});  // glLineStipple applies, not the polygon stipple
  }

  // provoking: the index in `poly` of the legacy provoking vertex (flat shading).
  struct Poly {  // a polygon's vertices, by address (no allocation for triangles and quads)
    const XVertex* const* v;
    size_t n;
    size_t size() const { return n; }
    const XVertex* operator[](size_t i) const { return v[i]; }
    const XVertex* const* begin() const { return v; }
    const XVertex* const* end() const { return v + n; }
  };
  void emitPolygon(Poly poly, const glm::vec4* flat, bool quad, size_t provoking) {
    // Orientation from the signed area in window coordinates (GL 2.1, 2.14.1 / 3.5.1).
    float area = 0;
    for (size_t i = 0; i < poly.size(); ++i) {
      const glm::vec2& p = poly[i]->win;
      const glm::vec2& q = poly[(i + 1) % poly.size()]->win;
      area += p.x * q.y - q.x * p.y;
    }
    const bool front = (area > 0) == (s.frontFace == gl::CCW);
    if (s.cull) {
      if (s.cullFace == gl::FrontAndBack) return;
      if ((s.cullFace == gl::Front) == front) return;
    }
    const unsigned mode = front ? s.polygonFront : s.polygonBack;
    if (mode == gl::Point) {
      for (const XVertex* v : poly) emitPoint(*v, flat ? *flat : v->color);
    } else if (mode == gl::Line) {
      for (size_t i = 0; i < poly.size(); ++i) emitLine(*poly[i], *poly[(i + 1) % poly.size()], 0, flat);
    } else {
      auto tri = [&](const XVertex* a, const XVertex* b, const XVertex* c) {
        if (!flat) return pushShared(s.polygonStipple, {a, b, c});
        push(kTriangles, s.polygonStipple, {gpu(*a, a->clip, *flat, 0), gpu(*b, b->clip, *flat, 0), gpu(*c, c->clip, *flat, 0)});
      };
      const bool litFlat = s.lighting && s.shadeModel == gl::Flat;
      if (quad) {
        // A GL_QUADS quad (a, b, c, d) is split as GL splits it, (a, b, d) and (b, c, d): both
        // triangles hold d, its provoking vertex, and the diagonal b-d decides how smooth colours
        // blend across it.
        tri(poly[0], poly[1], poly[3]);
        tri(poly[1], poly[2], poly[3]);
      } else {
        // A convex polygon (and a quad-strip quad) is filled as a fan around its first vertex;
        // lit and flat, each triangle is rotated so that the provoking vertex comes last.
        for (size_t i = 1; i + 1 < poly.size(); ++i) {
          const XVertex* t[3] = {poly[0], poly[i], poly[i + 1]};
          if (litFlat) {
            const XVertex* p = poly[provoking];
            if (t[0] == p) tri(t[1], t[2], t[0]);
            else if (t[1] == p) tri(t[2], t[0], t[1]);
            else tri(t[0], t[1], t[2]);
          } else {
            tri(t[0], t[1], t[2]);
          }
        }
      }
    }
  }

  // `last`: flush (upload and draw) after this block; a quadric's many small GLU blocks are
  // assembled into one upload and flushed once (one upload per block made GLU_LINE slow).
  void assemble(unsigned mode, const std::vector<Vertex>& in, bool color, bool normal, bool tex, bool last = true) {
    hasColor_ = color;
    hasNormal_ = normal;
    hasTex_ = tex;
    const int n = int(in.size());
    std::vector<XVertex> v(in.size());
    blockMv_ = glm::mat4(mv());
    blockMvp_ = glm::mat4(proj()) * blockMv_;
    blockNormal_ = glm::inverseTranspose(glm::mat3(blockMv_));
    if (in.size() >= 256 && last && data_.empty()) {
      const uint64_t key = blockKey(mode, in);
      auto it = blocks_.find(key);
      if (it != blocks_.end()) return drawBatches(*it->second.buffers, it->second.batches);
      if (blocks_.size() >= 16) blocks_.clear();  // parameters dragged in the panel make new blocks
      caching_ = key;
    }
    for (size_t i = 0; i < in.size(); ++i) v[i] = transform(in[i]);
    blockBase_ = v.data();
    slot_.assign(v.size(), -1);
    const AssemblyCount count = countPrimitives(mode, n);
    // Unlit flat shading: every primitive takes its provoking vertex's colour. (Lit, the
    // program's flat outputs do it with the lit colour.)
    const bool flatShade = s.shadeModel == gl::Flat && !s.lighting;
    auto flatOf = [&](int prim) -> const glm::vec4* {
      return flatShade ? &v[size_t(provokingVertex(mode, prim, n))].color : nullptr;
    };
    switch (mode) {
      case gl::Points:
        for (const auto& p : v) emitPoint(p, p.color);
        break;
      case gl::Lines:
        for (int i = 0; i < count.lines; ++i) emitLine(v[size_t(2 * i)], v[size_t(2 * i + 1)], 0, flatOf(i));
        break;
      case gl::LineStrip:
      case gl::LineLoop: {
        float dist = 0;  // the stipple counter continues along a strip or loop
        for (int i = 0; i < count.lines; ++i) {
          const XVertex& a = v[size_t(i)];
          const XVertex& b = v[size_t((i + 1) % n)];
          emitLine(a, b, dist, flatOf(i));
          const glm::vec2 d = b.win - a.win;
          dist += std::max(std::fabs(d.x), std::fabs(d.y));
        }
        break;
      }
      case gl::Triangles:
      case gl::TriangleStrip:
      case gl::TriangleFan:
        for (int i = 0; i < count.polygons; ++i) {
          int a, b, c;
          if (mode == gl::Triangles) { a = 3 * i; b = a + 1; c = a + 2; }
          else if (mode == gl::TriangleFan) { a = 0; b = i + 1; c = i + 2; }
          else if (i % 2 == 0) { a = i; b = i + 1; c = i + 2; }
          else { a = i + 1; b = i; c = i + 2; }  // odd strip triangles keep the strip's orientation
          const XVertex* t[3] = {&v[size_t(a)], &v[size_t(b)], &v[size_t(c)]};
          emitPolygon({t, 3}, flatOf(i), false, 2);
        }
        break;
      case gl::Quads:
      case gl::QuadStrip:
        for (int i = 0; i < count.polygons; ++i) {
          const size_t k = size_t(mode == gl::Quads ? 4 * i : 2 * i);
          const XVertex* q[4] = {&v[k], &v[k + 1], &v[mode == gl::Quads ? k + 2 : k + 3], &v[mode == gl::Quads ? k + 3 : k + 2]};
          emitPolygon({q, 4}, flatOf(i), mode == gl::Quads, mode == gl::Quads ? 3 : 2);
        }
        break;
      case gl::Polygon:
        if (count.polygons) {
          std::vector<const XVertex*> p;
          for (const auto& x : v) p.push_back(&x);
          emitPolygon({p.data(), p.size()}, flatOf(0), false, 0);
        }
        break;
    }
    if (last) flush();
  }

  // Everything assembly reads besides the geometry: the viewport, the state that changes how
  // primitives are assembled, the matrices and GL's current values. Shared by the block and the
  // quadric caches' keys.
  uint64_t assemblyStateHash(uint64_t h) const {
    const int ints[] = {hasColor_, hasNormal_, hasTex_, vx_, vy_, vw_, vh_, int(s.polygonFront), int(s.polygonBack),
                        int(s.frontFace), s.cull, int(s.cullFace), int(s.shadeModel), s.lighting, s.lineStipple, s.polygonStipple};
    h = hashBytes(h, ints, sizeof ints);
    const float floats[] = {s.pointSize, s.lineWidth};
    h = hashBytes(h, floats, sizeof floats);
    h = hashBytes(h, &blockMvp_, sizeof blockMvp_);
    h = hashBytes(h, &blockMv_, sizeof blockMv_);
    h = hashBytes(h, &s.color, sizeof s.color);
    h = hashBytes(h, &currentNormal_, sizeof currentNormal_);
    h = hashBytes(h, &currentTex_, sizeof currentTex_);
    return h | 1;  // never 0
  }
  uint64_t quadricKey(const Quadric& q) {
    blockMv_ = glm::mat4(mv());
    blockMvp_ = glm::mat4(proj()) * blockMv_;
    uint64_t h = 7809847782465536322ull;
    const double d[] = {q.radius, q.topRadius, q.height, q.innerRadius, q.startAngle, q.sweepAngle};
    h = hashBytes(h, d, sizeof d);
    const int qi[] = {int(q.kind), q.slices, q.stacks, q.style.drawStyle, q.style.normals, q.style.orientation, q.style.texture};
    return assemblyStateHash(hashBytes(h, qi, sizeof qi));
  }
  uint64_t blockKey(unsigned mode, const std::vector<Vertex>& in) const {
    uint64_t h = 1469598103934665603ull;
    h = hashBytes(h, in.data(), in.size() * sizeof(Vertex));
    const int m = int(mode);
    return assemblyStateHash(hashBytes(h, &m, sizeof m));
  }
  void drawBatches(const Stream& buf, const std::vector<Batch>& batches) {
    glBindVertexArray(buf.vao);
    for (const Batch& b : batches) {
      program(b.kind, true, b.stipple);
      glDrawElements(b.kind == kPoints ? GL_POINTS : b.kind == kLines ? GL_LINES : GL_TRIANGLES, GLsizei(b.count),
                     GL_UNSIGNED_INT, reinterpret_cast<void*>(b.first * sizeof(GLuint)));
    }
    glBindVertexArray(0);
  }
  void flush() {
    if (!data_.empty()) {
      Stream* buf = &stream_;
      if (caching_) {
        CachedBlock& c = blocks_[caching_];
        c.buffers = std::make_unique<Stream>();
        c.batches = batches_;
        buf = c.buffers.get();
      }
      glBindVertexArray(buf->vao);
      glBindBuffer(GL_ARRAY_BUFFER, buf->vbo);
      const GLenum usage = caching_ ? GL_STATIC_DRAW : GL_STREAM_DRAW;
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data_.size() * sizeof(GpuVertex)), data_.data(), usage);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices_.size() * sizeof(GLuint)), indices_.data(), usage);
      drawBatches(*buf, batches_);
    }
    caching_ = 0;
    batches_.clear();
    data_.clear();
    indices_.clear();
  }
};

ModernRenderer::ModernRenderer() : impl_(new Impl) { impl_->resetGl(); }
ModernRenderer::~ModernRenderer() = default;

void ModernRenderer::draw(const FrameDesc& frame, int width, int height) {
  impl_->phong_ = frame.phong;
  walk(frame, *impl_, width, height);
}

}  // namespace lab::ff
