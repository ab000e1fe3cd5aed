// Proves common/quadric against GLU itself: this program defines glBegin, glEnd, glNormal3f,
// glTexCoord2f and glVertex3f, and is linked with exported symbols (-rdynamic), so libGLU's calls
// land here with no GL context at all. Every primitive, vertex, normal and texture coordinate
// must match, for every draw style, normal mode, orientation and texture flag.
#include <GL/glu.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/math/quadric.hpp"

using namespace lab;

namespace {
QuadricMesh g_captured;
glm::vec3 g_normal{0, 0, 1};
glm::vec2 g_tex{0, 0};
}  // namespace

extern "C" {
void glBegin(GLenum mode) { g_captured.push_back({mode, {}}); }
void glEnd() {}
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { g_normal = {x, y, z}; }
void glTexCoord2f(GLfloat s, GLfloat t) { g_tex = {s, t}; }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { g_captured.back().vertices.push_back({{x, y, z}, g_normal, g_tex}); }
}

namespace {

struct Case {
  int style, normals, orientation;
  bool texture;
};

std::vector<Case> allCases() {
  std::vector<Case> v;
  for (int s : {glu::Fill, glu::Line, glu::Silhouette, glu::Point})
    for (int n : {glu::Smooth, glu::Flat, glu::None})
      for (int o : {glu::Outside, glu::Inside})
        for (bool t : {false, true}) v.push_back({s, n, o, t});
  return v;
}

GLUquadric* configure(const Case& c) {
  GLUquadric* q = gluNewQuadric();
  gluQuadricDrawStyle(q, GLenum(c.style));
  gluQuadricNormals(q, GLenum(c.normals));
  gluQuadricOrientation(q, GLenum(c.orientation));
  gluQuadricTexture(q, c.texture ? GL_TRUE : GL_FALSE);
  return q;
}

template <class Glu, class Ours> void compare(const char* what, Glu glu, Ours ours) {
  for (const Case& c : allCases()) {
    g_captured.clear();
    g_normal = {0, 0, 1};
    g_tex = {0, 0};
    GLUquadric* q = configure(c);
    glu(q);
    gluDeleteQuadric(q);
    QuadricMesh mine = ours(QuadricStyle{c.style, c.normals, c.orientation, c.texture});
    SCOPED_TRACE(std::string(what) + " style " + std::to_string(c.style) + " normals " + std::to_string(c.normals) +
                 " orientation " + std::to_string(c.orientation) + " texture " + std::to_string(c.texture));
    ASSERT_EQ(mine.size(), g_captured.size());
    // GLU fills its per-vertex normal caches for GLU_FLAT only when the style is GLU_LINE, yet
    // GLU_POINT and GLU_SILHOUETTE read them: those normals are whatever was on GLU's stack, so
    // they are not compared (ours are defined: the smooth normals, or zero).
    const bool normalsDefined =
        c.normals != glu::None && !(c.normals == glu::Flat && (c.style == glu::Point || c.style == glu::Silhouette));
    for (size_t p = 0; p < mine.size(); ++p) {
      ASSERT_EQ(mine[p].mode, g_captured[p].mode) << "primitive " << p;
      ASSERT_EQ(mine[p].vertices.size(), g_captured[p].vertices.size()) << "primitive " << p;
      for (size_t k = 0; k < mine[p].vertices.size(); ++k) {
        const auto &a = mine[p].vertices[k], &b = g_captured[p].vertices[k];
        ASSERT_EQ(a.position, b.position) << "primitive " << p << " vertex " << k;
        if (normalsDefined) ASSERT_EQ(a.normal, b.normal) << "primitive " << p << " vertex " << k;
        if (c.texture) ASSERT_EQ(a.texcoord, b.texcoord) << "primitive " << p << " vertex " << k;
      }
    }
  }
}

}  // namespace

TEST(GluQuadrics, Sphere) {
  for (auto [sl, st] : {std::pair{12, 8}, {16, 16}, {5, 3}, {3, 2}, {32, 1}})
    compare("sphere", [&](GLUquadric* q) { gluSphere(q, 1.5, sl, st); },
            [&](const QuadricStyle& s) { return sphere(s, 1.5, sl, st); });
}

TEST(GluQuadrics, Cylinder) {
  for (auto [sl, st] : {std::pair{12, 4}, {7, 1}, {30, 3}}) {
    compare("cylinder", [&](GLUquadric* q) { gluCylinder(q, 1.0, 0.5, 2.0, sl, st); },
            [&](const QuadricStyle& s) { return cylinder(s, 1.0, 0.5, 2.0, sl, st); });
    compare("cone", [&](GLUquadric* q) { gluCylinder(q, 0.8, 0.0, 1.3, sl, st); },
            [&](const QuadricStyle& s) { return cylinder(s, 0.8, 0.0, 1.3, sl, st); });
  }
}

TEST(GluQuadrics, Disk) {
  for (auto [sl, lo] : {std::pair{12, 3}, {5, 1}, {20, 4}}) {
    compare("disk", [&](GLUquadric* q) { gluDisk(q, 0.0, 1.0, sl, lo); },
            [&](const QuadricStyle& s) { return disk(s, 0.0, 1.0, sl, lo); });
    compare("annulus", [&](GLUquadric* q) { gluDisk(q, 0.4, 1.2, sl, lo); },
            [&](const QuadricStyle& s) { return disk(s, 0.4, 1.2, sl, lo); });
    compare("ring of zero width", [&](GLUquadric* q) { gluDisk(q, 1.0, 1.0, sl, lo); },
            [&](const QuadricStyle& s) { return disk(s, 1.0, 1.0, sl, lo); });
  }
}

TEST(GluQuadrics, PartialDisk) {
  for (auto [start, sweep] : {std::pair{30.0, 120.0}, {0.0, 360.0}, {90.0, -45.0}, {10.0, 400.0}}) {
    compare("partial disk", [&](GLUquadric* q) { gluPartialDisk(q, 0.3, 1.0, 10, 3, start, sweep); },
            [&](const QuadricStyle& s) { return partialDisk(s, 0.3, 1.0, 10, 3, start, sweep); });
    compare("partial disk from the centre", [&](GLUquadric* q) { gluPartialDisk(q, 0.0, 1.0, 10, 2, start, sweep); },
            [&](const QuadricStyle& s) { return partialDisk(s, 0.0, 1.0, 10, 2, start, sweep); });
  }
}

TEST(GluQuadrics, InvalidArgumentsDrawNothing) {
  GLUquadric* q = gluNewQuadric();
  g_captured.clear();
  gluSphere(q, 1.0, 1, 4);  // fewer than 2 slices
  gluCylinder(q, -1.0, 1.0, 1.0, 8, 2);
  gluDisk(q, 2.0, 1.0, 8, 2);  // inner > outer
  gluDeleteQuadric(q);
  EXPECT_TRUE(g_captured.empty());
  EXPECT_TRUE(sphere({}, 1.0, 1, 4).empty());
  EXPECT_TRUE(cylinder({}, -1.0, 1.0, 1.0, 8, 2).empty());
  EXPECT_TRUE(disk({}, 2.0, 1.0, 8, 2).empty());
}

TEST(Quadrics, TrianglesOfASphereFaceOutward) {
  auto tris = triangles(sphere({}, 1.0, 16, 8));
  ASSERT_EQ(tris.size() % 3, 0u);
  int outward = 0, total = 0;
  for (size_t i = 0; i < tris.size(); i += 3) {
    glm::vec3 n = glm::cross(tris[i + 1].position - tris[i].position, tris[i + 2].position - tris[i].position);
    if (glm::length(n) < 1e-6f) continue;  // the degenerate half of a pole quad
    ++total;
    outward += glm::dot(n, tris[i].position + tris[i + 1].position + tris[i + 2].position) > 0;
  }
  EXPECT_EQ(outward, total);
}
