// polygons — course section 2.3.4, "Poligoane": every polygon primitive, with its vertex order
// and triangle count made visible.
//
// Concept: GL_TRIANGLES takes vertices in threes [P(3k+1) P(3k+2) P(3k+3)] and ignores the
// leftovers (exercise 2.4.16: 40 vertices give 13 triangles); GL_TRIANGLE_STRIP and
// GL_TRIANGLE_FAN share edges; GL_QUADS takes fours, GL_QUAD_STRIP pairs; GL_POLYGON one convex
// polygon; glRect a rectangle. Flat shading paints each primitive in its own colour, so the
// count shows; 'extra' adds vertices that complete nothing; 'mode' is glPolygonMode.
// Controls: E extra vertices, M polygon mode.
#include "labs/primitives/prim_scene.hpp"

namespace primitives {

// One colour per primitive; flat shading uses the provoking vertex's.
static const glm::vec4 kPalette[6] = {{0.85f, 0.2f, 0.2f, 1}, {0.2f, 0.6f, 0.9f, 1}, {0.3f, 0.75f, 0.3f, 1},
                                      {0.95f, 0.7f, 0.1f, 1}, {0.6f, 0.35f, 0.8f, 1}, {0.1f, 0.7f, 0.7f, 1}};

class Polygons : public PrimScene<PolygonsParams, legacyPolygons> {
public:
  void declare(lab::ParamList& l) override {
    l.add("extra", p_.extra, 0, 3, "vertices beyond the last full primitive (drawn as grey dots)");
    l.choice("mode", p_.mode, polygonModeChoices(), "glPolygonMode(GL_FRONT_AND_BACK, mode)");
  }
  std::vector<lab::SceneKey> keys() const override { return {{'E', "extra", "one more leftover vertex"}, {'M', "mode", "polygon mode"}}; }

  void draw(lab::Frame& f) override {
    auto& st = begin2D(f, 1010, 520);
    st.smooth = false;  // glShadeModel(GL_FLAT)
    st.frontMode = st.backMode = GLenum(p_.mode);
    st.pointSize = 5;
    for (const auto& panel : kPolyPanels) {
      if (panel.mode == -1) {
        // glRecti(x1, y1, x2, y2) is the polygon (x1,y1) (x2,y1) (x2,y2) (x1,y2).
        prim_->rect(float(panel.x) + 40, float(panel.y) + 40, float(panel.x) + 200, float(panel.y) + 160, kPalette[3]);
        continue;
      }
      if (panel.mode < 0) continue;
      auto pts = polygonVertices(panel.mode, p_.extra, panel.x, panel.y);
      std::vector<Vertex> v;
      for (size_t i = 0; i < pts.size(); ++i) v.push_back(V(float(pts[i].x), float(pts[i].y), kPalette[0]));
      // Give the provoking vertex of primitive k the k-th colour.
      const int n = int(v.size());
      const auto count = lab::countPrimitives(GLenum(panel.mode), n);
      for (int k = 0; k < count.polygons; ++k)
        v[size_t(lab::provokingVertex(GLenum(panel.mode), k, n))].color = kPalette[k % 6];
      prim_->draw(GLenum(panel.mode), v);
      // Every vertex as a dark dot, the unused ones too.
      std::vector<Vertex> dots;
      for (const auto& p : pts) dots.push_back(V(float(p.x), float(p.y), {0.25f, 0.25f, 0.25f, 1}));
      lab::PrimitiveState saved = st;
      st.frontMode = st.backMode = lab::kFill;
      prim_->draw(Points, dots);
      st = saved;
    }
    polygonsLabels(p_, f);
  }
};

LAB_SCENE(Polygons, "polygons", "2.3.4", "Triangles, strips, fans, quads, quad strips, polygons, glRect: order, count, leftovers", 1010, 520);

}  // namespace primitives
