// vertex_forms — course section 2.3.1, "Vârfuri": glVertex* — the number of coordinates (2, 3,
// 4), the type (s GLshort, i GLint, f GLfloat, d GLdouble) and the v form (from an array).
//
// Concept: every form gives GL the same vertex (x, y, z, w): glVertex2* sets z = 0 and w = 1,
// glVertex3* w = 1; the v forms read the same numbers from an array, and the type only says how
// the numbers are stored. Each of the 24 cells is its own viewport with the same gluOrtho2D and
// draws Example 2.2's three points (50, 100), (70, 80), (90, 150) in one form; the legacy twin
// calls exactly that form, so the 24 identical pictures are GL's answer. The four-coordinate
// forms write x, y doubled with w = 2: the point (x/w, y/w) is the same (homogeneous coordinates,
// 3.1); another `w` moves the points.
// Controls: = / - point size, the panel's w.
#include "labs/primitives/primitives.hpp"

namespace primitives {

namespace {
constexpr int kExample22[3][2] = {{50, 100}, {70, 80}, {90, 150}};  // Example 2.2
constexpr char kTypes[4] = {'s', 'i', 'f', 'd'};
const char* const kTypeNames[4] = {"GLshort", "GLint", "GLfloat", "GLdouble"};
// Cell (row, col): row = the type, col = 2, 2v, 3, 3v, 4, 4v. Its viewport in design units.
// Each cell: the call on its first line, the first point's numbers on the second, then the view.
constexpr int kCellW = 160, kCellH = 116, kLeft = 20, kTop = 540;
glm::ivec4 viewport(int row, int col) { return {kLeft + kCellW * col + 6, kTop - kCellH * row - 110, 140, 74}; }
}  // namespace

class VertexForms : public lab::kit::KitScene {
public:
  VertexForms() : KitScene(Flat) {}
  void declare(lab::ParamList& l) override {
    l.add("point_size", pointSize_, 1, 10, "glPointSize of every cell's points");
    l.add("w", w_, 1, 4, "w of the four-coordinate forms, whose x and y are Example 2.2's doubled: w = 2 draws the same points");
  }
  std::vector<lab::SceneKey> keys() const override { return {{'=', "point_size", LAB_TEXT("point size +1")}, {'-', "point_size", LAB_TEXT("point size -1"), -1}}; }
  // Every cell's three points, where gluOrtho2D (30, 110, 70, 160) puts them in its viewport.
  std::vector<lab::kit::Probe> probes(const lab::Frame&) const override {
    std::vector<lab::kit::Probe> out;
    for (size_t v = 0; v < 24; ++v)
      for (const auto& p : kExample22) out.push_back({v + 1, glm::dvec4(p[0], p[1], 0, 1), {0.1f, 0.2f, 0.8f, 1}, "Example 2.2's point"});
    return out;
  }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    b.frame().governs = lab::ff::governs::PointSize;
    ortho2D(b, 1000, 600);  // the frame's first view: the cells' frames, in design units
    b.color(0.85f, 0.85f, 0.85f);
    b.comment(lab::tr("the 24 cells' frames (light grey), one per glVertex form"));
    b.begin(gl::Lines);
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 6; ++col) {
        const glm::ivec4 r = viewport(row, col);
        const int x0 = r.x - 1, y0 = r.y - 1, x1 = r.x + r.z, y1 = r.y + r.w;
        for (const auto& e : {glm::ivec4(x0, y0, x1, y0), glm::ivec4(x1, y0, x1, y1), glm::ivec4(x1, y1, x0, y1), glm::ivec4(x0, y1, x0, y0)}) {
          b.vertex2i(e.x, e.y);
          b.vertex2i(e.z, e.w);
        }
      }
    b.end();
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 6; ++col) {
        const glm::ivec4 r = viewport(row, col);
        newView(b, f, float(r.x), float(r.y), float(r.z), float(r.w));
        b.view().projection = {lab::ff::ortho2D(30, 110, 70, 160)};  // the same window in every cell
        const int size = 2 + col / 2;
        const bool vector = col % 2 == 1;
        const float w = size == 4 ? float(w_) : 1;
        b.state.pointSize = pointSize_;
        b.color(0.1f, 0.2f, 0.8f);
        const std::string call = "glVertex" + std::to_string(size) + kTypes[row] + (vector ? "v" : "");
        b.comment(size == 4 ? lab::fill(lab::tr("Example 2.2's points by {}: x and y doubled, w = {}"), {call, std::to_string(w_)})
                            : lab::fill(lab::tr("Example 2.2's points by {}"), {call}));
        b.begin(gl::Points);
        b.vertexForm(kTypes[row], vector);
        for (const auto& p : kExample22) {
          if (size == 2) b.vertex2i(p[0], p[1]);
          else if (size == 3) b.vertex3f(float(p[0]), float(p[1]), 0);
          else b.vertex4f(float(2 * p[0]), float(2 * p[1]), 0, w);
        }
        b.end();
      }
    labels(f);
  }

private:
  // The scene's text, in design units: the call each cell makes for its first point.
  void labels(lab::Frame& f) const {
    label(f, 20, 576, lab::tr("2.3.1: glVertex{2,3,4}{s,i,f,d}[v]: 24 forms, each cell its own viewport with gluOrtho2D (30, 110, 70, 160),"));
    label(f, 20, 558, lab::tr("each drawing Example 2.2's (50, 100), (70, 80), (90, 150). 2 coordinates: z = 0, w = 1; 3: w = 1; 4: (2x, 2y, 0, w)."));
    for (int row = 0; row < 4; ++row) {
      for (int col = 0; col < 6; ++col) {
        const glm::ivec4 r = viewport(row, col);
        const int size = 2 + col / 2;
        const bool vector = col % 2 == 1;
        const char t = kTypes[row];
        const std::string args = size == 2 ? "50, 100" : size == 3 ? "50, 100, 0" : "100, 200, 0, " + std::to_string(w_);
        std::string call = std::string("glVertex") + std::to_string(size) + t + (vector ? "v (p1)" : "");
        label(f, float(r.x), float(kTop - kCellH * row - 14), call, {0.2f, 0.2f, 0.2f, 1});
        // The first point's numbers, as arguments or as its array.
        label(f, float(r.x), float(kTop - kCellH * row - 30), vector ? "p1 = {" + args + "}" : "(" + args + ")", {0.35f, 0.35f, 0.35f, 1});
      }
    }
    for (int row = 0; row < 4; ++row)
      label(f, 4, float(kTop - kCellH * row - 76), std::string(1, kTypes[row]), {0.6f, 0.1f, 0.1f, 1});
    label(f, 20, 30, lab::fill(lab::tr("types: s {}, i {}, f {}, d {}; v: the coordinates from an array (const GLshort p1[] = {50, 100}; "
                                       "glVertex2sv (p1);)"),
                               {kTypeNames[0], kTypeNames[1], kTypeNames[2], kTypeNames[3]}));
    label(f, 20, 12, w_ == 2 ? lab::tr("Every cell the same: the form changes the call, not the vertex.")
                             : lab::tr("w != 2: the four-coordinate cells' points move to (2x / w, 2y / w)."),
          w_ == 2 ? lab::Color{0, 0, 0, 1} : lab::Color{0.8f, 0, 0, 1});
  }

  float pointSize_ = 5;
  int w_ = 2;
};

LAB_SCENE(VertexForms, "vertex_forms", "2.3.1", "glVertex* in all 24 forms (2/3/4 coordinates, s/i/f/d, v) drawing the same points", 1000, 600);

}  // namespace primitives
