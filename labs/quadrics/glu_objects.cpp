// objects, draw_styles — course 8.1.2: GLU's quadric objects and their properties.
//
// Concept: a GLUquadricObj (gluNewQuadric ... gluDeleteQuadric) carries how its objects are
// drawn: gluQuadricDrawStyle (GLU_POINT, GLU_LINE, GLU_SILHOUETTE: lines without the edges
// between coplanar faces, GLU_FILL), gluQuadricNormals (GLU_NONE, GLU_FLAT, GLU_SMOOTH),
// gluQuadricOrientation (GLU_OUTSIDE, GLU_INSIDE: which way the normals point) and
// gluQuadricTexture (texture coordinates). Then gluSphere (radius, slices, stacks),
// gluCylinder (base and top radius: a cone frustum when they differ, height along +z, no caps),
// gluDisk (inner and outer radius, slices, loops) and gluPartialDisk (and start and sweep
// angles, clockwise from +y). Two things the notes write differently: the partial disk is
// gluPartialDisk, not a seven-argument gluDisk, and GLU_OUTSIDE / GLU_INSIDE belong to
// gluQuadricOrientation; gluQuadricNormals takes GLU_NONE, GLU_FLAT or GLU_SMOOTH. The meshes are
// GLU's own (common/math/quadric, proven against libGLU).
// Controls: the panel's draw style, normals, orientation, texture, slices, stacks, loops,
// radii and angles; drag to orbit.
#include "labs/quadrics/quadrics.hpp"
#include "common/ff/procedures.hpp"

namespace quadrics {

namespace gl = lab::ff::gl;
namespace glu = lab::glu;

const std::vector<std::pair<std::string, int>>& styleChoices() {
  static const std::vector<std::pair<std::string, int>> c{
      {"GLU_POINT", glu::Point}, {"GLU_LINE", glu::Line}, {"GLU_SILHOUETTE", glu::Silhouette}, {"GLU_FILL", glu::Fill}};
  return c;
}

// The four objects with shared settings, each in its own view.
struct Objects {
  int slices = 24, stacks = 12, loops = 4;
  float radius = 1, base = 1, top = 0.4f, height = 1.8f, inner = 0.4f, outer = 1, start = 30, sweep = 240;
  lab::QuadricStyle style;
  ff::Quadric make(int kind) const {
    ff::Quadric q;
    q.style = style;
    q.slices = slices;
    q.stacks = kind >= ff::Quadric::Disk ? loops : stacks;
    switch (kind) {
      case ff::Quadric::Sphere: q.kind = ff::Quadric::Sphere; q.radius = radius; break;
      case ff::Quadric::Cylinder: q.kind = ff::Quadric::Cylinder; q.radius = base; q.topRadius = top; q.height = height; break;
      case ff::Quadric::Disk: q.kind = ff::Quadric::Disk; q.innerRadius = inner; q.radius = outer; break;
      default: q.kind = ff::Quadric::PartialDisk; q.innerRadius = inner; q.radius = outer; q.startAngle = start; q.sweepAngle = sweep;
    }
    return q;
  }
};

const char* kCalls[4] = {"gluSphere (q, radius, slices, stacks)", "gluCylinder (q, base, top, height, slices, stacks)",
                         "gluDisk (q, inner, outer, slices, loops)", "gluPartialDisk (q, inner, outer, slices, loops, start, sweep)"};

// One object in the current view: the camera, the light, and the quadric placed so that it sits
// in the middle (the cylinder's axis is +z from its base: it is moved down by half its height).
void place(Builder& b, const ff::Quadric& q, double yaw, double pitch, double aspect, bool lit) {
  quadricCamera(b.view(), yaw, pitch, 5.5, aspect);
  b.view().lightModel.twoSide = false;  // one-sided: GLU_INSIDE shows as the dark side
  b.state = ff::State();
  b.state.depthTest = true;
  b.transform = {ff::rotate(-90, 1, 0, 0)};  // the objects' +z up on the screen
  if (q.kind == ff::Quadric::Cylinder) b.transform.push_back(ff::translate(0, 0, -q.height / 2));
  if (lit) {
    b.state.lighting = true;
    b.state.front.ambient = {0.2f, 0.2f, 0.25f, 1};
    b.state.front.diffuse = {0.35f, 0.6f, 0.95f, 1};
    b.state.front.specular = {0.4f, 0.4f, 0.4f, 1};
    b.state.front.shininess = 30;
    if (q.style.texture) b.state.front.diffuse = {0.9f, 0.9f, 0.9f, 1};  // the texels' own colours, shaded
  } else {
    b.color(0.1f, 0.15f, 0.5f);
  }
  if (q.style.texture) b.state.texture = 0;  // the frame's checker (GL_MODULATE)
  using ff::cNumber;
  // The counts with their nouns (Romanian: "8 felii", "48 de felii").
  const std::string slices = lab::plural("{} slice", "{} slices", q.slices);
  const std::string stacks = lab::plural("{} stack", "{} stacks", q.stacks), loops = lab::plural("{} loop", "{} loops", q.stacks);
  switch (q.kind) {
    case ff::Quadric::Sphere:
      b.commentIfNone(lab::fill(lab::tr("the sphere of radius {}: {} around z, {}"), {cNumber(float(q.radius)), slices, stacks}));
      break;
    case ff::Quadric::Cylinder:
      b.commentIfNone(lab::fill(lab::tr("the cylinder from radius {} at z = 0 to {} at z = {}: {} around z, {}"),
                                {cNumber(float(q.radius)), cNumber(float(q.topRadius)), cNumber(float(q.height)), slices, stacks}));
      break;
    case ff::Quadric::Disk:
      b.commentIfNone(lab::fill(lab::tr("the disk between radii {} and {}: {}, {}"),
                                {cNumber(float(q.innerRadius)), cNumber(float(q.radius)), slices, loops}));
      break;
    default:
      b.commentIfNone(lab::fill(lab::tr("the partial disk from {} degrees (from +y, clockwise), sweeping {}: {}, {}"),
                                {cNumber(float(q.startAngle)), cNumber(float(q.sweepAngle)), slices, loops}));
  }
  b.quadric(q);
  b.transform.clear();
  b.state = ff::State();
}

class ObjectsScene : public KitScene {
public:
  void declare(lab::ParamList& l) override {
    l.choice("draw_style", o_.style.drawStyle, styleChoices(), LAB_TEXT("gluQuadricDrawStyle"));
    l.choice("normals", o_.style.normals, {{"GLU_NONE", glu::None}, {"GLU_FLAT", glu::Flat}, {"GLU_SMOOTH", glu::Smooth}},
             LAB_TEXT("gluQuadricNormals"));
    l.choice("orientation", o_.style.orientation, {{"GLU_OUTSIDE", glu::Outside}, {"GLU_INSIDE", glu::Inside}}, LAB_TEXT("gluQuadricOrientation"));
    l.add("texture", o_.style.texture, "gluQuadricTexture (a checker texture, GL_MODULATE)");
    l.add("slices", o_.slices, 3, 64, "slices (around the axis)");
    l.add("stacks", o_.stacks, 1, 64, "stacks (sphere, cylinder: along the axis)");
    l.add("loops", o_.loops, 1, 32, "loops (disks: rings from inner to outer)");
    l.add("radius", o_.radius, 0.1f, 2, "gluSphere's radius");
    l.add("base", o_.base, 0, 2, "gluCylinder's base radius");
    l.add("top", o_.top, 0, 2, "gluCylinder's top radius (0: a cone)");
    l.add("height", o_.height, 0.1f, 3, "gluCylinder's height");
    l.add("inner", o_.inner, 0, 2, "the disks' inner radius");
    l.add("outer", o_.outer, 0.1f, 2, "the disks' outer radius");
    l.add("start", o_.start, -360, 360, "gluPartialDisk's start angle (degrees, clockwise from +y)");
    l.add("sweep", o_.sweep, -360, 360, "gluPartialDisk's sweep angle (degrees)");
    declareOrbit(l, yaw_, pitch_, LAB_TEXT("the camera's"), 89);
  }
  std::vector<Probe> probes(const lab::Frame&) const override { return {}; }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    if (o_.style.texture) {
      ff::Texture t;
      lab::ff::setChecker(t, 64, 32, 8, {250, 250, 250, 255}, {200, 60, 40, 255});
      t.magFilter = t.minFilter = lab::tex::Nearest;
      t.name = "checker";
      b.frame().textures.push_back(t);
    }
    for (int k = 0; k < 4; ++k) {
      const float x = 500.0f * float(k % 2), y = k < 2 ? 350.0f : 0.0f;
      newView(b, f, x + 5, y + 5, 490, 310);
      b.view().clear = true;
      b.view().clearColor = {0.97f, 0.97f, 0.97f, 1};
      place(b, o_.make(k), yaw_, pitch_, 490.0 / 310.0, o_.style.drawStyle == glu::Fill);
      label(f, x + 10, y + 330, kCalls[k]);
    }
    // What the notes write differently (8.1.2): inside the lower views, clear of their calls above.
    label(f, 12, 298, lab::tr("notes: GLU_OUTSIDE / GLU_INSIDE belong to gluQuadricOrientation, not gluQuadricNormals"), {0.6f, 0.1f, 0.1f, 1});
    label(f, 510, 10, lab::tr("notes: the sector is gluPartialDisk, not a 7-argument gluDisk"), {0.6f, 0.1f, 0.1f, 1});
  }
private:
  Objects o_;
  float yaw_ = 25, pitch_ = 30;
};

LAB_SCENE(ObjectsScene, "objects", "8.1.2", "gluSphere, gluCylinder, gluDisk, gluPartialDisk with the quadric object's draw style, normals, orientation, texture", 1000, 700);

class DrawStyles : public KitScene {
public:
  void declare(lab::ParamList& l) override {
    l.choice("style", style_, styleChoices(), LAB_TEXT("the first row's gluQuadricDrawStyle (the others: GLU_LINE, GLU_POINT)"));
    l.add("slices", o_.slices, 3, 64, "slices");
    l.add("stacks", o_.stacks, 1, 64, "stacks");
    l.add("loops", o_.loops, 1, 32, "loops");
    declareOrbit(l, yaw_, pitch_, LAB_TEXT("the camera's"), 89);
  }
  std::vector<Probe> probes(const lab::Frame&) const override { return {}; }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    const int styles[3] = {style_, glu::Line, glu::Point};
    for (int row = 0; row < 3; ++row) {
      Objects o = o_;
      o.style.drawStyle = styles[row];
      o.style.normals = glu::None;
      std::string name;
      for (const auto& [n, v] : styleChoices())
        if (v == styles[row]) name = n;
      for (int k = 0; k < 4; ++k) {
        const float x = 250.0f * float(k), y = 700.0f - 228.0f * float(row + 1) - 16;
        newView(b, f, x + 3, y + 3, 244, 200);
        b.view().clear = true;
        b.view().clearColor = {0.97f, 0.97f, 0.97f, 1};
        b.comment(lab::fill(lab::tr("{} drawn with {}"), {kCalls[k], name}));
        place(b, o.make(k), yaw_, pitch_, 244.0 / 200.0, styles[row] == glu::Fill);
        label(f, x + 8, y + 210, name, row == 0 ? lab::Color{0.1f, 0.3f, 0.8f, 1} : lab::Color{0, 0, 0, 1});
      }
    }
    const char* names[4] = {"gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk"};
    for (int k = 0; k < 4; ++k) label(f, 250.0f * float(k) + 120, 686, names[k]);
    label(f, 10, 686, "8.1.2", {0.4f, 0.4f, 0.4f, 1});
    label(f, 10, 6, lab::tr("GLU_SILHOUETTE leaves out the edges between coplanar faces: a disk keeps only its circles"), {0.35f, 0.35f, 0.35f, 1});
  }

private:
  Objects o_;
  int style_ = glu::Silhouette;
  float yaw_ = 25, pitch_ = 30;
};

LAB_SCENE(DrawStyles, "draw_styles", "8.1.2", "GLU_SILHOUETTE (or a chosen draw style) against GLU_LINE and GLU_POINT on the four GLU objects", 1000, 700);

}  // namespace quadrics
