// raster — course section 2.2: rasterizing a segment, on a magnified pixel grid.
//
// Concept: the pixels chosen to join M0 and M_End by the direct equation y = m x + n, by DDA
// (add m at each step, then round) and by Bresenham (integers only: the decision parameter
// p_k picks the next row), for any octant and either direction; the ideal segment is drawn over
// them. The default is the course's figure 2.2, from (10, 20) to (20, 28). 'circle' shows the
// midpoint circle of exercise 2.4.13 instead. The pixels are computed by common/raster.
// Controls: A next algorithm, C line / circle.
#include <cmath>

#include "labs/primitives/primitives.hpp"

namespace primitives {

class Raster : public lab::kit::KitScene {
public:
  Raster() : KitScene(Flat) {}
  void declare(lab::ParamList& l) override {
    l.choice("algorithm", p_.algorithm, {{"direct", 0}, {"dda", 1}, {"bresenham", 2}}, LAB_TEXT("which of 2.2's three variants"));
    l.add("x0", p_.x0, -100, 100, "M0 x");
    l.add("y0", p_.y0, -100, 100, "M0 y");
    l.add("x1", p_.x1, -100, 100, "M_End x");
    l.add("y1", p_.y1, -100, 100, "M_End y");
    l.add("circle", p_.circle, "the midpoint circle of exercise 2.4.13 instead of the segment");
    l.add("radius", p_.radius, 1, 40, "circle radius");
  }
  std::vector<lab::SceneKey> keys() const override { return {{'A', "algorithm", LAB_TEXT("next algorithm")}, {'C', "circle", LAB_TEXT("segment / circle")}}; }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    ortho2D(b, f.width, f.height);
    const GridView g = rasterGrid(p_, f.width, f.height);
    auto cx = [&](int x) { return float(g.originX + x * g.cell); };
    auto cy = [&](int y) { return float(g.originY + y * g.cell); };
    // The selected pixels, each a magnified cell (glRect).
    b.color(0.95f, 0.25f, 0.2f);
    for (const auto& px : rasterPixels(p_)) {
      b.comment(lab::fill(lab::tr("pixel ({}, {}), chosen by the algorithm: one magnified cell"), {std::to_string(px.x), std::to_string(px.y)}));
      b.rect(cx(px.x), cy(px.y), cx(px.x) + float(g.cell), cy(px.y) + float(g.cell));
    }
    // The grid lines, on pixel centres.
    b.color(0.75f, 0.75f, 0.75f);
    b.comment(lab::tr("the pixel grid: lines through the pixels' centres"));
    b.begin(gl::Lines);
    for (int i = 0; i <= g.cols; ++i) {
      b.vertex2f(cx(g.firstX + i) + 0.5f, cy(g.firstY));
      b.vertex2f(cx(g.firstX + i) + 0.5f, cy(g.firstY + g.rows));
    }
    for (int j = 0; j <= g.rows; ++j) {
      b.vertex2f(cx(g.firstX), cy(g.firstY + j) + 0.5f);
      b.vertex2f(cx(g.firstX + g.cols), cy(g.firstY + j) + 0.5f);
    }
    b.end();
    // The ideal segment (or circle) through the cells' centres.
    b.color(0, 0, 0);
    b.state.lineWidth = 2;
    const float h = float(g.cell) * 0.5f;
    if (p_.circle) {
      b.comment(lab::tr("the ideal circle the pixels approximate"));
      b.begin(gl::LineLoop);
      for (int k = 0; k < 96; ++k) {
        const double a = 2 * M_PI * k / 96;
        b.vertex2f(cx(0) + h + float(p_.radius * std::cos(a)) * float(g.cell), cy(0) + h + float(p_.radius * std::sin(a)) * float(g.cell));
      }
      b.end();
    } else {
      b.comment(lab::tr("the ideal segment the pixels approximate"));
      b.begin(gl::Lines);
      b.vertex2f(cx(p_.x0) + h, cy(p_.y0) + h);
      b.vertex2f(cx(p_.x1) + h, cy(p_.y1) + h);
      b.end();
    }
    labels(f);
  }

private:
  // The scene's text, in pixels: the grid is laid out for the frame's own size.
  void labels(lab::Frame& f) const {
    const char* names[3] = {LAB_TEXT("variant 1: the direct equation y = m x + n"), LAB_TEXT("variant 2: DDA (y += m, then round)"),
                            LAB_TEXT("variant 3: Bresenham (integer decision parameter)")};
    const auto n = [](long v) { return std::to_string(v); };
    if (p_.circle)
      f.label(16, float(f.height) - 24,
              lab::fill(lab::tr("exercise 2.4.13: midpoint circle, r = {}, p0 = 1 - r, eight-way symmetry"), {n(p_.radius)}));
    else
      f.label(16, float(f.height) - 24,
              lab::fill(lab::tr("{} from ({},{}) to ({},{})"), {lab::tr(names[p_.algorithm % 3]), n(p_.x0), n(p_.y0), n(p_.x1), n(p_.y1)}));
    auto px = rasterPixels(p_);
    f.label(16, float(f.height) - 42,
            lab::fill(p_.circle ? lab::tr("{} pixels selected (red); the ideal circle in black")
                                : lab::tr("{} pixels selected (red); the ideal segment in black"),
                      {n(long(px.size()))}),
            {0.3f, 0.3f, 0.3f, 1});
    // Pixel coordinates along the grid's bottom and left edges (every other one when cells are small).
    const GridView g = rasterGrid(p_, f.width, f.height);
    const int every = g.cell >= 28 ? 1 : g.cell >= 14 ? 2 : 5;
    for (int i = 1; i + 1 < g.cols; ++i) {
      int x = g.firstX + i;
      if (x % every) continue;
      std::string t = std::to_string(x);
      f.label(float(g.originX + x * g.cell) + float(g.cell) * 0.5f - 3.5f * float(t.size()), float(g.originY + g.firstY * g.cell) - 14, t,
              {0.4f, 0.4f, 0.4f, 1});
    }
    for (int j = 1; j + 1 < g.rows; ++j) {
      int y = g.firstY + j;
      if (y % every) continue;
      std::string t = std::to_string(y);
      f.label(float(g.originX + g.firstX * g.cell) - 8 - 7 * float(t.size()), float(g.originY + y * g.cell) + float(g.cell) * 0.5f - 4, t,
              {0.4f, 0.4f, 0.4f, 1});
    }
    if (!p_.circle && p_.x0 == 10 && p_.y0 == 20 && p_.x1 == 20 && p_.y1 == 28)
      f.label(16, 10, lab::tr("the course's figure 2.2: (10, 20) to (20, 28)"), {0.3f, 0.3f, 0.3f, 1});
  }

  RasterParams p_;
};

LAB_SCENE(Raster, "raster", "2.2", "Direct equation, DDA and Bresenham on a magnified grid (figure 2.2); midpoint circle", 800, 600);

}  // namespace primitives
