#include "common/math/viewing.hpp"

#include <cmath>

namespace lab::view {

ViewFrame lookAtFrame(const glm::dvec3& eye, const glm::dvec3& ref, const glm::dvec3& up) {
  ViewFrame f;
  f.N = eye - ref;
  const double lenN = glm::length(f.N), lenV = glm::length(up);
  if (lenN == 0) { f.why = "P0 = Pref: no direction of view (N = 0)"; return f; }
  if (lenV == 0) { f.why = "V = 0: no vertical"; return f; }
  f.n = f.N / lenN;
  const glm::dvec3 c = glm::cross(up, f.n);
  const double lenC = glm::length(c);
  f.uNotes = c / lenV;
  f.uNotesLength = lenC / lenV;
  // sin(V, N) below 1e-6: parallel, up to the rounding of the numbers given (GL would normalise
  // the rounding noise of V x n into a frame pointing anywhere).
  if (lenC < 1e-6 * lenV) { f.why = "V is parallel to N: V x n = 0, so there is no u and no frame"; return f; }
  f.u = c / lenC;
  f.v = glm::cross(f.n, f.u);
  f.ok = true;
  return f;
}

glm::dmat4 viewingMatrix(const ViewFrame& f, const glm::dvec3& eye) {
  glm::dmat4 m(1.0);
  for (int c = 0; c < 3; ++c) {  // rows u, v, n: column c holds their c-th coordinates
    m[c][0] = f.u[c];
    m[c][1] = f.v[c];
    m[c][2] = f.n[c];
  }
  m[3] = glm::dvec4(-glm::dot(f.u, eye), -glm::dot(f.v, eye), -glm::dot(f.n, eye), 1);
  return m;
}

glm::dmat4 ortho(double l, double r, double b, double t, double n, double f) {
  const double zn = -n, zf = -f;  // the planes z = z_near, z = z_far of 4.2.1
  glm::dmat4 m(1.0);
  m[0][0] = 2 / (r - l);
  m[1][1] = 2 / (t - b);
  m[2][2] = -2 / (zn - zf);
  m[3] = glm::dvec4(-(r + l) / (r - l), -(t + b) / (t - b), (zn + zf) / (zn - zf), 1);
  return m;
}

glm::dmat4 frustum(double l, double r, double b, double t, double n, double f) {
  glm::dmat4 m(0.0);
  m[0][0] = 2 * n / (r - l);
  m[1][1] = 2 * n / (t - b);
  m[2][0] = (r + l) / (r - l);
  m[2][1] = (t + b) / (t - b);
  m[2][2] = -(f + n) / (f - n);
  m[2][3] = -1;
  m[3][2] = -2 * f * n / (f - n);
  return m;
}

FrustumArgs perspectiveFrustum(double fovy, double aspect, double n, double f) {
  const double top = n * std::tan(fovy * 3.14159265358979323846 / 360.0);
  return {-aspect * top, aspect * top, -top, top, n, f};
}

glm::dmat4 perspective(double fovy, double aspect, double n, double f) {
  const FrustumArgs a = perspectiveFrustum(fovy, aspect, n, f);
  return frustum(a.left, a.right, a.bottom, a.top, a.zNear, a.zFar);
}

glm::dmat4 obliqueShear(double phi, double L) {
  const double r = phi * 3.14159265358979323846 / 180.0;
  glm::dmat4 m(1.0);
  m[2][0] = -L * std::cos(r);  // x' = x - z L cos phi  (z = -d in front of the eye)
  m[2][1] = -L * std::sin(r);  // y' = y - z L sin phi
  return m;
}

double projectorAngle(double L) { return std::atan2(1.0, L) * 180.0 / 3.14159265358979323846; }

double windowDepth(const glm::dmat4& p, double d) {
  const glm::dvec4 c = p * glm::dvec4(0, 0, -d, 1);
  return 0.5 * (c.z / c.w) + 0.5;
}

double depthResolution(const glm::dmat4& p, double d) {
  // The derivative of the window depth with distance, by a central difference: a step of one
  // depth unit is 1 / (2^24 - 1) divided by it.
  const double h = d * 1e-4;
  const double slope = (windowDepth(p, d + h) - windowDepth(p, d - h)) / (2 * h);
  return (1.0 / 16777215.0) / std::fabs(slope);
}

}  // namespace lab::view
