// The modern renderer's CPU primitive assembly (GL 2.1, 2.6 and 3.3-3.6): where GL's own rules for
// points, wide and stippled lines, polygon modes and flat shading must be reproduced exactly,
// a block is transformed and assembled here and drawn as triangles; large blocks are cached.
#include "common/ff/modern_impl.hpp"

namespace lab::ff {

XVertex ModernRenderer::Impl::transform(const Vertex& v) const {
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

glm::vec2 ModernRenderer::Impl::toWindow(const glm::vec4& c) const {
  return {(c.x / c.w * 0.5f + 0.5f) * float(vw_) + float(vx_), (c.y / c.w * 0.5f + 0.5f) * float(vh_) + float(vy_)};
}

GpuVertex ModernRenderer::Impl::gpu(const XVertex& v, const glm::vec4& clip, const glm::vec4& color, float dist) {
  return {{clip.x, clip.y, clip.z, clip.w}, {v.eye.x, v.eye.y, v.eye.z}, {v.normal.x, v.normal.y, v.normal.z},
          {color.r, color.g, color.b, color.a}, {v.tex.x, v.tex.y, v.tex.z, v.tex.w}, dist};
}

void ModernRenderer::Impl::batch(Kind k, bool stipple, size_t count) {
  if (batches_.empty() || batches_.back().kind != k || batches_.back().stipple != stipple)
    batches_.push_back({k, stipple, indices_.size(), 0});
  batches_.back().count += count;
}

void ModernRenderer::Impl::pushShared(bool stipple, std::initializer_list<const XVertex*> vs) {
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

void ModernRenderer::Impl::push(Kind k, bool stipple, std::initializer_list<GpuVertex> vs) {
  batch(k, stipple, vs.size());
  for (const auto& v : vs) {
    indices_.push_back(GLuint(data_.size()));
    data_.push_back(v);
  }
}

void ModernRenderer::Impl::emitPoint(const XVertex& v, const glm::vec4& color) {
  // A non-antialiased point (GL 2.1, 3.3) is a square of side w = round(size) centred at
  // (floor(x) + 1/2, floor(y) + 1/2) when w is odd and at (floor(x + 1/2), floor(y + 1/2)) when w
  // is even. Core-profile points are centred at the vertex itself, so the vertex moves there.
  glm::vec4 clip = v.clip;
  const glm::vec2 centre = pointCentre(v.win, s.pointSize);
  clip.x = ((centre.x - float(vx_)) / float(vw_) * 2.0f - 1.0f) * clip.w;
  clip.y = ((centre.y - float(vy_)) / float(vh_) * 2.0f - 1.0f) * clip.w;
  push(kPoints, false, {gpu(v, clip, color, 0)});
}

void ModernRenderer::Impl::emitLine(const XVertex& a, const XVertex& b, float dist0, const glm::vec4* flat) {
  // The stipple counter advances one per fragment along the major axis (GL 2.1, 3.4.2).
  const float len = stippleLength(a.win, b.win);
  const glm::vec4 ca = flat ? *flat : a.color, cb = flat ? *flat : b.color;
  if (s.lineWidth <= 1.0f) {
    push(kLines, s.lineStipple, {gpu(a, a.clip, ca, dist0), gpu(b, b.clip, cb, dist0 + len)});
    return;
  }
  // A non-antialiased wide line (GL 2.1, 3.4.2): an x-major line covers a column of `width`
  // pixels at each x, i.e. the parallelogram offset by +-width/2 vertically (horizontally for a
  // y-major line). Offsets are made in window pixels and mapped back to clip space.
  const glm::vec2 off = wideLineOffset(a.win, b.win, s.lineWidth);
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

void ModernRenderer::Impl::emitPolygon(Poly poly, const glm::vec4* flat, bool quad, size_t provoking) {
  // Orientation from the signed area in window coordinates (GL 2.1, 2.14.1 / 3.5.1).
  glm::vec2 few[8];
  std::vector<glm::vec2> many;
  glm::vec2* win = few;
  if (poly.size() > 8) {
    many.resize(poly.size());
    win = many.data();
  }
  for (size_t i = 0; i < poly.size(); ++i) win[i] = poly[i]->win;
  const bool front = (signedArea(win, poly.size()) > 0) == (s.frontFace == gl::CCW);
  if (culled(front, s.cull, s.cullFace)) return;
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

void ModernRenderer::Impl::assemble(unsigned mode, const std::vector<Vertex>& in, bool color, bool normal, bool tex, bool last) {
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
        dist += stippleLength(a.win, b.win);
      }
      break;
    }
    case gl::Triangles:
    case gl::TriangleStrip:
    case gl::TriangleFan:
      for (int i = 0; i < count.polygons; ++i) {
        const std::array<int, 3> k = triangleVertices(mode, i);
        const XVertex* t[3] = {&v[size_t(k[0])], &v[size_t(k[1])], &v[size_t(k[2])]};
        emitPolygon({t, 3}, flatOf(i), false, 2);
      }
      break;
    case gl::Quads:
    case gl::QuadStrip:
      for (int i = 0; i < count.polygons; ++i) {
        const std::array<int, 4> k = quadVertices(mode, i);
        const XVertex* q[4] = {&v[size_t(k[0])], &v[size_t(k[1])], &v[size_t(k[2])], &v[size_t(k[3])]};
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

uint64_t ModernRenderer::Impl::assemblyStateHash(uint64_t h) const {
  const int ints[] = {hasColor_, hasNormal_, hasTex_, vx_, vy_, vw_, vh_, int(s.polygonFront), int(s.polygonBack),
                      int(s.frontFace), s.cull, int(s.cullFace), int(s.shadeModel), s.lighting, s.lineStipple, s.polygonStipple};
  h = fnv1aWide(ints, sizeof ints, h);
  const float floats[] = {s.pointSize, s.lineWidth};
  h = fnv1aWide(floats, sizeof floats, h);
  h = fnv1aWide(&blockMvp_, sizeof blockMvp_, h);
  h = fnv1aWide(&blockMv_, sizeof blockMv_, h);
  h = fnv1aWide(&s.color, sizeof s.color, h);
  h = fnv1aWide(&currentNormal_, sizeof currentNormal_, h);
  h = fnv1aWide(&currentTex_, sizeof currentTex_, h);
  return h | 1;  // never 0
}

uint64_t ModernRenderer::Impl::quadricKey(const Quadric& q) {
  blockMv_ = glm::mat4(mv());
  blockMvp_ = glm::mat4(proj()) * blockMv_;
  uint64_t h = 7809847782465536322ull;
  const double d[] = {q.radius, q.topRadius, q.height, q.innerRadius, q.startAngle, q.sweepAngle};
  h = fnv1aWide(d, sizeof d, h);
  const int qi[] = {int(q.kind), q.slices, q.stacks, q.style.drawStyle, q.style.normals, q.style.orientation, q.style.texture};
  return assemblyStateHash(fnv1aWide(qi, sizeof qi, h));
}

uint64_t ModernRenderer::Impl::blockKey(unsigned mode, const std::vector<Vertex>& in) const {
  uint64_t h = kFnvOffset;
  h = fnv1aWide(in.data(), in.size() * sizeof(Vertex), h);
  const int m = int(mode);
  return assemblyStateHash(fnv1aWide(&m, sizeof m, h));
}

void ModernRenderer::Impl::drawBatches(const Stream& buf, const std::vector<Batch>& batches) {
  glBindVertexArray(buf.vao);
  for (const Batch& b : batches) {
    program(b.kind, true, b.stipple);
    glDrawElements(b.kind == kPoints ? GL_POINTS : b.kind == kLines ? GL_LINES : GL_TRIANGLES, GLsizei(b.count),
                   GL_UNSIGNED_INT, reinterpret_cast<void*>(b.first * sizeof(GLuint)));
  }
  glBindVertexArray(0);
}

void ModernRenderer::Impl::flush() {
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
}  // namespace lab::ff
