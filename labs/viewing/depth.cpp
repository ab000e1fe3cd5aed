// depth — course 4.2.3: how dnear and dfar share out the depth buffer's precision.
//
// Concept: a perspective projection does not spread depth evenly: the window depth of a point at
// distance d is (f + n) / (2 (f - n)) - f n / ((f - n) d) + 1/2, a hyperbola that spends most of
// [0, 1] just beyond the near plane. Two cameras, the same gluPerspective but for dnear (0.1 on
// the left, 2 on the right by default), colour every vertex by the window depth its matrices give
// it (black 0, white 1): the depth buffer shown as a picture. With dnear = 0.1 almost everything
// is white, packed into a sliver of depth values; the numbers below are the distances a 24-bit
// depth buffer can still tell apart there (they grow as d^2 / dnear).
// Controls: the panel's two near distances and the common far distance.
#include <cmath>
#include <cstdio>
#include <memory>

#include "common/ff/print.hpp"
#include "labs/viewing/viewing.hpp"

namespace viewing {

// The scene's block as an exported program draws it: scene()'s loops and windowDepth in C.
static const char* const kDepthScene = R"(/* 4.2.3: the window depth of (x, y, z) under gluLookAt (0, 3, 6, 0, 0, -10, 0, 1, 0) and
 * gluPerspective (50, 1, n, f): d is the point's distance along the view direction (0, -3, -16) / sqrt (265),
 * and the depth (f + n) / (2 (f - n)) - f n / ((f - n) d) + 1/2 is its grey (black 0, white 1). */
void depthVertex (double x, double y, double z, double n, double f)
{
    double d = (-3.0 * (y - 3.0) - 16.0 * (z - 6.0)) / sqrt (265.0);
    float g = (float) ((f + n) / (2.0 * (f - n)) - f * n / ((f - n) * d) + 0.5);
    glColor3f (g, g, g);
    glVertex3f ((float) x, (float) y, (float) z);
}

/* The ground (x from -10 to 10, z from -40 to 4, in 2 x 1 quads) and two 2 x 2 x 2 boxes, their front
 * and top faces in 0.5 x 0.5 cells: every vertex grey by its window depth. */
void depthScene (float n, float f)
{
    static const double box[2][3] = {{-3.0, 0.0, -3.0}, {2.0, 0.0, -12.0}};  /* the boxes' corners */
    glBegin (GL_QUADS);
    for (int z = -40; z < 4; z++)
        for (int x = -10; x < 10; x += 2) {
            depthVertex (x, 0, z + 1, n, f);
            depthVertex (x + 2, 0, z + 1, n, f);
            depthVertex (x + 2, 0, z, n, f);
            depthVertex (x, 0, z, n, f);
        }
    for (int k = 0; k < 2; k++)
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                double x = box[k][0] + 0.5 * i, y = box[k][1], z = box[k][2], c = 0.5 * j;
                depthVertex (x, y + c, z + 2, n, f);  /* the front face, z = corner + 2 */
                depthVertex (x + 0.5, y + c, z + 2, n, f);
                depthVertex (x + 0.5, y + c + 0.5, z + 2, n, f);
                depthVertex (x, y + c + 0.5, z + 2, n, f);
                depthVertex (x, y + 2, z + c + 0.5, n, f);  /* the top face, y = corner + 2 */
                depthVertex (x + 0.5, y + 2, z + c + 0.5, n, f);
                depthVertex (x + 0.5, y + 2, z + c, n, f);
                depthVertex (x, y + 2, z + c, n, f);
            }
    glEnd ( );
}
)";

class Depth : public KitScene {
public:
  Depth() : KitScene(Still) {}
  void declare(lab::ParamList& l) override {
    l.add("near_left", nearA_, 0.01f, 10, "dnear of the left camera");
    l.add("near_right", nearB_, 0.01f, 10, "dnear of the right camera");
    l.add("far", far_, 11, 200, "dfar of both cameras");
  }

  glm::dmat4 pv(double zNear) const {
    const glm::dvec3 eye(0, 3, 6), ref(0, 0, -10);
    return lab::view::perspective(50, 1, zNear, far_) * lab::view::viewingMatrix(lab::view::lookAtFrame(eye, ref, {0, 1, 0}), eye);
  }
  static double depthOf(const glm::dmat4& m, const glm::dvec3& p) {
    const glm::dvec4 c = m * glm::dvec4(p, 1);
    return 0.5 * c.z / c.w + 0.5;
  }
  std::vector<Probe> probes(const lab::Frame&) const override {
    std::vector<Probe> out;
    for (int side = 0; side < 2; ++side) {
      const glm::dmat4 m = pv(side ? nearB_ : nearA_);
      for (const glm::dvec3& p : {glm::dvec3(-2, 0, 0), glm::dvec3(2, 0, -4), glm::dvec3(0, 0, -20), glm::dvec3(1, 0, -1)}) {
        const float g = float(depthOf(m, p));
        out.push_back({size_t(side), glm::dvec4(p, 1), {g, g, g, 1}, "a ground vertex's window depth", m});
      }
    }
    return out;
  }

protected:
  // The window depth the scene colours a vertex by (4.2.3), in closed form: gluLookAt (0, 3, 6,
  // 0, 0, -10, 0, 1, 0) looks along (0, -3, -16) / sqrt(265), so a point's distance along the view
  // direction is d (its clip w); gluPerspective's third row gives (f + n) / (2 (f - n)) -
  // f n / ((f - n) d) + 1/2. The probes compute it with the matrices (depthOf) instead.
  static double windowDepth(const glm::dvec3& p, double n, double f) {
    const double d = (-3.0 * (p.y - 3.0) - 16.0 * (p.z - 6.0)) / std::sqrt(265.0);
    return (f + n) / (2.0 * (f - n)) - f * n / ((f - n) * d) + 0.5;
  }
  // The ground (x in [-10, 10], z in [-40, 4], 2 x 1 quads) and two boxes, every vertex
  // coloured by its window depth; exports draw it with kDepthScene, the same loops in C.
  void scene(Builder& b, double n) const {
    b.state.depthTest = true;
    const double f = far_;
    auto v = [&](const glm::dvec3& p) {
      const float g = float(windowDepth(p, n, f));
      b.color(g, g, g);
      b.vertex3f(float(p.x), float(p.y), float(p.z));
    };
    b.begin(gl::Quads);
    for (int z = -40; z < 4; ++z)
      for (int x = -10; x < 10; x += 2) {
        v({x, 0, z + 1}); v({x + 2, 0, z + 1}); v({x + 2, 0, z}); v({x, 0, z});
      }
    // Two boxes, 2 x 2 x 2, their front and top faces in 0.5 cells.
    for (const glm::dvec3& o : {glm::dvec3(-3, 0, -3), glm::dvec3(2, 0, -12)})
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          const double a = 0.5 * i, c = 0.5 * j;
          v(o + glm::dvec3(a, c, 2)); v(o + glm::dvec3(a + 0.5, c, 2)); v(o + glm::dvec3(a + 0.5, c + 0.5, 2)); v(o + glm::dvec3(a, c + 0.5, 2));
          v(o + glm::dvec3(a, 2, c + 0.5)); v(o + glm::dvec3(a + 0.5, 2, c + 0.5)); v(o + glm::dvec3(a + 0.5, 2, c)); v(o + glm::dvec3(a, 2, c));
        }
    b.end(std::make_shared<const ff::Procedure>(ff::Procedure{"depthScene", kDepthScene,
                                                              "depthScene (" + ff::cNumber(float(n)) + ", " + ff::cNumber(f) + ")", {}}));
  }
  void build(Builder& b, lab::Frame& f) const override {
    for (int side = 0; side < 2; ++side) {
      const double n = side ? nearB_ : nearA_;
      newView(b, f, 500.0f * float(side), 120, 500, 480);
      b.view().clear = true;
      b.view().clearColor = {0.55f, 0.75f, 0.95f, 1};
      b.view().projection = {ff::perspective(50, 1, n, far_)};
      b.view().view = {ff::lookAt({0, 3, 6}, {0, 0, -10}, {0, 1, 0})};
      b.comment(lab::tr("every vertex coloured by the window depth gluPerspective and gluLookAt give it"));
      scene(b, n);
      b.flush();
      using lab::proj::num;
      const float x = 12 + 500.0f * float(side);
      label(f, x, 100, lab::fill(lab::tr("gluPerspective (50, 1, {}, {}): window depth, black 0 .. white 1"), {num(n, 2), num(far_)}));
      const glm::dmat4 p = lab::view::perspective(50, 1, n, far_);
      label(f, x, 80, lab::fill(lab::tr("depth at d = 5: {}, d = 20: {}, d = 40: {}"),
                                {num(lab::view::windowDepth(p, 5), 4), num(lab::view::windowDepth(p, 20), 4), num(lab::view::windowDepth(p, 40), 4)}));
      char g5[32], g40[32];
      std::snprintf(g5, sizeof g5, "%.2g", lab::view::depthResolution(p, 5));
      std::snprintf(g40, sizeof g40, "%.2g", lab::view::depthResolution(p, 40));
      label(f, x, 60, lab::fill(lab::tr("one 24-bit depth step: {} units at d = 5, {} at d = 40"), {g5, g40}));
    }
    label(f, 12, 30, lab::tr("4.2.3: a small dnear packs the whole scene into the last sliver of depth: keep dnear as large as the scene allows"));
  }

private:
  float nearA_ = 0.1f, nearB_ = 2, far_ = 50;
};

LAB_SCENE(Depth, "depth", "4.2.3", "The depth buffer as a picture: how dnear and dfar share out its precision", 1000, 600);

}  // namespace viewing
