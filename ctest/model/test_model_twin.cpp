// The fixed-function model beyond what the three chapters draw today: evaluators (glMap1 /
// glMap2, glEvalCoord, glMapGrid + glEvalMesh, GL_AUTO_NORMAL), fog in its three modes,
// blending (factors, equations, glBlendColor), the depth functions with glClearDepth, the alpha
// test, logic operations, the colour mask, texture environments and split viewports. Each frame
// is drawn by the modern renderer and by the legacy twin (Mesa's fixed-function pipeline) and the
// comparator must accept the modern picture against the twin's; a deliberate mistake must fail.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <memory>

#include "common/image/compare.hpp"
#include "common/image/image.hpp"
#include "common/gl/context.hpp"
#include "common/ff/builder.hpp"
#include "common/ff/legacy.hpp"
#include "common/ff/modern.hpp"
#include "common/ff/print.hpp"
#include "common/ff/procedures.hpp"
#include "common/gl/gpu.hpp"
#include "common/math/projective.hpp"
#include "common/app/text.hpp"

namespace ff = lab::ff;
namespace gl = lab::ff::gl;

namespace {

constexpr int W = 240, H = 180;

struct Renderers {
  std::unique_ptr<lab::Context> core;
  std::unique_ptr<lab::Framebuffer> fb;
  std::unique_ptr<ff::ModernRenderer> modern;
  std::unique_ptr<lab::LegacyContext> legacy;
  std::string error;
  Renderers() {
    core = lab::createHeadless(lab::defaultHeadless(), error);
    if (!core) return;
    fb = std::make_unique<lab::Framebuffer>(W, H);
    modern = std::make_unique<ff::ModernRenderer>();
    legacy = std::make_unique<lab::LegacyContext>(W, H);
  }
  lab::Image drawModern(const ff::FrameDesc& d) {
    core->makeCurrent();
    fb->bind();
    for (int i = 0; i < 2; ++i) modern->draw(d, W, H);  // the second frame takes the cached paths
    glFinish();
    lab::checkGl("model test");
    return {W, H, fb->read(), {}};
  }
  lab::Image drawLegacy(const ff::FrameDesc& d) {
    legacy->makeCurrent();
    ff::drawLegacy(d, W, H);
    legacy->finish();
    return {W, H, legacy->read(), {}};
  }
};

Renderers& renderers() {
  static Renderers r;
  return r;
}

// The modern picture against the twin's: the comparator's verdict, and some content drawn.
void expectTwin(const ff::FrameDesc& d, bool same = true) {
  Renderers& r = renderers();
  if (!r.core) GTEST_SKIP() << "no headless core context: " << r.error;
  const lab::Image twin = r.drawLegacy(d), modern = r.drawModern(d);
  const lab::CompareResult c = lab::compareImages(twin, modern);
  // LAB_MODEL_TEST_OUT=DIR keeps both pictures (and the diff), to look at.
  if (const char* dir = std::getenv("LAB_MODEL_TEST_OUT")) {
    static int n = 0;
    const std::string base = std::string(dir) + "/" + ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                             "_" + std::to_string(n++);
    lab::writePng(base + ".twin.png", twin);
    lab::writePng(base + ".modern.png", modern);
    lab::writePng(base + ".diff.png", lab::diffImage(twin, modern, c));
  }
  EXPECT_GT(c.content, 500) << "nothing drawn";
  if (same) EXPECT_NE(c.verdict, lab::CompareResult::Verdict::Fail) << lab::summaryLine(c);
  else EXPECT_EQ(c.verdict, lab::CompareResult::Verdict::Fail) << "a deliberate mistake passed: " << lab::summaryLine(c);
}


// A 3D view: gluPerspective (40, 4/3, 1, 50), gluLookAt from (0, 0, 6).
void look(ff::View& v) {
  v.projection = {ff::perspective(40, double(W) / H, 1, 50)};
  v.view = {ff::lookAt({0, 0, 6}, {0, 0, 0}, {0, 1, 0})};
}

ff::Map cubicCurve() {  // a cubic Bézier curve in the plane z = 0 (course 8.2.1)
  ff::Map m;
  m.target = gl::Map1Vertex3;
  m.uorder = 4;
  m.points = {-2.0f, -1.2f, 0, -1.0f, 1.8f, 0, 1.0f, -1.8f, 0, 2.0f, 1.2f, 0};
  return m;
}

ff::Map bicubicPatch() {  // a 4 x 4 patch with a bump in the middle
  ff::Map m;
  m.target = gl::Map2Vertex3;
  m.uorder = m.vorder = 4;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const float x = -1.5f + float(i), y = -1.5f + float(j);
      const float z = (i == 1 || i == 2) && (j == 1 || j == 2) ? 1.6f : -0.4f;
      m.points.insert(m.points.end(), {x, y, z});
    }
  return m;
}

TEST(ModelTwin, EvaluatorCurveMesh) {
  ff::FrameDesc d;
  d.clearColor = {1, 1, 1, 1};
  ff::Builder b(d);
  look(b.view());
  ff::Evaluator ev;
  ev.maps = {cubicCurve()};
  ev.nu = 30;
  b.state.lineWidth = 2;
  b.color(0.1f, 0.2f, 0.8f);
  b.view().draws.push_back({{}, b.state, ev, "glMapGrid1f + glEvalMesh1"});
  ff::Evaluator pts = ev;  // the same curve's grid as points
  pts.meshMode = gl::Point;
  pts.nu = 12;
  b.state.pointSize = 5;
  b.color(0.8f, 0.1f, 0.1f);
  b.view().draws.push_back({{}, b.state, pts, ""});
  expectTwin(d);
  const std::string code = ff::printGl(d, W, H);
  EXPECT_NE(code.find("glMap1f (GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, ctrlpoints);"), std::string::npos) << code;
  EXPECT_NE(code.find("glMapGrid1f (30, 0.0, 1.0);\nglEvalMesh1 (GL_LINE, 0, 30);"), std::string::npos) << code;
}

TEST(ModelTwin, EvaluatorCoordsWithColourMap) {
  ff::FrameDesc d;
  d.clearColor = {1, 1, 1, 1};
  ff::Builder b(d);
  look(b.view());
  ff::Evaluator ev;
  ff::Map colours;  // red to blue along the curve
  colours.target = gl::Map1Color4;
  colours.uorder = 2;
  colours.points = {1, 0, 0, 1, 0, 0, 1, 1};
  ev.maps = {cubicCurve(), colours};
  ev.grid = false;
  ev.mode = gl::LineStrip;
  for (int k = 0; k <= 40; ++k) ev.coords.push_back({float(k) / 40.0f, 0});
  b.state.lineWidth = 5;  // wide enough that its colours, not its edge pixels, decide
  b.view().draws.push_back({{}, b.state, ev, ""});
  expectTwin(d);
}

TEST(ModelTwin, EvaluatorSurfaceLitWithAutoNormal) {
  ff::FrameDesc d;
  ff::Builder b(d);
  look(b.view());
  b.view().lights[0].enabled = true;
  b.view().lights[0].position = {1, 1, 2, 0};
  ff::Evaluator ev;
  ev.maps = {bicubicPatch()};
  ev.autoNormal = true;
  ev.meshMode = gl::Fill;
  ev.nu = ev.nv = 16;
  b.state.lighting = true;
  b.state.depthTest = true;
  b.state.front.diffuse = b.state.back.diffuse = {0.9f, 0.6f, 0.2f, 1};
  b.state.front.specular = b.state.back.specular = {0.5f, 0.5f, 0.5f, 1};
  b.state.front.shininess = b.state.back.shininess = 30;
  b.transform = {ff::rotate(-50, 1, 0, 0)};
  b.view().draws.push_back({b.transform, b.state, ev, ""});
  expectTwin(d);
  ev.meshMode = gl::Line;  // the same patch as its grid of curves
  b.view().draws.back().geometry = ev;
  expectTwin(d);
}

// A wide stippled line: glLineStipple applies to it as to a thin one (the modern renderer draws
// it as a parallelogram, which must take the line's stipple, not the polygon stipple).
TEST(ModelTwin, WideStippledLines) {
  ff::FrameDesc d;
  d.clearColor = {1, 1, 1, 1};
  ff::Builder b(d);
  b.view().projection = {ff::ortho2D(0, W, 0, H)};
  b.state.lineStipple = true;
  b.state.stippleFactor = 2;
  b.state.stipplePattern = 0x0F0F;
  b.state.lineWidth = 3;
  b.color(0.1f, 0.1f, 0.6f);
  for (int k = 0; k < 4; ++k) {  // sloped, all inside the frame (y < 170 of 180)
    b.begin(gl::Lines);
    b.vertex2f(20, 30.5f + 40 * k);
    b.vertex2f(220, 30.5f + 40 * k + 6 * k);
    b.end();
  }
  expectTwin(d);
  // A deliberate mistake: one line left unstippled must fail against the twin's stippled picture.
  Renderers& r = renderers();
  if (!r.core) GTEST_SKIP();
  const lab::Image twin = r.drawLegacy(d);
  ff::FrameDesc wrong = d;
  wrong.views[0].draws[0].state.stipplePattern = 0xFFFF;
  EXPECT_EQ(lab::compareImages(twin, r.drawModern(wrong)).verdict, lab::CompareResult::Verdict::Fail);
}

ff::FrameDesc fogFrame(unsigned mode, float density) {
  ff::FrameDesc d;
  d.clearColor = {0.6f, 0.6f, 0.7f, 1};
  ff::Builder b(d);
  look(b.view());
  b.state.fog = true;
  b.state.fogParams.mode = mode;
  b.state.fogParams.density = density;
  b.state.fogParams.start = 4;
  b.state.fogParams.end = 16;
  b.state.fogParams.color = {0.6f, 0.6f, 0.7f, 1};
  b.state.depthTest = true;
  // A floor running away from the eye, and three quads at growing distance (6.3, formula 6.2).
  b.color(0.2f, 0.5f, 0.2f);
  b.begin(gl::Quads);
  b.vertex3f(-4, -1, 4);
  b.vertex3f(4, -1, 4);
  b.vertex3f(4, -1, -30);
  b.vertex3f(-4, -1, -30);
  b.end();
  for (int k = 0; k < 3; ++k) {
    const float z = -2.0f - 6.0f * float(k), x = -1.6f + 1.6f * float(k);
    b.color(0.8f, 0.1f, 0.1f);
    b.begin(gl::Quads);
    b.vertex3f(x - 0.5f, -0.5f, z);
    b.vertex3f(x + 0.5f, -0.5f, z);
    b.vertex3f(x + 0.5f, 0.8f, z);
    b.vertex3f(x - 0.5f, 0.8f, z);
    b.end();
  }
  return d;
}

TEST(ModelTwin, FogLinear) { expectTwin(fogFrame(gl::Linear, 1)); }
TEST(ModelTwin, FogExp) { expectTwin(fogFrame(gl::Exp, 0.12f)); }
TEST(ModelTwin, FogExp2) { expectTwin(fogFrame(gl::Exp2, 0.1f)); }

// The comparator sees a fog density the twin was not given.
TEST(ModelTwin, DeliberateMistakeIsCaught) {
  Renderers& r = renderers();
  if (!r.core) GTEST_SKIP() << r.error;
  const lab::Image twin = r.drawLegacy(fogFrame(gl::Exp, 0.12f)), modern = r.drawModern(fogFrame(gl::Exp, 0.2f));
  EXPECT_EQ(lab::compareImages(twin, modern).verdict, lab::CompareResult::Verdict::Fail);
}

// Two overlapping squares with the given blend state over a coloured background (6.1).
ff::FrameDesc blendFrame(unsigned src, unsigned dst, unsigned equation, glm::vec4 constant = {0.3f, 0.6f, 0.9f, 0.5f}) {
  ff::FrameDesc d;
  d.clearColor = {0.2f, 0.4f, 0.6f, 1};
  ff::Builder b(d);
  b.view().projection = {ff::ortho2D(0, W, 0, H)};
  b.color(0, 0.9f, 0, 0.5f);
  b.recti(30, 30, 150, 130);
  b.state.blend = true;
  b.state.blendSrcRGB = b.state.blendSrcAlpha = src;
  b.state.blendDstRGB = b.state.blendDstAlpha = dst;
  b.state.blendEquation = equation;
  b.state.blendColor = constant;
  b.color(0.9f, 0.1f, 0.1f, 0.5f);
  b.recti(90, 60, 210, 160);
  return d;
}

TEST(ModelTwin, BlendSourceAlpha) { expectTwin(blendFrame(gl::SrcAlpha, gl::OneMinusSrcAlpha, gl::FuncAdd)); }
TEST(ModelTwin, BlendReverseSubtract) { expectTwin(blendFrame(gl::One, gl::One, gl::FuncReverseSubtract)); }
TEST(ModelTwin, BlendMinMax) {
  expectTwin(blendFrame(gl::One, gl::One, gl::Min));
  expectTwin(blendFrame(gl::One, gl::One, gl::Max));
}
TEST(ModelTwin, BlendConstantAndSaturate) {
  expectTwin(blendFrame(gl::ConstantColor, gl::OneMinusConstantAlpha, gl::FuncAdd));
  expectTwin(blendFrame(gl::SrcAlphaSaturate, gl::One, gl::FuncAdd));
}

TEST(ModelTwin, DepthGreaterWithClearDepthZero) {
  // glClearDepth (0.0) and GL_GREATER: the farther of two crossing quads wins (6.2).
  ff::FrameDesc d;
  d.clearDepth = 0;
  ff::Builder b(d);
  look(b.view());
  b.state.depthTest = true;
  b.state.depthFunc = gl::Greater;
  b.color(0.9f, 0.3f, 0.1f);
  b.begin(gl::Quads);
  b.vertex3f(-1.5f, -1, -1); b.vertex3f(1.5f, -1, 1); b.vertex3f(1.5f, 1, 1); b.vertex3f(-1.5f, 1, -1);
  b.end();
  b.color(0.1f, 0.4f, 0.9f);
  b.begin(gl::Quads);
  b.vertex3f(-1.5f, -1, 1); b.vertex3f(1.5f, -1, -1); b.vertex3f(1.5f, 1, -1); b.vertex3f(-1.5f, 1, 1);
  b.end();
  expectTwin(d);
}

// A tilted quad and a line lying in it, the line drawn first: glPolygonOffset (1, 1) on the quad
// keeps the line in front on every rasterizer (without it the two fight for the same depth).
ff::FrameDesc lineOnSurface(bool offset) {
  ff::FrameDesc d;
  ff::Builder b(d);
  look(b.view());
  b.state.depthTest = true;
  b.state.lineWidth = 3;
  b.color(0.1f, 0.2f, 0.95f);
  b.begin(gl::Lines);
  b.vertex3f(-1.2f, -0.6f, -0.9f); b.vertex3f(1.2f, 0.6f, 0.9f);
  b.end();
  b.state.lineWidth = 1;
  b.state.polygonOffsetFill = offset;
  b.state.offsetFactor = b.state.offsetUnits = 1;
  b.color(0.9f, 0.6f, 0.2f);
  b.begin(gl::Quads);  // the plane z = 0.75 x (the line's plane), seen at a slant
  b.vertex3f(-1.6f, -1.2f, -1.2f); b.vertex3f(1.6f, -1.2f, 1.2f); b.vertex3f(1.6f, 1.2f, 1.2f); b.vertex3f(-1.6f, 1.2f, -1.2f);
  b.end();
  return d;
}

TEST(ModelTwin, PolygonOffsetKeepsALineOnASurfaceInFront) {
  const ff::FrameDesc d = lineOnSurface(true);
  expectTwin(d);
  Renderers& r = renderers();
  if (!r.core) GTEST_SKIP() << r.error;
  // The line's middle (the centre of the picture) is the line's blue in both.
  for (const lab::Image& img : {r.drawModern(d), r.drawLegacy(d)}) {
    long long blue = 0;
    for (int y = H / 2 - 12; y <= H / 2 + 12; ++y)
      for (int x = W / 2 - 12; x <= W / 2 + 12; ++x) blue += img.at(x, y)[2] > 200 && img.at(x, y)[0] < 60;
    EXPECT_GT(blue, 40) << "the line's pixels near the centre";
  }
  // The printed program says so, in GL's order: the factors, then the capability.
  const std::string code = ff::printGl(d, W, H);
  EXPECT_NE(code.find("glPolygonOffset (1.0, 1.0);\nglEnable (GL_POLYGON_OFFSET_FILL);"), std::string::npos) << code;
}

TEST(ModelTwin, AlphaTestLogicOpColourMask) {
  ff::FrameDesc d;
  d.clearColor = {1, 1, 1, 1};
  ff::Builder b(d);
  b.view().projection = {ff::ortho2D(0, W, 0, H)};
  // GL_ALPHA_TEST with GL_GREATER 0.5 on an alpha ramp: the left half is discarded.
  b.state.alphaTest = true;
  b.state.alphaFunc = gl::Greater;
  b.state.alphaRef = 0.5f;
  b.begin(gl::Quads);
  b.color(0.2f, 0.2f, 0.8f, 0); b.vertex2i(10, 10);
  b.color(0.2f, 0.2f, 0.8f, 1); b.vertex2i(230, 10);
  b.color(0.2f, 0.2f, 0.8f, 1); b.vertex2i(230, 60);
  b.color(0.2f, 0.2f, 0.8f, 0); b.vertex2i(10, 60);
  b.end();
  b.state.alphaTest = false;
  // GL_XOR over what is there.
  b.state.logicOp = true;
  b.state.logicOpMode = 0x1506;
  b.color(0.5f, 0.75f, 0.25f);
  b.recti(60, 30, 180, 110);
  b.state.logicOp = false;
  // glColorMask: only green is written.
  b.state.colorMask = {false, true, false, true};
  b.color(0.9f, 0.1f, 0.9f);
  b.recti(20, 120, 220, 170);
  expectTwin(d);
}

TEST(ModelTwin, TextureEnvironments) {
  for (unsigned env : {gl::Replace, gl::Decal, gl::Blend, gl::Add, gl::Modulate}) {
    ff::FrameDesc d;
    d.clearColor = {0.1f, 0.1f, 0.1f, 1};
    ff::Texture t;
    t.image = lab::tex::checker(8, 8, 2, {250, 200, 40, 120}, {30, 120, 220, 255});
    t.magFilter = t.minFilter = lab::tex::Nearest;
    d.textures = {t};
    ff::Builder b(d);
    b.view().projection = {ff::ortho2D(0, W, 0, H)};
    b.state.texture = 0;
    b.state.texEnv = env;
    b.state.texEnvColor = {0.9f, 0.2f, 0.6f, 1};
    b.begin(gl::Quads);
    b.color(0.2f, 0.9f, 0.3f, 0.7f);
    b.texCoord2(0, 0); b.vertex2i(20, 20);
    b.texCoord2(1, 0); b.vertex2i(220, 20);
    b.texCoord2(1, 1); b.vertex2i(220, 160);
    b.texCoord2(0, 1); b.vertex2i(20, 160);
    b.end();
    SCOPED_TRACE(ff::enumName("env", env));
    expectTwin(d);
  }
}

TEST(ModelTwin, SplitViewports) {
  // A scene seen by its camera on the left, and from outside on the right (chapter 4's split view).
  ff::FrameDesc d;
  ff::Builder b(d);
  b.view().width = W / 2;
  b.view().clear = true;
  b.view().clearColor = {0.15f, 0.15f, 0.2f, 1};
  b.view().projection = {ff::perspective(40, 1.0 * (W / 2) / H, 1, 50)};
  b.view().view = {ff::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0})};
  b.state.depthTest = true;
  auto scene = [&](ff::Builder& bb) {
    bb.color(0.9f, 0.5f, 0.1f);
    bb.begin(gl::Triangles);
    bb.vertex3f(-1, -1, 0); bb.vertex3f(1, -1, 0); bb.vertex3f(0, 1, -1);
    bb.end();
  };
  scene(b);
  b.newView(W / 2, 0, W / 2, H);
  b.view().clear = true;
  b.view().clearColor = {0.25f, 0.25f, 0.25f, 1};
  b.view().projection = {ff::ortho(-3, 3, -3, 3, -10, 10)};
  b.view().view = {ff::rotate(60, 0, 1, 0)};
  scene(b);
  expectTwin(d);
}

// 3.3's matrix stack: a hierarchy written with the draws' own glPushMatrix / glPopMatrix (chained
// draws), and 3.1's points at infinity drawn with glVertex4f (w = 0: the vanishing point).
ff::FrameDesc armFrame(bool forgetPop) {
  ff::FrameDesc d;
  ff::Builder b(d);
  look(b.view());
  // The far plane at infinity, or the point at infinity would lie beyond it and be clipped.
  b.view().projection = {ff::loadMatrix(glm::mat4(lab::proj::infinitePerspective(40, double(W) / H, 1)))};
  auto box = [&](float r, float g, float bl) {
    b.color(r, g, bl);
    b.begin(gl::Quads);
    b.vertex3f(0, -0.15f, 0); b.vertex3f(1, -0.15f, 0); b.vertex3f(1, 0.15f, 0); b.vertex3f(0, 0.15f, 0);
    b.end();
  };
  b.translate(-1.5, -0.5, 0);
  b.pushMatrix();
  b.rotate(40, 0, 0, 1);
  box(0.9f, 0.3f, 0.2f);         // the upper arm
  b.translate(1, 0, 0);
  b.pushMatrix();
  b.rotate(-70, 0, 0, 1);
  box(0.2f, 0.7f, 0.3f);         // the forearm, in the upper arm's frame
  if (!forgetPop) b.popMatrix();
  b.rotate(30, 0, 0, 1);
  box(0.2f, 0.4f, 0.9f);         // a second finger, in the upper arm's frame again
  if (forgetPop) b.popMatrix();
  b.popMatrix();
  b.color(0, 0, 0);
  b.state.pointSize = 9;
  b.begin(gl::Points);
  b.vertex4f(0.3f, 0.2f, -1, 0);  // a direction: it lands where every line along it vanishes
  b.end();
  b.translate(1.5, 0.5, 0);      // undo the first translate: the stack is balanced again
  b.flush();
  return d;
}

TEST(ModelTwin, MatrixStackHierarchyAndPointAtInfinity) {
  expectTwin(armFrame(false));
  // A pop in the wrong place moves the second finger: the grader must see it.
  Renderers& r = renderers();
  if (!r.core) GTEST_SKIP();
  const lab::CompareResult c = lab::compareImages(r.drawLegacy(armFrame(false)), r.drawModern(armFrame(true)));
  EXPECT_EQ(c.verdict, lab::CompareResult::Verdict::Fail) << lab::summaryLine(c);
  // The printed code nests like the course's: the forearm indented inside two pushes.
  const std::string code = ff::printGl(armFrame(false), W, H);
  EXPECT_NE(code.find("glPushMatrix ( );\n    glRotatef (40.0, 0.0, 0.0, 1.0);"), std::string::npos) << code;
  EXPECT_NE(code.find("glVertex4f (0.3, 0.2, -1.0, 0.0);"), std::string::npos) << code;
}

TEST(ModelTwin, UnbalancedStackIsRefused) {
  ff::FrameDesc d;
  ff::Builder b(d);
  b.pushMatrix();
  b.begin(gl::Points);
  b.vertex3f(0, 0, 0);
  b.end();
  b.flush();
  EXPECT_THROW(ff::printGl(d, W, H), std::logic_error);
  ff::Builder b2(d);
  EXPECT_THROW(b2.popMatrix(), std::logic_error);
}

}  // namespace

// An exported program writes a long block (a tessellated surface) as a file-scope array, one row
// per vertex, and a loop that sends each row: the same calls in the same order, a program that
// compiles in a second instead of four and reads as data. Short blocks stay vertex by vertex.
// A block with a Procedure is exported as its call, the C function written once however many
// blocks call it; a texture's procedure fills a declared array, halved in C for its mipmaps, and
// is dropped when the texels were painted over after it was made (they are written out).
TEST(ModelTwin, ExportWritesProceduresForComputedGeometry) {
  ff::FrameDesc d;
  ff::Builder b(d);
  auto ground = std::make_shared<const ff::Procedure>(ff::Procedure{"ground", "void ground (float half, int n)\n{\n}\n", "ground (3.5, 70)", {}});
  for (int k = 0; k < 2; ++k) {
    b.begin(gl::Quads);
    for (int i = 0; i < 4; ++i) b.vertex2f(float(i), 0);
    b.end();
    b.flush();
    std::get<ff::Immediate>(d.views.back().draws.back().geometry).procedure = ground;
  }
  ff::Texture computed, painted;
  ff::setChecker(computed, 8, 8, 2, {255, 255, 255, 255}, {0, 0, 0, 255});
  computed.mipmaps = true;
  computed.name = "board";
  ff::setChecker(painted, 4, 4, 2, {255, 255, 255, 255}, {0, 0, 0, 255});
  painted.image.at(0, 0)[0] = 7;
  painted.name = "painted";
  d.textures = {computed, painted};
  const std::string code = ff::exportGlut(d, W, H, {});
  auto count = [&](const std::string& s) {
    size_t n = 0;
    for (size_t at = code.find(s); at != std::string::npos; at = code.find(s, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("ground (3.5, 70);"), 2u) << code;
  EXPECT_EQ(count("void ground (float half, int n)"), 1u) << code;
  EXPECT_EQ(count("glVertex"), 0u) << code;  // no vertex of the blocks is written out
  EXPECT_EQ(count("static GLubyte board_level0[256];"), 1u) << code;
  EXPECT_EQ(count("checkerboard (board_level0, 8, 8, 2, 255, 255, 255, 0, 0, 0);"), 1u) << code;
  EXPECT_EQ(count("halve (board_level1, board_level0, 8, 8);"), 1u) << code;
  EXPECT_EQ(count("halve (board_level3, board_level2, 2, 2);"), 1u) << code;
  EXPECT_EQ(count("void halve (GLubyte* out, const GLubyte* in, int w, int h)"), 1u) << code;
  EXPECT_EQ(count("static const GLubyte painted[64] = {"), 1u) << code;  // written out: 7 is no checkerboard
  EXPECT_EQ(count("    7, 255, 255, 255,"), 1u) << code;
}

// A run of draws (a table's cells) drawn by one call: the export writes the call where the run
// was, none of its calls, and carries on from the state the run's last draw leaves (blending on,
// its colour), so the draw after it says only what differs; --print-gl still shows every call.
TEST(ModelTwin, ExportWritesARunOfDrawsAsOneCall) {
  ff::FrameDesc d;
  ff::Builder b(d);
  const size_t from = b.mark();
  for (int i = 0; i < 3; ++i) {
    b.state.blend = i > 0;
    b.color(0.25f * float(i), 0, 1);
    b.rect(float(i), 0, float(i) + 1, 1);
  }
  b.drawnBy(from, std::make_shared<const ff::Procedure>(ff::Procedure{"cells", "void cells (void)\n{\n}\n", "cells ( )", {}}));
  b.rect(5, 5, 6, 6);  // the run's state: blending on, colour (0.5, 0, 1)
  b.state.blend = false;
  b.color(0, 1, 0);
  b.rect(7, 7, 8, 8);
  const std::string code = ff::exportGlut(d, W, H, {});
  auto count = [&](const std::string& s) {
    size_t n = 0;
    for (size_t at = code.find(s); at != std::string::npos; at = code.find(s, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("    cells ( );\n    glRectf (5.0, 5.0, 6.0, 6.0);\n    glColor3f (0.0, 1.0, 0.0);\n    glDisable (GL_BLEND);\n"
                  "    glRectf (7.0, 7.0, 8.0, 8.0);\n"), 1u) << code;
  EXPECT_EQ(count("glRectf"), 2u) << code;
  EXPECT_EQ(count("glEnable (GL_BLEND)"), 0u) << code;  // the run's own
  EXPECT_EQ(count("void cells (void)"), 1u) << code;
  const std::string printed = ff::printGl(d, W, H);
  EXPECT_EQ(printed.find("cells"), std::string::npos) << printed;
  EXPECT_NE(printed.find("glRectf (2.0, 0.0, 3.0, 1.0);"), std::string::npos) << printed;
  // A run must be plain draws: a transform of its own is refused.
  ff::Builder b2(d);
  const size_t at = b2.mark();
  b2.transform = {ff::translate(1, 0, 0)};
  b2.rect(0, 0, 1, 1);
  EXPECT_THROW(b2.drawnBy(at, nullptr), std::logic_error);
}

// A call a parameter governs is written even at GL's initial value (FrameDesc::governs), once,
// where it first applies; not governed, a default is left out; the renderers are not affected.
TEST(ModelTwin, GovernedCallsAreWrittenAtTheirDefaults) {
  ff::FrameDesc d;
  ff::Builder b(d);
  b.rect(0, 0, 1, 1);
  b.state.blend = true;  // the equation applies from here
  b.rect(2, 2, 3, 3);
  b.state.lineWidth = 3;
  b.rect(4, 4, 5, 5);
  b.flush();
  auto count = [](const std::string& code, const std::string& s) {
    size_t n = 0;
    for (size_t at = code.find(s); at != std::string::npos; at = code.find(s, at + 1)) ++n;
    return n;
  };
  const std::string plain = ff::exportGlut(d, W, H, {});
  const std::string before = plain.substr(plain.find("void desen"), plain.find("glRectf (0.0") - plain.find("void desen"));
  for (const char* call : {"glLineWidth", "glCullFace", "GL_CULL_FACE", "glShadeModel"})
    EXPECT_EQ(count(before, call), 0u) << call << " written though nothing governs it:\n" << plain;
  EXPECT_EQ(count(plain, "glBlendEquation (GL_FUNC_ADD)"), 0u) << plain;
  d.governs = ff::governs::LineWidth | ff::governs::CullFace | ff::governs::BlendEquation | ff::governs::ShadeModel;
  for (const std::string& code : {ff::exportGlut(d, W, H, {}), ff::printGl(d, W, H)}) {
    EXPECT_EQ(count(code, "    glShadeModel (GL_SMOOTH);\n    glCullFace (GL_BACK);\n    glDisable (GL_CULL_FACE);\n"
                          "    glLineWidth (1.0);\n    glRectf (0.0, 0.0, 1.0, 1.0);\n"), code.find("void desen") == std::string::npos ? 0u : 1u)
        << code;
    EXPECT_EQ(count(code, "glLineWidth (1.0);"), code.find("void desen") == std::string::npos ? 1u : 2u) << code;  // + the restore
    EXPECT_EQ(count(code, "glBlendEquation (GL_FUNC_ADD);"), 1u) << code;  // where blending is first on
    EXPECT_LT(code.find("glBlendEquation (GL_FUNC_ADD)"), code.find("glRectf (2.0")) << code;
    EXPECT_GT(code.find("glBlendEquation (GL_FUNC_ADD)"), code.find("glRectf (0.0")) << code;
  }
}

TEST(ModelTwin, ExportWritesLongBlocksAsLoops) {
  ff::FrameDesc d;
  ff::Builder b(d);
  b.begin(gl::LineStrip);
  for (int i = 0; i < 100; ++i) {
    b.color(float(i) / 100, 0, 1 - float(i) / 100);
    b.vertex2f(float(i) / 50 - 1, 0.5f);
  }
  b.end();
  b.begin(gl::Points);  // 64 vertices: written one by one
  for (int i = 0; i < 64; ++i) b.vertex2i(i, 2 * i);
  b.end();
  b.begin(gl::Points);  // 65 integer vertices: a GLint array and glVertex2iv
  for (int i = 0; i < 65; ++i) b.vertex2i(i, 3 * i);
  b.end();
  b.flush();
  const std::string code = ff::exportGlut(d, W, H, {});
  auto has = [&](const std::string& s) { EXPECT_NE(code.find(s), std::string::npos) << "no '" << s << "' in\n" << code; };
  has("static const GLfloat mesh1[100][6] = {  /* one row per vertex: colour r g b a, position x y */\n"
      "    {0.0, 0.0, 1.0, 1.0, -1.0, 0.5},\n    {0.01, 0.0, 0.99, 1.0, -0.98, 0.5},\n");
  has("for (int i = 0; i < 100; i++) {  /* the rows of mesh1 */\n");
  has("glColor4fv (mesh1[i]);\n");
  has("glVertex2fv (mesh1[i] + 4);\n");
  has("glVertex2i (63, 126);\n");
  has("static const GLint mesh2[65][2] = {  /* one row per vertex: position x y */\n    {0, 0},\n    {1, 3},\n");
  has("glVertex2iv (mesh2[i]);\n");
  EXPECT_EQ(code.find("glVertex2i (64, 192)"), std::string::npos) << "the 65-vertex block was written out";
  // --print-gl still shows the first vertices of a long block and says how many it left out.
  const std::string printed = ff::printGl(d, W, H);
  EXPECT_NE(printed.find("more vertices (--export-glut writes them all)"), std::string::npos) << printed;
  EXPECT_EQ(printed.find("mesh1"), std::string::npos) << printed;
}

// The boxes drawLabels returns hold every pixel a label changed, and are tight (each edge has a
// changed pixel): the grader leaves exactly these out of a student program's picture.
TEST(Labels, BoxesHoldExactlyTheChangedPixels) {
  using namespace lab;
  Image img = Image::blank(300, 120, 0x204060ff);
  const Image before = img;
  std::vector<Label> labels(3);
  labels[0].x = 10; labels[0].y = 100; labels[0].text = "GL_SHININESS 5, 20 (across)"; labels[0].color = {1, 1, 1, 1};
  labels[1].x = 200; labels[1].y = 10; labels[1].text = "d=1.6: 0.66"; labels[1].color = {1, 0.8f, 0, 1};
  labels[2].x = 280; labels[2].y = 60; labels[2].text = "clipped at the edge"; labels[2].color = {0, 1, 0, 1};
  const std::vector<Box> boxes = drawLabels(img, labels);
  ASSERT_EQ(boxes.size(), 3u);
  auto inside = [&](int x, int y) {
    for (const Box& b : boxes)
      if (x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1) return true;
    return false;
  };
  long long changed = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (std::memcmp(img.at(x, y), before.at(x, y), 4) != 0) {
        ++changed;
        EXPECT_TRUE(inside(x, y)) << x << "," << y;
      }
  EXPECT_GT(changed, 100);
  for (const Box& b : boxes) {
    EXPECT_LE(b.x1, img.width - 1);
    bool left = false, right = false, top = false, bottom = false;
    for (int y = b.y0; y <= b.y1; ++y) {
      left |= std::memcmp(img.at(b.x0, y), before.at(b.x0, y), 4) != 0;
      right |= std::memcmp(img.at(b.x1, y), before.at(b.x1, y), 4) != 0;
    }
    for (int x = b.x0; x <= b.x1; ++x) {
      top |= std::memcmp(img.at(x, b.y0), before.at(x, b.y0), 4) != 0;
      bottom |= std::memcmp(img.at(x, b.y1), before.at(x, b.y1), 4) != 0;
    }
    EXPECT_TRUE(left && right && top && bottom) << formatBoxes({b});
  }
  // Label y is from the bottom: the first label's box lies near the top rows.
  EXPECT_LT(boxes[0].y1, 30);
  EXPECT_GT(boxes[1].y0, 90);
}

// 2.3.1: a block's glVertex form is what printed code and the twin call; the v forms read each
// vertex from its own array, declared in a { } block around glBegin / glEnd.
TEST(ModelTwin, VertexFormsAreWrittenAsGiven) {
  ff::FrameDesc d;
  ff::Builder b(d);
  b.begin(ff::gl::Points);
  b.vertexForm('s', true);
  b.vertex2i(50, 100);
  b.vertex2i(70, 80);
  b.end();
  b.begin(ff::gl::Points);
  b.vertexForm('d', false);
  b.vertex3f(50, 100, 0);
  b.end();
  b.begin(ff::gl::Points);
  b.vertex4f(100, 200, 0, 2);  // no form given: glVertex4f
  b.end();
  for (const std::string& indented : {ff::exportGlut(d, W, H, {}), ff::printGl(d, W, H)}) {
    std::string code;  // without each line's indentation (an export indents, --print-gl does not)
    for (size_t at = 0; at < indented.size();) {
      const size_t end = indented.find('\n', at), from = indented.find_first_not_of(' ', at);
      code += indented.substr(from, end == std::string::npos ? std::string::npos : end - from + 1);
      if (end == std::string::npos) break;
      at = end + 1;
    }
    EXPECT_NE(code.find("{\nconst GLshort p1[] = {50, 100}, p2[] = {70, 80};\nglBegin (GL_POINTS);\n"
                        "glVertex2sv (p1);\nglVertex2sv (p2);\nglEnd ( );\n}\n"),
              std::string::npos)
        << code;
    EXPECT_NE(code.find("glVertex3d (50.0, 100.0, 0.0);"), std::string::npos) << code;
    EXPECT_NE(code.find("glVertex4f (100.0, 200.0, 0.0, 2.0);"), std::string::npos) << code;
  }
  // GLshort and GLint hold whole numbers only; an unknown type is refused.
  ff::Builder c(d);
  c.begin(ff::gl::Points);
  c.vertexForm('i', false);
  c.vertex3f(0.5f, 1, 0);
  EXPECT_THROW(c.end(), std::logic_error);
  c.begin(ff::gl::Points);
  EXPECT_THROW(c.vertexForm('x', false), std::logic_error);
}
