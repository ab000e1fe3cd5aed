#include "labs/viewing/viewing.hpp"

#include <cmath>
#include <cstdio>

namespace viewing {

using lab::proj::num;

glm::dmat4 Projection::matrix() const {
  switch (kind) {
    case Ortho: return lab::view::ortho(left, right, bottom, top, zNear, zFar);
    case Oblique: return lab::view::ortho(left, right, bottom, top, zNear, zFar) * lab::view::obliqueShear(phi, factor);
    case Frustum: return lab::view::frustum(left, right, bottom, top, zNear, zFar);
    default: return lab::view::perspective(fovy, aspect, zNear, zFar);
  }
}

ff::Transform Projection::calls() const {
  switch (kind) {
    case Ortho: return {ff::ortho(left, right, bottom, top, zNear, zFar)};
    case Oblique:
      return {ff::ortho(left, right, bottom, top, zNear, zFar), ff::multMatrix(glm::mat4(lab::view::obliqueShear(phi, factor)))};
    case Frustum: return {ff::frustum(left, right, bottom, top, zNear, zFar)};
    default: return {ff::perspective(fovy, aspect, zNear, zFar)};
  }
}

std::string Projection::text() const {
  char s[200];
  const char* fn = kind == Frustum ? "glFrustum" : "glOrtho";
  if (kind == Perspective)
    std::snprintf(s, sizeof s, "gluPerspective (%s, %s, %s, %s);", num(fovy).c_str(), num(aspect, 4).c_str(), num(zNear).c_str(),
                  num(zFar).c_str());
  else
    std::snprintf(s, sizeof s, "%s (%s, %s, %s, %s, %s, %s);", fn, num(left).c_str(), num(right).c_str(), num(bottom).c_str(),
                  num(top).c_str(), num(zNear).c_str(), num(zFar).c_str());
  std::string t = s;
  if (kind == Oblique) t += " glMultMatrixf (shear);";
  return t;
}

std::string Projection::invalid() const {
  if (kind == Perspective) {
    if (zNear == zFar || aspect == 0 || std::sin(fovy * 3.14159265358979323846 / 360) == 0)
      return "gluPerspective does nothing: dnear = dfar, aspect 0 or theta 0";
    return {};
  }
  const std::string fn = kind == Frustum ? "glFrustum" : "glOrtho";
  if (left == right) return fn + ": GL_INVALID_VALUE (xwmin = xwmax)";
  if (bottom == top) return fn + ": GL_INVALID_VALUE (ywmin = ywmax)";
  if (zNear == zFar) return fn + ": GL_INVALID_VALUE (dnear = dfar)";
  if (kind == Frustum && (zNear <= 0 || zFar <= 0)) return "glFrustum: GL_INVALID_VALUE (dnear and dfar must be > 0)";
  return {};
}

void world(Builder& b, const ff::Transform& base) {
  b.state.depthTest = true;
  b.transform = base;
  grid(b, 12, 1, {0.85f, 0.85f, 0.85f, 1});
  axes(b, 1.5f);
  for (const glm::dvec3& c : kCubes) {
    b.transform = base;
    b.transform.push_back(ff::translate(c.x, c.y, c.z));
    cube(b, false);
    marker(b, {1, 1, 1, 1}, kMagenta, 8);
    b.transform.clear();
  }
}

void ViewingScene::declareOutside(lab::ParamList& l) {
  declareOrbit(l, yaw_, pitch_, LAB_TEXT("the outside observer's"));
}

std::vector<Probe> ViewingScene::probes(const lab::Frame& f) const {
  // Where the cubes' marked corners land in the camera view, by the notes' matrices: the
  // projection of 4.2 times R T of 4.1 (not the model's own gluLookAt / glOrtho).
  const CameraSpec c = camera(f);
  const lab::view::ViewFrame fr = lab::view::lookAtFrame(c.eye, c.ref, c.up);
  std::vector<Probe> out;
  if (!fr.ok || !c.projection.invalid().empty()) return out;
  const glm::dmat4 pv = c.projection.matrix() * lab::view::viewingMatrix(fr, c.eye);
  for (const glm::dvec3& cube : kCubes) {
    const glm::dvec4 w(cube + glm::dvec3(1), 1), clip = pv * w;
    const bool inside = clip.w > 0 && std::fabs(clip.x) < 0.95 * clip.w && std::fabs(clip.y) < 0.95 * clip.w && std::fabs(clip.z) < clip.w;
    if (!inside) continue;
    Probe p{0, w, kMagenta, "a cube's corner (1, 1, 1) in the camera view", pv};
    out.push_back(p);
  }
  return out;
}

void ViewingScene::outside(Builder& b, const CameraSpec& c, const lab::view::ViewFrame& fr, bool valid) const {
  setCamera(b.view(), Camera::orbit(yaw_, pitch_, outsideDistance_, outsideTarget_, 45), 500.0 / 600.0);
  world(b);
  b.comment(lab::tr("the camera: P0 (black), Pref (orange) and the line of sight"));
  b.state.lineWidth = 1;
  b.color(0.2f, 0.2f, 0.2f);
  b.begin(gl::Lines);
  b.vertex3f(float(c.eye.x), float(c.eye.y), float(c.eye.z));
  b.vertex3f(float(c.ref.x), float(c.ref.y), float(c.ref.z));
  b.end();
  marker(b, glm::vec4(glm::vec3(c.eye), 1), {0, 0, 0, 1}, 9);
  marker(b, glm::vec4(glm::vec3(c.ref), 1), kOrange, 9);
  if (fr.ok) {
    b.comment(lab::tr("the viewing frame at P0: u (red), v (green), n (blue)"));
    b.state.lineWidth = 3;
    b.begin(gl::Lines);
    const glm::dvec3 axesOf[3] = {fr.u, fr.v, fr.n};
    const float col[3][3] = {{0.85f, 0.1f, 0.1f}, {0.1f, 0.6f, 0.1f}, {0.1f, 0.2f, 0.85f}};
    for (int k = 0; k < 3; ++k) {
      b.color(col[k][0], col[k][1], col[k][2]);
      const glm::dvec3 tip = c.eye + 1.5 * axesOf[k];
      b.vertex3f(float(c.eye.x), float(c.eye.y), float(c.eye.z));
      b.vertex3f(float(tip.x), float(tip.y), float(tip.z));
    }
    b.end();
    b.state.lineWidth = 1;
  }
  if (valid) {
    b.comment(lab::tr("the view volume: the cube [-1, 1]^3 pulled back by (P (R T))^-1 = (R T)^-1 P^-1"));
    const glm::dmat4 V = lab::view::viewingMatrix(fr, c.eye), P = c.projection.matrix();
    b.transform = {ff::multMatrix(glm::mat4(glm::inverse(V))), ff::multMatrix(glm::mat4(glm::inverse(P)))};
    b.state.lineWidth = 2;
    b.begin(gl::Lines);
    for (int face = 0; face < 2; ++face) {  // near (z = -1, orange) and far (z = +1, purple)
      const float z = face ? 1.0f : -1.0f;
      if (face) b.color(0.55f, 0.2f, 0.7f);
      else b.color(0.95f, 0.55f, 0.1f);
      const float sq[5][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
      for (int k = 0; k < 4; ++k) {
        b.vertex3f(sq[k][0], sq[k][1], z);
        b.vertex3f(sq[k + 1][0], sq[k + 1][1], z);
      }
    }
    b.color(0.45f, 0.45f, 0.45f);
    for (const auto& xy : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
      b.vertex3f(xy.x, xy.y, -1);
      b.vertex3f(xy.x, xy.y, 1);
    }
    b.end();
    b.state.lineWidth = 1;
    b.transform.clear();
  }

}

void ViewingScene::build(Builder& b, lab::Frame& f) const {
  const CameraSpec c = camera(f);
  const lab::view::ViewFrame fr = lab::view::lookAtFrame(c.eye, c.ref, c.up);
  const std::string bad = !fr.ok ? fr.why : c.projection.invalid();

  // ---- Left: what the camera sees.
  newView(b, f, 0, 0, 500, 600);
  if (bad.empty()) {
    b.view().projection = c.projection.calls();
    b.view().view = {ff::lookAt(c.eye, c.ref, c.up)};
    b.comment(lab::tr("the world, seen by the camera"));
    world(b);
  }

  // ---- Right: the outside observer, the camera, its frame and its view volume.
  newView(b, f, 500, 0, 500, 600);
  b.view().clear = true;
  b.view().clearColor = {0.94f, 0.95f, 0.98f, 1};
  outside(b, c, fr, bad.empty());

  // ---- The shared numbers.
  label(f, 12, 582, lab::tr("the camera's view:"));
  char s[220];
  std::snprintf(s, sizeof s, "gluLookAt (%s, %s, %s,  %s, %s, %s,  %s, %s, %s);", num(c.eye.x).c_str(), num(c.eye.y).c_str(),
                num(c.eye.z).c_str(), num(c.ref.x).c_str(), num(c.ref.y).c_str(), num(c.ref.z).c_str(), num(c.up.x).c_str(),
                num(c.up.y).c_str(), num(c.up.z).c_str());
  label(f, 12, 564, s);
  label(f, 12, 546, c.projection.text());
  if (!bad.empty()) {
    label(f, 12, 300, lab::tr("nothing is drawn:"), {0.8f, 0, 0, 1});
    label(f, 12, 282, bad, {0.8f, 0, 0, 1});
  }
  label(f, 512, 582, lab::tr("outside: P0 (black), Pref (orange), u v n (red green blue),"));
  label(f, 512, 564, lab::tr("the view volume: near face orange, far face purple"));
  label(f, 512, 20, lab::tr("drag to orbit the observer"));
  explain(c, f);
}

}  // namespace viewing
