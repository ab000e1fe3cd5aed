// The mathematics of course chapter 4, GL-free: the viewing frame of gluLookAt (4.1) and its
// matrix R T, glOrtho's normalisation matrix (4.1), the shear of the oblique parallel projections
// (4.2.2: cavalier, cabinet), glFrustum's and gluPerspective's matrices and the frustum that
// gluPerspective stands for (4.2.3), and what a projection does to depth (the window depth of an
// eye-space distance, and the smallest step a 24-bit depth buffer can tell apart there).
#pragma once
#include <string>

#include <glm/glm.hpp>

namespace lab::view {

// gluLookAt (P0, Pref, V): N = P0 - Pref, n = N / |N|, u = V x n / |V x n|, v = n x u.
struct ViewFrame {
  glm::dvec3 N{0}, n{0}, u{0}, v{0};
  bool ok = false;           // false when V is parallel to N (or N = 0): there is no frame
  std::string why;           // what is wrong when !ok
  // The notes divide V x n by |V|: a unit vector only when V is perpendicular to N.
  glm::dvec3 uNotes{0};
  double uNotesLength = 0;   // |V x n| / |V| = sin(angle between V and N)
};
ViewFrame lookAtFrame(const glm::dvec3& eye, const glm::dvec3& ref, const glm::dvec3& up);
// R T of 4.1: rows u, v, n, and the last column -<u, P0>, -<v, P0>, -<n, P0> (column-major).
glm::dmat4 viewingMatrix(const ViewFrame& f, const glm::dvec3& eye);

// (4.1): glOrtho (xwmin, xwmax, ywmin, ywmax, dnear, dfar), with z_near = -dnear, z_far = -dfar.
glm::dmat4 ortho(double l, double r, double b, double t, double n, double f);
// glFrustum's matrix (the OpenGL specification's).
glm::dmat4 frustum(double l, double r, double b, double t, double n, double f);
struct FrustumArgs {
  double left, right, bottom, top, zNear, zFar;
};
// The frustum gluPerspective (theta, aspect, dnear, dfar) stands for: symmetric, top = dnear
// tan(theta / 2), right = aspect top; two of glFrustum's six numbers are fixed by symmetry.
FrustumArgs perspectiveFrustum(double fovyDegrees, double aspect, double zNear, double zFar);
glm::dmat4 perspective(double fovyDegrees, double aspect, double zNear, double zFar);

// 4.2.2: the oblique parallel projection as a shear before glOrtho. A point at depth d = -z
// (in front of the eye) moves by d L (cos phi, sin phi) on the projection plane: the receding
// edges are drawn at the angle phi with their length times L. L = 1: cavalier (projectors at 45
// degrees to the plane), L = 1/2: cabinet (projectors at atan 2 = 63.4 degrees).
glm::dmat4 obliqueShear(double phiDegrees, double L);
// The angle between the projectors and the projection plane for a length factor L: atan (1 / L).
double projectorAngle(double L);

// The window depth in [0, 1] that a projection gives a point at eye distance d in front (on the
// axis), with glDepthRange (0, 1).
double windowDepth(const glm::dmat4& projection, double d);
// The eye distance a 24-bit depth buffer cannot resolve at distance d: the distance between
// two points one depth step (1 / (2^24 - 1)) apart there.
double depthResolution(const glm::dmat4& projection, double d);

}  // namespace lab::view
