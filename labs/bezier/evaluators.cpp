// evaluators — course 8.2.2: the same Bézier curve and surface made by GL's evaluators.
//
// Concept: glMap1f (GL_MAP1_VERTEX_3, u1, u2, stride, order, points) + glEnable defines the
// curve's map; glEvalCoord1f (u) inside glBegin / glEnd then issues the vertex b(u), or
// glMapGrid1f (n, u1, u2) + glEvalMesh1 (GL_LINE, 0, n) does the n + 1 calls itself. A second
// map, GL_MAP1_COLOR_4, interpolates a colour by the same rule (here red at b_0 to blue at b_3,
// order 2). glMap2f + glMapGrid2f + glEvalMesh2 (GL_FILL) do the same for a surface, and
// glEnable (GL_AUTO_NORMAL) gives each vertex the normal ds/du x ds/dv, so it can be lit. The
// legacy twin runs Mesa's evaluators; the modern renderer evaluates the same maps on the CPU.
// Controls: the panel's mode (glEvalCoord1f or glEvalMesh1), grid sizes; drag to orbit.
#include "labs/bezier/bezier.hpp"

namespace bezier {

namespace gl = lab::ff::gl;

class Evaluators : public KitScene {
public:
  void declare(lab::ParamList& l) override {
    l.choice("mode", mode_, {{"glEvalMesh1", 0}, {"glEvalCoord1f", 1}}, LAB_TEXT("how the curve's points are evaluated"));
    l.add("segments", segments_, 1, 100, "glMapGrid1f's n (or the glEvalCoord1f steps)");
    l.add("grid", grid_, 1, 64, "glMapGrid2f's nu = nv");
    declareOrbit(l, yaw_, pitch_, LAB_TEXT("the camera's"), 89);
  }
  static std::vector<P2> polygon2() { return {{1, 1}, {2, 6}, {7, 7}, {9, 2}}; }
  static lab::Color colourAt(double t) { return {float(1 - t), 0, float(t), 1}; }  // GL_MAP1_COLOR_4, order 2
  std::vector<Probe> probes(const lab::Frame&) const override {
    std::vector<Probe> out;
    // The vertices glEvalMesh1 issues: b(i / n) with the colour map at i / n (a vertex's colour is exact).
    for (int i = 0; i <= segments_; i += std::max(1, segments_ / 10)) {
      const double t = double(i) / segments_;
      out.push_back({0, glm::dvec4(at(polygon2(), t), 0, 1), colourAt(t), "an evaluated vertex with its colour"});
    }
    return out;
  }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    newView(b, f, 10, 60, 480, 360);
    plane(b, -1, 11, -1, 8);
    drawPolygon(b, polygon2());
    ff::Map curve;
    curve.target = gl::Map1Vertex3;
    curve.uorder = 4;
    for (const P2& p : polygon2()) curve.points.insert(curve.points.end(), {float(p.x), float(p.y), 0});
    ff::Map colours;
    colours.target = gl::Map1Color4;
    colours.uorder = 2;
    colours.points = {1, 0, 0, 1, 0, 0, 1, 1};
    ff::Evaluator ev;
    ev.maps = {curve, colours};
    ev.nu = segments_;
    if (mode_ == 1) {
      ev.grid = false;
      ev.mode = gl::LineStrip;
      for (int i = 0; i <= segments_; ++i) ev.coords.push_back({float(i) / float(segments_), 0});
    }
    b.state.lineWidth = 3;
    b.comment(mode_ == 1 ? lab::tr("glEvalCoord1f (i / n) for i = 0 .. n inside glBegin (GL_LINE_STRIP)") : "glMapGrid1f (n, 0, 1) + glEvalMesh1 (GL_LINE, 0, n)");
    b.evaluator(ev);
    b.state = ff::State();
    label(f, 20, 430, lab::tr("glMap1f: GL_MAP1_VERTEX_3 (order 4) + GL_MAP1_COLOR_4 (order 2)"));
    label(f, 20, 40, mode_ == 1 ? "glBegin (GL_LINE_STRIP); glEvalCoord1f (i / n) ...; glEnd ()"
                                : "glMapGrid1f (" + std::to_string(segments_) + ", 0.0, 1.0); glEvalMesh1 (GL_LINE, 0, " + std::to_string(segments_) + ")");
    // The surface.
    newView(b, f, 510, 60, 480, 480);
    b.view().clear = true;
    b.view().clearColor = {0.97f, 0.97f, 0.97f, 1};
    setCamera(b.view(), Camera::orbit(yaw_, pitch_, 10, {0, -0.3, 0}, 40), 1);
    b.view().lights[0].enabled = true;
    b.view().lights[0].position = {0.3f, 1, 0.7f, 0};
    ff::Map patch;
    patch.target = gl::Map2Vertex3;
    patch.uorder = patch.vorder = 4;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const float x = -1 + 2.0f * float(i) / 3, y = -1 + 2.0f * float(j) / 3;
        patch.points.insert(patch.points.end(), {1.5f * x, 1.5f * y, 1.2f * (1 - x * x - y * y) + 0.8f * x * y});
      }
    ff::Evaluator sv;
    sv.maps = {patch};
    sv.autoNormal = true;
    sv.meshMode = gl::Fill;
    sv.nu = sv.nv = grid_;
    b.state.depthTest = true;
    b.state.lighting = true;
    b.state.front.ambient = b.state.back.ambient = {0.4f, 0.28f, 0.15f, 1};
    b.state.front.diffuse = b.state.back.diffuse = {0.95f, 0.6f, 0.25f, 1};
    b.state.front.specular = b.state.back.specular = {0.4f, 0.4f, 0.4f, 1};
    b.state.front.shininess = b.state.back.shininess = 30;
    // One-sided lighting: glEvalMesh2's quads wind clockwise seen from the side the normal
    // du x dv points to, so two-sided lighting would light them from behind.
    b.comment("glMap2f (GL_MAP2_VERTEX_3, ...) + GL_AUTO_NORMAL, glMapGrid2f + glEvalMesh2 (GL_FILL)");
    b.transform = {ff::rotate(-90, 1, 0, 0)};  // the patch's x3 up
    b.evaluator(sv);
    b.transform.clear();
    b.state = ff::State();
    label(f, 520, 570, "glMap2f: GL_MAP2_VERTEX_3 (4 x 4), glEnable (GL_AUTO_NORMAL)");
    label(f, 520, 40, "glMapGrid2f (" + std::to_string(grid_) + ", 0.0, 1.0, " + std::to_string(grid_) + ", 0.0, 1.0); glEvalMesh2 (GL_FILL, ...)");
  }

private:
  int mode_ = 0, segments_ = 30, grid_ = 16;
  float yaw_ = 30, pitch_ = 35;
};

LAB_SCENE(Evaluators, "evaluators", "8.2.2", "The curve and surface by glMap1f / glMap2f: glEvalCoord1f, glMapGrid + glEvalMesh, GL_MAP1_COLOR_4, GL_AUTO_NORMAL", 1000, 600);

}  // namespace bezier
