// The glossary (issue 32): the notes' Romanian terms, the English ones this suite's code and
// GL's documentation use, the GL names and where each is shown. Each term is one catalogue
// message, "term: what it means", so that the Romanian (po/ro.po's "termen: ce înseamnă") is the
// catalogue's, written once; --glossary prints the table and docs/glosar.md is that output
// (ctest's i18n.glossary fails when it is not, or when a scene named here does not exist).
#include "common/app/glossary.hpp"

#include <algorithm>

#include "common/i18n/i18n.hpp"

namespace lab {

const std::vector<GlossaryEntry>& glossary() {
  static const std::vector<GlossaryEntry> entries = {
      {LAB_TEXT("vertex: a point of a primitive, given by glVertex"), "glVertex*", "primitives intro, vertex_forms, points (2.3.1)"},
      {LAB_TEXT("primitive: what glBegin's mode makes of the vertices (points, lines, triangles, polygons)"),
       "glBegin, glEnd, GL_POINTS .. GL_POLYGON", "primitives points, lines, polygons (2.3)"},
      {LAB_TEXT("supporting line: the whole line a segment lies on"), "-", "primitives geometry (2.1.1)"},
      {LAB_TEXT("turn: the side a polygon bends to at a vertex (the sign of a cross product)"), "-",
       "primitives geometry, nonconvex (2.1.2)"},
      {LAB_TEXT("convex polygon: one that holds the segment between any two of its points (simple, every turn the same way)"), "GL_POLYGON", "primitives nonconvex (2.1.2)"},
      {LAB_TEXT("fan: triangles that share the first vertex"), "GL_TRIANGLE_FAN", "primitives polygons (2.3.4)"},
      {LAB_TEXT("counter-clockwise: the order of a front face's vertices, as GL sees them by default"), "glFrontFace (GL_CCW)",
       "primitives orientation, faces (2.1.3, 2.3.4)"},
      {LAB_TEXT("front / back face: the side a polygon shows, by the order of its vertices"), "GL_FRONT, GL_BACK, glCullFace",
       "primitives faces (2.3.4); lighting two_sided (5.2)"},
      {LAB_TEXT("stipple: the bit pattern a line or a polygon is drawn with"), "glLineStipple, glPolygonStipple",
       "primitives stipple, polygon_stipple (2.3.3, 2.3.4)"},
      {LAB_TEXT("rasterization: choosing the pixels that show a primitive"), "-", "primitives raster (2.2)"},
      {LAB_TEXT("shading model: one colour per primitive, or colours interpolated between its vertices"),
       "glShadeModel (GL_FLAT, GL_SMOOTH)", "primitives shading (2.3.4)"},
      {LAB_TEXT("homogeneous coordinates: a point as four numbers, equal up to a factor"), "glVertex4*, glMultMatrix",
       "transforms homogeneous, projective (3.1, 3.2)"},
      {LAB_TEXT("point at infinity: a homogeneous point with X0 = 0, where parallel lines meet"), "w = 0",
       "transforms homogeneous, projective (3.1, 3.2)"},
      {LAB_TEXT("translation: moving every point by the same vector"), "glTranslatef", "transforms matrices, composition (3.2)"},
      {LAB_TEXT("rotation: turning about an axis through the origin"), "glRotatef", "transforms matrices, quaternions (3.2, 3.3)"},
      {LAB_TEXT("scaling: multiplying each coordinate by its own factor"), "glScalef", "transforms matrices, composition (3.2)"},
      {LAB_TEXT("matrix stack: the saved matrices a hierarchy is drawn with"), "glPushMatrix, glPopMatrix", "transforms hierarchy (3.3)"},
      {LAB_TEXT("quaternion: four numbers q = (s, v); one of norm 1 is a rotation"), "glRotatef, glMultMatrixf", "transforms quaternions (3.3)"},
      {LAB_TEXT("unit vector: a vector of length 1"), "glNormal3f", "viewing look_at (4.1); lighting defaults (5.1)"},
      {LAB_TEXT("observer: where the scene is looked at from"), "gluLookAt", "viewing look_at (4.1)"},
      {LAB_TEXT("projection: mapping the scene onto the projection plane"), "glOrtho, glFrustum, gluPerspective",
       "viewing ortho, oblique, perspective (4.2)"},
      {LAB_TEXT("depth: the distance a fragment is compared by"), "GL_DEPTH_TEST, glDepthFunc, glClearDepth",
       "viewing depth (4.2.3); blending depth_test (6.2)"},
      {LAB_TEXT("light source: a light GL adds to the scene"), "glLightfv, GL_LIGHT0 .. GL_LIGHT7",
       "lighting defaults, positional, spot (5.1, 5.4)"},
      {LAB_TEXT("material: how a surface reflects each kind of light"), "glMaterialfv", "lighting materials, emission (5.3)"},
      {LAB_TEXT("normal: the vector perpendicular to a surface at a point"), "glNormal3f, GL_NORMALIZE",
       "lighting gouraud_phong (5.4); quadrics objects (8.1.2)"},
      {LAB_TEXT("diffuse reflection: light scattered equally in every direction"), "GL_DIFFUSE", "lighting defaults, materials (5.3)"},
      {LAB_TEXT("specular reflection: the highlight, seen near the mirror direction"), "GL_SPECULAR, GL_SHININESS",
       "lighting materials, separate_specular (5.2, 5.3)"},
      {LAB_TEXT("attenuation: light weakening with distance"), "GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION",
       "lighting attenuation (5.4)"},
      {LAB_TEXT("shadows: objects drawn again, flattened onto a plane"), "glMultMatrixf", "lighting shadows (5.5)"},
      {LAB_TEXT("blending: combining a fragment's colour with the colour already in the buffer"),
       "glBlendFunc, glBlendEquation, GL_BLEND", "blending factors, equations, transparency (6.1)"},
      {LAB_TEXT("fog: the colour of distance, mixed into every fragment"), "glFogi, glFogf, GL_FOG", "fog modes, lit_textured (6.3)"},
      {LAB_TEXT("texture: an image laid on a surface"), "glTexImage1D, glTexImage2D, glTexCoord2f",
       "textures texture1d, texture2d (7.2, 7.3)"},
      {LAB_TEXT("texel: one element of a texture"), "GL_NEAREST, GL_LINEAR", "textures filters (7.3.2)"},
      {LAB_TEXT("texture object: a named texture with its own texels and rules"), "glGenTextures, glBindTexture",
       "textures objects (7.3.1)"},
      {LAB_TEXT("texture coordinates: the (s, t) of a vertex in the texture"), "glTexCoord2f", "textures worked_example, affine (7.3.3)"},
      {LAB_TEXT("conic: the curve of a second-degree equation in the plane"), "-", "quadrics conics, canonical (8.1.1)"},
      {LAB_TEXT("imaginary ellipse: the canonical conic with no real point"), "-", "quadrics canonical (8.1.1)"},
      {LAB_TEXT("quadric: the surface of a second-degree equation in space"), "gluNewQuadric, gluSphere, gluCylinder, gluDisk",
       "quadrics table, quadric, objects (8.1)"},
      {LAB_TEXT("Bernstein polynomial: a weight of a Bezier curve's control point"), "-", "bezier bernstein (8.2.1)"},
      {LAB_TEXT("control polygon: the points a Bezier curve is made from"), "glMap1f", "bezier curve, properties (8.2.1)"},
      {LAB_TEXT("control net: the grid of points a Bezier surface is made from"), "glMap2f", "bezier surface, evaluators (8.2.1, 8.2.2)"},
      {LAB_TEXT("evaluator: GL computing a curve or a surface from its control points"), "glMap1f, glMap2f, glEvalCoord1f, glEvalMesh2",
       "bezier evaluators (8.2.2)"},
  };
  return entries;
}

static std::string cell(std::string s) {  // a Markdown table cell: no '|' breaks it
  for (size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\|");
  return s;
}

std::string glossaryMarkdown() {
  struct Row {
    std::string ro, en, meaning, gl, where;
  };
  std::vector<Row> rows;
  for (const GlossaryEntry& e : glossary()) {
    const std::string en = e.term, ro = romanianOf(e.term);
    const size_t ce = en.find(": "), cr = ro.find(": ");
    rows.push_back({ro.substr(0, cr), en.substr(0, ce), (language() == "ro" ? ro.substr(cr + 2) : en.substr(ce + 2)), e.gl, e.where});
  }
  // In the order of the Romanian alphabet's letters as ASCII sorts them, diacritics after their letter.
  const auto key = [](const std::string& s) {
    std::string k;
    for (size_t i = 0; i < s.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(s[i]);
      if (c < 0x80) { k += char(std::tolower(c)); k += '0'; continue; }
      const std::string two = s.substr(i, 2);
      const char base = two == "\xC4\x83" || two == "\xC3\xA2" ? 'a' : two == "\xC3\xAE" ? 'i' : two == "\xC8\x99" ? 's' : two == "\xC8\x9B" ? 't' : 'z';
      k += base;
      k += two == "\xC3\xA2" ? '2' : '1';
      ++i;
    }
    return k;
  };
  std::sort(rows.begin(), rows.end(), [&](const Row& a, const Row& b) { return key(a.ro) < key(b.ro); });
  std::string out = std::string("# ") + tr("Glossary") + "\n\n" +
                    tr("The notes' Romanian terms, the English the code and GL's documentation use, the GL names and where each "
                       "is shown (chapter, scenes, section). Printed by any chapter's --glossary; the Romanian is po/ro.po's.") +
                    "\n\n| " + tr("term (the notes)") + " | " + tr("English") + " | " + tr("what it means") + " | " + tr("GL") + " | " +
                    tr("where") + " |\n|---|---|---|---|---|\n";
  for (const Row& r : rows)
    out += "| **" + cell(r.ro) + "** | " + cell(r.en) + " | " + cell(r.meaning) + " | " + (r.gl == "-" ? "-" : "`" + cell(r.gl) + "`") +
           " | " + cell(r.where) + " |\n";
  return out;
}

}  // namespace lab
