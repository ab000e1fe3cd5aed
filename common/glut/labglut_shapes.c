/* labglut's solids: the freeglut shapes a student's program may draw, with freeglut's sizes,
 * placements and normals, so that `labgrade run` draws what the student saw in a freeglut window
 * (ctest/run/freeglut_shapes.sh compares the two pictures under Xvfb).
 *
 *   glutSolid|Wire Cube, Sphere, Cone
 *   glutSolidTorus / glutWireTorus         the torus around the z axis, tube radius r, centre circle R
 *   glutSolid|Wire Tetrahedron, Octahedron, Icosahedron (radius 1), Dodecahedron (radius sqrt 3),
 *                 RhombicDodecahedron      (its 14 vertices at distance 1 or sqrt(3) / 2)
 *   glutSolidCylinder / glutWireCylinder   z = 0 to z = height, closed at both ends (freeglut 3.x)
 *
 * Round shapes are sampled where freeglut samples them and drawn in the same strips, so that
 * smooth shading interpolates across the same triangles; the polyhedra keep freeglut's face order
 * (below). */
#include <GL/freeglut.h>
#include <math.h>
#include <stdlib.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- the circle freeglut samples its round shapes on ---------------------------------------------
 * Sample i of n around a circle (half a circle for the sphere's stacks), in single precision as
 * freeglut computes it; a negative n walks the circle clockwise. Sample 0 is exactly (1, 0), and
 * sample |n| closes the circle (or ends the half circle at (-1, 0)). */
static void circle(int n, int half, int i, GLfloat* s, GLfloat* c) {
  const int size = abs(n);
  const GLfloat angle = (half ? 1 : 2) * (GLfloat)M_PI / (GLfloat)(n == 0 ? 1 : n);
  if (i == 0 || (i == size && !half)) {
    *s = 0, *c = 1;
  } else if (i == size) {
    *s = 0, *c = -1;
  } else {
    *s = (GLfloat)sin(angle * i);
    *c = (GLfloat)cos(angle * i);
  }
}

static void vertex(const GLfloat n[3], const GLfloat p[3]) {
  glNormal3fv(n);
  glVertex3fv(p);
}

/* ---- the sphere: stacks from the north pole (z = radius) to the south, slices clockwise --------- */
static void sphere_point(double radius, int slices, int stacks, int i, int j, GLfloat p[3], GLfloat n[3]) {
  GLfloat s1, c1, s2, c2;
  const GLfloat r = (GLfloat)radius;
  circle(-slices, 0, j % slices, &s1, &c1);
  circle(stacks, 1, i, &s2, &c2);
  n[0] = c1 * s2, n[1] = s1 * s2, n[2] = c2;
  if (i == 0 || i == stacks) n[0] = n[1] = 0, n[2] = i ? -1.f : 1.f; /* the poles */
  p[0] = n[0] * r, p[1] = n[1] * r, p[2] = n[2] * r;
}

static void sphere(double radius, int slices, int stacks, int wire) {
  GLfloat p[3], n[3], q[3], m[3];
  int i, j;
  if (slices == 0 || stacks < 2) return; /* freeglut draws nothing either */
  if (wire) {
    for (j = 0; j < slices; ++j) { /* each slice: pole to pole */
      glBegin(GL_LINE_STRIP);
      for (i = 0; i <= stacks; ++i) sphere_point(radius, slices, stacks, i, j, p, n), vertex(n, p);
      glEnd();
    }
    for (i = 1; i < stacks; ++i) { /* each stack: a circle of latitude */
      glBegin(GL_LINE_LOOP);
      for (j = 0; j < slices; ++j) sphere_point(radius, slices, stacks, i, j, p, n), vertex(n, p);
      glEnd();
    }
    return;
  }
  for (i = 0; i < stacks; ++i) { /* one band between latitudes i and i + 1, as a strip */
    glBegin(GL_TRIANGLE_STRIP);
    for (j = 0; j <= slices; ++j) {
      sphere_point(radius, slices, stacks, i + 1, j, p, n);
      sphere_point(radius, slices, stacks, i, j, q, m);
      if (i == 0) vertex(n, p), vertex(m, q);      /* the cap around the north pole */
      else if (i == stacks - 1) vertex(m, q), vertex(n, p);  /* the south pole first, as freeglut */
      else vertex(n, p), vertex(m, q);
    }
    glEnd();
  }
}
void glutSolidSphere(double radius, GLint slices, GLint stacks) { sphere(radius, slices, stacks, 0); }
void glutWireSphere(double radius, GLint slices, GLint stacks) { sphere(radius, slices, stacks, 1); }

/* ---- the cone: base on z = 0, tip at z = height; rings of radius base - i base / stacks ---------
 * The side's normals all lean by the same angle (height and base of the cone's profile), the tip's
 * too (one per slice); the base is a disk facing down. Heights and radii are stepped in single
 * precision, as freeglut steps them. */
/* z of ring i: zStep added i times in single precision, as freeglut steps it. */
static GLfloat ring_z(GLfloat zStep, int i) {
  GLfloat z = 0;
  while (i-- > 0) z += zStep;
  return z;
}

/* A disk at height z facing down (the centre first) or up (the rim first), as freeglut closes its
 * cones and cylinders: one triangle strip between the centre (at centreZ) and the rim. */
static void cap(GLfloat radius, GLfloat rimZ, GLfloat centreZ, int slices, int up) {
  const GLfloat n[3] = {0, 0, up ? 1.f : -1.f}, centre[3] = {0, 0, centreZ};
  GLfloat p[3], s, c;
  int j;
  glBegin(GL_TRIANGLE_STRIP);
  for (j = 0; j <= slices; ++j) {
    circle(-slices, 0, j % slices, &s, &c);
    p[0] = c * radius, p[1] = s * radius, p[2] = rimZ;
    if (up) vertex(n, p), vertex(n, centre);
    else vertex(n, centre), vertex(n, p);
  }
  glEnd();
}

static void cone_ring(double base, double height, int stacks, int i, GLfloat* z, GLfloat* r) {
  const GLfloat rStep = (GLfloat)base / (GLfloat)(stacks > 0 ? stacks : 1);
  int k;
  *z = ring_z((GLfloat)height / (GLfloat)(stacks > 0 ? stacks : 1), i);
  *r = (GLfloat)base;
  for (k = 0; k < i; ++k) *r -= rStep;
}

static void cone(double base, double height, int slices, int stacks, int wire) {
  const GLfloat cosn = (GLfloat)(height / sqrt(height * height + base * base));
  const GLfloat sinn = (GLfloat)(base / sqrt(height * height + base * base));
  GLfloat p[3], n[3], s, c, z, r, z1, r1;
  int i, j;
  if (slices == 0 || stacks < 1) return;
  if (wire) {
    cone_ring(base, height, stacks, stacks, &z1, &r1);
    glBegin(GL_LINES); /* each slice: a line from the base to the tip (first, as freeglut) */
    for (j = 0; j < slices; ++j) {
      circle(-slices, 0, j, &s, &c);
      n[0] = c * cosn, n[1] = s * cosn, n[2] = sinn;
      p[0] = c * (GLfloat)base, p[1] = s * (GLfloat)base, p[2] = 0;
      vertex(n, p);
      p[0] = c * r1, p[1] = s * r1, p[2] = z1;
      vertex(n, p);
    }
    glEnd();
    for (i = 0; i < stacks; ++i) { /* then each ring but the tip's */
      cone_ring(base, height, stacks, i, &z, &r);
      glBegin(GL_LINE_LOOP);
      for (j = 0; j < slices; ++j) {
        circle(-slices, 0, j, &s, &c);
        n[0] = c * cosn, n[1] = s * cosn, n[2] = sinn;
        p[0] = c * r, p[1] = s * r, p[2] = z;
        vertex(n, p);
      }
      glEnd();
    }
    return;
  }
  cap((GLfloat)base, 0, 0, slices, 0); /* the base, facing down */
  for (i = 0; i < stacks; ++i) { /* the side, one band between rings i and i + 1 */
    cone_ring(base, height, stacks, i, &z, &r);
    cone_ring(base, height, stacks, i + 1, &z1, &r1);
    glBegin(GL_TRIANGLE_STRIP);
    for (j = 0; j <= slices; ++j) {
      circle(-slices, 0, j % slices, &s, &c);
      n[0] = c * cosn, n[1] = s * cosn, n[2] = sinn;
      p[0] = c * r, p[1] = s * r, p[2] = z;
      vertex(n, p);
      p[0] = c * r1, p[1] = s * r1, p[2] = z1;
      vertex(n, p);
    }
    glEnd();
  }
}
void glutSolidCone(double base, double height, GLint slices, GLint stacks) { cone(base, height, slices, stacks, 0); }
void glutWireCone(double base, double height, GLint slices, GLint stacks) { cone(base, height, slices, stacks, 1); }

/* ---- the torus (freeglut's parametrisation) ---------------------------------------------------
 * The point at ring angle psi (around z) and side angle phi (around the tube):
 *   (cos psi (R + r cos phi), sin psi (R + r cos phi), r sin phi), normal (cos psi cos phi, sin psi cos phi, sin phi);
 * psi_j = 2 pi j / rings, phi_i = -2 pi i / sides (freeglut walks the tube clockwise). */
static void torus_point(double r, double R, int sides, int rings, int i, int j, GLfloat p[3], GLfloat n[3]) {
  GLfloat sPsi, cPsi, sPhi, cPhi;
  const GLfloat fr = (GLfloat)r, fR = (GLfloat)R;
  circle(rings, 0, j % rings, &sPsi, &cPsi);
  circle(-sides, 0, i % sides, &sPhi, &cPhi);
  p[0] = cPsi * (fR + cPhi * fr);
  p[1] = sPsi * (fR + cPhi * fr);
  p[2] = sPhi * fr;
  n[0] = cPsi * cPhi;
  n[1] = sPsi * cPhi;
  n[2] = sPhi;
}

static void torus(double r, double R, int sides, int rings, int wire) {
  GLfloat p[3], n[3];
  int i, j;
  if (sides < 2 || rings < 2) return; /* freeglut draws nothing either */
  if (wire) {
    for (j = 0; j < rings; ++j) { /* each ring: a circle of the tube */
      glBegin(GL_LINE_LOOP);
      for (i = 0; i < sides; ++i) torus_point(r, R, sides, rings, i, j, p, n), vertex(n, p);
      glEnd();
    }
    for (i = 0; i < sides; ++i) { /* each side: a circle around the z axis */
      glBegin(GL_LINE_LOOP);
      for (j = 0; j < rings; ++j) torus_point(r, R, sides, rings, i, j, p, n), vertex(n, p);
      glEnd();
    }
    return;
  }
  for (i = 0; i < sides; ++i) { /* one band of the tube between side angles i and i + 1 */
    glBegin(GL_TRIANGLE_STRIP);
    for (j = 0; j <= rings; ++j) {
      torus_point(r, R, sides, rings, i, j, p, n), vertex(n, p);
      torus_point(r, R, sides, rings, i + 1, j, p, n), vertex(n, p);
    }
    glEnd();
  }
}
void glutSolidTorus(double inner, double outer, GLint sides, GLint rings) { torus(inner, outer, sides, rings, 0); }
void glutWireTorus(double inner, double outer, GLint sides, GLint rings) { torus(inner, outer, sides, rings, 1); }

/* ---- the polyhedra ---------------------------------------------------------------------------
 * Each is its vertices (numbered as freeglut numbers them) and its faces, each face's vertices
 * counter-clockwise seen from outside, the faces in freeglut's order: where two faces draw the
 * same edge (a wire frame, or a solid's shared border) the first one drawn keeps it, so the order
 * is part of the picture. A face's normal is its plane's outward unit normal, computed here from
 * its first three vertices; freeglut gives the rhombic dodecahedron's eight faces around the poles
 * normals of length sqrt(1/2), and so does this (it shows without GL_NORMALIZE). A solid face is a
 * GL_POLYGON, a wire one a GL_LINE_LOOP. */
#define MAX_FACE 5

static void polyhedron(const double (*v)[3], const int (*faces)[MAX_FACE], int count, int size, int rhombic, int wire) {
  int f, k;
  for (f = 0; f < count; ++f) {
    const double* a = v[faces[f][0]];
    const double* b = v[faces[f][1]];
    const double* c = v[faces[f][2]];
    const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (rhombic && fabs(n[2]) > 1e-9 * len) len *= sqrt(2.0); /* freeglut's shorter normals */
    glBegin(wire ? GL_LINE_LOOP : GL_POLYGON);
    glNormal3d(n[0] / len, n[1] / len, n[2] / len);
    for (k = 0; k < size; ++k) glVertex3dv(v[faces[f][k]]);
    glEnd();
  }
}

/* The cube of side `size` around the origin. */
static void cube(double size, int wire) {
  const double h = size / 2;
  const double v[8][3] = {{h, h, h}, {-h, h, h}, {-h, -h, h}, {h, -h, h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h}, {-h, -h, -h}};
  static const int faces[6][MAX_FACE] = {{0, 1, 2, 3}, {0, 3, 4, 5}, {0, 5, 6, 1}, {1, 6, 7, 2}, {7, 4, 3, 2}, {4, 7, 6, 5}};
  polyhedron(v, faces, 6, 4, 0, wire);
}
void glutSolidCube(double size) { cube(size, 0); }
void glutWireCube(double size) { cube(size, 1); }
/* The tetrahedron inscribed in the unit sphere with a vertex at (1, 0, 0) (edge 2 sqrt(6) / 3). */
static void tetrahedron(int wire) {
  const double s2 = sqrt(2.0), s6 = sqrt(6.0);
  const double v[4][3] = {{1, 0, 0}, {-1.0 / 3, 2 * s2 / 3, 0}, {-1.0 / 3, -s2 / 3, s6 / 3}, {-1.0 / 3, -s2 / 3, -s6 / 3}};
  static const int faces[4][MAX_FACE] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};
  polyhedron(v, faces, 4, 3, 0, wire);
}
/* The octahedron: the six unit points on the axes, one face per octant. */
static void octahedron(int wire) {
  const double v[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  static const int faces[8][MAX_FACE] = {{0, 1, 2}, {0, 5, 1}, {0, 2, 4}, {0, 4, 5}, {3, 2, 1}, {3, 1, 5}, {3, 4, 2}, {3, 5, 4}};
  polyhedron(v, faces, 8, 3, 0, wire);
}
/* The icosahedron in the unit sphere with vertices at (+-1, 0, 0) (0 and 11): two rings of five
 * at x = +-1/sqrt 5, radius 2/sqrt 5, the one near (1, 0, 0) at angles 72 k degrees (1..5),
 * the other at 180 - 72 k (6..10). */
static void icosahedron(int wire) {
  double v[12][3];
  static const int faces[20][MAX_FACE] = {{0, 1, 2},  {0, 2, 3},  {0, 3, 4},  {0, 4, 5},  {0, 5, 1},  {1, 8, 2},  {2, 7, 3},
                                          {3, 6, 4},  {4, 10, 5}, {5, 9, 1},  {1, 9, 8},  {2, 8, 7},  {3, 7, 6},  {4, 6, 10},
                                          {5, 10, 9}, {11, 9, 10}, {11, 8, 9}, {11, 7, 8}, {11, 6, 7}, {11, 10, 6}};
  const double x = 1 / sqrt(5.0), r = 2 / sqrt(5.0);
  int k;
  v[0][0] = 1, v[0][1] = 0, v[0][2] = 0;
  v[11][0] = -1, v[11][1] = 0, v[11][2] = 0;
  for (k = 0; k < 5; ++k) {
    const double a = k * 2 * M_PI / 5, b = M_PI - a;
    v[1 + k][0] = x, v[1 + k][1] = r * cos(a), v[1 + k][2] = r * sin(a);
    v[6 + k][0] = -x, v[6 + k][1] = r * cos(b), v[6 + k][2] = r * sin(b);
  }
  polyhedron((const double(*)[3])v, faces, 20, 3, 0, wire);
}
/* The dodecahedron around the cube (+-1, +-1, +-1), g the golden ratio: the cube's corners and
 * (0, +-g, +-1/g), (+-1/g, 0, +-g), (+-g, +-1/g, 0) (radius sqrt 3). */
static void dodecahedron(int wire) {
  const double g = (1 + sqrt(5.0)) / 2, h = 1 / g;
  const double v[20][3] = {{0, g, h},  {-1, 1, 1},  {-h, 0, g},   {h, 0, g},   {1, 1, 1},   {0, g, -h}, {1, 1, -1},
                           {h, 0, -g}, {-h, 0, -g}, {-1, 1, -1},  {0, -g, h},  {1, -1, 1},  {-1, -1, 1}, {0, -g, -h},
                           {-1, -1, -1}, {1, -1, -1}, {g, -h, 0}, {g, h, 0},   {-g, h, 0},  {-g, -h, 0}};
  static const int faces[12][MAX_FACE] = {{0, 1, 2, 3, 4},     {5, 6, 7, 8, 9},     {10, 11, 3, 2, 12},  {13, 14, 8, 7, 15},
                                          {3, 11, 16, 17, 4},  {2, 1, 18, 19, 12},  {7, 6, 17, 16, 15},  {8, 14, 19, 18, 9},
                                          {17, 6, 5, 0, 4},    {16, 11, 10, 13, 15}, {18, 1, 0, 5, 9},   {19, 14, 13, 10, 12}};
  polyhedron(v, faces, 12, 5, 0, wire);
}
/* The rhombic dodecahedron: (0, 0, +-1), (+-1/sqrt 2, 0, +-1/2), (0, +-1/sqrt 2, +-1/2),
 * (+-1/sqrt 2, +-1/sqrt 2, 0). */
static void rhombic_dodecahedron(int wire) {
  const double q = sqrt(0.5);
  const double v[14][3] = {{0, 0, 1},    {q, 0, 0.5},  {0, q, 0.5},  {-q, 0, 0.5},  {0, -q, 0.5},  {q, q, 0},   {-q, q, 0},
                           {-q, -q, 0},  {q, -q, 0},   {q, 0, -0.5}, {0, q, -0.5},  {-q, 0, -0.5}, {0, -q, -0.5}, {0, 0, -1}};
  static const int faces[12][MAX_FACE] = {{0, 1, 5, 2},  {0, 2, 6, 3},  {0, 3, 7, 4},   {0, 4, 8, 1},   {5, 10, 6, 2},  {6, 11, 7, 3},
                                          {7, 12, 8, 4}, {8, 9, 5, 1},  {5, 9, 13, 10}, {6, 10, 13, 11}, {7, 11, 13, 12}, {8, 12, 13, 9}};
  polyhedron(v, faces, 12, 4, 1, wire);
}
void glutSolidTetrahedron(void) { tetrahedron(0); }
void glutWireTetrahedron(void) { tetrahedron(1); }
void glutSolidOctahedron(void) { octahedron(0); }
void glutWireOctahedron(void) { octahedron(1); }
void glutSolidIcosahedron(void) { icosahedron(0); }
void glutWireIcosahedron(void) { icosahedron(1); }
void glutSolidDodecahedron(void) { dodecahedron(0); }
void glutWireDodecahedron(void) { dodecahedron(1); }
void glutSolidRhombicDodecahedron(void) { rhombic_dodecahedron(0); }
void glutWireRhombicDodecahedron(void) { rhombic_dodecahedron(1); }

/* ---- the cylinder: z = 0 to z = height, closed by a disk at each end ---------------------------
 * Rings at z_i = i height / stacks (stepped in single precision, as freeglut), side normals
 * horizontal, the disks facing down (z = 0) and up (z = height). */
static void cylinder(double radius, double height, int slices, int stacks, int wire) {
  const GLfloat r = (GLfloat)radius, zStep = (GLfloat)height / (GLfloat)(stacks > 0 ? stacks : 1);
  GLfloat p[3], n[3], s, c, top;
  int i, j;
  if (slices == 0 || stacks < 1) return;
  top = ring_z(zStep, stacks);
  if (wire) {
    glBegin(GL_LINES); /* each slice: a line from the bottom to the top (first, as freeglut) */
    for (j = 0; j < slices; ++j) {
      circle(-slices, 0, j, &s, &c);
      n[0] = c, n[1] = s, n[2] = 0;
      p[0] = c * r, p[1] = s * r, p[2] = 0;
      vertex(n, p);
      p[2] = top;
      vertex(n, p);
    }
    glEnd();
    for (i = 0; i <= stacks; ++i) { /* then each ring */
      glBegin(GL_LINE_LOOP);
      for (j = 0; j < slices; ++j) {
        circle(-slices, 0, j, &s, &c);
        n[0] = c, n[1] = s, n[2] = 0;
        p[0] = c * r, p[1] = s * r, p[2] = ring_z(zStep, i);
        vertex(n, p);
      }
      glEnd();
    }
    return;
  }
  cap(r, 0, 0, slices, 0); /* the bottom, facing down */
  for (i = 0; i < stacks; ++i) { /* the side, one band between rings i and i + 1 */
    glBegin(GL_TRIANGLE_STRIP);
    for (j = 0; j <= slices; ++j) {
      circle(-slices, 0, j % slices, &s, &c);
      n[0] = c, n[1] = s, n[2] = 0;
      p[0] = c * r, p[1] = s * r, p[2] = ring_z(zStep, i);
      vertex(n, p);
      p[2] = ring_z(zStep, i + 1);
      vertex(n, p);
    }
    glEnd();
  }
  cap(r, top, (GLfloat)height, slices, 1); /* the top, facing up */
}
void glutSolidCylinder(double radius, double height, GLint slices, GLint stacks) { cylinder(radius, height, slices, stacks, 0); }
void glutWireCylinder(double radius, double height, GLint slices, GLint stacks) { cylinder(radius, height, slices, stacks, 1); }
