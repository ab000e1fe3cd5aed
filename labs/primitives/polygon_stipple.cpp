// polygon_stipple — course section 2.3.4, "Șablonul de desenare" (a heading only in the notes).
//
// Concept: glPolygonStipple sets a 32x32 bit mask that repeats over the window: a fragment of a
// filled polygon at window pixel (x, y) is drawn only when bit (x mod 32) of row (y mod 32) is
// set. The 128 bytes list the rows bottom first, each row's first byte leftmost, most
// significant bit first. The mask is fixed to the window, not to the polygon.
// Controls: T next pattern, S stipple on/off.
#include "labs/primitives/primitives.hpp"

namespace primitives {

class PolygonStipple : public lab::kit::KitScene {
public:
  PolygonStipple() : KitScene(Flat) {}
  void declare(lab::ParamList& l) override {
    l.choice("pattern", p_.pattern, {{"checker", 0}, {"diagonal", 1}, {"halftone", 2}, {"letter", 3}}, LAB_TEXT("the 32x32 mask"));
    l.add("enabled", p_.enabled, "glEnable(GL_POLYGON_STIPPLE)");
  }
  std::vector<lab::SceneKey> keys() const override { return {{'T', "pattern", LAB_TEXT("next pattern")}, {'S', "enabled", LAB_TEXT("stipple on / off")}}; }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    ortho2D(b, 640, 400);
    b.state.polygonPattern = stipplePattern(p_.pattern);
    b.state.polygonStipple = p_.enabled;
    b.color(0.15f, 0.35f, 0.75f);
    b.comment(lab::tr("a pentagon, filled through the 32 x 32 stipple pattern when it is on"));
    b.begin(gl::Polygon);
    b.vertex2i(60, 60); b.vertex2i(280, 60); b.vertex2i(330, 200); b.vertex2i(170, 340); b.vertex2i(30, 210);
    b.end();
    b.color(0.8f, 0.3f, 0.1f);
    b.comment(lab::tr("a rectangle (glRecti): the same pattern, fixed to the window, not to the shape"));
    b.recti(360, 60, 600, 340);
    labels(f);
  }

private:
  // The scene's text, in design units.
  void labels(lab::Frame& f) const {
    label(f, 20, 6, lab::tr(kGlEndNote), {0.6f, 0.1f, 0.1f, 1});
    const char* names[4] = {LAB_TEXT("checker"), LAB_TEXT("diagonal"), LAB_TEXT("halftone"), LAB_TEXT("letter F")};
    label(f, 20, 375, lab::fill(p_.enabled ? lab::tr("glPolygonStipple({}): a 32x32 mask fixed to the window, enabled")
                                           : lab::tr("glPolygonStipple({}): a 32x32 mask fixed to the window, disabled"),
                                {lab::tr(names[p_.pattern % 4])}));
    label(f, 20, 20, lab::tr("first byte = bottom row, most significant bit = leftmost pixel"));
  }

  PolygonStippleParams p_;
};

LAB_SCENE(PolygonStipple, "polygon_stipple", "2.3.4", "glPolygonStipple: a 32x32 window-aligned mask and its bit order", 640, 400);

}  // namespace primitives
