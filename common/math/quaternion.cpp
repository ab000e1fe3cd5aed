#include "common/math/quaternion.hpp"

#include <cmath>

#include "common/math/projective.hpp"

namespace lab::quat {

std::string Quat::str(int decimals) const {
  std::string s = proj::num(w, decimals);
  const double c[3] = {x, y, z};
  const char* unit[3] = {"i", "j", "k"};
  for (int k = 0; k < 3; ++k) {
    const std::string v = proj::num(std::fabs(c[k]), decimals);
    s += (c[k] < 0 && v != "0" ? " - " : " + ") + (v == "1" ? "" : v) + unit[k];
  }
  return s;
}

Quat operator*(const Quat& a, const Quat& b) {
  // (a0 + a) (b0 + b) = a0 b0 - a . b + a0 b + b0 a + a x b
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
Quat operator+(const Quat& a, const Quat& b) { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
Quat operator*(double s, const Quat& q) { return {s * q.w, s * q.x, s * q.y, s * q.z}; }
Quat conjugate(const Quat& q) { return {q.w, -q.x, -q.y, -q.z}; }
double dot(const Quat& a, const Quat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
double norm(const Quat& q) { return std::sqrt(dot(q, q)); }
Quat normalize(const Quat& q) { return (1.0 / norm(q)) * q; }

Quat fromAxisAngle(double degrees, const glm::dvec3& axis) {
  const glm::dvec3 u = glm::normalize(axis);
  const double h = degrees * 3.14159265358979323846 / 360.0;  // half the angle, in radians
  return {std::cos(h), std::sin(h) * u.x, std::sin(h) * u.y, std::sin(h) * u.z};
}

glm::dvec3 rotate(const Quat& q, const glm::dvec3& v) { return (q * Quat{0, v.x, v.y, v.z} * conjugate(q)).vec(); }

glm::dmat4 matrix(const Quat& q) {
  // The columns are the images of e1, e2, e3 under v -> q v q*.
  glm::dmat4 m(1.0);
  for (int c = 0; c < 3; ++c) {
    glm::dvec3 e(0);
    e[c] = 1;
    m[c] = glm::dvec4(rotate(q, e), 0);
  }
  return m;
}

Quat slerp(Quat a, Quat b, double t) {
  double c = dot(a, b);
  if (c < 0) { b = -1.0 * b; c = -c; }  // the shorter of the two arcs
  if (c > 0.9995) return normalize((1 - t) * a + t * b);  // nearly equal: the chord is the arc
  const double th = std::acos(c);
  return (std::sin((1 - t) * th) / std::sin(th)) * a + (std::sin(t * th) / std::sin(th)) * b;
}

glm::dmat4 matrix(const Euler& e) {
  return proj::rotationY(e.yaw) * proj::rotationX(e.pitch) * proj::rotationZ(e.roll);
}
Quat fromEuler(const Euler& e) {
  return fromAxisAngle(e.yaw, {0, 1, 0}) * fromAxisAngle(e.pitch, {1, 0, 0}) * fromAxisAngle(e.roll, {0, 0, 1});
}
Euler lerp(const Euler& a, const Euler& b, double t) {
  return {a.yaw + t * (b.yaw - a.yaw), a.pitch + t * (b.pitch - a.pitch), a.roll + t * (b.roll - a.roll)};
}

}  // namespace lab::quat
