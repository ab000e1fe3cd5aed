// GL's evaluators on the CPU (course 8.2.2; OpenGL 2.1, 5.1): see evaluate.hpp.
#include "common/ff/evaluate.hpp"

#include <cmath>
#include <utility>

#include "common/math/evaluator.hpp"

namespace lab::ff {

Evaluated evaluate(const Evaluator& ev) {
  Evaluated out;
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
  if (!vertex) return out;  // glEvalCoord draws nothing without a vertex map
  const bool autoNormal = two && ev.autoNormal;
  auto at = [&](float u, float v) {
    auto value = [&](const Map& m, glm::vec4& dst) {
      const float uu = (u - m.u1) * (1.0f / (m.u2 - m.u1));
      const float vv = two ? (v - m.v1) * (1.0f / (m.v2 - m.v1)) : 0.0f;
      float d[4] = {0, 0, 0, 1};
      if (two) eval::surface(m.points.data(), mapSize(m.target), m.uorder, m.vorder, uu, vv, d);
      else eval::curve(m.points.data(), mapSize(m.target), m.uorder, uu, d);
      dst = {d[0], d[1], d[2], d[3]};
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
  out.color = color != nullptr;
  out.normal = normal || autoNormal;
  out.tex = tex != nullptr;
  // A finished block moves into the result (`v` is cleared before it is filled again).
  auto block = [&](unsigned mode, std::vector<Vertex>& v) { out.blocks.push_back({mode, std::move(v)}); };
  std::vector<Vertex> v;
  if (!ev.grid) {
    for (const glm::vec2& c : ev.coords) v.push_back(at(c.x, c.y));
    block(ev.mode, v);
    return out;
  }
  const int i2 = ev.i2 < 0 ? ev.nu : ev.i2, j2 = ev.j2 < 0 ? ev.nv : ev.j2;
  const float du = (ev.gu2 - ev.gu1) / float(ev.nu), u1 = ev.gu1 + float(ev.i1) * du;
  if (!two) {  // glEvalMesh1: one strip (GL_LINE) or points, u stepped by du
    float u = u1;
    for (int i = ev.i1; i <= i2; ++i, u += du) v.push_back(at(u, 0));
    block(ev.meshMode == gl::Point ? gl::Points : gl::LineStrip, v);
    return out;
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
  return out;
}

}  // namespace lab::ff
