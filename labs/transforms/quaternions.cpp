// quaternions — course 3.3, "Utilizarea cuaternionilor": rotations as unit quaternions.
//
// Concept: the unit quaternion q = cos(a/2) + sin(a/2) u rotates a vector v by the angle a about
// the axis u as v -> q v q* (q* the conjugate); q and -q give the same rotation, and products of
// quaternions compose rotations. Three views:
//   1. q v q* = glRotatef: the cube turned by glRotatef (a, u) (left) and by glMultMatrixf with
//      the matrix of v -> q v q* (right): the same orientation, the same matrix.
//   2. slerp against Euler angles: from orientation 0 to orientation 1, the tip of the object's
//      Ox3 axis moves on a circle at constant speed under slerp (blue path, magenta point), but on
//      a detour under linear interpolation of the three Euler angles (red path, orange point).
//   3. gimbal lock: Euler angles as three nested gimbals (yaw about Ox2, then pitch about Ox1,
//      then roll about Ox3, the course's three glRotatef calls); at pitch = 90 degrees the roll
//      ring lies in the yaw ring's plane: yaw and roll turn about the same axis.
// Controls: the panel's angle, axis, t and the Euler angles; `animate` runs t with the clock;
// drag to orbit the cameras.
#include "common/ff/print.hpp"
#include "labs/transforms/transforms.hpp"

#include <cmath>
#include <cstdio>

#include "common/math/quaternion.hpp"

namespace transforms {

namespace ff = lab::ff;
namespace quat = lab::quat;

class Quaternions : public TransformScene {
public:
  void declare(lab::ParamList& l) override {
    l.add("angle", angle_, -180, 180, "view 1: the rotation's angle a (degrees)");
    l.vec3("axis", axis_, -1, 1, "view 1: the rotation's axis u");
    l.vec3("euler0", euler0_, -180, 180, "view 2: orientation 0 as (yaw, pitch, roll) degrees");
    l.vec3("euler1", euler1_, -180, 180, "view 2: orientation 1 as (yaw, pitch, roll) degrees");
    l.add("t", t_, 0, 1, "view 2: how far from orientation 0 to orientation 1");
    l.add("animate", animate_, "run t back and forth with the clock");
    l.vec3("gimbal", gimbal_, -180, 180, "view 3: the gimbals' (yaw, pitch, roll) degrees");
    declareOrbit(l, yaw_, pitch_, LAB_TEXT("the cameras'"));
  }

  double t(double time) const { return animate_ ? 0.5 - 0.5 * std::cos(time * 0.9) : double(t_); }
  static quat::Euler euler(const lab::Vec3& v) { return {v[0], v[1], v[2]}; }
  quat::Quat q() const { return quat::fromAxisAngle(angle_, axis()); }
  glm::dvec3 axis() const {
    const glm::dvec3 a(axis_[0], axis_[1], axis_[2]);
    return glm::length(a) > 0 ? a : glm::dvec3(0, 0, 1);
  }
  static constexpr double kTip = 1.2;  // the tracked point: the object's Ox3 axis tip, (0, 0, 1.2)

  std::vector<Probe> probes(const lab::Frame& f) const override {
    const double tt = t(f.time);
    const glm::dvec3 corner(0.5, 0.5, 0.5), tip(0, 0, kTip);
    const quat::Quat a = quat::fromEuler(euler(euler0_)), b = quat::fromEuler(euler(euler1_));
    return {
        {0, glm::dvec4(glm::dvec3(-1.1, 0, 0) + glm::dvec3(lab::proj::rotation(angle_, axis()) * glm::dvec4(corner, 1)), 1), kMagenta,
         "glRotatef's cube corner"},
        {0, glm::dvec4(glm::dvec3(1.1, 0, 0) + quat::rotate(q(), corner), 1), kMagenta, "q v q*'s cube corner"},
        {1, glm::dvec4(quat::rotate(quat::slerp(a, b, tt), tip), 1), kMagenta, "the slerp point"},
        {1, glm::dvec4(quat::rotate(quat::fromEuler(quat::lerp(euler(euler0_), euler(euler1_), tt)), tip), 1), kOrange,
         "the Euler point"},
        {2, glm::dvec4(quat::rotate(quat::fromEuler(euler(gimbal_)), tip), 1), kMagenta, "the gimbals' object tip"}};
  }

protected:
  // A small object: the centred unit cube and its Ox3 axis up to the tracked tip.
  static void object(Builder& b, bool tipMarker) {
    b.pushMatrix();
    b.translate(-0.5, -0.5, -0.5);
    cube(b, false);
    b.popMatrix();
    b.state.lineWidth = 2;
    b.color(0.1f, 0.2f, 0.85f);
    b.comment(lab::tr("the object's tip: a blue stick along its z axis"));
    b.begin(gl::Lines);
    b.vertex3f(0, 0, 0);
    b.vertex3f(0, 0, float(kTip));
    b.end();
    b.state.lineWidth = 1;
    if (tipMarker) marker(b, {0, 0, float(kTip), 1}, kMagenta);
  }
  // The course's three calls for Euler angles: M = Ry(yaw) Rx(pitch) Rz(roll).
  static void eulerCalls(Builder& b, const quat::Euler& e) {
    b.rotate(e.yaw, 0, 1, 0);
    b.rotate(e.pitch, 1, 0, 0);
    b.rotate(e.roll, 0, 0, 1);
  }
  static void circle(Builder& b, float r, int plane, const lab::Color& c) {  // plane: the axis it is normal to
    b.color(c[0], c[1], c[2]);
    b.commentIfNone(lab::fill(lab::tr("a gimbal ring of radius {}, normal to the {} axis"), {lab::ff::cNumber(r), std::string(1, "xyz"[plane])}));
    b.begin(gl::LineLoop);
    for (int k = 0; k < 72; ++k) {
      const float a = float(k) * 6.2831853f / 72, u = r * std::cos(a), v = r * std::sin(a);
      if (plane == 0) b.vertex3f(0, u, v);
      else if (plane == 1) b.vertex3f(u, 0, v);
      else b.vertex3f(u, v, 0);
    }
    b.end();
  }
  void camera(Builder& b, const lab::Frame& f, int which, double distance, double fovy = 40) const {
    newView(b, f, 1000.0f / 3 * float(which), 170, 1000.0f / 3, 430);
    b.view().clear = true;
    b.view().clearColor = which == 1 ? glm::vec4(0.95f, 0.96f, 1, 1) : glm::vec4(1, 1, 1, 1);
    setCamera(b.view(), Camera::orbit(yaw_, pitch_, distance, {0, 0, 0}, fovy), (1000.0 / 3) / 430.0);
    b.state.depthTest = true;
  }

  void build(Builder& b, lab::Frame& f) const override {
    const double tt = t(f.time);
    const quat::Quat qq = q();
    // ---- 1. glRotatef against the matrix of q v q*.
    camera(b, f, 0, 11, 28);  // far and narrow: little perspective, so the two cubes compare
    b.comment("glRotatef (a, u)");
    b.pushMatrix();
    b.translate(-1.1, 0, 0);
    b.rotate(angle_, axis_[0], axis_[1], axis_[2]);
    object(b, false);
    marker(b, {0.5f, 0.5f, 0.5f, 1}, kMagenta);
    b.popMatrix();
    b.comment(lab::tr("glMultMatrixf (the matrix of v -> q v q*)"));
    b.pushMatrix();
    b.translate(1.1, 0, 0);
    b.multMatrix(glm::mat4(quat::matrix(qq)));
    object(b, false);
    marker(b, {0.5f, 0.5f, 0.5f, 1}, kMagenta);
    b.popMatrix();
    b.flush();

    // ---- 2. slerp against Euler-angle interpolation.
    camera(b, f, 1, 5.5);
    circle(b, float(kTip), 0, {0.8f, 0.8f, 0.8f, 1});
    circle(b, float(kTip), 1, {0.8f, 0.8f, 0.8f, 1});
    circle(b, float(kTip), 2, {0.8f, 0.8f, 0.8f, 1});
    const quat::Euler e0 = euler(euler0_), e1 = euler(euler1_);
    const quat::Quat q0 = quat::fromEuler(e0), q1 = quat::fromEuler(e1);
    b.comment(lab::tr("the tip's path: slerp (blue) and Euler angles interpolated (red), 40 steps each"));
    b.state.lineWidth = 2;
    for (int path = 0; path < 2; ++path) {
      b.color(path ? 0.85f : 0.15f, 0.2f, path ? 0.15f : 0.85f);
      b.begin(gl::LineStrip);
      for (int k = 0; k <= 40; ++k) {
        const double s = k / 40.0;
        const glm::dvec3 p = quat::rotate(path ? quat::fromEuler(quat::lerp(e0, e1, s)) : quat::slerp(q0, q1, s), {0, 0, kTip});
        b.vertex3f(float(p.x), float(p.y), float(p.z));
      }
      b.end();
    }
    b.state.lineWidth = 1;
    b.comment(lab::tr("the object at slerp (q0, q1, t), and the Euler point"));
    b.pushMatrix();
    b.multMatrix(glm::mat4(quat::matrix(quat::slerp(q0, q1, tt))));
    b.scale(0.6, 0.6, 1);
    b.pushMatrix();
    b.translate(-0.5, -0.5, -0.5);
    cube(b, false);
    b.popMatrix();
    b.popMatrix();
    b.pushMatrix();
    b.multMatrix(glm::mat4(quat::matrix(quat::slerp(q0, q1, tt))));
    marker(b, {0, 0, float(kTip), 1}, kMagenta);
    b.popMatrix();
    b.pushMatrix();
    eulerCalls(b, quat::lerp(e0, e1, tt));
    marker(b, {0, 0, float(kTip), 1}, kOrange);
    b.popMatrix();
    b.flush();

    // ---- 3. Gimbal lock.
    camera(b, f, 2, 7);
    const quat::Euler g = euler(gimbal_);
    b.comment(lab::tr("three gimbals: yaw about Ox2, then pitch about the turned Ox1, then roll"));
    b.pushMatrix();
    b.rotate(g.yaw, 0, 1, 0);
    b.state.lineWidth = 3;
    circle(b, 1.9f, 1, {0.1f, 0.6f, 0.1f, 1});   // the yaw ring, normal to Ox2
    b.rotate(g.pitch, 1, 0, 0);
    circle(b, 1.65f, 0, {0.85f, 0.1f, 0.1f, 1}); // the pitch ring, normal to the turned Ox1
    b.rotate(g.roll, 0, 0, 1);
    circle(b, 1.4f, 2, {0.1f, 0.2f, 0.85f, 1});  // the roll ring, normal to the turned Ox3
    b.state.lineWidth = 1;
    object(b, true);
    b.popMatrix();
    b.flush();

    // ---- The numbers.
    using lab::proj::num;
    char s[200];
    const glm::dvec3 u = glm::normalize(axis());
    label(f, 12, 582, "1. q v q* = glRotatef (a, u)");
    std::snprintf(s, sizeof s, "a = %s, u = %s", num(angle_).c_str(), str(u, 3).c_str());
    label(f, 12, 150, s);
    label(f, 12, 132, "q = " + qq.str(3));
    const glm::dmat4 mq = quat::matrix(qq), mr = lab::proj::rotation(angle_, axis());
    double worst = 0;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) worst = std::max(worst, std::fabs(mq[c][r] - mr[c][r]));
    const auto rows = lab::proj::rows(mq, 3);
    for (size_t i = 0; i < 3; ++i) label(f, 12, 112 - 16 * float(i), rows[i]);
    std::snprintf(s, sizeof s, "%.0e", worst);
    label(f, 12, 58, lab::fill(lab::tr("= glRotatef's matrix (largest difference {})"), {s}));
    label(f, 12, 40, lab::tr("left: glRotatef; right: glMultMatrixf (q)"));

    label(f, 345, 582, lab::tr("2. slerp (blue) against Euler angles (red)"));
    label(f, 345, 150, lab::fill(lab::tr("t = {}; from ({}, {}, {}) to ({}, {}, {})"),
                                 {num(tt, 2), num(e0.yaw), num(e0.pitch), num(e0.roll), num(e1.yaw), num(e1.pitch), num(e1.roll)}));
    const quat::Quat qs = quat::slerp(q0, q1, tt);
    label(f, 345, 132, "slerp = " + qs.str(3));
    label(f, 345, 114, lab::tr("slerp: one axis, constant speed (magenta)"));
    label(f, 345, 96, lab::tr("Euler lerp: a detour (orange)"));
    label(f, 345, 78, lab::fill(lab::tr("angle between q0 and q1: {} degrees"),
                                {num(2 * glm::degrees(std::acos(std::min(1.0, std::fabs(quat::dot(q0, q1))))), 1)}));

    label(f, 678, 582, lab::tr("3. Euler angles: gimbal lock"));
    std::snprintf(s, sizeof s, "yaw %s, pitch %s, roll %s", num(g.yaw).c_str(), num(g.pitch).c_str(), num(g.roll).c_str());
    label(f, 678, 150, s);
    label(f, 678, 132, "glRotatef (yaw, 0,1,0); (pitch, 1,0,0);");
    label(f, 678, 116, "glRotatef (roll, 0, 0, 1)");
    const bool locked = std::fabs(std::fabs(g.pitch) - 90) < 0.5;
    label(f, 678, 96, locked ? lab::tr("pitch = 90: the roll ring (blue) lies in") : lab::tr("at pitch = 90 the roll ring (blue) would lie"));
    label(f, 678, 80, locked ? lab::tr("the yaw ring's plane (green): yaw and roll") : lab::tr("in the yaw ring's plane (green): yaw and"));
    label(f, 678, 64, locked ? lab::tr("turn about one axis; a freedom is lost") : lab::tr("roll would turn about one axis"));
    label(f, 678, 40, lab::tr("drag to orbit the cameras"));
  }

private:
  float angle_ = 120, t_ = 0.5f, yaw_ = 30, pitch_ = 20;
  lab::Vec3 axis_{1, 1, 0}, euler0_{0, 0, 0}, euler1_{150, 70, 100}, gimbal_{30, 90, 20};
  bool animate_ = false;
};

LAB_SCENE(Quaternions, "quaternions", "3.3", "Unit quaternions: q v q* equals glRotatef, slerp against Euler angles, gimbal lock", 1000, 600);

}  // namespace transforms
