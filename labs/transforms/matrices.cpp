// matrices — course 3.2, "Reprezentarea matriceală a transformărilor": the 4x4 matrices.
//
// Concept: in homogeneous coordinates every affine map x -> a x + b (3.1) is one 4x4 matrix
// M_f = [a b; 0 1], so translations, rotations and scalings compose by matrix products. GL keeps
// that matrix (the modelview) and multiplies each vertex [x1, x2, x3, 1] by it. The scene moves
// the unit cube by one call (glTranslatef, glRotatef about Ox1, Ox2, Ox3 or any axis, glScalef, or
// glMultMatrixf with an affine map entered by its rows) and prints the call's matrix beside it,
// with the vertex (1, 1, 1) before (cyan) and after (magenta) the map.
// Controls: the panel chooses the transform and its numbers; drag to orbit the camera.
#include "labs/transforms/transforms.hpp"

#include <cstdio>

namespace transforms {

namespace ff = lab::ff;

class Matrices : public TransformScene {
public:
  enum Kind { Translate, RotateX, RotateY, RotateZ, Rotate, Scale, Affine };
  void declare(lab::ParamList& l) override {
    l.choice("transform", kind_, {{"translate", Translate}, {"rotate_x", RotateX}, {"rotate_y", RotateY},
                                  {"rotate_z", RotateZ}, {"rotate", Rotate}, {"scale", Scale}, {"affine", Affine}},
             LAB_TEXT("which map moves the cube"));
    l.vec3("t", t_, -3, 3, "glTranslatef's vector t");
    l.add("angle", angle_, -180, 180, "glRotatef's angle (degrees, counter-clockwise seen from the axis' tip)");
    l.vec3("axis", axis_, -1, 1, "glRotatef's axis (transform=rotate)");
    l.vec3("s", s_, -3, 3, "glScalef's factors");
    l.vec3("row1", row1_, -3, 3, "affine: the first row of a (x1' = a11 x1 + a12 x2 + a13 x3 + b1)");
    l.vec3("row2", row2_, -3, 3, "affine: the second row of a");
    l.vec3("row3", row3_, -3, 3, "affine: the third row of a");
    l.vec3("b", b_, -3, 3, "affine: the translation part b");
    declareOrbit(l, yaw_, pitch_);
  }
  std::vector<lab::SceneKey> keys() const override { return {{'T', "transform", LAB_TEXT("next transform")}}; }

  std::vector<Probe> probes(const lab::Frame&) const override {
    return {{0, {1, 1, 1, 1}, kCyan, "(1, 1, 1) before"}, {0, matrix() * glm::dvec4(1, 1, 1, 1), kMagenta, "(1, 1, 1) after"}};
  }

protected:
  static glm::dvec3 v(const lab::Vec3& a) { return {a[0], a[1], a[2]}; }
  // The course's matrix of the chosen map (common/math/projective).
  glm::dmat4 matrix() const {
    switch (kind_) {
      case Translate: return lab::proj::translation(v(t_));
      case RotateX: return lab::proj::rotationX(angle_);
      case RotateY: return lab::proj::rotationY(angle_);
      case RotateZ: return lab::proj::rotationZ(angle_);
      case Rotate: return lab::proj::rotation(angle_, v(axis_));
      case Scale: return lab::proj::scaling(v(s_));
      default: return lab::proj::affineMap(glm::transpose(glm::dmat3(v(row1_), v(row2_), v(row3_))), v(b_));
    }
  }
  // The GL call that makes it, as the model's matrix op.
  ff::MatrixOp call() const {
    switch (kind_) {
      case Translate: return ff::translate(t_[0], t_[1], t_[2]);
      case RotateX: return ff::rotate(angle_, 1, 0, 0);
      case RotateY: return ff::rotate(angle_, 0, 1, 0);
      case RotateZ: return ff::rotate(angle_, 0, 0, 1);
      case Rotate: return ff::rotate(angle_, axis_[0], axis_[1], axis_[2]);
      case Scale: return ff::scale(s_[0], s_[1], s_[2]);
      default: return ff::multMatrix(glm::mat4(matrix()));
    }
  }
  std::string callText() const {
    using lab::proj::num;
    char t[160];
    switch (kind_) {
      case Translate: std::snprintf(t, sizeof t, "glTranslatef (%s, %s, %s)", num(t_[0]).c_str(), num(t_[1]).c_str(), num(t_[2]).c_str()); break;
      case RotateX: return lab::fill(lab::tr("glRotatef ({}, 1, 0, 0): about Ox1"), {num(angle_)});
      case RotateY: return lab::fill(lab::tr("glRotatef ({}, 0, 1, 0): about Ox2"), {num(angle_)});
      case RotateZ: return lab::fill(lab::tr("glRotatef ({}, 0, 0, 1): about Ox3"), {num(angle_)});
      case Rotate:
        std::snprintf(t, sizeof t, "glRotatef (%s, %s, %s, %s)", num(angle_).c_str(), num(axis_[0]).c_str(),
                      num(axis_[1]).c_str(), num(axis_[2]).c_str());
        break;
      case Scale: std::snprintf(t, sizeof t, "glScalef (%s, %s, %s)", num(s_[0]).c_str(), num(s_[1]).c_str(), num(s_[2]).c_str()); break;
      default: return lab::tr("glMultMatrixf (M_f): the affine map (3.1)");
    }
    return t;
  }

  void build(Builder& b, lab::Frame& f) const override {
    newView(b, f, 0, 0, 600, 600);
    setCamera(b.view(), Camera::orbit(yaw_, pitch_, 11, {0.5, 0.5, 0.5}), 1.0);
    b.state.depthTest = true;
    grid(b, 10, 1, {0.88f, 0.88f, 0.88f, 1});
    b.comment(lab::tr("the unit cube where it is, as a grey ghost"));
    cube(b, true);
    axes(b, 3);
    b.comment(lab::tr("the cube moved by one call"));
    b.transform = {call()};
    cube(b, false);
    b.transform.clear();
    b.comment(lab::tr("the vertex (1, 1, 1) before and after, over everything"));
    marker(b, {1, 1, 1, 1}, kCyan);
    b.transform = {call()};
    marker(b, {1, 1, 1, 1}, kMagenta);
    b.transform.clear();

    // The numbers: the call, its matrix, and the vertex (1, 1, 1) through it.
    const glm::dmat4 m = matrix();
    label(f, 620, 575, lab::tr("3.2: one map, one 4x4 matrix (homogeneous coordinates)"));
    label(f, 620, 545, callText());
    matrixLabel(f, 620, 520, lab::tr("its matrix (what GL multiplies the modelview by):"), m);
    if (kind_ == Rotate) {
      const glm::dvec3 u = glm::normalize(v(axis_));
      label(f, 620, 430, lab::fill(lab::tr("u = axis / |axis| = {};"), {str(u)}));
      label(f, 620, 412, "R = u u^T (1 - cos) + cos I + sin [u]x");
    } else if (kind_ == Affine) {
      label(f, 620, 430, lab::tr("x -> a x + b: a = the 3x3 block, b = the last column;"));
      label(f, 620, 412, lab::tr("glMultMatrixf reads the 16 numbers column by column"));
    } else if (kind_ == Translate) {
      label(f, 620, 430, lab::tr("a translation is not linear in R^3 (3.2), but it is one"));
      label(f, 620, 412, lab::tr("4x4 matrix in homogeneous coordinates"));
    }
    const glm::dvec4 p(1, 1, 1, 1), q = m * p;
    label(f, 620, 380, lab::tr("the vertex (1, 1, 1):"));
    label(f, 620, 362, lab::fill(lab::tr("  before (cyan)    {}"), {str(p)}), {0, 0.45f, 0.65f, 1});
    label(f, 620, 344, lab::fill(lab::tr("  after (magenta)  M p = {}"), {str(q)}), {0.6f, 0, 0.6f, 1});
    label(f, 620, 314, lab::tr("the corners (1, 0, 0), (0, 1, 0), (0, 0, 1) go to the"));
    label(f, 620, 296, lab::tr("first three columns plus the last:"));
    for (int k = 0; k < 3; ++k) {
      glm::dvec4 e(0, 0, 0, 1);
      e[k] = 1;
      label(f, 620, 278 - 18 * float(k), "  " + str(glm::dvec3(e)) + " -> " + str(glm::dvec3(m * e)));
    }
    label(f, 12, 20, lab::tr("grey: the unit cube [0, 1]^3; coloured: its image. Drag to orbit."));
  }

private:
  int kind_ = Rotate;
  lab::Vec3 t_{1.5f, 0.5f, -1}, axis_{1, 1, 0}, s_{1.5f, 0.75f, 2};
  lab::Vec3 row1_{1, 0.5f, 0}, row2_{0, 1, 0}, row3_{0, 0, 1}, b_{0.5f, 0, 0};
  float angle_ = 60, yaw_ = 35, pitch_ = 25;
};

LAB_SCENE(Matrices, "matrices", "3.2", "Translation, rotations, scaling and an affine map as 4x4 matrices, with a vertex before and after", 1000, 600);

}  // namespace transforms
