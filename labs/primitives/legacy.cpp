// The legacy twins: the course's own fixed-function code for every scene of the chapter, drawn
// in an OSMesa compatibility context. This is the oracle that proves the shaders reproduce
// OpenGL's definitions, and the code a student sees in the notes. No glad here: <GL/gl.h>.
#include <GL/gl.h>
#include <GL/glu.h>

#include "labs/primitives/scenes.hpp"

namespace primitives {

// 1.1 — init() and desen() of the course's first program, as printed.
void legacyIntro(const IntroParams& p, lab::Frame& f) {
  glViewport(0, 0, f.width, f.height);
  glClearColor(1.0, 1.0, 1.0, 0.0);  // init
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 1200.0, 0.0, 700.0);
  glClear(GL_COLOR_BUFFER_BIT);      // main() wrote glClearColor(GL_COLOR_BUFFER_BIT)
  glPointSize(p.pointSize);

  glColor3f(0.0, 0.0, 1.0);  // desen: the points, blue
  glBegin(GL_POINTS);
  glVertex2i(20, 20);
  glVertex2i(21, 21);
  glVertex2i(22, 22);
  glVertex2i(23, 23);
  glVertex2i(24, 24);
  glVertex2i(27, 27);
  glVertex2i(100, 100);
  glEnd();
  glColor3f(1.0, 0.0, 0.0);  // the line strip, red
  glBegin(GL_LINE_STRIP);
  glVertex2i(0, 0);
  glVertex2i(200, 100);
  glVertex2i(300, 120);
  glVertex2i(255, 290);
  glEnd();
  glColor3f(0.0, 1.0, 0.0);  // the separate segments, green
  glBegin(GL_LINES);
  glVertex2i(400, 400);
  glVertex2i(600, 500);
  glVertex2i(700, 520);
  glVertex2i(655, 690);
  glEnd();
  glFlush();
}

}  // namespace primitives

#include <algorithm>
#include <cmath>

#include "common/assembly.hpp"
#include "common/geometry.hpp"

namespace primitives {

// Every twin below starts like the course's init(): a viewport over the window and
// gluOrtho2D over the scene's design size, a white background.
static void begin2D(const lab::Frame& f, double w, double h) {
  glViewport(0, 0, f.width, f.height);
  glClearColor(1.0, 1.0, 1.0, 1.0);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, w, 0.0, h);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

// 2.3.2 — Example 2.2, both forms, and glPointSize.
void legacyPoints(const PointsParams& p, lab::Frame& f) {
  begin2D(f, 640, 360);
  glPointSize(p.pointSize);
  glColor3f(0.0, 0.0, 0.0);
  if (!p.vectorForm) {  // I.
    glBegin(GL_POINTS);
    glVertex2i(150, 100);
    glVertex2i(170, 80);
    glVertex2i(190, 150);
    glEnd();
  } else {  // II.
    int p1[] = {150, 100};
    int p2[] = {170, 80};
    int p3[] = {190, 150};
    glBegin(GL_POINTS);
    glVertex2iv(p1);
    glVertex2iv(p2);
    glVertex2iv(p3);
    glEnd();
  }
  glColor3f(0.0, 0.0, 1.0);
  for (int i = 1; i <= 10; ++i) {
    glPointSize(GLfloat(i));
    glBegin(GL_POINTS);
    glVertex2i(200 + 40 * i, 220);
    glEnd();
  }
  pointsLabels(p, f);
}

// 2.3.3 — the same vertices as GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP.
void legacyLines(const LinesParams& p, lab::Frame& f) {
  begin2D(f, 900, 400);
  glLineWidth(p.width);
  glShadeModel(GLenum(p.shade));
  const GLenum modes[3] = {GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP};
  for (int panel = 0; panel < 3; ++panel) {
    const int ox = 10 + 300 * panel, oy = 60;
    glBegin(modes[panel]);
    for (int i = 0; i < p.vertices; ++i) {
      glColor3f(kLineColors[i][0], kLineColors[i][1], kLineColors[i][2]);
      glVertex2i(ox + kLineVertices[i].x, oy + kLineVertices[i].y);
    }
    glEnd();
    glPointSize(5);
    glColor3f(0.45f, 0.45f, 0.45f);
    glBegin(GL_POINTS);
    for (int i = 0; i < p.vertices; ++i) glVertex2i(ox + kLineVertices[i].x, oy + kLineVertices[i].y);
    glEnd();
  }
  linesLabels(p, f);
}

// 2.3.3 — glLineStipple(factor, pattern) on a strip and on separate segments.
void legacyStipple(const StippleParams& p, lab::Frame& f) {
  begin2D(f, 800, 420);
  glLineWidth(p.width);
  glEnable(GL_LINE_STIPPLE);
  glColor3f(0.1f, 0.1f, 0.5f);
  for (int r = 0; r < 6; ++r) {
    const int factor = r == 5 ? p.factor : kStippleRows[r].factor;
    const GLushort pattern = GLushort(r == 5 ? p.pattern : kStippleRows[r].pattern);
    glLineStipple(factor, pattern);
    const float y = 350.0f - 62.0f * float(r);
    glBegin(GL_LINE_STRIP);
    glVertex2f(330, y);
    glVertex2f(410, y);
    glVertex2f(460, y - 25);
    glVertex2f(540, y - 25);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(570, y);
    glVertex2f(650, y);
    glVertex2f(650, y);
    glVertex2f(700, y - 25);
    glVertex2f(700, y - 25);
    glVertex2f(780, y - 25);
    glEnd();
  }
  glDisable(GL_LINE_STIPPLE);
  stippleLabels(p, f);
}

// 2.3.3 / 2.3.4 — glShadeModel on a line strip, a triangle strip, quads and a polygon.
void legacyShading(const ShadingParams& p, lab::Frame& f) {
  begin2D(f, 900, 360);
  glShadeModel(GLenum(p.shade));
  glLineWidth(3);
  auto R = [] { glColor3f(1, 0, 0); };
  auto G = [] { glColor3f(0, 0.75f, 0); };
  auto B = [] { glColor3f(0, 0, 1); };
  auto Y = [] { glColor3f(0.95f, 0.8f, 0); };
  auto M = [] { glColor3f(0.8f, 0, 0.8f); };
  auto C = [] { glColor3f(0, 0.7f, 0.8f); };
  glBegin(GL_LINE_STRIP);
  R(); glVertex2i(20, 80); G(); glVertex2i(80, 280); B(); glVertex2i(140, 80); Y(); glVertex2i(200, 280);
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  R(); glVertex2i(240, 80); G(); glVertex2i(240, 280); B(); glVertex2i(320, 80);
  Y(); glVertex2i(320, 280); M(); glVertex2i(400, 80); C(); glVertex2i(400, 280);
  glEnd();
  glBegin(GL_QUADS);
  R(); glVertex2i(460, 80); G(); glVertex2i(560, 80); B(); glVertex2i(560, 180); Y(); glVertex2i(460, 180);
  M(); glVertex2i(470, 200); C(); glVertex2i(570, 200); R(); glVertex2i(570, 290); G(); glVertex2i(470, 290);
  glEnd();
  glBegin(GL_POLYGON);
  R(); glVertex2i(720, 70); G(); glVertex2i(840, 130); B(); glVertex2i(850, 240); Y(); glVertex2i(740, 300);
  M(); glVertex2i(660, 190);
  glEnd();
  shadingLabels(p, f);
}

// 2.3.4 — every polygon primitive, flat shaded so each primitive shows in its own colour.
void legacyPolygons(const PolygonsParams& p, lab::Frame& f) {
  static const GLfloat palette[6][3] = {{0.85f, 0.2f, 0.2f}, {0.2f, 0.6f, 0.9f}, {0.3f, 0.75f, 0.3f},
                                        {0.95f, 0.7f, 0.1f}, {0.6f, 0.35f, 0.8f}, {0.1f, 0.7f, 0.7f}};
  begin2D(f, 1010, 520);
  glShadeModel(GL_FLAT);
  glPolygonMode(GL_FRONT_AND_BACK, GLenum(p.mode));
  glPointSize(5);
  for (const auto& panel : kPolyPanels) {
    if (panel.mode == -1) {
      glColor3fv(palette[3]);
      glRecti(panel.x + 40, panel.y + 40, panel.x + 200, panel.y + 160);
      continue;
    }
    if (panel.mode < 0) continue;
    auto v = polygonVertices(panel.mode, p.extra, panel.x, panel.y);
    const int n = int(v.size());
    // Vertex i gets colour k when it is the provoking vertex of primitive k.
    std::vector<int> colour(size_t(n), 0);
    const auto count = lab::countPrimitives(unsigned(panel.mode), n);
    for (int k = 0; k < count.polygons; ++k) colour[size_t(lab::provokingVertex(unsigned(panel.mode), k, n))] = k % 6;
    glBegin(GLenum(panel.mode));
    for (int i = 0; i < n; ++i) {
      glColor3fv(palette[colour[size_t(i)]]);
      glVertex2i(v[size_t(i)].x, v[size_t(i)].y);
    }
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glColor3f(0.25f, 0.25f, 0.25f);
    glBegin(GL_POINTS);
    for (const auto& q : v) glVertex2i(q.x, q.y);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GLenum(p.mode));
  }
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  polygonsLabels(p, f);
}

// 2.3.4 — glPolygonMode per face, glFrontFace, glCullFace.
void legacyFaces(const FacesParams& p, lab::Frame& f) {
  begin2D(f, 800, 400);
  glPolygonMode(GL_FRONT, GLenum(p.frontMode));
  glPolygonMode(GL_BACK, GLenum(p.backMode));
  glFrontFace(GLenum(p.frontFace));
  if (p.cull) {
    glEnable(GL_CULL_FACE);
    glCullFace(GLenum(p.cullFace));
  }
  glLineWidth(2);
  glPointSize(6);
  glColor3f(0.2f, 0.45f, 0.85f);
  glBegin(GL_POLYGON);  // counter-clockwise
  glVertex2i(60, 100); glVertex2i(300, 100); glVertex2i(300, 330); glVertex2i(60, 330);
  glEnd();
  glColor3f(0.85f, 0.35f, 0.2f);
  glBegin(GL_TRIANGLES);
  glVertex2i(120, 150); glVertex2i(250, 150); glVertex2i(185, 280);
  glEnd();
  glColor3f(0.2f, 0.45f, 0.85f);
  glBegin(GL_POLYGON);  // clockwise
  glVertex2i(460, 100); glVertex2i(460, 330); glVertex2i(700, 330); glVertex2i(700, 100);
  glEnd();
  glColor3f(0.85f, 0.35f, 0.2f);
  glBegin(GL_TRIANGLES);
  glVertex2i(520, 150); glVertex2i(585, 280); glVertex2i(650, 150);
  glEnd();
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);  // "revenirea la aceasta trebuie precizată în mod explicit"
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  facesLabels(p, f);
}

// 2.3.4 — glPolygonStipple.
void legacyPolygonStipple(const PolygonStippleParams& p, lab::Frame& f) {
  begin2D(f, 640, 400);
  const auto mask = stipplePattern(p.pattern);
  glPolygonStipple(mask.data());
  if (p.enabled) glEnable(GL_POLYGON_STIPPLE);
  glColor3f(0.15f, 0.35f, 0.75f);
  glBegin(GL_POLYGON);
  glVertex2i(60, 60); glVertex2i(280, 60); glVertex2i(330, 200); glVertex2i(170, 340); glVertex2i(30, 210);
  glEnd();
  glColor3f(0.8f, 0.3f, 0.1f);
  glRecti(360, 60, 600, 340);
  glDisable(GL_POLYGON_STIPPLE);
  polygonStippleLabels(p, f);
}

// 2.1.1 / 2.1.2 — segments, their supporting lines, the common point; exercise 2.4.5's turns.
void legacyGeometry(const GeometryParams& p, lab::Frame& f) {
  using namespace lab::geo;
  begin2D(f, 1010, 500);
  for (int i = 0; i < 4; ++i) {
    const auto& c = kSegmentCases[i];
    const double ox = 10.0 + 200.0 * i + 20, oy = 290, s = 18;
    auto vtx = [&](double x, double y) { glVertex2f(GLfloat(ox + x * s), GLfloat(oy + y * s)); };
    if (p.showLines) {
      glColor3f(0.85f, 0.85f, 0.85f);
      auto ext = [&](const double* a, const double* b) {
        V2 d = glm::normalize(V2(b[0] - a[0], b[1] - a[1]));
        glBegin(GL_LINES);
        vtx(a[0] - 3 * d.x, a[1] - 3 * d.y);
        vtx(a[0], a[1]);
        vtx(b[0], b[1]);
        vtx(b[0] + 3 * d.x, b[1] + 3 * d.y);
        glEnd();
      };
      ext(c.a, c.b);
      ext(c.c, c.d);
    }
    glLineWidth(3);
    glColor3f(0.1f, 0.3f, 0.9f);
    glBegin(GL_LINES); vtx(c.a[0], c.a[1]); vtx(c.b[0], c.b[1]); glEnd();
    glLineWidth(1);
    glColor3f(0.9f, 0.4f, 0.1f);
    glBegin(GL_LINES); vtx(c.c[0], c.c[1]); vtx(c.d[0], c.d[1]); glEnd();
    Intersection r = intersect2d({c.a[0], c.a[1]}, {c.b[0], c.b[1]}, {c.c[0], c.c[1]}, {c.d[0], c.d[1]});
    if (r.relation == Relation::CollinearOverlap) {
      glLineWidth(5);
      glColor3f(0.8f, 0, 0.6f);
      glBegin(GL_LINES); vtx(r.overlapFrom.x, r.overlapFrom.y); vtx(r.overlapTo.x, r.overlapTo.y); glEnd();
      glLineWidth(1);
    } else if (r.intersects) {
      glPointSize(9);
      glColor3f(0.8f, 0, 0.6f);
      glBegin(GL_POINTS); vtx(r.point.x, r.point.y); glEnd();
    }
    glPointSize(5);
    glBegin(GL_POINTS);
    glColor3f(0.1f, 0.3f, 0.9f); vtx(c.a[0], c.a[1]); vtx(c.b[0], c.b[1]);
    glColor3f(0.9f, 0.4f, 0.1f); vtx(c.c[0], c.c[1]); vtx(c.d[0], c.d[1]);
    glEnd();
  }
  std::vector<V2> poly;
  for (const auto& q : kTurnPolygon) poly.push_back({q[0], q[1]});
  auto t = turns(poly);
  glLineWidth(2);
  glColor3f(0.2f, 0.2f, 0.2f);
  glBegin(GL_LINE_LOOP);
  for (const auto& q : poly) glVertex2f(GLfloat(840 + q.x * 18), GLfloat(270 + q.y * 20));
  glEnd();
  glPointSize(9);
  glBegin(GL_POINTS);
  for (size_t i = 0; i < poly.size(); ++i) {
    if (t[i] == Turn::Left) glColor3f(0, 0.65f, 0);
    else glColor3f(0.9f, 0, 0);
    glVertex2f(GLfloat(840 + poly[i].x * 18), GLfloat(270 + poly[i].y * 20));
  }
  glEnd();
  glLineWidth(1);
  geometryLabels(p, f);
}

// 2.1.3 — front faces filled, back faces outlined.
void legacyOrientation(const OrientationParams& p, lab::Frame& f) {
  begin2D(f, 800, 400);
  glPolygonMode(GL_FRONT, GL_FILL);
  glPolygonMode(GL_BACK, GL_LINE);
  glLineWidth(2);
  glColor3f(0.25f, 0.5f, 0.85f);
  glBegin(GL_POLYGON);  // A1 A2 A3 A4 (or reversed)
  if (!p.reversed) { glVertex2i(310, 310); glVertex2i(90, 310); glVertex2i(90, 90); glVertex2i(310, 90); }
  else { glVertex2i(310, 90); glVertex2i(90, 90); glVertex2i(90, 310); glVertex2i(310, 310); }
  glEnd();
  glColor3f(0.85f, 0.45f, 0.15f);
  glBegin(GL_TRIANGLES);  // A B C (or A C B)
  glVertex2i(560, 170);
  if (!p.reversed) { glVertex2i(710, 200); glVertex2i(460, 320); }
  else { glVertex2i(460, 320); glVertex2i(710, 200); }
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glPointSize(7);
  glColor3f(0, 0, 0);
  glBegin(GL_POINTS); glVertex2i(410, 140); glEnd();
  glLineWidth(1);
  orientationLabels(p, f);
}

// 2.2 — the selected pixels as glRect cells, the grid, the ideal segment.
void legacyRaster(const RasterParams& p, lab::Frame& f) {
  begin2D(f, f.width, f.height);
  const GridView g = rasterGrid(p, f.width, f.height);
  auto cx = [&](int x) { return GLfloat(g.originX + x * g.cell); };
  auto cy = [&](int y) { return GLfloat(g.originY + y * g.cell); };
  glColor3f(0.95f, 0.25f, 0.2f);
  for (const auto& px : rasterPixels(p)) glRectf(cx(px.x), cy(px.y), cx(px.x) + GLfloat(g.cell), cy(px.y) + GLfloat(g.cell));
  glColor3f(0.75f, 0.75f, 0.75f);
  glBegin(GL_LINES);
  for (int i = 0; i <= g.cols; ++i) {
    glVertex2f(cx(g.firstX + i) + 0.5f, cy(g.firstY));
    glVertex2f(cx(g.firstX + i) + 0.5f, cy(g.firstY + g.rows));
  }
  for (int j = 0; j <= g.rows; ++j) {
    glVertex2f(cx(g.firstX), cy(g.firstY + j) + 0.5f);
    glVertex2f(cx(g.firstX + g.cols), cy(g.firstY + j) + 0.5f);
  }
  glEnd();
  glColor3f(0, 0, 0);
  glLineWidth(2);
  const GLfloat h = GLfloat(g.cell) * 0.5f;
  if (p.circle) {
    glBegin(GL_LINE_LOOP);
    for (int k = 0; k < 96; ++k) {
      double a = 2 * M_PI * k / 96;
      glVertex2f(cx(0) + h + GLfloat(p.radius * std::cos(a)) * GLfloat(g.cell), cy(0) + h + GLfloat(p.radius * std::sin(a)) * GLfloat(g.cell));
    }
    glEnd();
  } else {
    glBegin(GL_LINES);
    glVertex2f(cx(p.x0) + h, cy(p.y0) + h);
    glVertex2f(cx(p.x1) + h, cy(p.y1) + h);
    glEnd();
  }
  glLineWidth(1);
  rasterLabels(p, f);
}

}  // namespace primitives
