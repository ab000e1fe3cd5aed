// raster — course section 2.2: rasterizing a segment, on a magnified pixel grid.
//
// Concept: the pixels chosen to join M0 and M_End by the direct equation y = m x + n, by DDA
// (add m at each step, then round) and by Bresenham (integers only: the decision parameter
// p_k picks the next row), for any octant and either direction; the ideal segment is drawn over
// them. The default is the course's figure 2.2, from (10, 20) to (20, 28). 'circle' shows the
// midpoint circle of exercise 2.4.13 instead. The pixels are computed by common/raster.
// Controls: A next algorithm, C line / circle.
#include <cmath>

#include "labs/primitives/prim_scene.hpp"

namespace primitives {

class Raster : public PrimScene<RasterParams, legacyRaster> {
public:
  void declare(lab::ParamList& l) override {
    l.choice("algorithm", p_.algorithm, {{"direct", 0}, {"dda", 1}, {"bresenham", 2}}, "which of 2.2's three variants");
    l.add("x0", p_.x0, -100, 100, "M0 x");
    l.add("y0", p_.y0, -100, 100, "M0 y");
    l.add("x1", p_.x1, -100, 100, "M_End x");
    l.add("y1", p_.y1, -100, 100, "M_End y");
    l.add("circle", p_.circle, "the midpoint circle of exercise 2.4.13 instead of the segment");
    l.add("radius", p_.radius, 1, 40, "circle radius");
  }
  std::vector<lab::SceneKey> keys() const override { return {{'A', "algorithm", "next algorithm"}, {'C', "circle", "segment / circle"}}; }

  void draw(lab::Frame& f) override {
    auto& st = begin2D(f, float(f.width), float(f.height));  // one unit = one window pixel
    const GridView g = rasterGrid(p_, f.width, f.height);
    auto cellX = [&](int x) { return float(g.originX + x * g.cell); };
    auto cellY = [&](int y) { return float(g.originY + y * g.cell); };
    // The selected pixels, each a filled cell (glRect).
    for (const auto& p : rasterPixels(p_))
      prim_->rect(cellX(p.x), cellY(p.y), cellX(p.x) + float(g.cell), cellY(p.y) + float(g.cell), {0.95f, 0.25f, 0.2f, 1});
    // The grid: pixel (i, j) is the cell whose lower-left corner is (i, j) times the cell size.
    // The grid lines, on pixel centres (+0.5) so that every rasterizer lights the same pixels.
    std::vector<Vertex> grid;
    const glm::vec4 line(0.75f, 0.75f, 0.75f, 1);
    const float gx0 = cellX(g.firstX), gx1 = cellX(g.firstX + g.cols), gy0 = cellY(g.firstY), gy1 = cellY(g.firstY + g.rows);
    for (int i = 0; i <= g.cols; ++i) {
      grid.push_back(V(cellX(g.firstX + i) + 0.5f, gy0, line));
      grid.push_back(V(cellX(g.firstX + i) + 0.5f, gy1, line));
    }
    for (int j = 0; j <= g.rows; ++j) {
      grid.push_back(V(gx0, cellY(g.firstY + j) + 0.5f, line));
      grid.push_back(V(gx1, cellY(g.firstY + j) + 0.5f, line));
    }
    prim_->draw(Lines, grid);
    // The ideal curve, through the pixel centres.
    const glm::vec4 ink(0, 0, 0, 1);
    st.lineWidth = 2;
    const float h = float(g.cell) * 0.5f;
    if (p_.circle) {
      std::vector<Vertex> c;
      for (int k = 0; k < 96; ++k) {
        double a = 2 * M_PI * k / 96;
        c.push_back(V(cellX(0) + h + float(p_.radius * std::cos(a)) * float(g.cell), cellY(0) + h + float(p_.radius * std::sin(a)) * float(g.cell), ink));
      }
      prim_->draw(LineLoop, c);
    } else {
      prim_->draw(Lines, {V(cellX(p_.x0) + h, cellY(p_.y0) + h, ink), V(cellX(p_.x1) + h, cellY(p_.y1) + h, ink)});
    }
    rasterLabels(p_, f);
  }
};

LAB_SCENE(Raster, "raster", "2.2", "Direct equation, DDA and Bresenham on a magnified grid (figure 2.2); midpoint circle", 800, 600);

}  // namespace primitives
