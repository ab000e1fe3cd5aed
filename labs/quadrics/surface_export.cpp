// A quadric's surface as an exported program draws it (issue 30: the loop, not its vertices):
// the patches common/math/conic's surface() samples, written as C data, and surface()'s grid,
// clipping and normals written as C functions, the same double operations in the same order,
// so the program draws the very triangles the scene draws (the export tests compare them).
#include <cstdio>
#include <cstdlib>

#include "labs/quadrics/quadrics.hpp"

namespace quadrics {

namespace {

// The functions every exported surface shares: conic.cpp's point(), grid() and its clipping.
const char* const kQuadricSurface = R"(/* 8.1.1: a quadric x^T A x = 0 (x = (x1, x2, x3, 1), A symmetric) and the cube |x_i| <= half that cuts it */
typedef struct {
    double A[4][4];
    double half;
} Quadric;

/* One parametrised piece of its surface, x (u, v) = o + terms along e[0], e[1], e[2] (the canonical axes)
 * with the numbers s[] (patchPoint), sampled on an nu x nv grid of [u0, u1] x [v0, v1]: the ranges are
 * computed to fill the cube */
typedef struct {
    int form;
    double o[3], e[3][3], s[3];
    double u0, u1, v0, v1;
    int nu, nv;
} Patch;
enum { ELLIPSOID, ONE_SHEET, TWO_SHEETS, CONE, PARABOLOID, ELLIPTIC_CYLINDER, HYPERBOLIC_CYLINDER, PARABOLIC_CYLINDER,
       PLANE };

/* The canonical parametrisations: cos and sin for the ellipses, cosh and sinh for the hyperbolas (s0 < 0:
 * the other sheet or branch), a graph for the parabolas (s0, s1: the lambdas, s2: beta) */
void patchPoint (const Patch* p, double u, double v, double x[3])
{
    double s0 = p->s[0], s1 = p->s[1], s2 = p->s[2];
    for (int k = 0; k < 3; k++) {
        double o = p->o[k], e0 = p->e[0][k], e1 = p->e[1][k], e2 = p->e[2][k];
        switch (p->form) {
        case ELLIPSOID:
            x[k] = o + s0 * sin (v) * cos (u) * e0 + s1 * sin (v) * sin (u) * e1 + s2 * cos (v) * e2;
            break;
        case ONE_SHEET:
            x[k] = o + s0 * cosh (v) * cos (u) * e0 + s1 * cosh (v) * sin (u) * e1 + s2 * sinh (v) * e2;
            break;
        case TWO_SHEETS:
            x[k] = o + s0 * cosh (v) * e0 + s1 * sinh (v) * cos (u) * e1 + s2 * sinh (v) * sin (u) * e2;
            break;
        case CONE:
            x[k] = o + v * (s0 * e0 + s1 * cos (u) * e1 + s2 * sin (u) * e2);
            break;
        case PARABOLOID:
            x[k] = o + u * e0 + v * e1 - (s0 * u * u + s1 * v * v) / (2 * s2) * e2;
            break;
        case ELLIPTIC_CYLINDER:
            x[k] = o + s0 * cos (u) * e0 + s1 * sin (u) * e1 + v * e2;
            break;
        case HYPERBOLIC_CYLINDER:
            x[k] = o + s0 * cosh (u) * e0 + s1 * sinh (u) * e1 + v * e2;
            break;
        case PARABOLIC_CYLINDER:
            x[k] = o + u * e0 - s0 * u * u / (2 * s2) * e1 + v * e2;
            break;
        default:  /* PLANE */
            x[k] = o + u * e0 + v * e1;
            break;
        }
    }
}

/* The normal at x: the gradient 2 (a x + b) of the left-hand side, made unit (it points outside) */
void quadricNormal (const Quadric* q, const double x[3], double n[3])
{
    double len;
    for (int i = 0; i < 3; i++) n[i] = q->A[i][0] * x[0] + q->A[i][1] * x[1] + q->A[i][2] * x[2] + q->A[i][3];
    len = sqrt (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int i = 0; i < 3; i++) n[i] = len > 0 ? n[i] / len : (i == 2);
}

/* One triangle, counter-clockwise seen from the gradient's side (that side is the front face: orange) */
void surfaceTriangle (const Quadric* q, const double* a, const double* b, const double* c)
{
    double ab[3], ac[3], n[3], m[3], g[3];
    const double* corner[3];
    for (int k = 0; k < 3; k++) {
        ab[k] = b[k] - a[k];
        ac[k] = c[k] - a[k];
        m[k] = (a[k] + b[k] + c[k]) / 3.0;
    }
    n[0] = ab[1] * ac[2] - ac[1] * ab[2];  /* n = ab x ac */
    n[1] = ab[2] * ac[0] - ac[2] * ab[0];
    n[2] = ab[0] * ac[1] - ac[0] * ab[1];
    if (sqrt (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) < 1e-14) return;  /* collapsed (a pole, a sliver) */
    quadricNormal (q, m, g);
    corner[0] = a;
    corner[1] = n[0] * g[0] + n[1] * g[1] + n[2] * g[2] < 0 ? c : b;
    corner[2] = corner[1] == b ? c : b;
    for (int k = 0; k < 3; k++) {
        quadricNormal (q, corner[k], g);
        glNormal3f ((float) g[0], (float) g[1], (float) g[2]);
        glVertex3f ((float) corner[k][0], (float) corner[k][1], (float) corner[k][2]);
    }
}

/* A grid triangle cut by the cube's six planes (Sutherland-Hodgman), the piece left fanned into triangles */
void clippedTriangle (const Quadric* q, const double* a, const double* b, const double* c)
{
    double poly[12][3], kept[12][3];
    int n = 3, inside = 1;
    for (int k = 0; k < 3; k++) {
        inside = inside && fabs (a[k]) <= q->half * 1.0001 && fabs (b[k]) <= q->half * 1.0001;
        inside = inside && fabs (c[k]) <= q->half * 1.0001;
        poly[0][k] = a[k];
        poly[1][k] = b[k];
        poly[2][k] = c[k];
    }
    if (inside) {
        surfaceTriangle (q, a, b, c);
        return;
    }
    for (int axis = 0; axis < 3 && n > 0; axis++)
        for (int side = 0; side < 2; side++) {  /* the planes x_axis = -half, then x_axis = half */
            double sgn = side ? 1.0 : -1.0;
            int m = 0;
            for (int i = 0; i < n; i++) {
                const double* p = poly[i];
                const double* r = poly[(i + 1) % n];
                double dp = sgn * p[axis] - q->half, dr = sgn * r[axis] - q->half;
                if (dp <= 0) {
                    for (int k = 0; k < 3; k++) kept[m][k] = p[k];
                    m++;
                }
                if ((dp <= 0) != (dr <= 0)) {  /* the edge crosses the plane */
                    for (int k = 0; k < 3; k++) kept[m][k] = p[k] + (r[k] - p[k]) * (dp / (dp - dr));
                    m++;
                }
            }
            for (int i = 0; i < m; i++)
                for (int k = 0; k < 3; k++) poly[i][k] = kept[i][k];
            n = m;
            if (n == 0) break;
        }
    for (int i = 1; i + 1 < n; i++) surfaceTriangle (q, poly[0], poly[i], poly[i + 1]);
}

/* A patch's (nu + 1) x (nv + 1) grid points, each cell two triangles cut by the cube */
void patchGrid (const Quadric* q, const Patch* p)
{
    static double x[97][97][3];  /* nu, nv <= 96 */
    for (int i = 0; i <= p->nu; i++)
        for (int j = 0; j <= p->nv; j++)
            patchPoint (p, p->u0 + (p->u1 - p->u0) * i / p->nu, p->v0 + (p->v1 - p->v0) * j / p->nv, x[i][j]);
    for (int i = 0; i < p->nu; i++)
        for (int j = 0; j < p->nv; j++) {
            clippedTriangle (q, x[i][j], x[i + 1][j], x[i + 1][j + 1]);
            clippedTriangle (q, x[i][j], x[i + 1][j + 1], x[i][j + 1]);
        }
}

/* The surface: every patch, as one block of triangles */
void quadricSurface (const Quadric* q, const Patch* patch, int count)
{
    glBegin (GL_TRIANGLES);
    for (int i = 0; i < count; i++) patchGrid (q, &patch[i]);
    glEnd ( );
}
)";

// The shortest text that reads back as the same double ("6.283185307179586", "1.0", "-0.5").
std::string exact(double x) {
  char b[40];
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(b, sizeof b, "%.*g", p, x);
    if (std::strtod(b, nullptr) == x) break;
  }
  std::string s = b;
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}
// A fraction as C computes it: "1.0 / 3" is the double Rational::value() gives.
std::string fraction(const Rational& r) {
  return r.d == 1 ? std::to_string(r.n) + ".0" : std::to_string(r.n) + ".0 / " + std::to_string(r.d);
}
std::string vec(const glm::dvec3& v) { return "{" + exact(v.x) + ", " + exact(v.y) + ", " + exact(v.z) + "}"; }

// A C initializer on lines of at most 116 columns, broken after a "}," where one is near, else
// after a ",", the continuation lines indented one more step.
std::string wrap(std::string text, int indent) {
  std::string out, pad(size_t(indent), ' ');
  while (pad.size() + text.size() > 116) {
    const size_t room = 116 - pad.size();
    size_t cut = text.rfind("}, ", room);
    if (cut == std::string::npos || cut < room / 2) cut = text.rfind(", ", room);
    else ++cut;
    if (cut == std::string::npos || cut == 0) break;
    out += pad + text.substr(0, cut + 1) + "\n";
    text = text.substr(cut + 2);
    pad = std::string(size_t(indent) + 4, ' ');
  }
  return out + pad + text + "\n";
}

const char* formName(cn::Patch::Form f) {
  static const char* const names[] = {"ELLIPSOID", "ONE_SHEET", "TWO_SHEETS", "CONE", "PARABOLOID", "ELLIPTIC_CYLINDER",
                                      "HYPERBOLIC_CYLINDER", "PARABOLIC_CYLINDER", "PLANE"};
  return names[int(f)];
}

}  // namespace

std::shared_ptr<const ff::Procedure> surfaceProcedure(const cn::Equation& e, const cn::Surface& s, double half,
                                                      const std::string& type) {
  static const auto common = std::make_shared<const ff::Procedure>(ff::Procedure{"quadricSurface", kQuadricSurface, "", {}});
  for (const cn::Patch& p : s.patches)
    if (p.nu > 96 || p.nv > 96) return nullptr;  // beyond the C grid's size: the vertices are written out
  std::string name;
  for (char c : type) name += c == ' ' ? '_' : c;
  std::string d = "/* " + lab::fill(lab::tr("{}: {}, cut by the cube |x_i| <= {}"), {e.text(), lab::tr(type), exact(half)}) + " */\n";
  d += "void " + name + " (void)\n{\n";
  std::string q = "static const Quadric q = {{";
  for (int i = 0; i < 4; ++i) {
    q += "{";
    for (int j = 0; j < 4; ++j) q += (j ? ", " : "") + fraction(e.A[size_t(i)][size_t(j)]);
    q += i < 3 ? "}, " : "}}, ";
  }
  d += wrap(q + exact(half) + "};", 4);
  d += "    static const Patch patch[" + std::to_string(s.patches.size()) + "] = {\n";
  for (size_t k = 0; k < s.patches.size(); ++k) {
    const cn::Patch& p = s.patches[k];
    d += wrap(std::string("{") + formName(p.form) + ", " + vec(p.o) + ", {" + vec(p.e[0]) + ", " + vec(p.e[1]) + ", " +
                  vec(p.e[2]) + "}, {" + exact(p.s[0]) + ", " + exact(p.s[1]) + ", " + exact(p.s[2]) + "}, " +
                  exact(p.u0) + ", " + exact(p.u1) + ", " + exact(p.v0) + ", " + exact(p.v1) + ", " + std::to_string(p.nu) +
                  ", " + std::to_string(p.nv) + "}" + (k + 1 < s.patches.size() ? "," : ""),
              8);
  }
  d += "    };\n    quadricSurface (&q, patch, " + std::to_string(s.patches.size()) + ");\n}\n";
  return std::make_shared<const ff::Procedure>(ff::Procedure{name, d, name + " ( )", {}, {common}});
}

}  // namespace quadrics
