#include "labs/quadrics/quadrics.hpp"

#include <cmath>
#include <map>

namespace quadrics {

namespace gl = lab::ff::gl;

const std::vector<ConicExample>& conicExamples() {
  static const std::vector<ConicExample> all = {
      {"8.1.1-i", cn::conic(Rational(1, 9), 0, Rational(1, 25), 0, 0, -1), "delta = 1/225, Delta = -1/225, r = 2, R = 3",
       Rational(1, 225), Rational(-1, 225), 2, 3},
      {"8.1.1-ii", cn::conic(2, 4, 10, -1, 1, -5), "delta = 12, Delta = -140, r = 2, R = 3", 12, -140, 2, 3},
      {"8.1.1-iii", cn::conic(1, -1, -1, 2, 0, -4), "delta = -2, Delta = 12, r = 2, R = 3", -2, 12, 2, 3},
      {"8.1.1-iv", cn::conic(0, 0, 1, -3, 0, 0), "delta = 0, Delta = -9, r = 1, R = 3", 0, -9, 1, 3},
      {"8.1.1-v", cn::conic(1, 1, 1, 0, 0, -4), "delta = 0, Delta = 0, r = 1, R = 2", 0, 0, 1, 2},
  };
  return all;
}

const std::vector<TableQuadric>& quadricTable() {
  static const std::vector<TableQuadric> all = {
      {"ellipsoid", cn::quadric(1, 1, 1, 0, 0, 0, 0, 0, 0, -1), ""},
      {"hyperboloid of one sheet", cn::quadric(1, 1, -1, 0, 0, 0, 0, 0, 0, -1), ""},
      {"hyperboloid of two sheets", cn::quadric(1, -1, -1, 0, 0, 0, 0, 0, 0, -1), ""},
      {"hyperbolic paraboloid", cn::quadric(1, -1, 0, 0, 0, 0, 0, 0, -1, 0),
       LAB_TEXT("the notes print x1^2 - x3^2 - 2 x3: R = 3")},
      {"cone", cn::quadric(1, 1, -1, 0, 0, 0, 0, 0, 0, 0), ""},
      {"elliptic cylinder", cn::quadric(1, 1, 0, 0, 0, 0, 0, 0, 0, -1), ""},
      {"hyperbolic cylinder", cn::quadric(1, -1, 0, 0, 0, 0, 0, 0, 0, -1), ""},
      {"parabolic cylinder", cn::quadric(1, 0, 0, 0, 0, 0, 0, -1, 0, 0), ""},
      {"double line", cn::quadric(1, 1, 0, 0, 0, 0, 0, 0, 0, 0), LAB_TEXT("only the x3 axis is real")},
      {"secant planes", cn::quadric(1, -1, 0, 0, 0, 0, 0, 0, 0, 0), ""},
      {"parallel planes", cn::quadric(1, 0, 0, 0, 0, 0, 0, 0, 0, -1), ""},
      {"double plane", cn::quadric(1, 0, 0, 0, 0, 0, 0, 0, 0, 0), ""},
  };
  return all;
}

glm::dvec2 viewCentre(const cn::Equation& e) {
  const cn::Canonical c = cn::canonical(e);
  return {c.origin.x, c.origin.y};
}

void drawConic(Builder& b, const cn::Equation& e, glm::dvec2 c, double half, double tolerance) {
  b.state = ff::State();
  b.view().projection = {ff::ortho2D(c.x - half, c.x + half, c.y - half, c.y + half)};
  // The unit grid (light grey) and the axes x1, x2 (dark grey) where they cross the square.
  b.color(0.88f, 0.88f, 0.88f);
  b.comment(lab::tr("the unit grid (light grey)"));
  b.begin(gl::Lines);
  for (double g = std::ceil(c.x - half); g <= c.x + half; ++g) {
    b.vertex2f(float(g), float(c.y - half)); b.vertex2f(float(g), float(c.y + half));
  }
  for (double g = std::ceil(c.y - half); g <= c.y + half; ++g) {
    b.vertex2f(float(c.x - half), float(g)); b.vertex2f(float(c.x + half), float(g));
  }
  b.end();
  b.color(0.45f, 0.45f, 0.45f);
  b.comment(lab::tr("the axes x1 and x2 (dark grey)"));
  b.begin(gl::Lines);
  b.vertex2f(float(c.x - half), 0); b.vertex2f(float(c.x + half), 0);
  b.vertex2f(0, float(c.y - half)); b.vertex2f(0, float(c.y + half));
  b.end();
  const cn::Canonical k = cn::canonical(e);
  // The canonical frame: the axes of the squares (and the parabola's axis) from the new origin.
  b.comment(lab::tr("the canonical frame (orange): the eigenvectors of a from the centre / vertex"));
  b.color(kCanonical[0], kCanonical[1], kCanonical[2]);
  b.begin(gl::Lines);
  std::vector<glm::dvec3> frame = k.axes;
  if (k.linear) frame.push_back(k.linearAxis);
  for (const glm::dvec3& a : frame) {
    b.vertex2f(float(k.origin.x), float(k.origin.y));
    b.vertex2f(float(k.origin.x + 1.5 * a.x), float(k.origin.y + 1.5 * a.y));
  }
  b.end();
  // The line of centres under the curve (for a double line it is the curve itself).
  const cn::Centres centres = cn::centres(e);
  if (centres.dimension == 1) {
    const glm::dvec2 p(centres.point[0].value(), centres.point[1].value());
    const glm::dvec2 d = glm::normalize(glm::dvec2(centres.directions[0][0].value(), centres.directions[0][1].value()));
    // From edge to edge of the square: its dashes then start where the line does, inside the view
    // (where a clipped stippled line's pattern starts is the implementation's choice).
    double t0 = -1e300, t1 = 1e300;
    for (int k = 0; k < 2; ++k) {
      if (std::abs(d[k]) < 1e-12) continue;
      const double a = (c[k] - half - p[k]) / d[k], z = (c[k] + half - p[k]) / d[k];
      t0 = std::max(t0, std::min(a, z));
      t1 = std::min(t1, std::max(a, z));
    }
    b.comment(lab::tr("the line of centres (magenta, dashed)"));
    b.state.lineStipple = true;
    b.state.stipplePattern = 0x0F0F;
    b.color(kCentre[0], kCentre[1], kCentre[2]);
    b.begin(gl::Lines);
    b.vertex2f(float(p.x + t0 * d.x), float(p.y + t0 * d.y));
    b.vertex2f(float(p.x + t1 * d.x), float(p.y + t1 * d.y));
    b.end();
    b.state.lineStipple = false;
  }
  const cn::Curve curve = cn::curve(k, c, half, tolerance);
  b.comment(lab::fill(lab::tr("the real points of {}: {}"), {e.text(), lab::tr(cn::type(k))}));
  b.state.lineWidth = 2;
  b.color(kCurve[0], kCurve[1], kCurve[2]);
  for (const auto& piece : curve.pieces) {
    b.begin(gl::LineStrip);
    for (const glm::dvec2& p : piece) b.vertex2f(float(p.x), float(p.y));
    b.end();
  }
  b.state.lineWidth = 1;
  if (!curve.points.empty()) {  // a double point: the curve is one point
    b.state.pointSize = 12;
    b.begin(gl::Points);
    for (const glm::dvec2& p : curve.points) b.vertex2f(float(p.x), float(p.y));
    b.end();
  }
  if (centres.dimension == 0) {
    b.comment(lab::tr("the centre (magenta)"));
    b.state.pointSize = 8;
    b.color(kCentre[0], kCentre[1], kCentre[2]);
    b.begin(gl::Points);
    b.vertex2f(float(centres.point[0].value()), float(centres.point[1].value()));
    b.end();
  }
  b.state = ff::State();
}

std::vector<glm::dvec2> solvedPoints(const cn::Equation& e, glm::dvec2 c, double half, int count) {
  // (8.1) as a polynomial in x2: A x2^2 + B x2 + C = 0 with A = a22, B = 2 (a12 x1 + a23),
  // C = a11 x1^2 + 2 a13 x1 + a33.
  std::vector<glm::dvec2> out;
  for (int i = 0; i < count; ++i) {
    const double x1 = c.x - half + 2 * half * (i + 0.5) / count;
    const double A = e.at(1, 1), B = 2 * (e.at(0, 1) * x1 + e.at(1, 2)), C = e.at(0, 0) * x1 * x1 + 2 * e.at(0, 2) * x1 + e.at(2, 2);
    std::vector<double> roots;
    if (A == 0) {
      if (B != 0) roots.push_back(-C / B);
    } else {
      const double disc = B * B - 4 * A * C;
      if (disc >= 0) {
        roots.push_back((-B + std::sqrt(disc)) / (2 * A));
        if (disc > 0) roots.push_back((-B - std::sqrt(disc)) / (2 * A));
      }
    }
    for (double x2 : roots)
      if (std::abs(x2 - c.y) < half * 0.97 && std::abs(x1 - c.x) < half * 0.97) out.push_back({x1, x2});
  }
  return out;
}

void quadricCamera(ff::View& v, double yaw, double pitch, double distance, double aspect) {
  setCamera(v, Camera::orbit(yaw, pitch, distance, {0, 0, 0}, 35), aspect);
  v.lightModel.twoSide = true;  // the inside of an open surface is lit too (GL_LIGHT_MODEL_TWO_SIDE)
  v.lights[0].enabled = true;
  v.lights[0].position = {0.4f, 1, 0.8f, 0};  // a directional light from above right, behind the eye
}

// A quadric's canonical form and its surface cut by the cube, computed once per equation: the
// frames of a scene redraw the same quadrics (the camera moves, the surfaces do not), and
// computing them again was a third of a frame of `table` (16 quadrics) on llvmpipe.
struct DrawnQuadric {
  cn::Canonical k;
  cn::Surface s;
};
static const DrawnQuadric& drawnQuadric(const cn::Equation& e, double half, int resolution) {
  static std::map<std::vector<double>, DrawnQuadric> cache;
  std::vector<double> key{double(e.n), half, double(resolution)};
  for (int i = 0; i <= e.n; ++i)
    for (int j = 0; j <= e.n; ++j) key.push_back(e.at(i, j));
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  if (cache.size() >= 64) cache.clear();  // a panel's sliders make a new equation each step
  DrawnQuadric d{cn::canonical(e), {}};
  d.s = cn::surface(e, d.k, {0, 0, 0}, half, resolution);
  return cache.emplace(std::move(key), std::move(d)).first->second;
}

// The cube's edges as an exported program draws them: the loops above, in C.
static const char* const kBox = R"(/* The cube |x_i| <= half that cuts the surface: its 12 edges, 4 along each axis */
void box (float half)
{
    glBegin (GL_LINES);
    for (int a = 0; a < 3; a++)
        for (int s1 = -1; s1 <= 1; s1 += 2)
            for (int s2 = -1; s2 <= 1; s2 += 2) {
                float p[3], q[3];  /* the edge from p to q along the axis a */
                p[a] = -half;
                q[a] = half;
                p[(a + 1) % 3] = q[(a + 1) % 3] = s1 * half;
                p[(a + 2) % 3] = q[(a + 2) % 3] = s2 * half;
                glVertex3fv (p);
                glVertex3fv (q);
            }
    glEnd ( );
}
)";

void drawQuadric(Builder& b, const cn::Equation& e, double half, int resolution) {
  const DrawnQuadric& drawn = drawnQuadric(e, half, resolution);
  const cn::Canonical& k = drawn.k;
  const cn::Surface& s = drawn.s;
  b.pushMatrix();
  b.rotate(-90, 1, 0, 0);  // x3 up on the screen, for the box, the axes and the surface alike
  // The box that cuts the surface, as 12 grey edges.
  b.state = ff::State();
  b.state.depthTest = true;
  b.color(0.7f, 0.7f, 0.7f);
  b.comment(lab::fill(lab::tr("the box |x1|, |x2|, |x3| <= {} that cuts the surface: its 12 edges, grey"), {ff::cNumber(float(half))}));
  b.begin(gl::Lines);
  const float h = float(half);
  for (int a = 0; a < 3; ++a)
    for (int sgn1 : {-1, 1})
      for (int sgn2 : {-1, 1}) {
        glm::vec3 p(0), q(0);
        p[a] = -h; q[a] = h;
        p[(a + 1) % 3] = q[(a + 1) % 3] = float(sgn1) * h;
        p[(a + 2) % 3] = q[(a + 2) % 3] = float(sgn2) * h;
        b.vertex3f(p.x, p.y, p.z); b.vertex3f(q.x, q.y, q.z);
      }
  b.end(std::make_shared<const ff::Procedure>(ff::Procedure{"box", kBox, "box (" + ff::cNumber(h) + ")", {}}));
  axes(b, float(std::round(600.0 * half) / 1000), 2);  // 0.6 of the cube's half side, to 3 places (0.96)
  if (!s.positions.empty()) {
    b.comment(e.text() + ": " + lab::tr(cn::type(k)));
    b.state.lighting = true;
    b.state.front.ambient = {0.45f, 0.3f, 0.15f, 1};
    b.state.front.diffuse = {0.95f, 0.6f, 0.25f, 1};
    b.state.back.ambient = {0.15f, 0.25f, 0.45f, 1};
    b.state.back.diffuse = {0.35f, 0.55f, 0.95f, 1};
    b.state.front.specular = b.state.back.specular = {0.3f, 0.3f, 0.3f, 1};
    b.state.front.shininess = b.state.back.shininess = 20;
    // The surface a little behind its own depth (glPolygonOffset (1, 1)): the axes and the box's
    // edges that lie in it (the x3 axis in both secant planes x1^2 = x2^2, the cut along the box)
    // are drawn in front, on every rasterizer, instead of fighting it for the same depth.
    b.state.polygonOffsetFill = true;
    b.state.offsetFactor = b.state.offsetUnits = 1;
    b.begin(gl::Triangles);
    for (size_t i = 0; i < s.positions.size(); ++i) {
      b.normal(float(s.normals[i].x), float(s.normals[i].y), float(s.normals[i].z));
      b.vertex3f(float(s.positions[i].x), float(s.positions[i].y), float(s.positions[i].z));
    }
    b.end(surfaceProcedure(e, s, half, cn::type(k)));
    b.state.lighting = false;
    b.state.polygonOffsetFill = false;
  }
  if (!s.lines.empty() || !s.points.empty()) {
    b.state.lineWidth = 4;
    b.state.pointSize = 10;
    b.color(kCurve[0], kCurve[1], kCurve[2]);
    b.comment(lab::tr("the surface's real lines (where it is only lines)"));
    for (const auto& l : s.lines) {
      b.begin(gl::LineStrip);
      for (const glm::dvec3& p : l) b.vertex3f(float(p.x), float(p.y), float(p.z));
      b.end();
    }
    if (!s.points.empty()) {
      b.comment(lab::tr("the surface's real points (where it is only points)"));
      b.begin(gl::Points);
      for (const glm::dvec3& p : s.points) b.vertex3f(float(p.x), float(p.y), float(p.z));
      b.end();
    }
  }
  b.state = ff::State();
  b.popMatrix();
  b.flush();
}

std::vector<std::string> matrixRows(const lab::proj::Mat& m) {
  std::vector<std::string> out;
  std::vector<size_t> width(m.at(0).size(), 0);
  for (const auto& r : m)
    for (size_t j = 0; j < r.size(); ++j) width[j] = std::max(width[j], r[j].str().size());
  for (const auto& r : m) {
    std::string s = "[ ";
    for (size_t j = 0; j < r.size(); ++j) {
      const std::string v = r[j].str();
      s += std::string(width[j] - v.size(), ' ') + v + "  ";
    }
    out.push_back(s + "]");
  }
  return out;
}

std::string numbers(const cn::Invariants& inv) {
  return "delta = " + inv.delta.str() + ", Delta = " + inv.Delta.str() + ", r = " + std::to_string(inv.r) +
         ", R = " + std::to_string(inv.R);
}

}  // namespace quadrics
