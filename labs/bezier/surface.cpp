// surface — course 8.2.1: a tensor-product Bézier surface from its (m + 1) x (n + 1) net.
//
// Concept: s(u, v) = sum_i sum_j B_i^m(u) B_j^n(v) b_ij. The net (grey) is the control
// polyhedron; the surface (lit: orange on the side ds/du x ds/dv points to, blue on the other) passes through its four corners,
// and its boundary curves s(0, .), s(1, .), s(., 0), s(., 1) (red) are the Bézier curves of the
// net's outer rows and columns. The notes' bilinear example (m = n = 1, b00 = (0, 0, 0),
// b01 = (1, 0, 0), b10 = (0, 1, 0), b11 = (1, 1, 1)) is s(u, v) = (v, u, uv), a hyperbolic
// paraboloid; the marked point is s(u, v) at the panel's u, v.
// Controls: drag to orbit; the panel's net, m, n, lift and twist, u and v.
#include <cmath>

#include <memory>
#include <vector>

#include "common/ff/print.hpp"
#include "labs/bezier/bezier.hpp"

namespace bezier {

namespace gl = lab::ff::gl;
using P3 = glm::dvec3;

constexpr lab::Color kBoundary{0.85f, 0.1f, 0.1f, 1};

// The surface's block as an exported program draws it: common/math/bezier.hpp's Bernstein form,
// the partial derivatives and the grid below, the same double operations in C.
static const char* const kSurfaceGrid = R"(/* 8.2.1: the Bernstein polynomial B_i^n (t) = C(n, i) t^i (1 - t)^(n - i) */
double bernstein (int n, int i, double t)
{
    long long c = 1;  /* C(n, i), exact at every step */
    double ti = 1.0, si = 1.0;
    for (int k = 1; k <= i; k++) c = c * (n - i + k) / k;
    for (int k = 0; k < i; k++) ti = ti * t;
    for (int k = 0; k < n - i; k++) si = si * (1.0 - t);
    return (double) c * ti * si;
}

/* Formula (8.2): the point b (t) of the Bezier curve with the control points b[0] .. b[n] */
void curvePoint (double b[][3], int n, double t, double p[3])
{
    p[0] = p[1] = p[2] = 0.0;
    for (int i = 0; i <= n; i++)
        for (int k = 0; k < 3; k++) p[k] = p[k] + bernstein (n, i, t) * b[i][k];
}

/* Its tangent b' (t) = n sum (b_(i+1) - b_i) B_i^(n-1) (t): the curve of the differences, times n */
void curveTangent (double b[][3], int n, double t, double p[3])
{
    double d[6][3];
    if (n < 1) {
        p[0] = p[1] = p[2] = 0.0;
        return;
    }
    for (int i = 0; i < n; i++)
        for (int k = 0; k < 3; k++) d[i][k] = n * b[i + 1][k] + -n * b[i][k];
    curvePoint (d, n - 1, t, p);
}

/* The surface s (u, v) = sum_i sum_j B_i^m (u) B_j^n (v) b_ij of the net b (m + 1 rows of n + 1 points)
 * on a 24 x 24 grid of (u, v), as triangles lit with the normal ds/du x ds/dv */
void surfaceGrid (double net[6][6][3], int m, int n)
{
    static double p[25][25][3], nrm[25][25][3];  /* each grid point once: a corner of up to six triangles */
    for (int i = 0; i <= 24; i++)
        for (int j = 0; j <= 24; j++) {
            double u = i / 24.0, v = j / 24.0, rows[6][3], rowsDv[6][3], du[3], dv[3], c[3], len;
            for (int r = 0; r <= m; r++) {  /* each row of the net at v: a curve point and its tangent */
                curvePoint (net[r], n, v, rows[r]);
                curveTangent (net[r], n, v, rowsDv[r]);
            }
            curveTangent (rows, m, u, du);  /* ds/du */
            curvePoint (rowsDv, m, u, dv);  /* ds/dv */
            c[0] = du[1] * dv[2] - dv[1] * du[2];
            c[1] = du[2] * dv[0] - dv[2] * du[0];
            c[2] = du[0] * dv[1] - dv[0] * du[1];
            len = sqrt (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
            for (int k = 0; k < 3; k++) {
                nrm[i][j][k] = len > 1e-12 ? c[k] * (1.0 / len) : (k == 2);
                p[i][j][k] = 0.0;
            }
            for (int a = 0; a <= m; a++)  /* the point itself, in Bernstein form */
                for (int b = 0; b <= n; b++) {
                    double w = bernstein (m, a, u) * bernstein (n, b, v);
                    for (int k = 0; k < 3; k++) p[i][j][k] = p[i][j][k] + w * net[a][b][k];
                }
        }
    glBegin (GL_TRIANGLES);
    for (int i = 0; i < 24; i++)
        for (int j = 0; j < 24; j++) {  /* the cell (i, j) .. (i + 1, j + 1) in two triangles */
            static const int corner[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
            for (int k = 0; k < 6; k++) {
                int a = i + corner[k][0], b = j + corner[k][1];
                glNormal3f ((float) nrm[a][b][0], (float) nrm[a][b][1], (float) nrm[a][b][2]);
                glVertex3f ((float) p[a][b][0], (float) p[a][b][1], (float) p[a][b][2]);
            }
        }
    glEnd ( );
}
)";
static const char* const kDome = R"(
/* The dome net: (m + 1) x (n + 1) points over the square [-1.5, 1.5]^2, at the height
 * lift (1 - x^2 - y^2) + twist x y (x, y in [-1, 1]) */
void domeSurface (int m, int n, float lift, float twist)
{
    double net[6][6][3];
    for (int i = 0; i <= m; i++)
        for (int j = 0; j <= n; j++) {
            double x = 2.0 * i / m - 1, y = 2.0 * j / n - 1;
            net[i][j][0] = 1.5 * x;
            net[i][j][1] = 1.5 * y;
            net[i][j][2] = lift * (1 - x * x - y * y) + twist * x * y;
        }
    surfaceGrid (net, m, n);
}
)";
static const char* const kBilinear = R"(
/* The notes' bilinear example: b00 = (0, 0, 0), b01 = (1, 0, 0), b10 = (0, 1, 0), b11 = (1, 1, 1) */
void bilinearSurface (void)
{
    static double net[6][6][3] = {{{0, 0, 0}, {1, 0, 0}}, {{0, 1, 0}, {1, 1, 1}}};
    surfaceGrid (net, 1, 1);
}
)";

class Surface : public KitScene {
public:
  void declare(lab::ParamList& l) override {
    l.choice("net", net_, {{"bilinear", 0}, {"dome", 1}}, LAB_TEXT("the notes' bilinear example, or an m x n dome with a twist"));
    auto dome = [this] { return net_ == 1; };  // the bilinear net has its own m = n = 1
    l.add("m", m_, 1, 5, "the degree in u (the dome: m + 1 rows)").shown = dome;
    l.add("n", n_, 1, 5, "the degree in v (the dome: n + 1 columns)").shown = dome;
    l.add("lift", lift_, -2, 2, "the dome's height").shown = dome;
    l.add("twist", twist_, -2, 2, "the dome's twist").shown = dome;
    l.add("u", u_, 0, 1, "the marked point's u");
    l.add("v", v_, 0, 1, "the marked point's v");
    declareOrbit(l, yaw_, pitch_, LAB_TEXT("the camera's"), 89);
  }
  bz::Net<double> net() const {
    if (net_ == 0) return {{{0, 0, 0}, {1, 0, 0}}, {{0, 1, 0}, {1, 1, 1}}};
    bz::Net<double> out;
    for (int i = 0; i <= m_; ++i) {
      bz::Polygon<double> row;
      for (int j = 0; j <= n_; ++j) {
        const double x = 2.0 * i / m_ - 1, y = 2.0 * j / n_ - 1;
        row.push_back({1.5 * x, 1.5 * y, lift_ * (1 - x * x - y * y) + twist_ * x * y});
      }
      out.push_back(row);
    }
    return out;
  }
  static P3 p3(const bz::Point<double>& p) { return {p[0], p[1], p[2]}; }
  // The scene's coordinates (x3 up) as world coordinates: glRotatef (-90, 1, 0, 0).
  static glm::dvec4 world(const P3& p) { return {p.x, p.z, -p.y, 1}; }
  std::vector<Probe> probes(const lab::Frame&) const override {
    std::vector<Probe> out;
    const bz::Net<double> nt = net();
    const bz::Polygon<double> edges[4] = {nt.front(), nt.back(), bz::column(nt, 0), bz::column(nt, nt[0].size() - 1)};
    for (const auto& e : edges)
      for (int k = 1; k < 8; ++k) out.push_back({0, world(p3(bz::curve(e, k / 8.0))), kBoundary, "a boundary curve's point (Bernstein)"});
    out.push_back({0, world(p3(bz::surface(nt, double(u_), double(v_)))), kPoint, "s(u, v)"});
    return out;
  }

protected:
  void build(Builder& b, lab::Frame& f) const override {
    const bz::Net<double> nt = net();
    newView(b, f, 10, 10, 620, 630);
    b.view().clear = true;
    b.view().clearColor = {0.97f, 0.97f, 0.97f, 1};
    const P3 centre = net_ == 0 ? P3(0.5, 0.5, 0.4) : P3(0, 0, -0.3);
    setCamera(b.view(), Camera::orbit(yaw_, pitch_, net_ == 0 ? 3.6 : 9.5, glm::dvec3(world(centre)), 40), 620.0 / 630.0);
    b.view().lightModel.twoSide = true;
    b.view().lights[0].enabled = true;
    b.view().lights[0].position = {0.3f, 1, 0.7f, 0};
    b.transform = {ff::rotate(-90, 1, 0, 0)};
    // The surface: a 24 x 24 grid of points s(u, v) with the normal ds/du x ds/dv.
    const int N = 24;
    b.comment(lab::tr("the surface s(u, v) on a 24 x 24 grid, normals ds/du x ds/dv"));
    b.state.depthTest = true;
    b.state.lighting = true;
    b.state.front.ambient = {0.4f, 0.28f, 0.15f, 1};
    b.state.front.diffuse = {0.95f, 0.6f, 0.25f, 1};
    b.state.back.ambient = {0.15f, 0.25f, 0.45f, 1};
    b.state.back.diffuse = {0.35f, 0.55f, 0.95f, 1};
    // Each grid point's s(u, v) and normal once (a point is a corner of up to six triangles).
    std::vector<P3> position(size_t((N + 1) * (N + 1))), normal(position.size());
    for (int i = 0; i <= N; ++i)
      for (int j = 0; j <= N; ++j) {
        const double u = double(i) / N, v = double(j) / N;
        bz::Point<double> du, dv;
        bz::surfacePartials(nt, u, v, du, dv);
        P3 n = glm::cross(p3(du), p3(dv));
        normal[size_t(i * (N + 1) + j)] = glm::length(n) > 1e-12 ? glm::normalize(n) : P3(0, 0, 1);
        position[size_t(i * (N + 1) + j)] = p3(bz::surface(nt, u, v));
      }
    auto vertex = [&](int i, int j) {
      const P3 &n = normal[size_t(i * (N + 1) + j)], &p = position[size_t(i * (N + 1) + j)];
      b.normal(float(n.x), float(n.y), float(n.z));
      b.vertex3f(float(p.x), float(p.y), float(p.z));
    };
    b.begin(gl::Triangles);
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) {
        vertex(i, j); vertex(i + 1, j); vertex(i + 1, j + 1);
        vertex(i, j); vertex(i + 1, j + 1); vertex(i, j + 1);
      }
    if (net_ == 0)
      b.end(std::make_shared<const ff::Procedure>(ff::Procedure{"bilinearSurface", std::string(kSurfaceGrid) + kBilinear, "bilinearSurface ( )", {}}));
    else
      b.end(std::make_shared<const ff::Procedure>(ff::Procedure{"domeSurface", std::string(kSurfaceGrid) + kDome,
          "domeSurface (" + std::to_string(m_) + ", " + std::to_string(n_) + ", " + ff::cNumber(lift_) + ", " + ff::cNumber(twist_) + ")", {}}));
    b.state.lighting = false;
    // The net: its rows and columns, and its points.
    b.comment(lab::tr("the Bezier net (control polyhedron): rows and columns"));
    b.color(0.3f, 0.3f, 0.3f);
    for (const auto& row : nt) {
      b.begin(gl::LineStrip);
      for (const auto& p : row) b.vertex3f(float(p[0]), float(p[1]), float(p[2]));
      b.end();
    }
    for (size_t j = 0; j < nt[0].size(); ++j) {
      b.begin(gl::LineStrip);
      for (const auto& p : bz::column(nt, j)) b.vertex3f(float(p[0]), float(p[1]), float(p[2]));
      b.end();
    }
    b.state.pointSize = 7;
    b.comment(lab::tr("the control points b_ij"));
    b.begin(gl::Points);
    for (const auto& row : nt)
      for (const auto& p : row) b.vertex3f(float(p[0]), float(p[1]), float(p[2]));
    b.end();
    // The boundary curves, over everything.
    b.comment(lab::tr("the boundary curves s(0, .), s(1, .), s(., 0), s(., 1): Bezier curves of the outer rows and columns"));
    b.state.depthTest = false;
    b.state.lineWidth = 3;
    b.color(kBoundary[0], kBoundary[1], kBoundary[2]);
    const bz::Polygon<double> edges[4] = {nt.front(), nt.back(), bz::column(nt, 0), bz::column(nt, nt[0].size() - 1)};
    for (const auto& e : edges) {
      b.begin(gl::LineStrip);
      for (int k = 0; k <= 40; ++k) {
        const auto p = bz::curve(e, k / 40.0);
        b.vertex3f(float(p[0]), float(p[1]), float(p[2]));
      }
      b.end();
    }
    b.state.lineWidth = 1;
    const P3 s = p3(bz::surface(nt, double(u_), double(v_)));
    b.state.pointSize = 11;
    b.color(kPoint[0], kPoint[1], kPoint[2]);
    b.comment(lab::tr("the point s(u, v) at the chosen (u, v)"));
    b.begin(gl::Points);
    b.vertex3f(float(s.x), float(s.y), float(s.z));
    b.end();
    b.state = ff::State();
    b.transform.clear();
    // The numbers.
    using lab::proj::num;
    float y = 620;
    auto line = [&](const std::string& t, lab::Color c = {0, 0, 0, 1}) { label(f, 650, y, t, c); y -= 17; };
    line("s(u, v) = sum_i sum_j B_i^m(u) B_j^n(v) b_ij");
    line(lab::fill(lab::tr("m = {}, n = {}: a {} x {} net"), {std::to_string(nt.size() - 1), std::to_string(nt[0].size() - 1),
                                                                std::to_string(nt.size()), std::to_string(nt[0].size())}));
    y -= 6;
    for (size_t i = 0; i < nt.size() && i < 6; ++i) {
      std::string r;
      for (size_t j = 0; j < nt[i].size() && j < 2; ++j) r += "(" + num(nt[i][j][0], 1) + "," + num(nt[i][j][1], 1) + "," + num(nt[i][j][2], 1) + ") ";
      if (nt[i].size() > 2) r += "...";
      line("b" + std::to_string(i) + "j: " + r, {0.3f, 0.3f, 0.3f, 1});
    }
    y -= 6;
    line("s(" + num(u_, 3) + ", " + num(v_, 3) + ") = (" + num(s.x, 4) + ", " + num(s.y, 4) + ", " + num(s.z, 4) + ")", kPoint);
    if (net_ == 0) {
      line(lab::tr("notes: s = (1-u, u) [b00 b01; b10 b11] (1-v, v)^T"));
      line("       = (v, u, uv) = (" + num(v_, 3) + ", " + num(u_, 3) + ", " + num(double(u_) * v_, 4) + ")");
    }
    y -= 6;
    line(lab::tr("corners: s(0,0) = b00, s(0,1) = b0n,"));
    line("         s(1,0) = bm0, s(1,1) = bmn");
    line(lab::tr("red: the boundary curves, the Bezier"), kBoundary);
    line(lab::tr("curves of the net's outer rows / columns"), kBoundary);
    line(lab::tr("grey: the net; orange: the side ds/du x ds/dv"), {0.4f, 0.4f, 0.4f, 1});
    line(lab::tr("points to, blue: the other"), {0.4f, 0.4f, 0.4f, 1});
  }

private:
  int net_ = 1, m_ = 3, n_ = 3;
  float lift_ = 1.2f, twist_ = 0.8f, u_ = 0.3f, v_ = 0.6f, yaw_ = 30, pitch_ = 35;
};

LAB_SCENE(Surface, "surface", "8.2.1", "A tensor-product Bezier surface: its net, the lit surface, the boundary curves, the notes' bilinear example", 1000, 650);

}  // namespace bezier
