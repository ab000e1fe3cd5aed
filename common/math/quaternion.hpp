// Quaternions for course section 3.3, GL-free: q = w + x i + y j + z k with Hamilton's
// product (i^2 = j^2 = k^2 = ijk = -1), the rotation of a vector by a unit quaternion as
// v -> q v q*, its 3x3 / 4x4 matrix (equal to glRotate's for the same axis and angle), slerp
// between two orientations, and Euler angles (the three glRotate calls they stand for) with
// gimbal lock.
#pragma once
#include <string>

#include <glm/glm.hpp>

namespace lab::quat {

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
  glm::dvec3 vec() const { return {x, y, z}; }
  std::string str(int decimals = 3) const;  // "6 + 11i - 7j - 13k"
};
Quat operator*(const Quat& a, const Quat& b);  // Hamilton's product (not commutative)
Quat operator+(const Quat& a, const Quat& b);
Quat operator*(double s, const Quat& q);
Quat conjugate(const Quat& q);
double norm(const Quat& q);
Quat normalize(const Quat& q);
double dot(const Quat& a, const Quat& b);

// The unit quaternion of the rotation by `degrees` about `axis`: cos(a/2) + sin(a/2) u.
Quat fromAxisAngle(double degrees, const glm::dvec3& axis);
// v rotated by a unit quaternion: the vector part of q (0 + v) q*.
glm::dvec3 rotate(const Quat& q, const glm::dvec3& v);
// The matrix of v -> q v q* (q of norm 1), column-major as GL loads it.
glm::dmat4 matrix(const Quat& q);

// Spherical linear interpolation: the shortest great arc from a to b (b negated if a . b < 0,
// q and -q being the same rotation), at constant angular speed.
Quat slerp(Quat a, Quat b, double t);

// Euler angles as the course's glRotate calls would apply them to the object:
//   glRotatef(yaw, 0, 1, 0); glRotatef(pitch, 1, 0, 0); glRotatef(roll, 0, 0, 1);
// i.e. M = Ry(yaw) Rx(pitch) Rz(roll). At pitch = +-90 degrees roll and yaw turn about the same
// world axis: one degree of freedom is lost (gimbal lock).
struct Euler {
  double yaw = 0, pitch = 0, roll = 0;  // degrees
};
glm::dmat4 matrix(const Euler& e);
Quat fromEuler(const Euler& e);
// The linear interpolation of the three angles (what "interpolating Euler angles" means).
Euler lerp(const Euler& a, const Euler& b, double t);

}  // namespace lab::quat
