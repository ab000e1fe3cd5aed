#include "common/draw2d.hpp"

#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

namespace lab {

using namespace legacy_mode;

glm::mat4 ortho2D(float left, float right, float bottom, float top) {
  return glm::ortho(left, right, bottom, top, -1.0f, 1.0f);  // gluOrtho2D = glOrtho(..., -1, 1)
}

PrimitiveRenderer::PrimitiveRenderer()
    : program_("common/prim.vert", "common/prim.frag"), mesh_({{0, 4}, {1, 4}, {2, 1}}) {}

glm::vec2 PrimitiveRenderer::toWindow(const glm::vec3& p) const {
  glm::vec4 c = state.mvp * glm::vec4(p, 1.0f);
  return {(c.x / c.w * 0.5f + 0.5f) * float(vw_), (c.y / c.w * 0.5f + 0.5f) * float(vh_)};
}

void PrimitiveRenderer::push(Kind k, Stipple st, std::initializer_list<GpuVertex> vs) {
  if (batches_.empty() || batches_.back().kind != k || batches_.back().stipple != st)
    batches_.push_back({k, st, data_.size(), 0});
  for (const auto& v : vs) data_.push_back(v);
  batches_.back().count += vs.size();
}

static PrimitiveRenderer::GpuVertex gpu(const glm::vec4& clip, const glm::vec4& c, float dist) {
  return {clip.x, clip.y, clip.z, clip.w, c.r, c.g, c.b, c.a, dist};
}

void PrimitiveRenderer::emitPoint(const Vertex& v) {
  // A non-antialiased point (GL 2.1, 3.3) is a square of side w = round(size) centred at
  // (floor(x) + 1/2, floor(y) + 1/2) when w is odd and at (floor(x + 1/2), floor(y + 1/2)) when w
  // is even. Core-profile points are squares centred at the vertex itself, so we move the vertex
  // to that centre first: a point at (100, 100) then lights pixel (100, 100), as it always did.
  const float w = std::max(1.0f, std::round(state.pointSize));
  glm::vec4 clip = state.mvp * glm::vec4(v.position, 1);
  // Rasterizers snap window coordinates to a sub-pixel grid (1/256 px in llvmpipe) before
  // anything else; doing so here keeps 99.99999 (float round-off of 100) from becoming 99.
  glm::vec2 win = glm::round(toWindow(v.position) * 256.0f) / 256.0f;
  const bool odd = int(w) % 2 == 1;
  glm::vec2 centre = odd ? glm::floor(win) + 0.5f : glm::floor(win + 0.5f);
  clip.x = (centre.x / float(vw_) * 2.0f - 1.0f) * clip.w;
  clip.y = (centre.y / float(vh_) * 2.0f - 1.0f) * clip.w;
  push(kPoints, kNoStipple, {gpu(clip, v.color, 0)});
}

void PrimitiveRenderer::emitLine(const Vertex& a, const Vertex& b, float dist0, const glm::vec4* flat) {
  const glm::vec2 wa = toWindow(a.position), wb = toWindow(b.position);
  const glm::vec2 d = wb - wa;
  const bool xMajor = std::fabs(d.x) >= std::fabs(d.y);
  // The stipple counter advances one per fragment along the major axis (GL 2.1, 3.4.2).
  const float len = xMajor ? std::fabs(d.x) : std::fabs(d.y);
  const glm::vec4 ca = flat ? *flat : a.color, cb = flat ? *flat : b.color;
  const glm::vec4 pa = state.mvp * glm::vec4(a.position, 1), pb = state.mvp * glm::vec4(b.position, 1);
  if (state.lineWidth <= 1.0f) {
    push(kLines, state.lineStipple ? kLineStipple : kNoStipple, {gpu(pa, ca, dist0), gpu(pb, cb, dist0 + len)});
    return;
  }
  // A non-antialiased wide line (GL 2.1, 3.4.2): an x-major line covers a column of `width`
  // pixels at each x, i.e. the parallelogram offset by +-width/2 vertically (horizontally for a
  // y-major line). Offsets are made in window pixels and mapped back to clip space.
  const float hw = std::round(state.lineWidth) * 0.5f;
  const glm::vec2 off = xMajor ? glm::vec2(0, hw) : glm::vec2(hw, 0);
  auto shift = [&](const glm::vec4& clip, glm::vec2 px) {
    glm::vec4 c = clip;
    c.x += px.x * 2.0f / float(vw_) * clip.w;
    c.y += px.y * 2.0f / float(vh_) * clip.w;
    return c;
  };
  const auto v0 = gpu(shift(pa, -off), ca, dist0), v1 = gpu(shift(pb, -off), cb, dist0 + len);
  const auto v2 = gpu(shift(pb, off), cb, dist0 + len), v3 = gpu(shift(pa, off), ca, dist0);
  push(kTriangles, state.lineStipple ? kLineStipple : kNoStipple, {v0, v1, v2, v0, v2, v3});
}

void PrimitiveRenderer::emitPolygon(const std::vector<Vertex>& poly, const std::vector<bool>& boundary,
                                    const glm::vec4* flat, bool quad) {
  // Orientation from the signed area in window coordinates (GL 2.1, 2.14.1 / 3.5.1).
  float area = 0;
  std::vector<glm::vec2> w(poly.size());
  for (size_t i = 0; i < poly.size(); ++i) w[i] = toWindow(poly[i].position);
  for (size_t i = 0; i < poly.size(); ++i) {
    const glm::vec2& p = w[i];
    const glm::vec2& q = w[(i + 1) % poly.size()];
    area += p.x * q.y - q.x * p.y;
  }
  const bool front = (area > 0) == state.frontFaceCCW;
  if (state.cull) {
    if (state.cullFace == 0x0408 /* GL_FRONT_AND_BACK */) return;
    if ((state.cullFace == 0x0404 /* GL_FRONT */) == front) return;
  }
  const GLenum mode = front ? state.frontMode : state.backMode;
  if (mode == kPoint) {
    for (const auto& v : poly) emitPoint(flat ? Vertex{v.position, *flat} : v);
  } else if (mode == kLine) {
    for (size_t i = 0; i < poly.size(); ++i)
      if (boundary[i]) emitLine(poly[i], poly[(i + 1) % poly.size()], 0, flat);
  } else if (quad) {
    // A GL_QUADS quad (a, b, c, d) is split as GL splits it, (a, b, d) and (b, c, d): both
    // triangles hold d, its provoking vertex, and the diagonal b-d decides how smooth colours
    // blend across it.
    const Vertex* t[2][3] = {{&poly[0], &poly[1], &poly[3]}, {&poly[1], &poly[2], &poly[3]}};
    for (const auto& tri : t) {
      GpuVertex g[3];
      for (int k = 0; k < 3; ++k) g[k] = gpu(state.mvp * glm::vec4(tri[k]->position, 1), flat ? *flat : tri[k]->color, 0);
      push(kTriangles, state.polygonStipple ? kPolygonStipple : kNoStipple, {g[0], g[1], g[2]});
    }
  } else {
    // A convex polygon (and a quad-strip quad) is filled as a fan around its first vertex.
    for (size_t i = 1; i + 1 < poly.size(); ++i) {
      const Vertex* t[3] = {&poly[0], &poly[i], &poly[i + 1]};
      GpuVertex g[3];
      for (int k = 0; k < 3; ++k)
        g[k] = gpu(state.mvp * glm::vec4(t[k]->position, 1), flat ? *flat : t[k]->color, 0);
      push(kTriangles, state.polygonStipple ? kPolygonStipple : kNoStipple, {g[0], g[1], g[2]});
    }
  }
}

void PrimitiveRenderer::draw(GLenum mode, const std::vector<Vertex>& v) {
  const int n = int(v.size());
  const AssemblyCount count = countPrimitives(mode, n);
  const bool flatShade = !state.smooth;
  auto flatOf = [&](int prim) -> const glm::vec4* {
    return flatShade ? &v[size_t(provokingVertex(mode, prim, n))].color : nullptr;
  };
  switch (mode) {
    case Points:
      for (const auto& p : v) emitPoint(p);
      break;
    case Lines:
      for (int i = 0; i < count.lines; ++i) emitLine(v[size_t(2 * i)], v[size_t(2 * i + 1)], 0, flatOf(i));
      break;
    case LineStrip:
    case LineLoop: {
      float dist = 0;  // the stipple counter continues along a strip or loop
      for (int i = 0; i < count.lines; ++i) {
        const Vertex& a = v[size_t(i)];
        const Vertex& b = v[size_t((i + 1) % n)];
        emitLine(a, b, dist, flatOf(i));
        glm::vec2 d = toWindow(b.position) - toWindow(a.position);
        dist += std::max(std::fabs(d.x), std::fabs(d.y));
      }
      break;
    }
    case Triangles:
    case TriangleStrip:
    case TriangleFan:
      for (int i = 0; i < count.polygons; ++i) {
        int a, b, c;
        if (mode == Triangles) { a = 3 * i; b = a + 1; c = a + 2; }
        else if (mode == TriangleFan) { a = 0; b = i + 1; c = i + 2; }
        else if (i % 2 == 0) { a = i; b = i + 1; c = i + 2; }
        else { a = i + 1; b = i; c = i + 2; }  // odd strip triangles keep the strip's orientation
        emitPolygon({v[size_t(a)], v[size_t(b)], v[size_t(c)]}, {true, true, true}, flatOf(i));
      }
      break;
    case Quads:
    case QuadStrip:
      for (int i = 0; i < count.polygons; ++i) {
        std::vector<Vertex> q;
        if (mode == Quads) q = {v[size_t(4 * i)], v[size_t(4 * i + 1)], v[size_t(4 * i + 2)], v[size_t(4 * i + 3)]};
        else q = {v[size_t(2 * i)], v[size_t(2 * i + 1)], v[size_t(2 * i + 3)], v[size_t(2 * i + 2)]};
        emitPolygon(q, {true, true, true, true}, flatOf(i), mode == Quads);
      }
      break;
    case Polygon:
      if (count.polygons) emitPolygon(v, std::vector<bool>(v.size(), true), flatOf(0));
      break;
  }
  flush();
}

void PrimitiveRenderer::rect(float x1, float y1, float x2, float y2, const glm::vec4& c) {
  draw(Polygon, {{{x1, y1, 0}, c}, {{x2, y1, 0}, c}, {{x2, y2, 0}, c}, {{x1, y2, 0}, c}});
}

void PrimitiveRenderer::flush() {
  if (data_.empty()) { batches_.clear(); return; }
  static_assert(sizeof(GpuVertex) == 9 * sizeof(float));
  std::vector<float> flat(data_.size() * 9);
  std::memcpy(flat.data(), data_.data(), flat.size() * sizeof(float));
  mesh_.upload(flat);
  program_.use();
  program_.set("uPointSize", std::max(1.0f, std::round(state.pointSize)));
  program_.set("uStippleFactor", std::max(1, state.stippleFactor));
  program_.set("uStipplePattern", int(state.stipplePattern));
  int rows[32];
  for (int r = 0; r < 32; ++r) {
    unsigned word = 0;
    for (int byte = 0; byte < 4; ++byte) {
      const uint8_t b = state.polygonPattern[size_t(r * 4 + byte)];
      for (int bit = 0; bit < 8; ++bit)  // most significant bit first: x = 8 * byte + bit
        if (b & (0x80 >> bit)) word |= 1u << (8 * byte + bit);
    }
    rows[r] = int(word);
  }
  program_.setArray("uPolygonRows[0]", rows, 32);
  glEnable(GL_PROGRAM_POINT_SIZE);
  for (const Batch& b : batches_) {
    program_.set("uLineStipple", int(b.stipple == kLineStipple));
    program_.set("uPolygonStipple", int(b.stipple == kPolygonStipple));
    mesh_.draw(b.kind == kPoints ? GL_POINTS : b.kind == kLines ? GL_LINES : GL_TRIANGLES, int(b.first), int(b.count));
  }
  batches_.clear();
  data_.clear();
}

}  // namespace lab
