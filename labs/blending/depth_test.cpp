// depth_test — course 6.2, "Teste de adâncime": glEnable (GL_DEPTH_TEST), the eight glDepthFunc
// tests, glClearDepth (maxDepth) and glDepthMask.
//
// Concept: with the depth test on, a fragment is kept when its depth (0 at the near plane, 1 at
// the far one) passes the test against the depth stored for its pixel. Top row: a blue square
// at depth 0.5 is drawn with GL_LESS, then a red square tilted through it (depth 0.2 on its left,
// 0.8 on its right) with each of the eight tests: GL_LESS keeps red where it is nearer, GL_GREATER
// where it is farther (and where nothing was drawn, the cleared 1.0 fails GREATER), GL_EQUAL
// almost nowhere, GL_NEVER nothing, GL_ALWAYS all. Bottom row: the test off (the order of drawing
// decides); glClearDepth (maxDepth) = 0.45, so anything beyond 0.45 (the blue square too) fails
// GL_LESS everywhere; the
// same square drawn twice at the same depth, the second pass (yellow) with `func` (GL_LEQUAL keeps
// it, GL_LESS rejects it: the off-by-one); glDepthMask (GL_FALSE) for the blue square, so the red
// one is drawn everywhere; and the depth buffer itself as a picture (grey = the depth GL_LESS's
// panel stores, black 0, white 1). Orthographic views (glOrtho, near 0, far 1), so depth is linear.
// Controls: `func` (the second pass), `max_depth`.
#include "labs/blending/blending.hpp"

namespace blending {

namespace gl = lab::ff::gl;

class DepthTest : public KitScene {
public:
  DepthTest() : KitScene(Still) {}
  void declare(lab::ParamList& l) override {
    l.choice("func", func_, {{"GL_LESS", int(gl::Less)}, {"GL_LEQUAL", int(gl::Lequal)}, {"GL_EQUAL", int(gl::Equal)}},
             LAB_TEXT("the second pass's glDepthFunc (bottom row, third panel)"));
    l.add("max_depth", maxDepth_, 0, 1, "glClearDepth for the bottom row's second panel");
  }

  static const unsigned kFuncs[8];
  // Panel k's rectangle in design units, and the world point (panel coordinates -1..1) of a probe.
  static glm::vec2 origin(int k) { return {10 + 123.0f * float(k < 8 ? k : k - 8), k < 8 ? 330.0f : 40.0f}; }
  std::vector<Probe> probes(const lab::Frame&) const override {
    std::vector<Probe> out;
    const lab::Color red{0.9f, 0.2f, 0.2f, 1}, blue{0.2f, 0.4f, 0.9f, 1}, yellow{0.95f, 0.85f, 0.2f, 1};
    for (int k = 0; k < 8; ++k) {
      // x = -0.5: red at depth 0.35 (nearer than blue's 0.5); x = +0.5: red at 0.65 (farther).
      const bool nearPass = pass(kFuncs[k], 0.35, 0.5), farPass = pass(kFuncs[k], 0.65, 0.5);
      out.push_back({size_t(k), {-0.5, 0, 0, 1}, nearPass ? red : blue, "red nearer"});
      out.push_back({size_t(k), {0.5, 0, 0, 1}, farPass ? red : blue, "red farther"});
    }
    out.push_back({8, {0.5, 0, 0, 1}, red, "test off: the last drawn"});
    out.push_back({9, {-0.5, 0, 0, 1}, double(maxDepth_) > 0.25 ? red : lab::Color{0.93f, 0.93f, 0.93f, 1}, "max depth: red at 0.24"});
    out.push_back({9, {0.5, 0, 0, 1}, lab::Color{0.93f, 0.93f, 0.93f, 1}, "max depth: nothing beyond it"});
    out.push_back({10, {0, 0, 0, 1}, pass(unsigned(func_), 0.5, 0.5) ? yellow : blue, "the second pass"});
    out.push_back({11, {0.5, 0, 0, 1}, red, "mask off: red everywhere"});
    // The depth buffer as a picture: grey = the depth the LESS panel stores (red 0.24 at x = -0.5,
    // blue 0.5 outside the red square).
    out.push_back({12, {-0.5, 0, 0, 1}, lab::Color{0.24f, 0.24f, 0.24f, 1}, "stored depth 0.24"});
    out.push_back({12, {0.7, 0, 0, 1}, lab::Color{0.5f, 0.5f, 0.5f, 1}, "stored depth 0.5"});
    return out;
  }
  static bool pass(unsigned f, double z, double stored) {
    switch (f) {
      case gl::Never: return false;
      case gl::Less: return z < stored;
      case gl::Equal: return z == stored;
      case gl::Lequal: return z <= stored;
      case gl::Greater: return z > stored;
      case gl::Notequal: return z != stored;
      case gl::Gequal: return z >= stored;
      default: return true;
    }
  }

protected:
  // A square over panel coordinates [-s, s]^2 at window depth d (glOrtho (-1, 1, -1, 1, 0, 1):
  // eye z = -d); `tilt`: depth from d - 0.31 on the left to d + 0.29 on the right.
  static void square(Builder& b, float s, float d, bool tilt, const glm::vec3& c) {
    b.color(c.r, c.g, c.b);
    const float dl = tilt ? d - 0.31f : d, dr = tilt ? d + 0.29f : d;
    b.commentIfNone(tilt ? lab::fill(lab::tr("a square tilted in depth, {} on the left to {} on the right, through the one drawn before"),
                                   {ff::cNumber(dl), ff::cNumber(dr)})
                         : lab::fill(lab::tr("a square at window depth {}"), {ff::cNumber(d)}));
    b.begin(gl::Quads);
    // Not symmetric about d: the depth equals d between two pixel centres, never on one, so that
    // GL_EQUAL / GL_NOTEQUAL do not hang on the last bit of the interpolation.
    b.vertex3f(-s, -s, -dl); b.vertex3f(s, -s, -dr); b.vertex3f(s, s, -dr); b.vertex3f(-s, s, -dl);
    b.end();
  }
  void build(Builder& b, lab::Frame& f) const override {
    b.frame().governs = lab::ff::governs::DepthFunc;  // its parameters' calls, written even at GL's defaults
    const glm::vec3 red(0.9f, 0.2f, 0.2f), blue(0.2f, 0.4f, 0.9f), yellow(0.95f, 0.85f, 0.2f);
    for (int k = 0; k < 13; ++k) {
      const glm::vec2 o = origin(k);
      newView(b, f, o.x, o.y, 115, 180);
      b.view().clear = true;
      b.view().clearColor = {0.93f, 0.93f, 0.93f, 1};
      b.view().projection = {ff::ortho(-1, 1, -1.5, 1.5, 0, 1)};
      b.state = ff::State();
      b.state.depthTest = k != 8;
      if (k < 8) {
        b.comment(lab::fill(lab::tr("the panel of {}: first the blue square at depth 0.5, with GL_LESS"), {name("func", kFuncs[k])}));
        square(b, 0.8f, 0.5f, false, blue);
        b.state.depthFunc = kFuncs[k];
        square(b, 0.6f, 0.5f, true, red);
        label(f, o.x, o.y + 186, name("func", kFuncs[k]));
      } else if (k == 8) {
        b.comment(lab::tr("the panel without the depth test: blue, then red over it wherever it is drawn"));
        square(b, 0.8f, 0.5f, false, blue);
        square(b, 0.6f, 0.5f, true, red);
        label(f, o.x, o.y + 186, lab::tr("test off"));
      } else if (k == 9) {
        b.view().clearDepth = maxDepth_;
        b.comment(lab::fill(lab::tr("the panel cleared to depth {}: what is farther is never drawn"), {ff::cNumber(maxDepth_)}));
        square(b, 0.8f, 0.5f, false, blue);
        square(b, 0.6f, 0.5f, true, red);
        label(f, o.x, o.y + 200, "glClearDepth");  // two lines: one is wider than the panel
        label(f, o.x, o.y + 186, lab::proj::num(maxDepth_, 2));
      } else if (k == 10) {
        b.comment(lab::tr("the panel of the same depth twice: blue at 0.5, then yellow at 0.5 with the chosen function"));
        square(b, 0.8f, 0.5f, false, blue);
        b.state.depthFunc = unsigned(func_);
        square(b, 0.5f, 0.5f, false, yellow);
        label(f, o.x, o.y + 186, lab::fill(lab::tr("again: {}"), {name("func", unsigned(func_))}));
      } else if (k == 12) {
        // The GL_LESS panel again, every vertex coloured by its own depth (exact here: glOrtho
        // makes depth linear across each square): what the depth buffer holds after it.
        auto graySquare = [&](float sz, float d, bool tilt) {
          const float dl = tilt ? d - 0.31f : d, dr = tilt ? d + 0.29f : d;
          b.comment(tilt ? lab::tr("the tilted square, each vertex grey by its own depth") : lab::tr("the blue square, grey by its depth (0.5)"));
          b.begin(gl::Quads);
          b.color(dl, dl, dl); b.vertex3f(-sz, -sz, -dl);
          b.color(dr, dr, dr); b.vertex3f(sz, -sz, -dr);
          b.color(dr, dr, dr); b.vertex3f(sz, sz, -dr);
          b.color(dl, dl, dl); b.vertex3f(-sz, sz, -dl);
          b.end();
        };
        graySquare(0.8f, 0.5f, false);
        graySquare(0.6f, 0.5f, true);
        label(f, o.x, o.y + 186, lab::tr("GL_LESS's depths"));
      } else {
        b.state.depthMask = false;
        b.comment(lab::tr("the panel of glDepthMask (GL_FALSE): blue writes no depth, so red covers all of it"));
        square(b, 0.8f, 0.5f, false, blue);
        b.state.depthMask = true;
        square(b, 0.6f, 0.5f, true, red);
        label(f, o.x, o.y + 186, lab::tr("blue: mask off"));
      }
    }
    b.state = ff::State();
    label(f, 12, 580, lab::tr("6.2: blue at depth 0.5 (GL_LESS), then red tilted through it (0.2 .. 0.8) with glDepthFunc (test):"));
    label(f, 12, 290, lab::tr("the test off; glClearDepth (maxDepth); the same square twice (yellow: func); glDepthMask (GL_FALSE); the depths"));
    label(f, 12, 16, lab::tr("glEnable (GL_DEPTH_TEST) needs GLUT_DEPTH in glutInitDisplayMode and glClear (GL_DEPTH_BUFFER_BIT)"));
  }

private:
  int func_ = int(gl::Lequal);
  float maxDepth_ = 0.45f;
};

const unsigned DepthTest::kFuncs[8] = {gl::Less, gl::Lequal, gl::Equal, gl::Notequal, gl::Greater, gl::Gequal, gl::Never, gl::Always};

LAB_SCENE(DepthTest, "depth_test", "6.2", "The eight glDepthFunc tests, the test off, glClearDepth, an equal-depth second pass, glDepthMask", 1000, 600);

}  // namespace blending
