// look_at — course 4.1, "Coordonate de vizualizare": gluLookAt and the viewing frame.
//
// Concept: gluLookAt (x0, y0, z0, xref, yref, zref, Vx, Vy, Vz) puts the eye at P0, looking at
// Pref, with V giving the vertical. N = P0 - Pref points back at the eye; the frame is
// n = N / |N|, u = V x n / |V x n|, v = n x u, and the matrix R T of 4.1 (rows u, v, n; last
// column -<u, P0>, -<v, P0>, -<n, P0>) takes world coordinates to viewing coordinates, where the
// eye is at the origin looking down -n. The defaults (P0 = 0, Pref = (0, 0, -1), V = (0, 1, 0))
// give the identity. When V is parallel to N there is no u: the scene says so and draws nothing.
// The notes divide V x n by |V|, a unit vector only when V is perpendicular to N: both shown.
// Controls: the panel's eye, ref and up; drag to orbit the outside observer.
#include "labs/viewing/viewing.hpp"

#include <cmath>
#include <cstdio>

namespace viewing {

class LookAt : public ViewingScene {
public:
  void declare(lab::ParamList& l) override {
    l.vec3("eye", eye_, -15, 15, "P0: where the eye is (x0, y0, z0)");
    l.vec3("ref", ref_, -15, 15, "Pref: the point looked at");
    l.vec3("up", up_, -1, 1, "V: the vertical of the viewing plane");
    declareOutside(l);
  }

protected:
  CameraSpec camera(const lab::Frame&) const override {
    CameraSpec c;
    c.eye = {eye_[0], eye_[1], eye_[2]};
    c.ref = {ref_[0], ref_[1], ref_[2]};
    c.up = {up_[0], up_[1], up_[2]};
    c.projection.kind = Projection::Perspective;
    c.projection.fovy = 50;
    c.projection.aspect = 500.0 / 600.0;
    c.projection.zNear = 1;
    c.projection.zFar = 12;
    return c;
  }
  void explain(const CameraSpec& c, lab::Frame& f) const override {
    using lab::proj::num;
    const lab::view::ViewFrame fr = lab::view::lookAtFrame(c.eye, c.ref, c.up);
    label(f, 12, 508, "N = P0 - Pref = " + str(fr.N, 3));
    if (!fr.ok) {
      label(f, 12, 490, "V = " + str(c.up, 3) + " = " + lab::proj::num(glm::length(c.up) / glm::length(fr.N), 3) + " N", {0.8f, 0, 0, 1});
      return;
    }
    label(f, 12, 490, "n = N / |N| = " + str(fr.n, 3), {0.1f, 0.2f, 0.85f, 1});
    label(f, 12, 472, "u = V x n / |V x n| = " + str(fr.u, 3), {0.85f, 0.1f, 0.1f, 1});
    label(f, 12, 454, "v = n x u = " + str(fr.v, 3), {0.1f, 0.5f, 0.1f, 1});
    label(f, 12, 430, lab::fill(lab::tr("the notes' u = V x n / |V| = {}, length {}"), {str(fr.uNotes, 3), num(fr.uNotesLength, 4)}));
    label(f, 12, 412, fr.uNotesLength > 0.9999 ? lab::tr("  (a unit vector: V is perpendicular to N)")
                                              : lab::tr("  (not a unit vector: V is not perpendicular to N)"));
    const glm::dmat4 rt = lab::view::viewingMatrix(fr, c.eye);
    // In the observer's view, below the view volume: clear of the camera view's axes and ground.
    matrixLabel(f, 512, 176, lab::tr("R T (4.1) = what gluLookAt builds:"), rt);
    const glm::dvec4 ref = rt * glm::dvec4(c.ref, 1);
    label(f, 512, 40, lab::fill(lab::tr("Pref in viewing coordinates: {} = (0, 0, -|N|)"), {str(glm::dvec3(ref), 3)}));
  }

private:
  lab::Vec3 eye_{5, 3, 7}, ref_{0, 0.5f, -1}, up_{0, 1, 0};
};

LAB_SCENE(LookAt, "look_at", "4.1", "gluLookAt: P0, Pref, V, the frame (u, v, n) and R T, seen from outside", 1000, 600);

}  // namespace viewing
