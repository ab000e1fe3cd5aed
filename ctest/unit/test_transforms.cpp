// CPU probes of the transforms references: every scene names points that GL draws through its
// own calls (glTranslatef, glRotatef, glMultMatrixf, the matrix stack, glVertex4f at infinity)
// as big markers, and predicts their world position from the course's matrices
// (common/math/projective, common/math/quaternion). The view's projection and viewing matrices
// and the viewport then give the pixel, where the reference must show the marker's colour. A
// prediction made with a deliberately wrong matrix must not find it.
#include <gtest/gtest.h>

#include <cmath>

#include "common/image/image.hpp"
#include "ctest/unit/scene_registry.hpp"
#include "labs/transforms/transforms.hpp"

using namespace lab;

namespace {

using lab::test::makeScene;

struct Case {
  std::unique_ptr<Scene> scene;
  ParamList params;
  Frame frame;
  ff::FrameDesc desc;
  Image reference;
};

// A scene at its default parameters, its frame at the design size, and its committed reference.
std::unique_ptr<Case> load(const std::string& name, const std::vector<std::string>& sets = {}) {
  auto c = std::make_unique<Case>();
  c->scene = makeScene(name, c->params);
  if (!c->scene) return nullptr;
  for (const std::string& kv : sets) EXPECT_EQ(c->params.find(kv.substr(0, kv.find('=')))->assign(kv.substr(kv.find('=') + 1)), "");
  for (const auto& s : sceneRegistry())
    if (s.name == name) { c->frame.width = s.width; c->frame.height = s.height; }
  c->desc = dynamic_cast<transforms::TransformScene*>(c->scene.get())->describe(c->frame);
  EXPECT_TRUE(readImage(std::string(LAB_REFERENCE_DIR) + "/transforms/" + name + ".png", c->reference).ok) << name;
  return c;
}

// Is a pixel of colour `c` (within 10 levels) within 2 pixels of the window point p?
bool found(const Image& img, glm::dvec2 p, const Color& c) {
  const int cx = int(std::floor(p.x)), cy = img.height - 1 - int(std::floor(p.y));
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const int x = cx + dx, y = cy + dy;
      if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
      const uint8_t* px = img.at(x, y);
      bool same = true;
      for (int k = 0; k < 3; ++k) same = same && std::abs(int(px[k]) - int(std::lround(c[size_t(k)] * 255))) <= 10;
      if (same) return true;
    }
  return false;
}

}  // namespace

TEST(TransformsProbes, EveryMarkerIsWhereTheMatricesSendIt) {
  int scenes = 0, probes = 0;
  for (const auto& info : sceneRegistry()) {
    auto c = load(info.name);
    ASSERT_TRUE(c) << info.name;
    if (c->reference.empty()) continue;
    ++scenes;
    const auto* ts = dynamic_cast<transforms::TransformScene*>(c->scene.get());
    for (const transforms::Probe& p : ts->probes(c->frame)) {
      ASSERT_LT(p.view, c->desc.views.size()) << info.name;
      const glm::dvec2 w = transforms::windowOf(c->desc.views[p.view], p.world);
      EXPECT_TRUE(found(c->reference, w, p.color))
          << info.name << ": " << p.what << " predicted at (" << w.x << ", " << w.y << ") is not in the reference";
      ++probes;
    }
  }
  EXPECT_EQ(scenes, 6);
  EXPECT_GE(probes, 20);
}

TEST(TransformsProbes, WrongMatricesAreNotFound) {
  // 3.4.4: scale-then-translate where translate-then-scale was drawn (the order swapped).
  auto c = load("composition");
  ASSERT_TRUE(c);
  const glm::dmat4 T = proj::translation({2, 3, 1}), S = proj::scaling({-1, 3, 5});
  const glm::dvec4 p(1, 1, 1, 1);
  EXPECT_TRUE(found(c->reference, transforms::windowOf(c->desc.views[0], T * S * p), transforms::kMagenta));
  EXPECT_FALSE(found(c->reference, transforms::windowOf(c->desc.views[0], S * T * p), transforms::kMagenta));
  // Example 3.2's A transposed (rows read as columns) sends P elsewhere.
  auto q = load("projective");
  ASSERT_TRUE(q);
  const glm::dmat4 A = glm::transpose(glm::dmat4(1, 2, 0, 1, 0, 1, 3, -1, 1, 0, 0, -1, 1, 1, -1, 2));  // rows, as the notes print
  EXPECT_TRUE(found(q->reference, transforms::windowOf(q->desc.views[1], A * p), transforms::kMagenta));
  EXPECT_FALSE(found(q->reference, transforms::windowOf(q->desc.views[1], glm::transpose(A) * p), transforms::kMagenta));
  // A rotation about the wrong axis: Ox1 instead of (1, 1, 0).
  auto m = load("matrices");
  ASSERT_TRUE(m);
  EXPECT_TRUE(found(m->reference, transforms::windowOf(m->desc.views[0], proj::rotation(60, {1, 1, 0}) * p), transforms::kMagenta));
  EXPECT_FALSE(found(m->reference, transforms::windowOf(m->desc.views[0], proj::rotationX(60) * p), transforms::kMagenta));
}

TEST(TransformsProbes, PointsAtInfinityLandOnTheVanishingPoint) {
  // 3.1: a long rail's far end approaches the vanishing point of [d, 0]: at distance s the
  // pixel converges to the point at infinity's.
  auto c = load("homogeneous");
  ASSERT_TRUE(c);
  const double a = glm::radians(75.0);
  const glm::dvec3 d(std::cos(a), 0, -std::sin(a));
  const glm::dvec2 inf = transforms::windowOf(c->desc.views[0], glm::dvec4(d, 0));
  double last = 1e9;
  for (double s : {10.0, 100.0, 1000.0, 10000.0, 100000.0}) {
    const double gap = glm::length(transforms::windowOf(c->desc.views[0], glm::dvec4(s * d, 1)) - inf);
    EXPECT_LT(gap, last);
    last = gap;
  }
  EXPECT_LT(last, 0.05);  // about 1800 / s pixels
}
