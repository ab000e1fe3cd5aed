// polygons — course section 2.3.4, "Poligoane": every polygon primitive, with its vertex order
// and triangle count made visible.
//
// Concept: GL_TRIANGLES takes vertices in threes [P(3k+1) P(3k+2) P(3k+3)] and ignores the
// leftovers (exercise 2.4.16: 40 vertices give 13 triangles); GL_TRIANGLE_STRIP and
// GL_TRIANGLE_FAN share edges; GL_QUADS takes fours, GL_QUAD_STRIP pairs; GL_POLYGON one convex
// polygon; glRect a rectangle. Flat shading paints each primitive in its own colour, so the
// count shows; 'extra' adds vertices that complete nothing; 'mode' is glPolygonMode.
// Controls: E extra vertices, M polygon mode.
#include "common/ff/print.hpp"
#include "common/math/assembly.hpp"
#include "labs/primitives/primitives.hpp"

namespace primitives {

// One colour per primitive; flat shading uses the provoking vertex's.
static const glm::vec4 kPalette[6] = {{0.85f, 0.2f, 0.2f, 1}, {0.2f, 0.6f, 0.9f, 1}, {0.3f, 0.75f, 0.3f, 1},
                                      {0.95f, 0.7f, 0.1f, 1}, {0.6f, 0.35f, 0.8f, 1}, {0.1f, 0.7f, 0.7f, 1}};

class Polygons : public lab::kit::KitScene {
public:
  Polygons() : KitScene(Flat) {}
  void declare(lab::ParamList& l) override {
    l.add("extra", p_.extra, 0, 3, "vertices beyond the last full primitive (drawn as grey dots)");
    l.choice("mode", p_.mode, polygonModeChoices(), LAB_TEXT("glPolygonMode(GL_FRONT_AND_BACK, mode)"));
  }
  std::vector<lab::SceneKey> keys() const override { return {{'E', "extra", LAB_TEXT("one more leftover vertex")}, {'M', "mode", LAB_TEXT("polygon mode")}}; }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    b.frame().governs = lab::ff::governs::PolygonMode;  // its parameters' calls, written even at GL's defaults
    static const float palette[6][3] = {{0.85f, 0.2f, 0.2f}, {0.2f, 0.6f, 0.9f}, {0.3f, 0.75f, 0.3f},
                                        {0.95f, 0.7f, 0.1f}, {0.6f, 0.35f, 0.8f}, {0.1f, 0.7f, 0.7f}};
    auto colour = [&](int k) { b.color(palette[k][0], palette[k][1], palette[k][2]); };
    ortho2D(b, 1010, 520);
    b.state.shadeModel = gl::Flat;  // each primitive in the colour of its provoking vertex
    b.state.pointSize = 5;
    for (const auto& panel : kPolyPanels) {
      b.state.polygonFront = b.state.polygonBack = unsigned(p_.mode);
      if (panel.mode == -1) {  // glRect: a GL_POLYGON of four vertices
        colour(3);
        b.comment(lab::tr("glRect: one rectangle, a polygon of four vertices"));
        b.recti(panel.x + 40, panel.y + 40, panel.x + 200, panel.y + 160);
        continue;
      }
      if (panel.mode < 0) continue;
      const auto v = polygonVertices(panel.mode, p_.extra, panel.x, panel.y);
      const int n = int(v.size());
      // Vertex i gets colour k when it is the provoking vertex of primitive k.
      std::vector<int> colours(size_t(n), 0);
      const auto count = lab::countPrimitives(unsigned(panel.mode), n);
      for (int k = 0; k < count.polygons; ++k) colours[size_t(lab::provokingVertex(unsigned(panel.mode), k, n))] = k % 6;
      b.comment(lab::fill(lab::tr("{} over {}: {}, each in its provoking vertex's colour"),
                          {lab::ff::enumName("mode", unsigned(panel.mode)), lab::plural("{} vertex", "{} vertices", n),
                           lab::plural("{} polygon", "{} polygons", count.polygons)}));
      b.begin(unsigned(panel.mode));
      for (int i = 0; i < n; ++i) {
        colour(colours[size_t(i)]);
        b.vertex2i(v[size_t(i)].x, v[size_t(i)].y);
      }
      b.end();
      // Every vertex as a grey dot, the leftovers included.
      b.state.polygonFront = b.state.polygonBack = gl::Fill;
      b.color(0.25f, 0.25f, 0.25f);
      b.comment(lab::tr("the same vertices as grey dots, the ones no polygon uses included"));
      b.begin(gl::Points);
      for (const auto& q : v) b.vertex2i(q.x, q.y);
      b.end();
    }
    labels(f);
  }

private:
  // The scene's text, in design units.
  void labels(lab::Frame& f) const {
    label(f, 20, 6, lab::tr(kGlEndNote), {0.6f, 0.1f, 0.1f, 1});
    for (const auto& panel : kPolyPanels) {
      label(f, float(panel.x) + 8, float(panel.y) + 228, panel.mode == -2 ? lab::tr(panel.name) : panel.name);  // the others: GL names
      if (panel.mode < 0) continue;
      auto v = polygonVertices(panel.mode, p_.extra, panel.x, panel.y);
      for (size_t i = 0; i < v.size(); ++i)
        label(f, float(v[i].x) + 4, float(v[i].y) + 4, std::to_string(i + 1), {0.2f, 0.2f, 0.2f, 1});
      const int n = int(v.size());
      // The same assembly rules the renderer draws with (common/assembly).
      const lab::AssemblyCount c = lab::countPrimitives(unsigned(panel.mode), n);
      const bool quads = panel.mode == kQuads || panel.mode == kQuadStrip;
      std::string b = lab::fill(quads ? lab::tr("{} vertices: {} quads") : panel.mode == kPolygon ? lab::tr("{} vertices: {} polygon")
                                                                             : lab::tr("{} vertices: {} triangles"),
                                {std::to_string(n), std::to_string(c.polygons)});
      if (c.unused) b += ", " + lab::fill(lab::tr("{} unused"), {std::to_string(c.unused)});
      label(f, float(panel.x) + 8, float(panel.y) + 212, b, {0.3f, 0.3f, 0.3f, 1});
    }
    // Exercise 2.4.16: 40 vertices between glBegin(GL_TRIANGLES) and glEnd().
    const auto& ex = kPolyPanels[7];
    const lab::AssemblyCount forty = lab::countPrimitives(kTriangles, 40);
    label(f, float(ex.x) + 8, float(ex.y) + 180, lab::tr("40 vertices in GL_TRIANGLES:"));
    label(f, float(ex.x) + 8, float(ex.y) + 160,
        "40 = 3 x " + std::to_string(forty.triangles) + " + " + std::to_string(forty.unused));
    label(f, float(ex.x) + 8, float(ex.y) + 140,
        lab::fill(lab::tr("-> {} triangles, {} vertex unused"), {std::to_string(forty.triangles), std::to_string(forty.unused)}));
    label(f, float(ex.x) + 8, float(ex.y) + 110,
          lab::fill(lab::tr("polygon mode: {}"), {p_.mode == kModeFill ? "GL_FILL" : p_.mode == kModeLine ? "GL_LINE" : "GL_POINT"}));
    label(f, float(ex.x) + 8, float(ex.y) + 90, lab::tr("glShadeModel(GL_FLAT): one colour"));
    label(f, float(ex.x) + 8, float(ex.y) + 74, lab::tr("per primitive"));
  }

  PolygonsParams p_;
};

LAB_SCENE(Polygons, "polygons", "2.3.4", "Triangles, strips, fans, quads, quad strips, polygons, glRect: order, count, leftovers", 1010, 520);

}  // namespace primitives
