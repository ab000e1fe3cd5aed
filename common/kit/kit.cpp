#include "common/kit/kit.hpp"

#include <cmath>
#include <memory>

#include "common/ff/print.hpp"

namespace lab::kit {

namespace ff = lab::ff;

glm::dvec3 Camera::eye() const {
  const double y = glm::radians(yaw), p = glm::radians(pitch);
  return target + distance * glm::dvec3(std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y));
}

Camera Camera::orbit(double yaw, double pitch, double distance, const glm::dvec3& target, double fovy) {
  Camera c;
  c.yaw = yaw;
  c.pitch = pitch;
  c.distance = distance;
  c.target = target;
  c.fovy = fovy;
  return c;
}

Camera Camera::looking(const glm::dvec3& eye, const glm::dvec3& target, double fovy) {
  const glm::dvec3 back = eye - target;
  const double d = glm::length(back);
  return orbit(glm::degrees(std::atan2(back.x, back.z)), glm::degrees(std::asin(back.y / d)), d, target, fovy);
}

void setCamera(ff::View& v, const Camera& c, double aspect) {
  aspect = std::round(aspect * 10000) / 10000;  // 4 decimals, for the printed code
  if (c.farAtInfinity)
    v.projection = {ff::loadMatrix(glm::mat4(lab::proj::infinitePerspective(c.fovy, aspect, c.zNear)))};
  else
    v.projection = {ff::perspective(c.fovy, aspect, c.zNear, c.zFar)};
  // Up is Ox2 unless the camera looks straight down or up, where gluLookAt would have no frame.
  const bool vertical = std::fabs(c.pitch) > 89.9;
  // The eye to 3 decimals: the printed gluLookAt reads like code a student writes.
  const glm::dvec3 eye = glm::round(c.eye() * 1000.0) / 1000.0, target = glm::round(c.target * 1000.0) / 1000.0;
  v.view = {ff::lookAt(eye, target, vertical ? glm::dvec3(0, 0, -1) : glm::dvec3(0, 1, 0))};
}

// The block below as an exported program writes it (called with the length).
static const char* const kAxes = R"(/* The axes x (red), y (green) and z (blue), from the origin, each `length` long */
void axes (float length)
{
    glBegin (GL_LINES);
    glColor3f (0.85, 0.1, 0.1);
    glVertex3f (0.0, 0.0, 0.0);
    glVertex3f (length, 0.0, 0.0);
    glColor3f (0.1, 0.6, 0.1);
    glVertex3f (0.0, 0.0, 0.0);
    glVertex3f (0.0, length, 0.0);
    glColor3f (0.1, 0.2, 0.85);
    glVertex3f (0.0, 0.0, 0.0);
    glVertex3f (0.0, 0.0, length);
    glEnd ( );
}
)";

void axes(Builder& b, float length, float width) {
  const float saved = b.state.lineWidth;
  b.state.lineWidth = width;
  b.commentIfNone(lab::fill(lab::tr("the axes x (red), y (green) and z (blue), {} long"), {ff::cNumber(length)}));
  b.begin(gl::Lines);
  b.color(0.85f, 0.1f, 0.1f); b.vertex3f(0, 0, 0); b.vertex3f(length, 0, 0);
  b.color(0.1f, 0.6f, 0.1f); b.vertex3f(0, 0, 0); b.vertex3f(0, length, 0);
  b.color(0.1f, 0.2f, 0.85f); b.vertex3f(0, 0, 0); b.vertex3f(0, 0, length);
  b.end(std::make_shared<const ff::Procedure>(ff::Procedure{"axes", kAxes, "axes (" + ff::cNumber(length) + ")", {}}));
  b.state.lineWidth = saved;
}

void cube(Builder& b, bool ghost) {
  // The corners of [0, 1]^3, and each face counter-clockwise seen from outside.
  static const float v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  static const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}};
  static const float colors[6][3] = {{0.6f, 0.7f, 0.95f}, {0.35f, 0.45f, 0.9f}, {0.95f, 0.65f, 0.7f},
                                     {0.9f, 0.4f, 0.45f}, {0.6f, 0.85f, 0.6f}, {0.35f, 0.7f, 0.4f}};
  static const int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  if (!ghost) {
    b.commentIfNone(lab::tr("the unit cube [0, 1]^3: opposite faces in two shades of one colour (x pink, y green, z blue)"));
    b.begin(gl::Quads);
    for (int f = 0; f < 6; ++f) {
      b.color(colors[f][0], colors[f][1], colors[f][2]);
      for (int k = 0; k < 4; ++k) b.vertex3f(v[faces[f][k]][0], v[faces[f][k]][1], v[faces[f][k]][2]);
    }
    b.end();
    return;  // no edges over the faces: two rasterizers draw a line on a polygon differently
  }
  // The ghost writes no depth: the axes drawn after it on its three edges from the origin win,
  // and nothing can fight it.
  const bool mask = b.state.depthMask;
  b.state.depthMask = false;
  b.commentIfNone(lab::tr("the unit cube's 12 edges, grey, writing no depth"));
  b.begin(gl::Lines);
  b.color(0.6f, 0.6f, 0.6f);
  for (const auto& e : edges)
    for (int k : e) b.vertex3f(v[k][0], v[k][1], v[k][2]);
  b.end();
  b.state.depthMask = mask;
}

void marker(Builder& b, const glm::vec4& p, const lab::Color& c, float size) {
  const ff::State saved = b.state;
  b.state.depthTest = false;
  b.state.pointSize = size;
  b.color(c[0], c[1], c[2]);
  b.commentIfNone(p.w == 1 ? lab::fill(lab::tr("a marker at ({}, {}, {})"), {ff::cNumber(p.x), ff::cNumber(p.y), ff::cNumber(p.z)})
                           : lab::fill(lab::tr("a marker at the point [{}, {}, {}, {}]"),
                                       {ff::cNumber(p.x), ff::cNumber(p.y), ff::cNumber(p.z), ff::cNumber(p.w)}));
  b.begin(gl::Points);
  if (p.w == 1) b.vertex3f(p.x, p.y, p.z);
  else b.vertex4f(p.x, p.y, p.z, p.w);
  b.end();
  b.state = saved;
}

void grid(Builder& b, int n, float cell, const lab::Color& c) {
  // Drawn without writing depth: the axes and edges that lie on it are never hidden by it.
  const bool mask = b.state.depthMask;
  b.state.depthMask = false;
  const float h = float(n) * cell / 2;
  b.color(c[0], c[1], c[2]);
  b.commentIfNone(lab::fill(lab::tr("the ground: {} of side {} in the plane y = 0, writing no depth"),
                            {lab::plural("{} cell", "{} cells", n, std::to_string(n) + " x " + std::to_string(n)), ff::cNumber(cell)}));
  b.begin(gl::Lines);
  for (int i = 0; i <= n; ++i) {
    const float t = -h + float(i) * cell;
    b.vertex3f(t, 0, -h); b.vertex3f(t, 0, h);
    b.vertex3f(-h, 0, t); b.vertex3f(h, 0, t);
  }
  b.end();
  b.state.depthMask = mask;
}

ff::FrameDesc KitScene::describe(lab::Frame& f) const {
  ff::FrameDesc d;
  d.clearColor = {1, 1, 1, 1};
  d.clearDepthBuffer = kind_ != Flat;  // 2D: no depth buffer in use
  Builder b(d);
  build(b, f);
  b.flush();
  for (ff::View& v : d.views)  // a view over the whole frame says so in pixels (for the probes)
    if (v.width == 0) { v.width = f.width; v.height = f.height; }
  return d;
}

void KitScene::label(lab::Frame& f, float x, float y, const std::string& text, lab::Color c) const {
  f.label(x * float(f.width) / designWidth(), y * float(f.height) / designHeight(), text, c);
}

void KitScene::codeLabel(lab::Frame& f, float x, float y, const std::string& text, lab::Color c) const {
  f.codeLabel(x * float(f.width) / designWidth(), y * float(f.height) / designHeight(), text, c);
}

void KitScene::matrixLabel(lab::Frame& f, float x, float y, const std::string& title, const glm::dmat4& m) const {
  label(f, x, y, title);
  const auto r = lab::proj::rows(m, 3);
  for (size_t i = 0; i < r.size(); ++i) codeLabel(f, x, y - 15 * float(i + 1), r[i]);  // its columns aligned
}

void KitScene::newView(Builder& b, const lab::Frame& f, float x, float y, float w, float h) const {
  const float sx = float(f.width) / designWidth(), sy = float(f.height) / designHeight();
  const int x0 = int(std::lround(x * sx)), y0 = int(std::lround(y * sy));
  const int x1 = int(std::lround((x + w) * sx)), y1 = int(std::lround((y + h) * sy));
  if (b.frame().views.size() == 1 && b.view().draws.empty() && b.view().width == 0) {
    ff::View& v = b.view();  // the first view: the builder made one over the whole frame
    v.x = x0; v.y = y0; v.width = x1 - x0; v.height = y1 - y0;
  } else {
    b.newView(x0, y0, x1 - x0, y1 - y0);
  }
}

glm::dvec2 windowOf(const ff::View& v, const glm::dmat4& m, const glm::dvec4& p) {
  const glm::dvec4 c = m * p;
  return {v.x + (c.x / c.w * 0.5 + 0.5) * v.width, v.y + (c.y / c.w * 0.5 + 0.5) * v.height};
}
glm::dvec2 windowOf(const ff::View& v, const glm::dvec4& p) { return windowOf(v, ff::projectionMatrix(v) * ff::viewMatrix(v), p); }
glm::dvec2 windowOf(const ff::View& v, const Probe& p) { return p.clipFromWorld ? windowOf(v, *p.clipFromWorld, p.world) : windowOf(v, p.world); }

std::string str(const glm::dvec3& v, int d) {
  return "(" + lab::proj::num(v.x, d) + ", " + lab::proj::num(v.y, d) + ", " + lab::proj::num(v.z, d) + ")";
}
std::string str(const glm::dvec4& v, int d) {
  return "[" + lab::proj::num(v.x, d) + ", " + lab::proj::num(v.y, d) + ", " + lab::proj::num(v.z, d) + ", " +
         lab::proj::num(v.w, d) + "]";
}

void KitScene::declareOrbit(lab::ParamList& l, float& yaw, float& pitch, const std::string& whose, float maxPitch) {
  // `whose` is marked LAB_TEXT where it is written ("the camera's"): translated here.
  l.add("yaw", yaw, -180, 180, lab::fill(lab::tr("{} yaw, about the vertical axis (degrees; drag)"), {lab::tr(whose)}));
  l.add("pitch", pitch, -maxPitch, maxPitch, lab::fill(lab::tr("{} pitch, the height above the ground (degrees; drag)"), {lab::tr(whose)}));
}

}  // namespace lab::kit
