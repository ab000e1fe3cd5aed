// The kit every scene is written on (KitScene), and the pieces of the 3D chapters: an orbiting
// camera (gluPerspective + gluLookAt, dragged with the mouse), the objects matrices move (axes,
// the unit cube, big points that mark a vertex, a ground grid), labels laid out in design units,
// and the CPU probes: points whose window position the tests predict from the course's own
// matrices (common/math) and find in the reference picture. GL-free: the scenes write the
// course's calls with lab::ff::Builder; the framework draws them modern and as the twin.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/ff/builder.hpp"
#include "common/app/scene.hpp"
#include "common/i18n/i18n.hpp"
#include "common/math/projective.hpp"

namespace lab::kit {

namespace gl = lab::ff::gl;
using lab::ff::Builder;

// A point a test can find: drawn by GL through the scene's transforms, predicted on the CPU.
struct Probe {
  size_t view = 0;       // which viewport
  glm::dvec4 world;      // where the course's matrices send it (world coordinates, w may be 0)
  lab::Color color;      // the marker's colour
  std::string what;
  // Where set, the course's own projection x viewing matrix, used in place of the view's (so
  // that the probe checks the notes' formulas, not the model's gluLookAt and glOrtho).
  std::optional<glm::dmat4> clipFromWorld = std::nullopt;
};

// The camera of a 3D view: it orbits `target` (yaw about Oy, pitch above the ground plane).
struct Camera {
  double yaw = 30, pitch = 20, distance = 10;
  glm::dvec3 target{0, 0, 0};
  double fovy = 40, zNear = 0.5, zFar = 200;
  bool farAtInfinity = false;  // 3.1: a projection that draws points at infinity
  glm::dvec3 eye() const;
  static Camera orbit(double yaw, double pitch, double distance, const glm::dvec3& target, double fovy = 40);
  static Camera looking(const glm::dvec3& eye, const glm::dvec3& target, double fovy = 40);  // from an eye point
};
// glViewport's view `v`: gluPerspective (or the infinite-far matrix) and gluLookAt of `c`.
void setCamera(lab::ff::View& v, const Camera& c, double aspect);

// White text, for the lighting and textures scenes' dark backgrounds (label's default is black).
constexpr lab::Color kWhite{1, 1, 1, 1};
// Marker colours: nothing else in the chapter is drawn in them.
constexpr lab::Color kMagenta{1, 0, 1, 1}, kOrange{1, 0.5f, 0, 1}, kCyan{0, 0.75f, 1, 1};

// Ox1 red, Ox2 green, Ox3 blue, `length` long, from the origin of the current frame.
void axes(Builder& b, float length, float width = 2);
// The unit cube [0, 1]^3 of the current frame: faces in soft colours (x faces pink, y faces
// green, z faces blue, each pair in two shades), or its 12 edges only (ghost: grey lines,
// writing no depth: draw it before what may lie on its edges).
void cube(Builder& b, bool ghost);
// A big point at p (homogeneous: w = 0 is a point at infinity), drawn over everything.
void marker(Builder& b, const glm::vec4& p, const lab::Color& c, float size = 9);
// A ground grid in the plane x2 = 0: n x n cells of side `cell`, centred at the origin, drawn
// with glDepthMask (GL_FALSE) so that it hides nothing drawn after it.
void grid(Builder& b, int n, float cell, const lab::Color& c);

// The one base every scene is written on. A scene binds its parameters (declare), and build()
// writes its frame in the course's own calls with the Builder and adds its labels, placed in
// design units (LAB_SCENE's size) and scaled with the frame. The framework draws that frame
// modern and as the legacy twin, prints it and exports it (common/app/scene.hpp).
class KitScene : public lab::Scene {
public:
  // Orbit: a 3D frame whose camera has `yaw` and `pitch` parameters, dragged with the left button.
  // Still: a 3D frame with a fixed camera. Flat: a 2D frame (the course's gluOrtho2D scenes): no
  // depth buffer in use.
  enum Kind { Orbit, Still, Flat };
  explicit KitScene(Kind kind = Orbit) : kind_(kind) {}
  lab::ff::FrameDesc describe(lab::Frame& f) const override;
  std::vector<lab::SceneDrag> drags() const override {
    if (kind_ != Orbit) return {};
    return {{0, "yaw", "pitch", -0.4, LAB_TEXT("orbit the camera")}};
  }
  // The points a test predicts (for the current parameters and a frame of this size): the CPU
  // probes of ctest/probes/probes.hpp. A scene whose pixels are probed otherwise has none.
  virtual std::vector<Probe> probes(const lab::Frame&) const { return {}; }

protected:
  // The frame's draws, in the course's calls; the labels are added to `f`.
  virtual void build(Builder& b, lab::Frame& f) const = 0;
  // The orbit camera's two parameters, the ones the left drag moves: `yaw` about the vertical
  // axis (-180..180) and `pitch` above the ground (-maxPitch..maxPitch), in degrees; `whose`
  // names the camera in their help ("the camera's", "the left camera's").
  static void declareOrbit(lab::ParamList& l, float& yaw, float& pitch, const std::string& whose = LAB_TEXT("the camera's"),
                           float maxPitch = 80);
  // gluOrtho2D (0, w, 0, h) for the current view: one unit is one pixel of the design size.
  static void ortho2D(Builder& b, double w, double h) { b.view().projection = {lab::ff::ortho2D(0, w, 0, h)}; }
  // A label at (x, y) in design units (origin bottom-left), scaled with the frame: the one way a
  // scene places its text.
  void label(lab::Frame& f, float x, float y, const std::string& text, lab::Color c = {0, 0, 0, 1}) const;
  // The same, in a font of fixed width: a line of a code listing or of a matrix, columns aligned.
  void codeLabel(lab::Frame& f, float x, float y, const std::string& text, lab::Color c = {0, 0, 0, 1}) const;
  // A 4x4 matrix as four label rows under a title, the first row at y.
  void matrixLabel(lab::Frame& f, float x, float y, const std::string& title, const glm::dmat4& m) const;
  // The view rectangle (x, y, w, h) in pixels of a design-unit rectangle.
  void newView(Builder& b, const lab::Frame& f, float x, float y, float w, float h) const;

private:
  Kind kind_;
};

// Where a homogeneous world point lands in view `v` (pixels, origin bottom-left): the view's
// projection and viewing matrices, the perspective division, the viewport.
glm::dvec2 windowOf(const lab::ff::View& v, const glm::dvec4& world);
// The same with a given projection x viewing matrix, and for a probe (its own matrix if it has one).
glm::dvec2 windowOf(const lab::ff::View& v, const glm::dmat4& clipFromWorld, const glm::dvec4& world);
glm::dvec2 windowOf(const lab::ff::View& v, const Probe& p);

// "(1, 2.5, -3)"
std::string str(const glm::dvec3& v, int decimals = 3);
std::string str(const glm::dvec4& v, int decimals = 3);  // "[1, 2.5, -3, 1]"

}  // namespace lab::kit
