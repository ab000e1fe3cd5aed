// The modern renderer's programs: one specialised per state (defines on ff.vert / ff.frag), its
// uniforms looked up once and sent when their group changed.
#include "common/ff/modern_impl.hpp"

namespace lab::ff {

ProgramEntry& ModernRenderer::Impl::program(Kind kind, bool cpu, bool stipple) {
  // The key: everything that changes the code.
  std::array<uint64_t, 2> k{0, 0};
  int bit = 0;
  auto put = [&](uint64_t v, int bits) {  // bit by bit into two words
    for (int b = 0; b < bits; ++b, ++bit)
      if (v >> b & 1) k[size_t(bit / 64)] |= uint64_t(1) << (bit % 64);
  };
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
  put(s.shadeModel == gl::Flat, 1);
  const int target = textureTarget();
  put(unsigned(target), 2);
  if (target) {
    const unsigned env = s.texEnv;
    put(env == gl::Modulate ? 0 : env == gl::Replace ? 1 : env == gl::Decal ? 2 : env == gl::Blend ? 3 : 4, 3);
    const SamplerRules& w = wraps_[target == 1 ? bound1D_ : bound2D_];
    put(w.clampS, 1);
    put(w.clampT && target == 2, 1);
    put(w.borderS, 1);
    put(w.borderT, 1);
    if (w.borderS || w.borderT) {
      auto mode = [](int m) { return m == tex::Repeat ? 0u : m == tex::MirroredRepeat ? 1u : 2u; };
      put(mode(w.wrapS), 2);
      put(mode(w.wrapT), 2);
      put(w.linear, 1);
    } else {
      bit += 5;
    }
  } else {
    bit += 12;
  }
  put(s.fog ? (s.fogParams.mode == gl::Linear ? 1 : s.fogParams.mode == gl::Exp ? 2 : 3) : 0, 2);
  put(s.alphaTest && s.alphaFunc != gl::Always ? (s.alphaFunc - gl::Never + 1) : 0, 4);
  put((kind == kLines || kind == kWideLines) && stipple, 1);
  put(kind == kTriangles && stipple, 1);
#ifdef LAB_WEBGL
  put(s.logicOp, 1);
  put(s.logicOp ? s.logicOpMode - 0x1500u : 0, 4);  // GL_CLEAR .. GL_SET
  put(!s.logicOp && movesSourceFactor(), 1);
#endif
  auto it = programs_.find(k);
  if (it == programs_.end()) it = programs_.emplace(k, compile(kind, cpu, stipple, target)).first;
  ProgramEntry& p = it->second;
  p.program.use();
  sync(p, cpu, target);
#ifdef LAB_WEBGL
  webglBlend(p);
#endif
  return p;
}

ProgramEntry ModernRenderer::Impl::compile(Kind kind, bool cpu, bool stipple, int target) {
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
    // Unlit and flat, the CPU assembly gives every vertex of a primitive its provoking vertex's
    // colour: flat outputs carry it unchanged, with nothing to interpolate per fragment.
    if (s.shadeModel == gl::Flat) def("FLAT");
  }
  if (target) {
    def("TEXTURE", std::to_string(target));
    char env[16];
    std::snprintf(env, sizeof env, "0x%04X", s.texEnv);
    def("ENV", env);
    const SamplerRules& w = wraps_[target == 1 ? bound1D_ : bound2D_];
    if (w.clampS) def("CLAMP_S");
    if (w.clampT && target == 2) def("CLAMP_T");
    if (w.borderS) def("BORDER_S");
    if (w.borderT) def("BORDER_T");
    if (w.borderS || w.borderT) {
      def("WRAP_S", std::to_string(w.wrapS));
      def("WRAP_T", std::to_string(w.wrapT));
      if (w.linear) def("LINEAR_FILTER");
    }
  }
#ifdef LAB_WEBGL
  if (s.logicOp) {
    char op[16];
    std::snprintf(op, sizeof op, "0x%04X", s.logicOpMode);
    def("LOGIC_OP", op);
  } else if (movesSourceFactor()) {
    def("SRC_FACTOR");
  }
#endif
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
  p.borderColor = loc("uBorderColor");
  p.dest = loc("uDest");
  p.srcFactor = loc("uSrcFactor");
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
  if (p.dest >= 0) glUniform1i(p.dest, 1);
  return p;
}

void ModernRenderer::Impl::sync(ProgramEntry& p, bool cpu, int target) {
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
    const GLuint id = target == 1 ? bound1D_ : bound2D_;
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(target == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D, id);
    if (p.borderColor >= 0) glUniform4fv(p.borderColor, 1, glm::value_ptr(wraps_[id].border));
  }
}
#ifdef LAB_WEBGL
// WebGL 2 refuses a constant colour factor with a constant alpha one (GL_INVALID_OPERATION: WebGL
// 2.0, 6.13); GL allows it. The source's factor is then applied in ff.frag (SRC_FACTOR: the source
// colour times the constant, exactly the blender's product) and the blend takes GL_ONE for it.
// GL_MIN and GL_MAX ignore the factors: nothing to move.
bool ModernRenderer::Impl::movesSourceFactor() const {
  auto colour = [](unsigned f) { return f == gl::ConstantColor || f == gl::OneMinusConstantColor; };
  auto alpha = [](unsigned f) { return f == gl::ConstantAlpha || f == gl::OneMinusConstantAlpha; };
  const bool clash = (colour(s.blendSrcRGB) && alpha(s.blendDstRGB)) || (alpha(s.blendSrcRGB) && colour(s.blendDstRGB));
  return s.blend && clash && s.blendEquation != gl::Min && s.blendEquation != gl::Max;
}

void ModernRenderer::Impl::webglBlend(ProgramEntry& p) {
  if (s.logicOp) {
    // GL: the logic op replaces blending (GL 3.3, 4.1.11). ff.frag combines the fragment with
    // this draw's destination, copied from the framebuffer first (overlapping primitives of one
    // draw see the destination from before it).
    glDisable(GL_BLEND);
    glActiveTexture(GL_TEXTURE1);
    if (!destTex_ || destW_ != frameW_ || destH_ != frameH_) {
      if (!destTex_) glGenTextures(1, &destTex_);
      glBindTexture(GL_TEXTURE_2D, destTex_);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, frameW_, frameH_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      destW_ = frameW_;
      destH_ = frameH_;
    }
    glBindTexture(GL_TEXTURE_2D, destTex_);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, frameW_, frameH_);
    glActiveTexture(GL_TEXTURE0);
    return;
  }
  if (!s.blend) {
    glDisable(GL_BLEND);
    return;  // the factors are unused
  }
  glEnable(GL_BLEND);
  const bool move = movesSourceFactor();
  // In the alpha channel a constant colour factor is the constant's alpha: the same as GL's
  // constant alpha factor, which WebGL 2 takes beside the other.
  auto alpha = [](unsigned f) {
    return f == gl::ConstantColor ? gl::ConstantAlpha : f == gl::OneMinusConstantColor ? gl::OneMinusConstantAlpha : f;
  };
  // Under GL_MIN / GL_MAX a refused pair is still refused, though unused: GL_ONE stands in.
  auto legal = [&](unsigned f) {
    const bool constant = f == gl::ConstantAlpha || f == gl::OneMinusConstantAlpha;
    return (s.blendEquation == gl::Min || s.blendEquation == gl::Max) && constant ? gl::One : f;
  };
  glBlendFuncSeparate(move ? GLenum(GL_ONE) : GLenum(s.blendSrcRGB), legal(s.blendDstRGB), alpha(s.blendSrcAlpha),
                      alpha(s.blendDstAlpha));
  if (move && p.srcFactor >= 0) {
    const glm::vec4& k = s.blendColor;
    glm::vec3 f = s.blendSrcRGB == gl::ConstantColor ? glm::vec3(k) : s.blendSrcRGB == gl::OneMinusConstantColor ? glm::vec3(1) - glm::vec3(k)
                : s.blendSrcRGB == gl::ConstantAlpha ? glm::vec3(k.a) : glm::vec3(1 - k.a);
    glUniform4f(p.srcFactor, f.r, f.g, f.b, 1);
  }
}
#endif

}  // namespace lab::ff
