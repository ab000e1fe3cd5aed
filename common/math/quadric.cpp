// The quadrics as libGLU generates them. Arithmetic follows GLU's types: angles and caches are
// single-precision floats computed from double expressions (sin and cos in double), so our
// floats equal GLU's bit for bit.
#include "common/math/quadric.hpp"

#include <cmath>

#include "common/math/assembly.hpp"

namespace lab {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kCache = 240;  // GLU clamps slices (and sphere stacks) to 239

// Records GL immediate-mode calls the way GL sees them: normal and texture coordinate are
// state, captured by each vertex.
class Recorder {
public:
  Recorder(const QuadricStyle& s) : style_(s) {}
  void begin(unsigned mode) { mesh_.push_back({mode, {}}); }
  void normal(float x, float y, float z) { normal_ = {x, y, z}; }
  void tex(float s, float t) { tex_ = {s, t}; }
  void vertex(float x, float y, float z) { mesh_.back().vertices.push_back({{x, y, z}, normal_, tex_}); }
  QuadricMesh take() { return std::move(mesh_); }
  const QuadricStyle& style() const { return style_; }

private:
  QuadricStyle style_;
  QuadricMesh mesh_;
  glm::vec3 normal_{0, 0, 1};
  glm::vec2 tex_{0, 0};
};

using namespace legacy_mode;

inline float fsin(float a) { return float(std::sin(double(a))); }
inline float fcos(float a) { return float(std::cos(double(a))); }
// GLU multiplies sin(angle) (a double) before storing: one rounding, not two.
inline double dsin(float a) { return std::sin(double(a)); }
inline double dcos(float a) { return std::cos(double(a)); }

}  // namespace

QuadricMesh cylinder(const QuadricStyle& st, double baseRadius, double topRadius, double height, int slices, int stacks) {
  if (slices >= kCache) slices = kCache - 1;
  if (slices < 2 || stacks < 1 || baseRadius < 0.0 || topRadius < 0.0 || height < 0.0) return {};
  const float deltaRadius = float(baseRadius - topRadius);
  const float length = float(std::sqrt(double(deltaRadius * deltaRadius) + height * height));
  if (length == 0.0f) return {};
  Recorder r(st);
  const bool smooth = st.normals == glu::Smooth, flat = st.normals == glu::Flat, outside = st.orientation == glu::Outside;
  // Vertex directions, per-vertex normals (smooth, and flat lines) and per-face normals (flat).
  // GLU fills the per-vertex normals for GLU_FLAT only with GLU_LINE, but reads them for
  // GLU_POINT and GLU_SILHOUETTE too (uninitialised there); we fill them whenever normals are on.
  const bool wantVertexNormals = smooth || flat;
  const bool wantFaceNormals = flat && st.drawStyle != glu::Point;
  const float zNormal = deltaRadius / length;
  const float xyRatio = float(height / double(length));
  std::vector<float> s1(size_t(slices) + 1), c1(size_t(slices) + 1), s2(s1.size(), 0), c2(s1.size(), 0),
      s3(s1.size(), 0), c3(s1.size(), 0);
  for (int i = 0; i < slices; ++i) {
    const float a = float(2 * kPi * i / slices);
    if (wantVertexNormals) {
      s2[size_t(i)] = float(double(outside ? xyRatio : -xyRatio) * dsin(a));
      c2[size_t(i)] = float(double(outside ? xyRatio : -xyRatio) * dcos(a));
    }
    s1[size_t(i)] = fsin(a);
    c1[size_t(i)] = fcos(a);
  }
  if (wantFaceNormals)
    for (int i = 0; i < slices; ++i) {
      const float a = float(2 * kPi * (i - 0.5) / slices);  // the middle of face i-1 .. i
      s3[size_t(i)] = float(double(outside ? xyRatio : -xyRatio) * dsin(a));
      c3[size_t(i)] = float(double(outside ? xyRatio : -xyRatio) * dcos(a));
    }
  const size_t n = size_t(slices);
  s1[n] = s1[0]; c1[n] = c1[0]; s2[n] = s2[0]; c2[n] = c2[0]; s3[n] = s3[0]; c3[n] = c3[0];

  auto z = [&](int j) { return float(j * height / stacks); };
  auto radius = [&](int j) { return float(baseRadius - double(deltaRadius * (float(j) / float(stacks)))); };
  auto u = [&](int i) { return 1 - float(i) / float(slices); };
  auto v = [&](int j) { return float(j) / float(stacks); };
  auto setNormal = [&](int i, bool faceNormals) {
    if (faceNormals && flat) r.normal(s3[size_t(i)], c3[size_t(i)], zNormal);
    else if (smooth || (flat && !faceNormals)) r.normal(s2[size_t(i)], c2[size_t(i)], zNormal);
  };
  auto put = [&](int i, int j) {
    if (st.texture) r.tex(u(i), v(j));
    r.vertex(radius(j) * s1[size_t(i)], radius(j) * c1[size_t(i)], z(j));
  };

  switch (st.drawStyle) {
    case glu::Fill:
      // One quad strip per stack, bottom to top; GLU_INSIDE swaps each pair so faces turn inward.
      for (int j = 0; j < stacks; ++j) {
        r.begin(QuadStrip);
        for (int i = 0; i <= slices; ++i) {
          setNormal(i, true);
          if (outside) { put(i, j); put(i, j + 1); }
          else { put(i, j + 1); put(i, j); }
        }
      }
      break;
    case glu::Point:
      r.begin(Points);
      for (int i = 0; i < slices; ++i) {
        if (smooth || flat) r.normal(s2[size_t(i)], c2[size_t(i)], zNormal);
        for (int j = 0; j <= stacks; ++j) put(i, j);
      }
      break;
    case glu::Line:
    case glu::Silhouette:
      if (st.drawStyle == glu::Line)  // the inner rings; then, as for the silhouette, the two ends
        for (int j = 1; j < stacks; ++j) {
          r.begin(LineStrip);
          for (int i = 0; i <= slices; ++i) { setNormal(i, true); put(i, j); }
        }
      for (int j = 0; j <= stacks; j += stacks) {
        r.begin(LineStrip);
        for (int i = 0; i <= slices; ++i) { setNormal(i, true); put(i, j); }
      }
      for (int i = 0; i < slices; ++i) {  // the lines along the side
        if (smooth || flat) r.normal(s2[size_t(i)], c2[size_t(i)], 0.0f);
        r.begin(LineStrip);
        for (int j = 0; j <= stacks; ++j) put(i, j);
      }
      break;
    default: break;
  }
  return r.take();
}

QuadricMesh disk(const QuadricStyle& s, double innerRadius, double outerRadius, int slices, int loops) {
  return partialDisk(s, innerRadius, outerRadius, slices, loops, 0.0, 360.0);
}

QuadricMesh partialDisk(const QuadricStyle& st, double innerRadius, double outerRadius, int slices, int loops,
                        double startAngle, double sweepAngle) {
  if (slices >= kCache) slices = kCache - 1;
  if (slices < 2 || loops < 1 || outerRadius <= 0.0 || innerRadius < 0.0 || innerRadius > outerRadius) return {};
  if (sweepAngle < -360.0) sweepAngle = 360.0;
  if (sweepAngle > 360.0) sweepAngle = 360.0;
  if (sweepAngle < 0) { startAngle += sweepAngle; sweepAngle = -sweepAngle; }
  const bool full = sweepAngle == 360.0;
  const int slices2 = full ? slices : slices + 1;  // radial lines: one more when the disk is open
  const float deltaRadius = float(outerRadius - innerRadius);
  Recorder r(st);
  const bool outside = st.orientation == glu::Outside;
  std::vector<float> s1(size_t(slices) + 1), c1(size_t(slices) + 1);
  const float angleOffset = float(startAngle / 180.0 * kPi);
  for (int i = 0; i <= slices; ++i) {
    const float a = float(double(angleOffset) + ((kPi * sweepAngle) / 180.0) * i / slices);
    s1[size_t(i)] = fsin(a);
    c1[size_t(i)] = fcos(a);
  }
  if (full) { s1[size_t(slices)] = s1[0]; c1[size_t(slices)] = c1[0]; }
  // A disk is flat: one normal, +z or -z, set once before everything.
  if (st.normals == glu::Flat || st.normals == glu::Smooth) r.normal(0, 0, outside ? 1.0f : -1.0f);

  auto radius = [&](int j) { return float(outerRadius - double(deltaRadius * (float(j) / float(loops)))); };
  auto texR = [&](float rad) { return float(double(rad) / outerRadius / 2); };
  auto put = [&](float rad, float tr, int i) {
    if (st.texture) r.tex(float(double(tr * s1[size_t(i)]) + 0.5), float(double(tr * c1[size_t(i)]) + 0.5));
    r.vertex(rad * s1[size_t(i)], rad * c1[size_t(i)], 0.0f);
  };

  switch (st.drawStyle) {
    case glu::Fill: {
      int finish = loops;
      if (innerRadius == 0.0) {
        // The innermost loop is a fan around the centre.
        finish = loops - 1;
        r.begin(TriangleFan);
        if (st.texture) r.tex(0.5f, 0.5f);
        r.vertex(0, 0, 0);
        const float rad = radius(loops - 1), tr = st.texture ? texR(rad) : 0.0f;
        if (outside) for (int i = slices; i >= 0; --i) put(rad, tr, i);
        else for (int i = 0; i <= slices; ++i) put(rad, tr, i);
      }
      for (int j = 0; j < finish; ++j) {
        const float lo = radius(j), hi = radius(j + 1);
        const float tlo = st.texture ? texR(lo) : 0.0f, thi = st.texture ? texR(hi) : 0.0f;
        r.begin(QuadStrip);
        for (int i = 0; i <= slices; ++i) {
          if (outside) { put(lo, tlo, i); put(hi, thi, i); }
          else { put(hi, thi, i); put(lo, tlo, i); }
        }
      }
      break;
    }
    case glu::Point:
      r.begin(Points);
      for (int i = 0; i < slices2; ++i)
        for (int j = 0; j <= loops; ++j) {
          const float rad = radius(j);
          put(rad, texR(rad), i);
        }
      break;
    case glu::Line:
      if (innerRadius == outerRadius) {
        r.begin(LineStrip);
        for (int i = 0; i <= slices; ++i) {
          if (st.texture) r.tex(float(double(s1[size_t(i)]) / 2 + 0.5), float(double(c1[size_t(i)]) / 2 + 0.5));
          r.vertex(float(innerRadius) * s1[size_t(i)], float(innerRadius) * c1[size_t(i)], 0.0f);
        }
        break;
      }
      for (int j = 0; j <= loops; ++j) {  // the circles
        const float rad = radius(j), tr = st.texture ? texR(rad) : 0.0f;
        r.begin(LineStrip);
        for (int i = 0; i <= slices; ++i) put(rad, tr, i);
      }
      for (int i = 0; i < slices2; ++i) {  // the radii
        r.begin(LineStrip);
        for (int j = 0; j <= loops; ++j) {
          const float rad = radius(j);
          put(rad, st.texture ? texR(rad) : 0.0f, i);
        }
      }
      break;
    case glu::Silhouette:
      if (sweepAngle < 360.0)
        for (int i = 0; i <= slices; i += slices) {  // the two straight edges
          r.begin(LineStrip);
          for (int j = 0; j <= loops; ++j) {
            const float rad = radius(j);
            put(rad, st.texture ? texR(rad) : 0.0f, i);
          }
        }
      for (int j = 0; j <= loops; j += loops) {  // the outer and inner circles
        const float rad = radius(j), tr = st.texture ? texR(rad) : 0.0f;
        r.begin(LineStrip);
        for (int i = 0; i <= slices; ++i) put(rad, tr, i);
        if (innerRadius == outerRadius) break;
      }
      break;
    default: break;
  }
  return r.take();
}

namespace {

// GLU's sine and cosine caches for a sphere: a around the z axis (slices), b from the +z pole
// down (stacks); 1 positions, 2 vertex normals, 3 face normals (half a step back).
struct SphereCaches {
  std::vector<float> s1a, c1a, s2a, c2a, s3a, c3a, s1b, c1b, s2b, c2b, s3b, c3b;
  SphereCaches(double radius, int slices, int stacks, bool outside, bool wantVertexNormals, bool wantFaceNormals) {
    const size_t NA = size_t(std::max(slices, stacks)) + 1, NB = size_t(stacks) + 1;
    s1a.assign(NA, 0); c1a.assign(NA, 0); s2a.assign(NA, 0); c2a.assign(NA, 0); s3a.assign(NA, 0); c3a.assign(NA, 0);
    s1b.assign(NB, 0); c1b.assign(NB, 0); s2b.assign(NB, 0); c2b.assign(NB, 0); s3b.assign(NB, 0); c3b.assign(NB, 0);
    for (int i = 0; i < slices; ++i) {
      const float a = float(2 * kPi * i / slices);
      s1a[size_t(i)] = fsin(a);
      c1a[size_t(i)] = fcos(a);
      if (wantVertexNormals) { s2a[size_t(i)] = s1a[size_t(i)]; c2a[size_t(i)] = c1a[size_t(i)]; }
    }
    for (int j = 0; j <= stacks; ++j) {
      const float a = float(kPi * j / stacks);
      if (wantVertexNormals) {
        s2b[size_t(j)] = outside ? fsin(a) : -fsin(a);
        c2b[size_t(j)] = outside ? fcos(a) : -fcos(a);
      }
      s1b[size_t(j)] = float(radius * dsin(a));
      c1b[size_t(j)] = float(radius * dcos(a));
    }
    s1b[0] = 0;  // the poles are exact points
    s1b[size_t(stacks)] = 0;
    if (wantFaceNormals) {
      for (int i = 0; i < slices; ++i) {
        const float a = float(2 * kPi * (i - 0.5) / slices);
        s3a[size_t(i)] = fsin(a);
        c3a[size_t(i)] = fcos(a);
      }
      for (int j = 0; j <= stacks; ++j) {
        const float a = float(kPi * (j - 0.5) / stacks);
        s3b[size_t(j)] = outside ? fsin(a) : -fsin(a);
        c3b[size_t(j)] = outside ? fcos(a) : -fcos(a);
      }
    }
    const size_t n = size_t(slices);
    s1a[n] = s1a[0]; c1a[n] = c1a[0];
    if (wantVertexNormals) { s2a[n] = s2a[0]; c2a[n] = c2a[0]; }
    if (wantFaceNormals) { s3a[n] = s3a[0]; c3a[n] = c3a[0]; }
    // GLU reads the slice caches at index `stacks` for the pole normals even when stacks > slices;
    // those entries are past what it filled. We extend the caches with the same formula (GLU's
    // value there is whatever the stack held: only the tiny x, y of a pole normal depend on it).
    if (wantVertexNormals)
      for (size_t i = n + 1; i < NA; ++i) {
        const float a = float(2 * kPi * double(i) / slices);
        s2a[i] = fsin(a);
        c2a[i] = fcos(a);
      }
  }
};

}  // namespace

QuadricMesh sphere(const QuadricStyle& st, double radius, int slices, int stacks) {
  if (slices >= kCache) slices = kCache - 1;
  if (stacks >= kCache) stacks = kCache - 1;
  if (slices < 2 || stacks < 1 || radius < 0.0) return {};
  Recorder r(st);
  const bool smooth = st.normals == glu::Smooth, flat = st.normals == glu::Flat, outside = st.orientation == glu::Outside;
  // GLU fills the per-vertex normals for GLU_FLAT only with GLU_LINE, but reads them for
  // GLU_POINT and GLU_SILHOUETTE too (uninitialised there); we fill them whenever normals are on.
  const bool wantVertexNormals = smooth || flat;
  const bool wantFaceNormals = flat && st.drawStyle != glu::Point;
  const SphereCaches k(radius, slices, stacks, outside, wantVertexNormals, wantFaceNormals);
  const auto &s1a = k.s1a, &c1a = k.c1a, &s2a = k.s2a, &c2a = k.c2a, &s3a = k.s3a, &c3a = k.c3a;
  const auto &s1b = k.s1b, &c1b = k.c1b, &s2b = k.s2b, &c2b = k.c2b, &s3b = k.s3b, &c3b = k.c3b;

  auto ring = [&](int i, int j) { r.vertex(s1b[size_t(j)] * s1a[size_t(i)], s1b[size_t(j)] * c1a[size_t(i)], c1b[size_t(j)]); };
  auto uv = [&](int i, int j) { return glm::vec2(1 - float(i) / float(slices), 1 - float(j) / float(stacks)); };

  switch (st.drawStyle) {
    case glu::Fill: {
      int start = 0, finish = stacks;
      if (!st.texture) {
        // Without texture coordinates the two caps are triangle fans around the poles.
        start = 1;
        finish = stacks - 1;
        float sn = 0, cn = 0;
        // The +z cap.
        if (flat) { sn = s3b[1]; cn = c3b[1]; }
        else if (smooth) { sn = s2b[1]; cn = c2b[1]; r.normal(s2a[0] * s2b[0], c2a[0] * s2b[0], c2b[0]); }
        r.begin(TriangleFan);
        r.vertex(0, 0, float(radius));
        auto capVertex = [&](int i, int j, bool reverse) {
          if (smooth) r.normal(s2a[size_t(i)] * sn, c2a[size_t(i)] * sn, cn);
          else if (flat) {
            if (!reverse) r.normal(s3a[size_t(i)] * sn, c3a[size_t(i)] * sn, cn);
            else if (i != slices) r.normal(s3a[size_t(i) + 1] * sn, c3a[size_t(i) + 1] * sn, cn);
          }
          ring(i, j);
        };
        if (outside) for (int i = slices; i >= 0; --i) capVertex(i, 1, true);
        else for (int i = 0; i <= slices; ++i) capVertex(i, 1, false);
        // The -z cap.
        if (flat) { sn = s3b[size_t(stacks)]; cn = c3b[size_t(stacks)]; }
        else if (smooth) {
          sn = s2b[size_t(stacks) - 1];
          cn = c2b[size_t(stacks) - 1];
          r.normal(s2a[size_t(stacks)] * s2b[size_t(stacks)], c2a[size_t(stacks)] * s2b[size_t(stacks)], c2b[size_t(stacks)]);
        }
        r.begin(TriangleFan);
        r.vertex(0, 0, float(-radius));
        if (outside) for (int i = 0; i <= slices; ++i) capVertex(i, stacks - 1, false);
        else for (int i = slices; i >= 0; --i) capVertex(i, stacks - 1, true);
      }
      for (int j = start; j < finish; ++j) {
        // Normals of the upper (3) and lower (4) ring of this band.
        float s3 = 0, c3 = 0, s4 = 0, c4 = 0;
        if (flat) { s4 = s3b[size_t(j) + 1]; c4 = c3b[size_t(j) + 1]; }
        else if (smooth) {
          if (outside) { s3 = s2b[size_t(j) + 1]; c3 = c2b[size_t(j) + 1]; s4 = s2b[size_t(j)]; c4 = c2b[size_t(j)]; }
          else { s3 = s2b[size_t(j)]; c3 = c2b[size_t(j)]; s4 = s2b[size_t(j) + 1]; c4 = c2b[size_t(j) + 1]; }
        }
        r.begin(QuadStrip);
        for (int i = 0; i <= slices; ++i) {
          if (smooth) r.normal(s2a[size_t(i)] * s3, c2a[size_t(i)] * s3, c3);
          const int first = outside ? j + 1 : j, second = outside ? j : j + 1;
          if (st.texture) { glm::vec2 t = uv(i, first); r.tex(t.x, t.y); }
          ring(i, first);
          if (smooth) r.normal(s2a[size_t(i)] * s4, c2a[size_t(i)] * s4, c4);
          else if (flat) r.normal(s3a[size_t(i)] * s4, c3a[size_t(i)] * s4, c4);
          if (st.texture) { glm::vec2 t = uv(i, second); r.tex(t.x, t.y); }
          ring(i, second);
        }
      }
      break;
    }
    case glu::Point:
      r.begin(Points);
      for (int j = 0; j <= stacks; ++j) {
        const float sn = s2b[size_t(j)], cn = c2b[size_t(j)];
        for (int i = 0; i < slices; ++i) {
          if (smooth || flat) r.normal(s2a[size_t(i)] * sn, c2a[size_t(i)] * sn, cn);
          if (st.texture) { glm::vec2 t = uv(i, j); r.tex(t.x, t.y); }
          ring(i, j);
        }
      }
      break;
    case glu::Line:
    case glu::Silhouette:
      for (int j = 1; j < stacks; ++j) {  // the parallels
        const float sn = s2b[size_t(j)], cn = c2b[size_t(j)];
        r.begin(LineStrip);
        for (int i = 0; i <= slices; ++i) {
          if (flat) r.normal(s3a[size_t(i)] * sn, c3a[size_t(i)] * sn, cn);
          else if (smooth) r.normal(s2a[size_t(i)] * sn, c2a[size_t(i)] * sn, cn);
          if (st.texture) { glm::vec2 t = uv(i, j); r.tex(t.x, t.y); }
          ring(i, j);
        }
      }
      for (int i = 0; i < slices; ++i) {  // the meridians
        const float sa = s2a[size_t(i)], ca = c2a[size_t(i)];
        r.begin(LineStrip);
        for (int j = 0; j <= stacks; ++j) {
          if (flat) r.normal(sa * s3b[size_t(j)], ca * s3b[size_t(j)], c3b[size_t(j)]);
          else if (smooth) r.normal(sa * s2b[size_t(j)], ca * s2b[size_t(j)], c2b[size_t(j)]);
          if (st.texture) { glm::vec2 t = uv(i, j); r.tex(t.x, t.y); }
          r.vertex(s1a[size_t(i)] * s1b[size_t(j)], c1a[size_t(i)] * s1b[size_t(j)], c1b[size_t(j)]);
        }
      }
      break;
    default: break;
  }
  return r.take();
}

std::vector<unsigned> triangleIndices(const QuadricMesh& mesh) {
  std::vector<unsigned> out;
  unsigned base = 0;
  for (const auto& p : mesh) {
    const unsigned n = unsigned(p.vertices.size());
    if (p.mode == QuadStrip) {
      for (unsigned i = 0; i + 3 < n; i += 2)
        out.insert(out.end(), {base + i, base + i + 1, base + i + 3, base + i, base + i + 3, base + i + 2});
    } else if (p.mode == TriangleFan) {
      for (unsigned i = 1; i + 1 < n; ++i) out.insert(out.end(), {base, base + i, base + i + 1});
    } else if (p.mode == Triangles) {
      for (unsigned i = 0; i < n; ++i) out.push_back(base + i);
    }
    base += n;
  }
  return out;
}

std::vector<QuadricVertex> triangles(const QuadricMesh& mesh) {
  std::vector<QuadricVertex> all, out;
  for (const auto& p : mesh) all.insert(all.end(), p.vertices.begin(), p.vertices.end());
  for (unsigned i : triangleIndices(mesh)) out.push_back(all[i]);
  return out;
}

}  // namespace lab
