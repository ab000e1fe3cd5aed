// The modern renderer (modern.hpp): the walk's state mirrored, textures, geometry, the frame.
#include "common/ff/modern_impl.hpp"

namespace lab::ff {

uint64_t fingerprint(const Texture& t) {
  uint64_t h = kFnvOffset;
  const int rules[6] = {t.dim, t.wrapS, t.wrapT, t.magFilter, t.minFilter, int(t.mipmaps)};
  h = fnv1a(rules, sizeof rules, h);
  h = fnv1a(&t.border[0], sizeof(float) * 4, h);
  auto texels = [&](const tex::Texels& x) {
    h = fnv1a(&x.width, sizeof x.width, h);
    h = fnv1a(&x.height, sizeof x.height, h);
    h = fnv1a(x.rgba.data(), x.rgba.size(), h);
  };
  texels(t.image);
  for (const SubImage& s : t.subImages) {
    h = fnv1a(&s.x, sizeof s.x, h);
    h = fnv1a(&s.y, sizeof s.y, h);
    texels(s.texels);
  }
  return h;
}

ModernRenderer::Impl::~Impl() {
  for (Tex& t : textures_)
    if (t.id) glDeleteTextures(1, &t.id);
}

void ModernRenderer::Impl::beginFrame(int w, int h) {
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

void ModernRenderer::Impl::resetGl() {
  glClearColor(0, 0, 0, 0);
  glClearDepth(1);
  glDisable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ZERO);
  glBlendEquation(GL_FUNC_ADD);
  glBlendColor(0, 0, 0, 0);
#ifndef LAB_WEBGL  // WebGL 2 has no logic ops (emulated: logicOp below)
  glDisable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_COPY);
#endif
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
#ifndef LAB_WEBGL  // WebGL 2's points always take gl_PointSize
  glEnable(GL_PROGRAM_POINT_SIZE);
#endif
}

void ModernRenderer::Impl::endFrame() {
  resetGl();
  glViewport(0, 0, frameW_, frameH_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_1D, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void ModernRenderer::Impl::section(const std::string& name) {
  if (name == "init") {
    inInit_ = true;
    texCalls_.clear();
    return;
  }
  if (inInit_) syncTextures();
  inInit_ = false;
}

void ModernRenderer::Impl::logicOp(unsigned op) {
  s.logicOpMode = op;
#ifndef LAB_WEBGL
  glLogicOp(op);
#endif
}

void ModernRenderer::Impl::viewport(int x, int y, int w, int h) {
  vx_ = x; vy_ = y; vw_ = w; vh_ = h;
  glViewport(x, y, w, h);
}

void ModernRenderer::Impl::enable(unsigned cap, bool on) {
  auto gl = [&](GLenum c) { on ? glEnable(c) : glDisable(c); };
  switch (cap) {
    case gl::Lighting: s.lighting = on; break;
    case gl::Normalize: s.normalize = on; break;
    case gl::CullFace: s.cull = on; break;
    case gl::LineStippleCap: s.lineStipple = on; break;
    case gl::PolygonStippleCap: s.polygonStipple = on; break;
    case gl::FogCap: s.fog = on; break;
    case gl::BlendCap: s.blend = on; gl(GL_BLEND); break;
    case gl::ColorLogicOp:
      s.logicOp = on;
#ifndef LAB_WEBGL
      gl(GL_COLOR_LOGIC_OP);
#endif
      break;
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

void ModernRenderer::Impl::matrix(const MatrixOp& o) {
  auto& st = matrixMode_ == gl::Projection ? projection_ : modelview_;
  if (o.kind == MatrixOp::Push) st.push_back(st.back());
  else if (o.kind == MatrixOp::Pop) { if (st.size() > 1) st.pop_back(); }
  else if (o.kind == MatrixOp::Identity) st.back() = glm::dmat4(1.0);
  else if (o.kind == MatrixOp::Load) st.back() = matrixOf(o);
  else st.back() = st.back() * matrixOf(o);
  ++vMatrices_;
}

void ModernRenderer::Impl::light(int i, unsigned pname, const float* v, int n) {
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

void ModernRenderer::Impl::lightModel(unsigned pname, const float* v, int) {
  switch (pname) {
    case gl::LightModelAmbient: model_.ambient = glm::make_vec4(v); break;
    case gl::LightModelLocalViewer: model_.localViewer = v[0] != 0; break;
    case gl::LightModelTwoSide: model_.twoSide = v[0] != 0; break;
    case gl::LightModelColorControl: model_.separateSpecular = unsigned(v[0]) == gl::SeparateSpecularColor; break;
  }
  ++vLighting_;
}

void ModernRenderer::Impl::material(unsigned face, unsigned pname, const float* v, int) {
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

void ModernRenderer::Impl::polygonMode(unsigned face, unsigned m) {
  if (face != gl::Back) s.polygonFront = m;
  if (face != gl::Front) s.polygonBack = m;
}

void ModernRenderer::Impl::lineStipple(int factor, uint16_t pattern) {
  s.stippleFactor = factor;
  s.stipplePattern = pattern;
  ++vMisc_;
}

void ModernRenderer::Impl::texEnv(unsigned pname, const float* v, int) {
  if (pname == gl::TextureEnvMode) s.texEnv = unsigned(v[0]);
  else { s.texEnvColor = glm::make_vec4(v); ++vMisc_; }
}

void ModernRenderer::Impl::fog(unsigned pname, const float* v, int) {
  switch (pname) {
    case gl::FogMode: s.fogParams.mode = unsigned(v[0]); break;
    case gl::FogDensity: s.fogParams.density = v[0]; break;
    case gl::FogStart: s.fogParams.start = v[0]; break;
    case gl::FogEnd: s.fogParams.end = v[0]; break;
    case gl::FogColor: s.fogParams.color = glm::make_vec4(v); break;
  }
  ++vMisc_;
}

void ModernRenderer::Impl::syncTextures() {
  uint64_t key = kFnvOffset;
  for (const TexCall& c : texCalls_) {
    const uint64_t k = c.t ? fingerprint(*c.t) : 0;
    key = fnv1a(&c.index, sizeof c.index, key);
    key = fnv1a(&k, sizeof k, key);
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
    const bool linear = c.t->magFilter != tex::Nearest;
    SamplerRules& r = wraps_[t.id];
    r = SamplerRules();
    r.clampS = c.t->wrapS == tex::Clamp;
    r.clampT = c.t->dim == 2 && c.t->wrapT == tex::Clamp;
#ifdef LAB_WEBGL
    // No border colour in WebGL 2: the sampler clamps to the edge, and where the border would show
    // ff.frag fetches and filters the texels itself (BORDER_S, BORDER_T).
    r.borderS = c.t->wrapS == tex::ClampToBorder || (r.clampS && linear);
    r.borderT = c.t->dim == 2 && (c.t->wrapT == tex::ClampToBorder || (r.clampT && linear));
    r.wrapS = c.t->wrapS;
    r.wrapT = c.t->dim == 2 ? c.t->wrapT : tex::ClampToEdge;
    r.linear = linear;
    r.border = c.t->border;
    glBindTexture(t.target, t.id);
    if (r.clampS || c.t->wrapS == tex::ClampToBorder) glTexParameteri(t.target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    if (r.clampT || (c.t->dim == 2 && c.t->wrapT == tex::ClampToBorder))
      glTexParameteri(t.target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
#else
    // GL_CLAMP: the shader clamps the coordinate, the sampler then takes the border (linear
    // filters: half the border colour blends in at the edge, as GL_CLAMP did) or the edge texel.
    const GLint clamp = linear ? GL_CLAMP_TO_BORDER : GL_CLAMP_TO_EDGE;
    if (r.clampS) glTexParameteri(t.target, GL_TEXTURE_WRAP_S, clamp);
    if (r.clampT) glTexParameteri(t.target, GL_TEXTURE_WRAP_T, clamp);
#endif
  }
  texCallsKey_ = key;
}

// The model's texture target as GL's (in WebGL 2 a 1D texture is an N x 1 2D one: gl.hpp).
static GLenum glTarget(unsigned target) { return target == gl::Texture1D ? GL_TEXTURE_1D : GL_TEXTURE_2D; }

void ModernRenderer::Impl::newTexture(int, unsigned target) {
  glGenTextures(1, &creating_);
  glBindTexture(glTarget(target), creating_);
}

void ModernRenderer::Impl::texImage(unsigned target, int level, const tex::Texels& t, const std::string&) {
  if (target == gl::Texture1D) glTexImage1D(target, level, GL_RGBA8, t.width, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
  else glTexImage2D(target, level, GL_RGBA8, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
}

void ModernRenderer::Impl::texSubImage(unsigned target, int x, int y, const tex::Texels& t, const std::string&) {
  glTexSubImage2D(glTarget(target), 0, x, y, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
}

void ModernRenderer::Impl::texParameter(unsigned target, unsigned pname, const float* v, int n) {
#ifdef LAB_WEBGL
  if (n == 4) return;  // the border colour: ff.frag's (syncTextures)
  if ((pname == gl::TextureWrapS || pname == gl::TextureWrapT) && int(v[0]) == tex::ClampToBorder) return;
#else
  if (n == 4) return glTexParameterfv(target, pname, v);
#endif
  // GL_CLAMP is not a core wrap mode: syncTextures sets its stand-in once the filters are known.
  if ((pname == gl::TextureWrapS || pname == gl::TextureWrapT) && int(v[0]) == tex::Clamp) return;
  glTexParameteri(glTarget(target), pname, GLint(v[0]));
}

void ModernRenderer::Impl::bindTexture(unsigned target, int index) {
  const GLuint id = size_t(index) < textures_.size() ? textures_[size_t(index)].id : 0;
  if (target == gl::Texture1D) bound1D_ = id;
  else bound2D_ = id;
}

void ModernRenderer::Impl::immediate(const Immediate& b) {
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

void ModernRenderer::Impl::rect(const Rect& r) {
  // glRect: a GL_POLYGON (x1, y1), (x2, y1), (x2, y2), (x1, y2), normal (0, 0, 1) current.
  std::vector<Vertex> v(4);
  const float xs[4] = {r.x1, r.x2, r.x2, r.x1}, ys[4] = {r.y1, r.y1, r.y2, r.y2};
  for (int i = 0; i < 4; ++i) v[size_t(i)].position = {xs[i], ys[i], 0, 1};
  assemble(gl::Polygon, v, false, false, false);
}

void ModernRenderer::Impl::quadric(const Quadric& q) {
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

void ModernRenderer::Impl::evaluator(const Evaluator& ev) {
  // The maps evaluated on the CPU as GL's evaluators do (common/ff/evaluate), then assembled
  // block by block like glBegin / glEnd; the current colour, normal and texture coordinates are
  // left as the last evaluated vertex set them.
  const Evaluated e = evaluate(ev);
  for (const Evaluated::Block& b : e.blocks) {
    assemble(b.mode, b.vertices, e.color, e.normal, e.tex);
    if (b.vertices.empty()) continue;
    if (e.color) s.color = b.vertices.back().color;
    if (e.normal) currentNormal_ = b.vertices.back().normal;
    if (e.tex) currentTex_ = b.vertices.back().texcoord;
  }
}

ModernRenderer::ModernRenderer() : impl_(new Impl) { impl_->resetGl(); }
ModernRenderer::~ModernRenderer() = default;

void ModernRenderer::draw(const FrameDesc& frame, int width, int height) {
  impl_->phong_ = frame.phong;
  walk(frame, *impl_, width, height);
}

}  // namespace lab::ff
