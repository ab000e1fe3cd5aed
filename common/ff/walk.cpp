#include "common/ff/walk.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

#include <glm/gtc/type_ptr.hpp>

namespace lab::ff {

namespace {

// How many levels a run of matrix ops pushes (negative: pops).
int stackChange(const Transform& t) {
  int d = 0;
  for (const MatrixOp& o : t) d += o.kind == MatrixOp::Push ? 1 : o.kind == MatrixOp::Pop ? -1 : 0;
  return d;
}

void materials(Emitter& e, const Material& curF, const Material& curB, const Material& f, const Material& b) {
  // 5.3: one call per property that changed; GL_FRONT_AND_BACK when both faces take one value.
  auto prop = [&](unsigned pname, const float* cf, const float* cb, const float* wf, const float* wb, int n) {
    auto same = [n](const float* x, const float* y) {
      for (int i = 0; i < n; ++i)
        if (x[i] != y[i]) return false;
      return true;
    };
    const bool df = !same(cf, wf), db = !same(cb, wb);
    if (!df && !db) return;
    if (same(wf, wb)) e.material(gl::FrontAndBack, pname, wf, n);
    else {
      if (df) e.material(gl::Front, pname, wf, n);
      if (db) e.material(gl::Back, pname, wb, n);
    }
  };
  prop(gl::Ambient, glm::value_ptr(curF.ambient), glm::value_ptr(curB.ambient), glm::value_ptr(f.ambient),
       glm::value_ptr(b.ambient), 4);
  prop(gl::Diffuse, glm::value_ptr(curF.diffuse), glm::value_ptr(curB.diffuse), glm::value_ptr(f.diffuse),
       glm::value_ptr(b.diffuse), 4);
  prop(gl::Specular, glm::value_ptr(curF.specular), glm::value_ptr(curB.specular), glm::value_ptr(f.specular),
       glm::value_ptr(b.specular), 4);
  prop(gl::Emission, glm::value_ptr(curF.emission), glm::value_ptr(curB.emission), glm::value_ptr(f.emission),
       glm::value_ptr(b.emission), 4);
  prop(gl::Shininess, &curF.shininess, &curB.shininess, &f.shininess, &b.shininess, 1);
}

unsigned targetOf(const FrameDesc& d, int texture) {
  return d.textures[size_t(texture)].dim == 1 ? gl::Texture1D : gl::Texture2D;
}

// Brings GL from `cur` to `want`, emitting each call that changes something.
void applyState(const FrameDesc& d, Emitter& e, State& cur, const State& want) {
  const bool wasLit = cur.lighting;  // cap() below updates cur.lighting
  auto cap = [&](unsigned c, bool& have, bool w) {
    if (have != w) e.enable(c, w);
    have = w;
  };
  if (cur.color != want.color) e.color(want.color);
  if (cur.shadeModel != want.shadeModel) e.shadeModel(want.shadeModel);
  if (want.lighting || cur.lighting) materials(e, cur.front, cur.back, want.front, want.back);
  cap(gl::Lighting, cur.lighting, want.lighting);
  cap(gl::Normalize, cur.normalize, want.normalize);
  if (cur.polygonFront != want.polygonFront || cur.polygonBack != want.polygonBack) {
    if (want.polygonFront == want.polygonBack) e.polygonMode(gl::FrontAndBack, want.polygonFront);
    else {
      if (cur.polygonFront != want.polygonFront) e.polygonMode(gl::Front, want.polygonFront);
      if (cur.polygonBack != want.polygonBack) e.polygonMode(gl::Back, want.polygonBack);
    }
  }
  if (cur.frontFace != want.frontFace) e.frontFace(want.frontFace);
  // (cullFace 0: unsettle's mark that the call is written even while culling is off.)
  if ((want.cull || cur.cullFace == 0) && cur.cullFace != want.cullFace) { e.cullFace(want.cullFace); cur.cullFace = want.cullFace; }
  cap(gl::CullFace, cur.cull, want.cull);
  if (cur.pointSize != want.pointSize) e.pointSize(want.pointSize);
  if (cur.lineWidth != want.lineWidth) e.lineWidth(want.lineWidth);
  if (want.lineStipple && (cur.stippleFactor != want.stippleFactor || cur.stipplePattern != want.stipplePattern)) {
    e.lineStipple(want.stippleFactor, want.stipplePattern);
    cur.stippleFactor = want.stippleFactor;
    cur.stipplePattern = want.stipplePattern;
  }
  cap(gl::LineStippleCap, cur.lineStipple, want.lineStipple);
  if (want.polygonStipple && cur.polygonPattern != want.polygonPattern) {
    e.polygonStipple(want.polygonPattern);
    cur.polygonPattern = want.polygonPattern;
  }
  cap(gl::PolygonStippleCap, cur.polygonStipple, want.polygonStipple);
  // 7.1 step 3: texturing on for the texture's target, its object bound.
  if (cur.texture != want.texture) {
    const unsigned had = cur.texture >= 0 ? targetOf(d, cur.texture) : 0;
    const unsigned wants = want.texture >= 0 ? targetOf(d, want.texture) : 0;
    if (had && had != wants) e.enable(had, false);
    if (wants) {
      e.bindTexture(wants, want.texture);
      if (had != wants) e.enable(wants, true);
    }
  }
  if (want.texture >= 0 && cur.texEnv != want.texEnv) {
    const float m = float(want.texEnv);
    e.texEnv(gl::TextureEnvMode, &m, 1);
    cur.texEnv = want.texEnv;
  }
  if (want.texture >= 0 && cur.texEnvColor != want.texEnvColor) {
    e.texEnv(gl::TextureEnvColor, glm::value_ptr(want.texEnvColor), 4);
    cur.texEnvColor = want.texEnvColor;
  }
  // 6.3: fog.
  if (want.fog) {
    const Fog& f = want.fogParams;
    Fog& c = cur.fogParams;
    if (c.mode != f.mode) { const float m = float(f.mode); e.fog(gl::FogMode, &m, 1); }
    if (c.density != f.density) e.fog(gl::FogDensity, &f.density, 1);
    if (c.start != f.start) e.fog(gl::FogStart, &f.start, 1);
    if (c.end != f.end) e.fog(gl::FogEnd, &f.end, 1);
    if (c.color != f.color) e.fog(gl::FogColor, glm::value_ptr(f.color), 4);
    c = f;
  }
  cap(gl::FogCap, cur.fog, want.fog);
  // 6.1: blending and logic operations.
  if (want.blend) {
    if (cur.blendSrcRGB != want.blendSrcRGB || cur.blendDstRGB != want.blendDstRGB ||
        cur.blendSrcAlpha != want.blendSrcAlpha || cur.blendDstAlpha != want.blendDstAlpha) {
      e.blendFunc(want.blendSrcRGB, want.blendDstRGB, want.blendSrcAlpha, want.blendDstAlpha);
      cur.blendSrcRGB = want.blendSrcRGB;
      cur.blendDstRGB = want.blendDstRGB;
      cur.blendSrcAlpha = want.blendSrcAlpha;
      cur.blendDstAlpha = want.blendDstAlpha;
    }
    if (cur.blendEquation != want.blendEquation) { e.blendEquation(want.blendEquation); cur.blendEquation = want.blendEquation; }
    if (cur.blendColor != want.blendColor) { e.blendColor(want.blendColor); cur.blendColor = want.blendColor; }
  }
  cap(gl::BlendCap, cur.blend, want.blend);
  if (want.logicOp && cur.logicOpMode != want.logicOpMode) { e.logicOp(want.logicOpMode); cur.logicOpMode = want.logicOpMode; }
  cap(gl::ColorLogicOp, cur.logicOp, want.logicOp);
  // 6.2: the depth test.
  if (want.depthTest && cur.depthFunc != want.depthFunc) { e.depthFunc(want.depthFunc); cur.depthFunc = want.depthFunc; }
  cap(gl::DepthTest, cur.depthTest, want.depthTest);
  if (cur.depthMask != want.depthMask) e.depthMask(want.depthMask);
  if (cur.depthNear != want.depthNear || cur.depthFar != want.depthFar) e.depthRange(want.depthNear, want.depthFar);
  // Filled polygons' depth moved by factor * slope + units * r before the test (a line lying on a
  // surface is drawn in front of it, whatever the rasterizer's depth interpolation).
  if (want.polygonOffsetFill && (cur.offsetFactor != want.offsetFactor || cur.offsetUnits != want.offsetUnits)) {
    e.polygonOffset(want.offsetFactor, want.offsetUnits);
    cur.offsetFactor = want.offsetFactor;
    cur.offsetUnits = want.offsetUnits;
  }
  cap(gl::PolygonOffsetFill, cur.polygonOffsetFill, want.polygonOffsetFill);
  if (want.alphaTest && (cur.alphaFunc != want.alphaFunc || cur.alphaRef != want.alphaRef)) {
    e.alphaFunc(want.alphaFunc, want.alphaRef);
    cur.alphaFunc = want.alphaFunc;
    cur.alphaRef = want.alphaRef;
  }
  cap(gl::AlphaTest, cur.alphaTest, want.alphaTest);
  if (cur.colorMask != want.colorMask) e.colorMask(want.colorMask);
  // What is now in force (fields emitted only when enabled keep what GL holds).
  State next = want;
  next.cullFace = cur.cullFace;
  next.stippleFactor = cur.stippleFactor;
  next.stipplePattern = cur.stipplePattern;
  next.polygonPattern = cur.polygonPattern;
  next.texEnv = cur.texEnv;
  next.texEnvColor = cur.texEnvColor;
  next.fogParams = cur.fogParams;
  next.blendSrcRGB = cur.blendSrcRGB;
  next.blendDstRGB = cur.blendDstRGB;
  next.blendSrcAlpha = cur.blendSrcAlpha;
  next.blendDstAlpha = cur.blendDstAlpha;
  next.blendEquation = cur.blendEquation;
  next.blendColor = cur.blendColor;
  next.logicOpMode = cur.logicOpMode;
  next.depthFunc = cur.depthFunc;
  next.offsetFactor = cur.offsetFactor;
  next.offsetUnits = cur.offsetUnits;
  next.alphaFunc = cur.alphaFunc;
  next.alphaRef = cur.alphaRef;
  // Materials are emitted only while lighting is (or was) on: an unlit draw after an unlit one
  // leaves GL's materials as they were. (Testing cur.lighting here, already updated, kept the
  // old material in the tracker after a lit draw's materials had been reset: issue 13's table.)
  if (!want.lighting && !wasLit) { next.front = cur.front; next.back = cur.back; }
  cur = next;
}

void lights(Emitter& e, const View& v, std::array<Light, lab::light::kMaxLights>& have, LightModel& model) {
  // 5.2: the lighting model.
  if (model.ambient != v.lightModel.ambient) e.lightModel(gl::LightModelAmbient, glm::value_ptr(v.lightModel.ambient), 4);
  auto flag = [&](unsigned pname, bool h, bool w, float on) {
    if (h != w) { const float x = w ? on : 0.0f; e.lightModel(pname, &x, 1); }
  };
  flag(gl::LightModelLocalViewer, model.localViewer, v.lightModel.localViewer, 1);
  flag(gl::LightModelTwoSide, model.twoSide, v.lightModel.twoSide, 1);
  if (model.separateSpecular != v.lightModel.separateSpecular) {
    const float x = float(v.lightModel.separateSpecular ? gl::SeparateSpecularColor : gl::SingleColor);
    e.lightModel(gl::LightModelColorControl, &x, 1);
  }
  model = v.lightModel;
  // 5.1: each light, set after the view so that GL moves its position into eye coordinates.
  for (int i = 0; i < lab::light::kMaxLights; ++i) {
    const Light& w = v.lights[size_t(i)];
    Light& h = have[size_t(i)];
    if (!w.enabled) {
      if (h.enabled) e.enable(gl::Light0 + unsigned(i), false);
      h.enabled = false;
      continue;
    }
    auto v4 = [&](unsigned pname, glm::vec4& hv, const glm::vec4& wv, bool always) {
      if (always || hv != wv) e.light(i, pname, glm::value_ptr(wv), 4);
      hv = wv;
    };
    auto f1 = [&](unsigned pname, float& hv, float wv) {
      if (hv != wv) e.light(i, pname, &wv, 1);
      hv = wv;
    };
    v4(gl::Ambient, h.ambient, w.ambient, false);
    v4(gl::Diffuse, h.diffuse, w.diffuse, false);
    v4(gl::Specular, h.specular, w.specular, false);
    v4(gl::Position, h.position, w.position, true);
    if (w.spotDirection != glm::vec3(0, 0, -1) || h.spotDirection != w.spotDirection)
      e.light(i, gl::SpotDirection, glm::value_ptr(w.spotDirection), 3);
    h.spotDirection = w.spotDirection;
    f1(gl::SpotExponent, h.spotExponent, w.spotExponent);
    f1(gl::SpotCutoff, h.spotCutoff, w.spotCutoff);
    f1(gl::ConstantAttenuation, h.constantAttenuation, w.constantAttenuation);
    f1(gl::LinearAttenuation, h.linearAttenuation, w.linearAttenuation);
    f1(gl::QuadraticAttenuation, h.quadraticAttenuation, w.quadraticAttenuation);
    if (!h.enabled) e.enable(gl::Light0 + unsigned(i), true);
    h.enabled = true;
  }
}

// Printed code writes the calls the scene's parameters govern (FrameDesc::governs) even where they
// hold GL's initial value: before the first draw each one applies to, the tracked state is made to
// differ from it, so that applyState writes the call. Returns the bits still waiting for a draw
// (blending, the depth test, fog or lighting not on yet).
unsigned unsettle(State& cur, const State& want, unsigned pending) {
  auto take = [&](unsigned bit, bool applies) {
    if (!(pending & bit) || !applies) return false;
    pending &= ~bit;
    return true;
  };
  if (take(governs::PointSize, true)) cur.pointSize = -1;
  if (take(governs::LineWidth, true)) cur.lineWidth = -1;
  if (take(governs::ShadeModel, true)) cur.shadeModel = 0;
  if (take(governs::PolygonMode, true)) cur.polygonFront = cur.polygonBack = 0;
  if (take(governs::FrontFace, true)) cur.frontFace = 0;
  if (take(governs::CullFace, true)) {
    cur.cull = !want.cull;  // glEnable or glDisable (GL_CULL_FACE), and glCullFace
    cur.cullFace = 0;
  }
  if (take(governs::BlendEquation, want.blend)) cur.blendEquation = 0;
  if (take(governs::DepthFunc, want.depthTest)) cur.depthFunc = 0;
  if (take(governs::Fog, want.fog)) cur.fogParams = Fog{0, -1, -1e30f, -1e30f, glm::vec4(-1)};
  if (take(governs::Material, want.lighting)) {
    Material none;
    none.ambient = none.diffuse = none.specular = none.emission = glm::vec4(-1);
    none.shininess = -1;
    cur.front = cur.back = none;
  }
  return pending;
}

// glColor inside a block leaves the current colour at the block's last colour: the next draw
// that wants another colour must say so.
void afterGeometry(const Geometry& g, State& cur) {
  if (const auto* im = std::get_if<Immediate>(&g))
    if ((im->attribs & Immediate::Color) && !im->vertices.empty()) cur.color = im->vertices.back().color;
  // A colour map leaves the current colour at its last value: unknown here, so the next draw
  // sets its own.
  if (const auto* ev = std::get_if<Evaluator>(&g))
    for (const Map& m : ev->maps)
      if (m.target == gl::Map1Color4 || m.target == gl::Map2Color4) cur.color = glm::vec4(-1);
}

// The end of a printed display function: GL's initial value of everything the frame changed, the
// parameters that GL keeps while their capability is off included.
// `first`: what the frame's first draw is drawn with. A capability, the colour, a size or a mode
// that draw sets to a value of its own is set again by the next redraw before anything uses it,
// so it needs no putting back; one it leaves at GL's initial value does (a later draw changed it).
void restoreInitial(const FrameDesc& d, Emitter& e, State& cur, const State* first,
                    std::array<Light, lab::light::kMaxLights>& have, LightModel& model) {
  const State init;
  State back = init;
  if (first) {
    auto keep = [&](auto State::*field) {
      if (first->*field != init.*field) back.*field = cur.*field;
    };
    keep(&State::color), keep(&State::shadeModel), keep(&State::pointSize), keep(&State::lineWidth);
    keep(&State::polygonFront), keep(&State::polygonBack), keep(&State::frontFace), keep(&State::lighting);
    keep(&State::normalize), keep(&State::cull), keep(&State::lineStipple), keep(&State::polygonStipple);
    keep(&State::texture), keep(&State::fog), keep(&State::blend), keep(&State::logicOp), keep(&State::depthTest);
    keep(&State::polygonOffsetFill), keep(&State::alphaTest);
  }
  applyState(d, e, cur, back);  // the capabilities, the colour, the sizes, the modes
  materials(e, cur.front, cur.back, init.front, init.back);
  if (cur.cullFace != init.cullFace) e.cullFace(init.cullFace);
  if (cur.stippleFactor != init.stippleFactor || cur.stipplePattern != init.stipplePattern)
    e.lineStipple(init.stippleFactor, init.stipplePattern);
  if (cur.polygonPattern != init.polygonPattern) e.polygonStipple(init.polygonPattern);
  if (cur.texEnv != init.texEnv) { const float m = float(init.texEnv); e.texEnv(gl::TextureEnvMode, &m, 1); }
  if (cur.texEnvColor != init.texEnvColor) e.texEnv(gl::TextureEnvColor, glm::value_ptr(init.texEnvColor), 4);
  const Fog &f = init.fogParams, &c = cur.fogParams;
  if (c.mode != f.mode) { const float m = float(f.mode); e.fog(gl::FogMode, &m, 1); }
  if (c.density != f.density) e.fog(gl::FogDensity, &f.density, 1);
  if (c.start != f.start) e.fog(gl::FogStart, &f.start, 1);
  if (c.end != f.end) e.fog(gl::FogEnd, &f.end, 1);
  if (c.color != f.color) e.fog(gl::FogColor, glm::value_ptr(f.color), 4);
  if (cur.blendSrcRGB != init.blendSrcRGB || cur.blendDstRGB != init.blendDstRGB || cur.blendSrcAlpha != init.blendSrcAlpha ||
      cur.blendDstAlpha != init.blendDstAlpha)
    e.blendFunc(init.blendSrcRGB, init.blendDstRGB, init.blendSrcAlpha, init.blendDstAlpha);
  if (cur.blendEquation != init.blendEquation) e.blendEquation(init.blendEquation);
  if (cur.blendColor != init.blendColor) e.blendColor(init.blendColor);
  if (cur.logicOpMode != init.logicOpMode) e.logicOp(init.logicOpMode);
  if (cur.depthFunc != init.depthFunc) e.depthFunc(init.depthFunc);
  if (cur.offsetFactor != init.offsetFactor || cur.offsetUnits != init.offsetUnits) e.polygonOffset(init.offsetFactor, init.offsetUnits);
  if (cur.alphaFunc != init.alphaFunc || cur.alphaRef != init.alphaRef) e.alphaFunc(init.alphaFunc, init.alphaRef);
  cur = init;
  // The lights: off, and each parameter the frame set back to its initial value; the model too.
  lights(e, View(), have, model);
  const auto initial = lab::light::Lighting::defaultLights();
  for (int i = 0; i < lab::light::kMaxLights; ++i) {
    const Light &h = have[size_t(i)], &w = initial[size_t(i)];
    auto v = [&](unsigned pname, const glm::vec4& hv, const glm::vec4& wv) {
      if (hv != wv) e.light(i, pname, glm::value_ptr(wv), 4);
    };
    auto f1 = [&](unsigned pname, float hv, float wv) {
      if (hv != wv) e.light(i, pname, &wv, 1);
    };
    v(gl::Ambient, h.ambient, w.ambient);
    v(gl::Diffuse, h.diffuse, w.diffuse);
    v(gl::Specular, h.specular, w.specular);
    if (h.spotDirection != w.spotDirection) e.light(i, gl::SpotDirection, glm::value_ptr(w.spotDirection), 3);
    f1(gl::SpotExponent, h.spotExponent, w.spotExponent);
    f1(gl::SpotCutoff, h.spotCutoff, w.spotCutoff);
    f1(gl::ConstantAttenuation, h.constantAttenuation, w.constantAttenuation);
    f1(gl::LinearAttenuation, h.linearAttenuation, w.linearAttenuation);
    f1(gl::QuadraticAttenuation, h.quadraticAttenuation, w.quadraticAttenuation);
  }
  have = initial;
}

}  // namespace

void Emitter::genTexture(int index, const Texture& t) {
  const unsigned target = t.dim == 1 ? gl::Texture1D : gl::Texture2D;
  newTexture(index, target);
  pixelStore(gl::UnpackAlignment, 1);  // texel rows are packed: RGBA8 rows of any width
  const std::vector<tex::Texels> ls = levels(t);
  const std::string base = t.name.empty() ? "texels" + std::to_string(index) : t.name;
  auto levelName = [&](size_t l) { return ls.size() > 1 ? base + "_level" + std::to_string(l) : base; };
  const bool computed = t.procedure && t.procedure->texels == t.image.rgba;
  for (size_t l = 0; l < ls.size(); ++l) {
    if (computed) texelsMadeBy(levelName(l), int(l), *t.procedure, l ? levelName(l - 1) : "", ls[l ? l - 1 : 0]);
    texImage(target, int(l), ls[l], levelName(l));
  }
  auto param = [&](unsigned pname, float v) { texParameter(target, pname, &v, 1); };
  if (ls.size() > 1) param(gl::TextureMaxLevel, float(ls.size() - 1));
  for (size_t k = 0; k < t.subImages.size(); ++k)
    texSubImage(target, t.subImages[k].x, t.subImages[k].y, t.subImages[k].texels, base + "_sub" + std::to_string(k));
  // 7.1 step 2: how texels meet pixels. Printed code writes all four rules, as the notes do,
  // GL's initial values too (the rule to edit is there); the renderers set only what differs.
  const bool all = writesCode();
  if (all || t.wrapS != tex::Repeat) param(gl::TextureWrapS, float(t.wrapS));
  if (t.dim == 2 && (all || t.wrapT != tex::Repeat)) param(gl::TextureWrapT, float(t.wrapT));
  if (all || t.magFilter != tex::Linear) param(gl::TextureMagFilter, float(t.magFilter));
  if (all || t.minFilter != tex::NearestMipmapLinear) param(gl::TextureMinFilter, float(t.minFilter));
  if (t.border != glm::vec4(0)) texParameter(target, gl::TextureBorderColor, &t.border[0], 4);
}

void walk(const FrameDesc& d, Emitter& e, int width, int height) {
  e.beginFrame(width, height);
  // 7.1 step 1: the texture objects, made once.
  e.section("init");
  for (size_t i = 0; i < d.textures.size(); ++i)
    if (int(i) != d.replacementIndex) e.genTexture(int(i), d.textures[i]);
  if (d.deleteIndex >= 0) e.deleteTexture(d.deleteIndex);
  if (d.replacementIndex >= 0) e.genTexture(d.replacementIndex, d.textures[size_t(d.replacementIndex)]);
  if (d.clearColor != glm::vec4(0)) e.clearColor(d.clearColor);
  if (d.clearDepth != 1) e.clearDepth(d.clearDepth);

  e.section("display");
  e.clear(gl::ColorBufferBit | (d.clearDepthBuffer ? gl::DepthBufferBit : 0));
  State cur;
  std::array<Light, lab::light::kMaxLights> have = lab::light::Lighting::defaultLights();
  LightModel model;
  bool projectionSet = false, viewportSet = false;
  std::optional<State> first;  // the first draw's state (a printed program's)
  unsigned pending = e.writesCode() ? d.governs : 0;  // governed calls not written yet
  for (const View& v : d.views) {
    const int vw = v.width > 0 ? v.width : width, vh = v.height > 0 ? v.height : height;
    const bool whole = v.x == 0 && v.y == 0 && vw == width && vh == height;
    if (!whole || viewportSet) { e.viewport(v.x, v.y, vw, vh); viewportSet = true; }
    if (v.clear) {
      // Only this viewport's pixels: glClear ignores the viewport, the scissor box does not.
      e.enable(gl::ScissorTest, true);
      e.scissor(v.x, v.y, vw, vh);
      e.clearColor(v.clearColor);
      if (v.clearDepth >= 0) e.clearDepth(v.clearDepth);
      e.clear(gl::ColorBufferBit | gl::DepthBufferBit);
      e.enable(gl::ScissorTest, false);
      e.clearColor(d.clearColor);
      if (v.clearDepth >= 0) e.clearDepth(d.clearDepth);
    }
    // One view over the whole window: its projection is the window's (a printed program sets it
    // in its reshape function, once per window size); several views set theirs every frame.
    const bool windowsOwn = d.views.size() == 1 && whole && !v.projection.empty();
    if (!v.projection.empty() || projectionSet) {
      if (windowsOwn) e.section("reshape");
      e.matrixMode(gl::Projection);
      e.matrix(identity());
      for (const MatrixOp& o : v.projection) e.matrix(o);
      e.matrixMode(gl::Modelview);
      if (windowsOwn) e.section("display");
      projectionSet = !windowsOwn;
    }
    e.matrix(identity());
    for (const MatrixOp& o : v.view) e.matrix(o);
    if ((pending & governs::Light0) && v.lights[0].enabled) {  // every parameter of light 0 written
      Light& h = have[0];
      h.ambient = h.diffuse = h.specular = glm::vec4(-1);
      h.spotDirection = glm::vec3(2);
      h.spotExponent = h.spotCutoff = h.constantAttenuation = h.linearAttenuation = h.quadraticAttenuation = -1;
      pending &= ~governs::Light0;
    }
    if (pending & governs::LightModel) {  // the four settings of the light model written
      model.ambient = glm::vec4(-1);
      model.localViewer = !v.lightModel.localViewer;
      model.twoSide = !v.lightModel.twoSide;
      model.separateSpecular = !v.lightModel.separateSpecular;
      pending &= ~governs::LightModel;
    }
    lights(e, v, have, model);
    int depth = 0;  // the chained draws' own glPushMatrix depth
    // The state a draw is drawn with; a block that colours its own vertices needs no glColor.
    auto stateOf = [&](const Draw& dr) {
      const auto* im = std::get_if<Immediate>(&dr.geometry);
      State want = dr.state;
      if (im && (im->attribs & Immediate::Color)) want.color = cur.color;
      if (!first && e.restoresState()) first = want;  // only a printed program puts state back
      if (pending) pending = unsettle(cur, want, pending);
      applyState(d, e, cur, want);
    };
    for (size_t k = 0; k < v.draws.size(); ++k) {
      const Draw& dr = v.draws[k];
      if (!dr.comment.empty()) e.comment(dr.comment);
      if (dr.procedure && !dr.chained && e.callProcedure(*dr.procedure)) {
        const size_t last = std::min(v.draws.size(), k + dr.procedureDraws);
        for (; k < last; ++k) {
          stateOf(v.draws[k]);
          afterGeometry(v.draws[k].geometry, cur);
        }
        --k;
        e.endProcedure();
        continue;
      }
      // A hierarchy's matrix calls come first, so that its state changes read as the next part's.
      if (dr.chained) {
        for (const MatrixOp& o : dr.transform) e.matrix(o);
        depth += stackChange(dr.transform);
      }
      const auto* im = std::get_if<Immediate>(&dr.geometry);
      stateOf(dr);
      if (!dr.chained && !dr.transform.empty()) {
        e.matrix(push());
        for (const MatrixOp& o : dr.transform) e.matrix(o);
      }
      if (im) e.immediate(*im);
      else if (const auto* r = std::get_if<Rect>(&dr.geometry)) e.rect(*r);
      else if (const auto* q = std::get_if<Quadric>(&dr.geometry)) e.quadric(*q);
      else if (const auto* ev = std::get_if<Evaluator>(&dr.geometry)) e.evaluator(*ev);
      afterGeometry(dr.geometry, cur);
      if (dr.chained) {
        for (const MatrixOp& o : dr.after) e.matrix(o);
        depth += stackChange(dr.after);
      } else if (!dr.transform.empty()) {
        e.matrix(pop());
      }
      if (depth < 0) throw std::logic_error("glPopMatrix with nothing pushed in a view's draws");
    }
    if (depth != 0) throw std::logic_error("a view's draws leave " + std::to_string(depth) + " glPushMatrix without glPopMatrix");
  }
  if (e.restoresState()) {
    e.section("restore");
    restoreInitial(d, e, cur, first ? &*first : nullptr, have, model);
    if (viewportSet) e.viewport(0, 0, width, height);
    if (projectionSet) {
      e.matrixMode(gl::Projection);
      e.matrix(identity());
      e.matrixMode(gl::Modelview);
    }
    e.section("display");
  }
  e.endFrame();
}

}  // namespace lab::ff
