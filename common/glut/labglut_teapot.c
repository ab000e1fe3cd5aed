/* labglut's teapot: glutSolidTeapot and glutWireTeapot as freeglut 3.4 draws them, so that a
 * student's teapot in `labgrade run` is the one the freeglut window showed.
 *
 * The Utah teapot (Martin Newell, 1975) is 32 bicubic Bezier patches (course section 8.2: a
 * tensor-product surface of degree 3 x 3, sixteen control points each). One quarter of the rim,
 * body, lid and bottom is given and turned about the vertical axis into the other three; one half
 * of the handle and spout is given and mirrored. The control points are Newell's, arranged as
 * freeglut arranges them (a bottom added, each point given once; freeglut's fg_teapot_data.h, MIT
 * licence): 10 patches over 129 points, in the teapot's own frame, z up.
 *
 * Each patch is evaluated on an N x N grid of (u, v) (N = 8 solid, 10 wire) with the Bernstein
 * polynomials of degree 3; a vertex's normal is the cross product of the surface's two partial
 * derivatives there. The teapot is drawn with y up: (x, y, z) -> (x, z - 1.575, -y) size / 2,
 * which centres it on the origin. Solid: two triangles per grid square; wire: the grid's lines. */
#include <GL/freeglut.h>
#include <math.h>
#include <string.h>

static const int patches[10][16] = {
    {  0,   1,   2,   3,   4,   5,   6,   7,   8,   9,  10,  11,  12,  13,  14,  15}, /* rim */
    { 12,  13,  14,  15,  16,  17,  18,  19,  20,  21,  22,  23,  24,  25,  26,  27}, /* body */
    { 24,  25,  26,  27,  28,  29,  30,  31,  32,  33,  34,  35,  36,  37,  38,  39},
    { 40,  41,  42,  40,  43,  44,  45,  46,  47,  47,  47,  47,  48,  49,  50,  51}, /* lid */
    { 48,  49,  50,  51,  52,  53,  54,  55,  56,  57,  58,  59,  60,  61,  62,  63},
    { 64,  64,  64,  64,  65,  66,  67,  68,  69,  70,  71,  72,  39,  38,  37,  36}, /* bottom */
    { 73,  74,  75,  76,  77,  78,  79,  80,  81,  82,  83,  84,  85,  86,  87,  88}, /* handle */
    { 85,  86,  87,  88,  89,  90,  91,  92,  93,  94,  95,  96,  97,  98,  99, 100},
    {101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116}, /* spout */
    {113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128},
};
static const GLfloat points[129][3] = {
    {1.4, 0, 2.4}, {1.4, -0.784, 2.4}, {0.784, -1.4, 2.4}, {0, -1.4, 2.4}, {1.3375, 0, 2.53125},
    {1.3375, -0.749, 2.53125}, {0.749, -1.3375, 2.53125}, {0, -1.3375, 2.53125}, {1.4375, 0, 2.53125},
    {1.4375, -0.805, 2.53125}, {0.805, -1.4375, 2.53125}, {0, -1.4375, 2.53125}, {1.5, 0, 2.4},
    {1.5, -0.84, 2.4}, {0.84, -1.5, 2.4}, {0, -1.5, 2.4}, {1.75, 0, 1.875}, {1.75, -0.98, 1.875},
    {0.98, -1.75, 1.875}, {0, -1.75, 1.875}, {2, 0, 1.35}, {2, -1.12, 1.35}, {1.12, -2, 1.35}, {0, -2, 1.35},
    {2, 0, 0.9}, {2, -1.12, 0.9}, {1.12, -2, 0.9}, {0, -2, 0.9}, {2, 0, 0.45}, {2, -1.12, 0.45},
    {1.12, -2, 0.45}, {0, -2, 0.45}, {1.5, 0, 0.225}, {1.5, -0.84, 0.225}, {0.84, -1.5, 0.225},
    {0, -1.5, 0.225}, {1.5, 0, 0.15}, {1.5, -0.84, 0.15}, {0.84, -1.5, 0.15}, {0, -1.5, 0.15}, {0, 0, 3.15},
    {0, -0.002, 3.15}, {0.002, 0, 3.15}, {0.8, 0, 3.15}, {0.8, -0.45, 3.15}, {0.45, -0.8, 3.15},
    {0, -0.8, 3.15}, {0, 0, 2.85}, {0.2, 0, 2.7}, {0.2, -0.112, 2.7}, {0.112, -0.2, 2.7}, {0, -0.2, 2.7},
    {0.4, 0, 2.55}, {0.4, -0.224, 2.55}, {0.224, -0.4, 2.55}, {0, -0.4, 2.55}, {1.3, 0, 2.55},
    {1.3, -0.728, 2.55}, {0.728, -1.3, 2.55}, {0, -1.3, 2.55}, {1.3, 0, 2.4}, {1.3, -0.728, 2.4},
    {0.728, -1.3, 2.4}, {0, -1.3, 2.4}, {0, 0, 0}, {0, -1.425, 0}, {0.798, -1.425, 0}, {1.425, -0.798, 0},
    {1.425, 0, 0}, {0, -1.5, 0.075}, {0.84, -1.5, 0.075}, {1.5, -0.84, 0.075}, {1.5, 0, 0.075},
    {-1.6, 0, 2.025}, {-1.6, -0.3, 2.025}, {-1.5, -0.3, 2.25}, {-1.5, 0, 2.25}, {-2.3, 0, 2.025},
    {-2.3, -0.3, 2.025}, {-2.5, -0.3, 2.25}, {-2.5, 0, 2.25}, {-2.7, 0, 2.025}, {-2.7, -0.3, 2.025},
    {-3, -0.3, 2.25}, {-3, 0, 2.25}, {-2.7, 0, 1.8}, {-2.7, -0.3, 1.8}, {-3, -0.3, 1.8}, {-3, 0, 1.8},
    {-2.7, 0, 1.575}, {-2.7, -0.3, 1.575}, {-3, -0.3, 1.35}, {-3, 0, 1.35}, {-2.5, 0, 1.125},
    {-2.5, -0.3, 1.125}, {-2.65, -0.3, 0.9375}, {-2.65, 0, 0.9375}, {-2, 0, 0.9}, {-2, -0.3, 0.9},
    {-1.9, -0.3, 0.6}, {-1.9, 0, 0.6}, {1.7, 0, 1.425}, {1.7, -0.66, 1.425}, {1.7, -0.66, 0.6}, {1.7, 0, 0.6},
    {2.6, 0, 1.425}, {2.6, -0.66, 1.425}, {3.1, -0.66, 0.825}, {3.1, 0, 0.825}, {2.3, 0, 2.1},
    {2.3, -0.25, 2.1}, {2.4, -0.25, 2.025}, {2.4, 0, 2.025}, {2.7, 0, 2.4}, {2.7, -0.25, 2.4},
    {3.3, -0.25, 2.4}, {3.3, 0, 2.4}, {2.8, 0, 2.475}, {2.8, -0.25, 2.475}, {3.525, -0.25, 2.49375},
    {3.525, 0, 2.49375}, {2.9, 0, 2.475}, {2.9, -0.15, 2.475}, {3.45, -0.15, 2.5125}, {3.45, 0, 2.5125},
    {2.8, 0, 2.4}, {2.8, -0.15, 2.4}, {3.2, -0.15, 2.4}, {3.2, 0, 2.4},
};

#define MAX_N 10

/* B_i(x) and its derivative for the cubic Bernstein basis, in single precision as freeglut. */
static void bernstein(int i, GLfloat x, GLfloat* b, GLfloat* d) {
  const GLfloat y = 1.f - x;
  switch (i) {
    case 0: *b = y * (y * y), *d = -3 * (y * y); break;
    case 1: *b = 3 * x * (y * y), *d = 3 * (y * y) - 6 * x * y; break;
    case 2: *b = 3 * (x * x) * y, *d = 6 * x * y - 3 * (x * x); break;
    default: *b = x * (x * x), *d = 3 * (x * x); break;
  }
}

/* One patch on the N x N grid, in the drawing frame: positions p, unit normals n, grid [u][v]. */
typedef struct {
  GLfloat p[MAX_N][MAX_N][3], n[MAX_N][MAX_N][3];
} Grid;

static void evaluate(int patch, GLfloat size, int N, Grid* g) {
  GLfloat cp[4][4][3], b[MAX_N][4], d[MAX_N][4];
  int i, j, u, v, k;
  for (k = 0; k < 16; ++k) {
    const GLfloat* q = points[patches[patch][k]];
    cp[k / 4][k % 4][0] = q[0] * size / 2.f;
    cp[k / 4][k % 4][1] = (q[2] - 1.575f) * size / 2.f;
    cp[k / 4][k % 4][2] = -q[1] * size / 2.f;
  }
  for (u = 0; u < N; ++u)
    for (i = 0; i < 4; ++i) bernstein(i, u / (N - 1.f), &b[u][i], &d[u][i]);
  for (u = 0; u < N; ++u)
    for (v = 0; v < N; ++v) {
      GLfloat dv[3] = {0, 0, 0}, du[3] = {0, 0, 0}, len;
      GLfloat* p = g->p[u][v];
      GLfloat* n = g->n[u][v];
      p[0] = p[1] = p[2] = 0;
      for (i = 0; i < 4; ++i) {
        GLfloat row[3] = {0, 0, 0}, rowD[3] = {0, 0, 0}; /* the row's curve at v, and its v-derivative */
        for (j = 0; j < 4; ++j)
          for (k = 0; k < 3; ++k) row[k] += b[v][j] * cp[i][j][k], rowD[k] += d[v][j] * cp[i][j][k];
        for (k = 0; k < 3; ++k) p[k] += b[u][i] * row[k], dv[k] += b[u][i] * rowD[k], du[k] += d[u][i] * row[k];
      }
      n[0] = dv[1] * du[2] - dv[2] * du[1];
      n[1] = dv[2] * du[0] - dv[0] * du[2];
      n[2] = dv[0] * du[1] - dv[1] * du[0];
      len = (GLfloat)sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (len > 0) n[0] /= len, n[1] /= len, n[2] /= len;
    }
  /* The lid's knob (patch 3) and the bottom's centre (patch 5) meet in one point, where the
   * derivatives vanish: their first row gets the vertical normal. */
  if (patch == 3 || patch == 5)
    for (v = 0; v < N; ++v) g->n[0][v][0] = 0, g->n[0][v][1] = patch == 3 ? 1.f : -1.f, g->n[0][v][2] = 0;
}

/* Copy c of a patch: c = 0 itself; for the quarter patches, c = 1..3 turned 90, 180, 270 degrees
 * about the y axis; for the half patches, c = 1 mirrored in z (rows reversed, so the triangles
 * still turn counter-clockwise outside). */
static void copy_of(const Grid* g, int quarter, int c, int N, Grid* out) {
  int u, v, s;
  for (u = 0; u < N; ++u)
    for (v = 0; v < N; ++v)
      for (s = 0; s < 2; ++s) {
        const GLfloat* a = s ? g->n[quarter || !c ? u : N - 1 - u][v] : g->p[quarter || !c ? u : N - 1 - u][v];
        GLfloat* o = s ? out->n[u][v] : out->p[u][v];
        if (!c) memcpy(o, a, 3 * sizeof(GLfloat));
        else if (!quarter) o[0] = a[0], o[1] = a[1], o[2] = -a[2];
        else if (c == 1) o[0] = a[2], o[1] = a[1], o[2] = -a[0];
        else if (c == 2) o[0] = -a[0], o[1] = a[1], o[2] = -a[2];
        else o[0] = -a[2], o[1] = a[1], o[2] = a[0];
      }
}

static void put(const Grid* g, int u, int v, int N, int textured) {
  if (textured) glTexCoord2f(u / (N - 1.f), v / (N - 1.f));
  glNormal3fv(g->n[u][v]);
  glVertex3fv(g->p[u][v]);
}

static void teapot(double size, int wire) {
  static Grid grids[32];
  const int N = wire ? 10 : 8;
  int patch, c, u, v, count = 0, k;
  for (patch = 0; patch < 10; ++patch) { /* every patch and its copies, in freeglut's order */
    Grid g;
    const int quarter = patch < 6;
    evaluate(patch, (GLfloat)size, N, &g);
    for (c = 0; c < (quarter ? 4 : 2); ++c) copy_of(&g, quarter, c, N, &grids[count++]);
  }
  if (!wire) {
    glBegin(GL_TRIANGLES);
    for (k = 0; k < count; ++k)
      for (u = 0; u + 1 < N; ++u)
        for (v = 0; v + 1 < N; ++v) { /* the square (u, v)..(u + 1, v + 1) as two triangles */
          put(&grids[k], u, v, N, 1), put(&grids[k], u + 1, v, N, 1), put(&grids[k], u + 1, v + 1, N, 1);
          put(&grids[k], u, v, N, 1), put(&grids[k], u + 1, v + 1, N, 1), put(&grids[k], u, v + 1, N, 1);
        }
    glEnd();
    return;
  }
  for (k = 0; k < count; ++k) /* the lines of constant v, then those of constant u */
    for (v = 0; v < N; ++v) {
      glBegin(GL_LINE_STRIP);
      for (u = 0; u < N; ++u) put(&grids[k], u, v, N, 0);
      glEnd();
    }
  for (k = 0; k < count; ++k)
    for (u = 0; u < N; ++u) {
      glBegin(GL_LINE_STRIP);
      for (v = 0; v < N; ++v) put(&grids[k], u, v, N, 0);
      glEnd();
    }
}

void glutSolidTeapot(double size) { teapot(size, 0); }
void glutWireTeapot(double size) { teapot(size, 1); }
