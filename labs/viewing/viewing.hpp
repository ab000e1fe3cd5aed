// What every viewing scene shares (course chapter 4): the split window of the classic lesson.
// On the left, the scene as the camera sees it (gluLookAt and a projection); on the right, the
// same world seen by an outside observer (orbited with the mouse), with the camera, its (u, v, n)
// frame and its view volume drawn. The volume is drawn the way GL sees it: the normalised cube
// [-1, 1]^3 pulled back into the world by the inverse matrices (glMultMatrixf (V^-1);
// glMultMatrixf (P^-1)), GL doing the homogeneous division, so a box comes out for glOrtho and a
// frustum for glFrustum. Every number on screen comes from common/math/viewing (the notes'
// formulas); the probes predict where world points land in the camera view from the same formulas.
#pragma once
#include <string>

#include "common/kit/kit.hpp"
#include "common/math/viewing.hpp"

namespace viewing {

using namespace lab::kit;
namespace ff = lab::ff;

// The camera's projection, as the course's calls.
struct Projection {
  enum Kind { Ortho, Oblique, Frustum, Perspective } kind = Perspective;
  double left = -1, right = 1, bottom = -1, top = 1, zNear = 1, zFar = 30;  // glOrtho / glFrustum
  double fovy = 50, aspect = 1;   // gluPerspective
  double phi = 45, factor = 0.5;  // oblique: the receding edges' angle and length factor (4.2.2)
  glm::dmat4 matrix() const;      // from common/math/viewing
  ff::Transform calls() const;    // glOrtho / glFrustum / gluPerspective / glOrtho + glMultMatrixf
  std::string text() const;       // the call(s), as the course writes them
  std::string invalid() const;    // why GL would refuse the numbers (GL_INVALID_VALUE), or ""
};

struct CameraSpec {
  glm::dvec3 eye{0, 0, 0}, ref{0, 0, -1}, up{0, 1, 0};
  Projection projection;
};

// The world both views draw: a ground grid, the axes, and three equal unit cubes at different
// depths (their top corner (1, 1, 1) marked magenta).
void world(Builder& b, const ff::Transform& base = {});  // `base`: applied before everything
const glm::dvec3 kCubes[3] = {{-2.5, 0, 1}, {0, 0, -2}, {2.5, 0, -5}};

class ViewingScene : public KitScene {
public:
  std::vector<Probe> probes(const lab::Frame& f) const override;

protected:
  virtual CameraSpec camera(const lab::Frame& f) const = 0;
  // Labels of the scene's own (the shared part prints the frame and the matrices).
  virtual void explain(const CameraSpec& c, lab::Frame& f) const = 0;
  void build(Builder& b, lab::Frame& f) const override;
  // The outside view's content (its viewport is set): by default the world, the camera, its frame
  // and, when the camera is `valid`, its view volume.
  virtual void outside(Builder& b, const CameraSpec& c, const lab::view::ViewFrame& fr, bool valid) const;
  // The outside observer: yaw / pitch (dragged), distance and what it looks at.
  double outsideDistance_ = 30;
  glm::dvec3 outsideTarget_{1, 1, 0};
  float yaw_ = 60, pitch_ = 35;
  void declareOutside(lab::ParamList& l);
};

}  // namespace viewing
