#include "common/ff/model.hpp"

#include "common/math/viewing.hpp"

#include <cmath>

namespace lab::ff {

static MatrixOp op(MatrixOp::Kind k, std::initializer_list<double> args) {
  MatrixOp m;
  m.kind = k;
  size_t i = 0;
  for (double a : args) m.v[i++] = a;
  return m;
}

MatrixOp identity() { return op(MatrixOp::Identity, {}); }
MatrixOp translate(double x, double y, double z) { return op(MatrixOp::Translate, {x, y, z}); }
MatrixOp rotate(double deg, double x, double y, double z) { return op(MatrixOp::Rotate, {deg, x, y, z}); }
MatrixOp scale(double x, double y, double z) { return op(MatrixOp::Scale, {x, y, z}); }
MatrixOp multMatrix(const glm::mat4& m) {
  MatrixOp o;
  o.kind = MatrixOp::Mult;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) o.v[size_t(c * 4 + r)] = m[c][r];
  return o;
}
MatrixOp loadMatrix(const glm::mat4& m) {
  MatrixOp o = multMatrix(m);
  o.kind = MatrixOp::Load;
  return o;
}
MatrixOp push() { return op(MatrixOp::Push, {}); }
MatrixOp pop() { return op(MatrixOp::Pop, {}); }
MatrixOp ortho2D(double l, double r, double b, double t) { return op(MatrixOp::Ortho2D, {l, r, b, t}); }
MatrixOp ortho(double l, double r, double b, double t, double n, double f) { return op(MatrixOp::Ortho, {l, r, b, t, n, f}); }
MatrixOp frustum(double l, double r, double b, double t, double n, double f) {
  return op(MatrixOp::Frustum, {l, r, b, t, n, f});
}
MatrixOp perspective(double fovy, double aspect, double n, double f) { return op(MatrixOp::Perspective, {fovy, aspect, n, f}); }
MatrixOp lookAt(glm::dvec3 e, glm::dvec3 c, glm::dvec3 u) {
  return op(MatrixOp::LookAt, {e.x, e.y, e.z, c.x, c.y, c.z, u.x, u.y, u.z});
}

// glOrtho and glFrustum (OpenGL 2.1, 2.11.2) are the course's matrices (4.1) and (4.2.3):
// common/math/viewing.
static glm::dmat4 orthoMatrix(double l, double r, double b, double t, double n, double f) { return lab::view::ortho(l, r, b, t, n, f); }
static glm::dmat4 frustumMatrix(double l, double r, double b, double t, double n, double f) {
  return lab::view::frustum(l, r, b, t, n, f);
}

glm::dmat4 matrixOf(const MatrixOp& o) {
  const auto& v = o.v;
  switch (o.kind) {
    case MatrixOp::Identity: return glm::dmat4(1.0);
    case MatrixOp::Translate: {
      glm::dmat4 m(1.0);
      m[3] = glm::dvec4(v[0], v[1], v[2], 1);
      return m;
    }
    case MatrixOp::Scale: {
      glm::dmat4 m(1.0);
      m[0][0] = v[0];
      m[1][1] = v[1];
      m[2][2] = v[2];
      return m;
    }
    case MatrixOp::Rotate: {
      // glRotate (OpenGL 2.1, 2.11.2): about the unit axis u = (x, y, z) / |(x, y, z)|,
      // R = u u^T + cos a (I - u u^T) + sin a S, S the cross-product matrix of u.
      glm::dvec3 u(v[1], v[2], v[3]);
      const double len = glm::length(u);
      if (len == 0) return glm::dmat4(1.0);
      u /= len;
      const double a = v[0] * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
      glm::dmat4 m(1.0);
      m[0] = glm::dvec4(u.x * u.x * (1 - c) + c, u.y * u.x * (1 - c) + u.z * s, u.x * u.z * (1 - c) - u.y * s, 0);
      m[1] = glm::dvec4(u.x * u.y * (1 - c) - u.z * s, u.y * u.y * (1 - c) + c, u.y * u.z * (1 - c) + u.x * s, 0);
      m[2] = glm::dvec4(u.x * u.z * (1 - c) + u.y * s, u.y * u.z * (1 - c) - u.x * s, u.z * u.z * (1 - c) + c, 0);
      return m;
    }
    case MatrixOp::Mult:
    case MatrixOp::Load: {
      glm::dmat4 m;
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c][r] = v[size_t(c * 4 + r)];
      return m;
    }
    case MatrixOp::Push:
    case MatrixOp::Pop: return glm::dmat4(1.0);
    case MatrixOp::Ortho2D: return orthoMatrix(v[0], v[1], v[2], v[3], -1, 1);
    case MatrixOp::Ortho: return orthoMatrix(v[0], v[1], v[2], v[3], v[4], v[5]);
    case MatrixOp::Frustum: return frustumMatrix(v[0], v[1], v[2], v[3], v[4], v[5]);
    case MatrixOp::Perspective: {
      // gluPerspective: f = cot(fovy / 2); x scaled by f / aspect, y by f.
      const double r = v[0] / 2 * M_PI / 180.0, dz = v[3] - v[2], sine = std::sin(r);
      if (dz == 0 || sine == 0 || v[1] == 0) return glm::dmat4(1.0);
      const double cot = std::cos(r) / sine;
      glm::dmat4 m(1.0);
      m[0][0] = cot / v[1];
      m[1][1] = cot;
      m[2][2] = -(v[3] + v[2]) / dz;
      m[2][3] = -1;
      m[3][2] = -2 * v[2] * v[3] / dz;
      m[3][3] = 0;
      return m;
    }
    case MatrixOp::LookAt: {
      // gluLookAt: the rows s, u, -f (f = centre - eye, s = f x up, u = s x f), then the eye moved
      // to the origin: the viewing matrix R * T of course section 4.1.
      const glm::dvec3 eye(v[0], v[1], v[2]), ctr(v[3], v[4], v[5]), up(v[6], v[7], v[8]);
      glm::dvec3 f = ctr - eye;
      if (glm::length(f) > 0) f = glm::normalize(f);
      glm::dvec3 s = glm::cross(f, up);
      if (glm::length(s) > 0) s = glm::normalize(s);
      const glm::dvec3 u = glm::cross(s, f);
      glm::dmat4 m(1.0);
      for (int i = 0; i < 3; ++i) {
        m[i][0] = s[i];
        m[i][1] = u[i];
        m[i][2] = -f[i];
      }
      glm::dmat4 t(1.0);
      t[3] = glm::dvec4(-eye, 1);
      return m * t;
    }
  }
  return glm::dmat4(1.0);
}

glm::dmat4 evaluate(const Transform& ops, const glm::dmat4& start) {
  std::vector<glm::dmat4> stack{start};
  for (const MatrixOp& o : ops) {
    if (o.kind == MatrixOp::Push) stack.push_back(stack.back());
    else if (o.kind == MatrixOp::Pop) { if (stack.size() > 1) stack.pop_back(); }
    else if (o.kind == MatrixOp::Identity) stack.back() = glm::dmat4(1.0);
    else if (o.kind == MatrixOp::Load) stack.back() = matrixOf(o);
    else stack.back() = stack.back() * matrixOf(o);
  }
  return stack.back();
}

std::vector<tex::Texels> levels(const Texture& t) {
  return t.mipmaps ? tex::mipmaps(t.image) : std::vector<tex::Texels>{t.image};
}

glm::dmat4 projectionMatrix(const View& v) { return evaluate(v.projection); }
glm::dmat4 viewMatrix(const View& v) { return evaluate(v.view); }

lab::light::Lighting eyeLighting(const View& v) {
  lab::light::Lighting l;
  l.model = v.lightModel;
  const glm::mat4 m = glm::mat4(viewMatrix(v));
  for (size_t i = 0; i < v.lights.size(); ++i) {
    l.lights[i] = v.lights[i];
    l.lights[i].position = m * v.lights[i].position;
    l.lights[i].spotDirection = glm::mat3(m) * v.lights[i].spotDirection;
  }
  return l;
}

int mapSize(unsigned t) {
  switch (t) {
    case gl::Map1Color4: case gl::Map2Color4: case gl::Map1Vertex4: case gl::Map2Vertex4: return 4;
    case gl::Map1Normal: case gl::Map2Normal: case gl::Map1Vertex3: case gl::Map2Vertex3: return 3;
    case gl::Map1TexCoord2: case gl::Map2TexCoord2: return 2;
    default: return 1;
  }
}
bool isMap2(unsigned t) { return t >= gl::Map2Color4 && t <= gl::Map2Vertex4; }

QuadricMesh mesh(const Quadric& q) {
  switch (q.kind) {
    case Quadric::Sphere: return sphere(q.style, q.radius, q.slices, q.stacks);
    case Quadric::Cylinder: return cylinder(q.style, q.radius, q.topRadius, q.height, q.slices, q.stacks);
    case Quadric::Disk: return disk(q.style, q.innerRadius, q.radius, q.slices, q.stacks);
    case Quadric::PartialDisk:
      return partialDisk(q.style, q.innerRadius, q.radius, q.slices, q.stacks, q.startAngle, q.sweepAngle);
  }
  return {};
}

}  // namespace lab::ff
