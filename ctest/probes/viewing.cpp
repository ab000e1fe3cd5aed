// CPU probes of the viewing references: the cubes' marked corners, predicted in the camera view
// by the notes' own matrices (the projection of 4.2 times R T of 4.1, common/math/viewing), and
// the depth scene's grey levels, predicted as the window depth of ground vertices. Predictions
// made with a deliberate mistake (the up vector wrong, glFrustum's left and right swapped) must
// not be found.
#include <gtest/gtest.h>

#include "ctest/probes/probes.hpp"
#include "labs/viewing/viewing.hpp"

using namespace lab;
using lab::test::found;
using lab::test::load;

TEST(ViewingProbes, EveryMarkerIsWhereTheNotesMatricesSendIt) {
  const auto [scenes, probes] = lab::test::probeEveryScene("viewing");
  EXPECT_EQ(scenes, 5);
  EXPECT_GE(probes, 15);  // 8 grey levels of the depth scene, the rest corners inside the camera view
}

namespace {
// Where (1, 1, 1) of the middle cube lands in the camera view of `scene` under matrix m.
glm::dvec2 corner(const lab::test::Case& c, const glm::dmat4& m) {
  return kit::windowOf(c.desc.views[0], m, glm::dvec4(viewing::kCubes[1] + glm::dvec3(1), 1));
}
}  // namespace

TEST(ViewingProbes, WrongMatricesAreNotFound) {
  auto c = load("viewing", "look_at");
  ASSERT_TRUE(c);
  const glm::dvec3 eye(5, 3, 7), ref(0, 0.5, -1);
  const glm::dmat4 P = view::perspective(50, 500.0 / 600.0, 1, 12);
  const view::ViewFrame good = view::lookAtFrame(eye, ref, {0, 1, 0}), tilted = view::lookAtFrame(eye, ref, {1, 1, 0});
  EXPECT_TRUE(found(c->reference, corner(*c, P * view::viewingMatrix(good, eye)), kit::kMagenta));
  EXPECT_FALSE(found(c->reference, corner(*c, P * view::viewingMatrix(tilted, eye)), kit::kMagenta));

  auto p = load("viewing", "perspective");
  ASSERT_TRUE(p);
  const glm::dvec3 e2(0, 2.5, 9), r2(0, 0.5, -2);
  const glm::dmat4 V2 = view::viewingMatrix(view::lookAtFrame(e2, r2, {0, 1, 0}), e2);
  EXPECT_TRUE(found(p->reference, corner(*p, view::frustum(-1.2, 0.6, -0.9, 0.6, 1.5, 16) * V2), kit::kMagenta));
  EXPECT_FALSE(found(p->reference, corner(*p, view::frustum(0.6, -1.2, -0.9, 0.6, 1.5, 16) * V2), kit::kMagenta));
}

TEST(ViewingProbes, DepthStepsGrowAsDistanceSquaredOverNear) {
  // The depth scene's labels: a 24-bit step at d = 40 is (40 / 5)^2 = 64 times the step at d = 5.
  const glm::dmat4 p = view::perspective(50, 1, 2, 50);
  EXPECT_NEAR(view::depthResolution(p, 40) / view::depthResolution(p, 5), 64, 0.5);
}

TEST(ViewingProbes, NoFrameNoPicture) {
  // V parallel to N: the camera view draws nothing (GL would draw with a frame made of rounding
  // noise) and names the reason; the outside view still shows the camera.
  ParamList params;
  auto sc = lab::test::makeScene("look_at", params);
  ASSERT_TRUE(sc);
  ASSERT_EQ(params.find("up")->assign("0.5,0.25,0.8"), "");  // N = (5, 2.5, 8) = 10 V
  Frame f;
  f.width = 1000;
  f.height = 600;
  const ff::FrameDesc d = dynamic_cast<kit::KitScene*>(sc.get())->describe(f);
  ASSERT_EQ(d.views.size(), 2u);
  EXPECT_TRUE(d.views[0].draws.empty());
  EXPECT_FALSE(d.views[1].draws.empty());
  bool said = false;
  for (const Label& l : f.labels) said = said || l.text.find("V is parallel to N") != std::string::npos;
  EXPECT_TRUE(said);
}

LAB_LABELS_IN_ROMANIAN_TEST(ViewingProbes)
