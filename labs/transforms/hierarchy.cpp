// hierarchy — course 3.3, "Transformări de modelare standard în OpenGL": glTranslatef,
// glRotatef, glScalef and the matrix stack (glPushMatrix / glPopMatrix) on an articulated arm.
//
// Concept: each call multiplies the current matrix on the right, so a part drawn after a chain
// of calls is moved by all of them. Read top-down, each call moves the *local frame* the next
// parts are drawn in (the forearm hangs from the elbow, which hangs from the shoulder); read
// bottom-up, the same calls act on the vertices in *global* terms, the last one first.
// glPushMatrix saves the current frame and glPopMatrix returns to it: the two fingers are
// siblings, each drawn from the wrist's frame. The arm is animated by the framework clock; the
// stack depth and each level's frame are printed; markers: the elbow (orange), the wrist (cyan)
// and the first finger's tip (magenta), where the tests predict them from the matrices.
// Controls: the panel's angles, `animate`; `forget_pop` leaves out the pop after the first finger
// (the second one is then drawn in the first one's frame); drag to orbit the camera.
#include "labs/transforms/transforms.hpp"

#include <cmath>
#include <cstdio>

namespace transforms {

namespace ff = lab::ff;
using lab::proj::rotationY;
using lab::proj::rotationZ;
using lab::proj::translation;

class Hierarchy : public TransformScene {
public:
  void declare(lab::ParamList& l) override {
    l.add("base", base_, -180, 180, "the base's turn about Ox2 (degrees)");
    l.add("shoulder", shoulder_, -90, 90, "the upper arm's angle about the local Ox3");
    l.add("elbow", elbow_, -150, 150, "the forearm's angle, in the upper arm's frame");
    l.add("finger", finger_, 0, 80, "the fingers open +-finger, in the wrist's frame");
    l.add("animate", animate_, "swing the joints with the clock (sin of the time)");
    l.add("forget_pop", forgetPop_, "leave out the glPopMatrix after the first finger (a mistake)");
    declareOrbit(l, yaw_, pitch_);
  }

  struct Angles { double base, shoulder, elbow, finger; };
  Angles angles(double time) const {
    const double s = animate_ ? std::sin(time * 1.3) : 0;
    return {base_ + 40 * s, shoulder_ + 15 * s, elbow_ - 30 * s, finger_ + 10 * s};
  }
  // The course's matrices of each level (world = modelling only, the view apart).
  glm::dmat4 shoulderFrame(const Angles& a) const { return rotationY(a.base) * translation({0, 0.4, 0}) * rotationZ(a.shoulder); }
  glm::dmat4 elbowFrame(const Angles& a) const { return shoulderFrame(a) * translation({kUpper, 0, 0}) * rotationZ(a.elbow); }
  glm::dmat4 wristFrame(const Angles& a) const { return elbowFrame(a) * translation({kFore, 0, 0}); }
  std::vector<Probe> probes(const lab::Frame& f) const override {
    const Angles a = angles(f.time);
    const glm::dvec4 o(0, 0, 0, 1);
    return {{0, elbowFrame(a) * o, kOrange, "the elbow"},
            {0, wristFrame(a) * o, kCyan, "the wrist"},
            {0, wristFrame(a) * rotationZ(a.finger) * glm::dvec4(kFinger, 0, 0, 1), kMagenta, "the first finger's tip"}};
  }

protected:
  static constexpr double kUpper = 2.2, kFore = 1.8, kFinger = 0.7;
  // A box along the local Ox1 from 0 to `length`, `thick` across: the unit cube scaled, inside
  // its own push / pop so that the scaling stays with this part.
  static void segment(Builder& b, double length, double thick) {
    b.pushMatrix();
    b.scale(length, thick, thick);
    b.translate(0, -0.5, -0.5);
    cube(b, false);
    b.popMatrix();
  }

  void build(Builder& b, lab::Frame& f) const override {
    const Angles a = angles(f.time);
    newView(b, f, 0, 0, 590, 600);
    setCamera(b.view(), Camera::orbit(yaw_, pitch_, 13, {1.2, 1.4, 0}), 590.0 / 600.0);
    b.state.depthTest = true;
    grid(b, 10, 1, {0.87f, 0.87f, 0.87f, 1});
    axes(b, 1.5f);

    b.comment(lab::tr("the base, turned about Ox2"));
    b.pushMatrix();                                      // depth 1
    b.rotate(a.base, 0, 1, 0);
    b.pushMatrix();
    b.scale(1.2, 0.4, 1.2);
    b.translate(-0.5, 0, -0.5);
    cube(b, false);
    b.popMatrix();
    b.comment(lab::tr("the upper arm: up to the shoulder, turned about the local Ox3"));
    b.translate(0, 0.4, 0);
    b.rotate(a.shoulder, 0, 0, 1);
    segment(b, kUpper, 0.4);
    b.comment(lab::tr("the forearm, in the upper arm's frame: moved to the elbow, turned"));
    b.translate(kUpper, 0, 0);
    b.rotate(a.elbow, 0, 0, 1);
    marker(b, {0, 0, 0, 1}, kOrange);
    segment(b, kFore, 0.3);
    b.comment(lab::tr("the wrist: two sibling fingers, each from the wrist's frame"));
    b.translate(kFore, 0, 0);
    marker(b, {0, 0, 0, 1}, kCyan);
    b.pushMatrix();                                      // depth 2
    b.rotate(a.finger, 0, 0, 1);
    segment(b, kFinger, 0.14);
    marker(b, {float(kFinger), 0, 0, 1}, kMagenta);
    if (!forgetPop_) b.popMatrix();
    b.pushMatrix();
    b.rotate(-a.finger, 0, 0, 1);
    segment(b, kFinger, 0.14);
    b.popMatrix();
    if (forgetPop_) b.popMatrix();                       // the missing pop, too late
    b.popMatrix();                                       // back to the world frame

    // ---- The numbers: the code with its stack depths, each joint's position, the wrist's frame.
    using lab::proj::num;
    const float x = 600;
    label(f, x, 582, lab::tr("3.3: the matrix stack (the modelling part)"));
    label(f, x, 564, lab::fill(lab::tr("base {}, shoulder {}, elbow {}, finger +-{} degrees"),
                               {num(a.base, 1), num(a.shoulder, 1), num(a.elbow, 1), num(a.finger, 1)}));
    // The code as a listing, its comments in the reader's language (each line one message).
    const char* code[] = {lab::tr("glPushMatrix ();                       depth 1"),
                          lab::tr("  glRotatef (base, 0, 1, 0);     the base"),
                          "  glTranslatef (0, 0.4, 0);",
                          lab::tr("  glRotatef (shoulder, 0, 0, 1); upper arm"),
                          "  glTranslatef (2.2, 0, 0);",
                          lab::tr("  glRotatef (elbow, 0, 0, 1);    forearm"),
                          lab::tr("  glTranslatef (1.8, 0, 0);      the wrist"),
                          lab::tr("  glPushMatrix ();                     depth 2"),
                          lab::tr("    glRotatef (finger, 0, 0, 1); finger 1"),
                          forgetPop_ ? lab::tr("  (no glPopMatrix: finger 2 inherits finger 1)") : lab::tr("  glPopMatrix ();                      depth 1"),
                          forgetPop_ ? lab::tr("  glPushMatrix ();                     depth 3") : lab::tr("  glPushMatrix ();                     depth 2"),
                          lab::tr("    glRotatef (-finger, 0, 0, 1); finger 2"),
                          "  glPopMatrix ();",
                          forgetPop_ ? lab::tr("  glPopMatrix ();   the missing pop, too late") : "",
                          lab::tr("glPopMatrix ();                        depth 0")};
    float y = 540;
    for (const char* line : code) {
      if (!*line) continue;
      codeLabel(f, x, y, line, {0.15f, 0.15f, 0.45f, 1});
      y -= 16;
    }
    const glm::dvec4 o(0, 0, 0, 1);
    label(f, x, 308, lab::fill(lab::tr("elbow {} (orange)"), {str(glm::dvec3(elbowFrame(a) * o), 2)}), {0.7f, 0.35f, 0, 1});
    label(f, x, 292, lab::fill(lab::tr("wrist {} (cyan)"), {str(glm::dvec3(wristFrame(a) * o), 2)}), {0, 0.45f, 0.65f, 1});
    label(f, x, 276, lab::tr("finger 1's tip (magenta)"), {0.6f, 0, 0.6f, 1});
    matrixLabel(f, x, 248, lab::tr("the wrist's frame M = Ry Tb Rz(s) Tu Rz(e) Tf:"), wristFrame(a));
    label(f, x, 150, lab::tr("top-down (local frames): each call moves the"));
    label(f, x, 134, lab::tr("  frame the next parts are drawn in;"));
    label(f, x, 112, lab::tr("bottom-up (global): the same calls act on the"));
    label(f, x, 96, lab::tr("  vertices, the one written last first."));
    label(f, 12, 20, animate_ ? lab::tr("animated by the clock; drag to orbit") : lab::tr("drag to orbit"));
  }

private:
  float base_ = 30, shoulder_ = 35, elbow_ = -60, finger_ = 35, yaw_ = 20, pitch_ = 20;
  bool animate_ = true, forgetPop_ = false;
};

LAB_SCENE(Hierarchy, "hierarchy", "3.3", "An articulated arm on the matrix stack: glPushMatrix / glPopMatrix, local and global readings", 1000, 600);

}  // namespace transforms
