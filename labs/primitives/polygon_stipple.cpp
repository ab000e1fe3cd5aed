// polygon_stipple — course section 2.3.4, "Șablonul de desenare" (a heading only in the notes).
//
// Concept: glPolygonStipple sets a 32x32 bit mask that repeats over the window: a fragment of a
// filled polygon at window pixel (x, y) is drawn only when bit (x mod 32) of row (y mod 32) is
// set. The 128 bytes list the rows bottom first, each row's first byte leftmost, most
// significant bit first. The mask is fixed to the window, not to the polygon.
// Controls: T next pattern, S stipple on/off.
#include "labs/primitives/prim_scene.hpp"

namespace primitives {

class PolygonStipple : public PrimScene<PolygonStippleParams, legacyPolygonStipple> {
public:
  void declare(lab::ParamList& l) override {
    l.choice("pattern", p_.pattern, {{"checker", 0}, {"diagonal", 1}, {"halftone", 2}, {"letter", 3}}, "the 32x32 mask");
    l.add("enabled", p_.enabled, "glEnable(GL_POLYGON_STIPPLE)");
  }
  std::vector<lab::SceneKey> keys() const override { return {{'T', "pattern", "next pattern"}, {'S', "enabled", "stipple on / off"}}; }

  void draw(lab::Frame& f) override {
    auto& st = begin2D(f, 640, 400);
    st.polygonStipple = p_.enabled;
    st.polygonPattern = stipplePattern(p_.pattern);
    const glm::vec4 c1(0.15f, 0.35f, 0.75f, 1), c2(0.8f, 0.3f, 0.1f, 1);
    prim_->draw(Polygon, {V(60, 60, c1), V(280, 60, c1), V(330, 200, c1), V(170, 340, c1), V(30, 210, c1)});
    prim_->rect(360, 60, 600, 340, c2);
    polygonStippleLabels(p_, f);
  }
};

LAB_SCENE(PolygonStipple, "polygon_stipple", "2.3.4", "glPolygonStipple: a 32x32 window-aligned mask and its bit order", 640, 400);

}  // namespace primitives
