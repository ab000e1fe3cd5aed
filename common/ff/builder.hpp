// Writing a frame of the model the way the course writes GL: glColor, glBegin, glVertex, glEnd,
// glRect, with the state (glPointSize, glPolygonMode, glEnable, ...) set on `state` in between.
// Each glEnd (glRect, quadric) appends one Draw with the state in force. GL-free.
#pragma once
#include <string>

#include "common/ff/model.hpp"

namespace lab::ff {

class Builder {
public:
  explicit Builder(FrameDesc& d);  // one view over the whole frame
  FrameDesc& frame() { return d_; }
  View& view() { return d_.views.back(); }
  void newView(int x, int y, int width, int height);

  State state;          // what the next draw is drawn with
  Transform transform;  // the next draw's modelling transform (after the view)
  // The comment an export prints above the next draw: what it draws, in graphics terms (issue 30).
  void comment(std::string c) { comment_ = std::move(c); }
  // A shared helper's own description of its draw, kept only when the caller said nothing.
  void commentIfNone(std::string c) {
    if (comment_.empty()) comment_ = std::move(c);
  }

  void color(float r, float g, float b, float a = 1);  // glColor: the state's, or the vertex's in a block
  void normal(float x, float y, float z);
  void texCoord1(float s);
  void texCoord2(float s, float t);
  void begin(unsigned mode);
  void vertex2i(int x, int y);
  void vertex2f(float x, float y);
  void vertex3f(float x, float y, float z);
  void end();
  // glEnd of a block that an exported program draws by calling `p` (the same vertices, computed).
  void end(std::shared_ptr<const Procedure> p);
  // The draws made since `mark` (view().draws.size() then) are, in an export, one call of `p`.
  size_t mark() { return view().draws.size(); }
  void drawnBy(size_t mark, std::shared_ptr<const Procedure> p);
  void rect(float x1, float y1, float x2, float y2);  // glRectf
  void recti(int x1, int y1, int x2, int y2);
  void quadric(const Quadric& q);
  void evaluator(const Evaluator& e);  // glMap1f / glMap2f + glEvalCoord or glMapGrid + glEvalMesh (8.2.2)
  void vertex4f(float x, float y, float z, float w);  // w = 0: a point at infinity (3.1)
  // The glVertex form of the open block's vertices (2.3.1): type 's', 'i', 'f' or 'd', and the v
  // form (from an array); 's' and 'i' take whole coordinates only (std::logic_error otherwise).
  void vertexForm(char type, bool vectorForm);

  // The matrix stack written as the course writes a hierarchy (3.3): glPushMatrix,
  // glTranslatef, ... glPopMatrix between the draws. Once one of these is called, the view's
  // draws are chained (Draw::chained): each continues the modelview the previous one left, and
  // `transform` must stay empty. flush() (or newView) ends the view's hierarchy.
  void pushMatrix() { matrix(ff::push()); }
  void popMatrix() { matrix(ff::pop()); }
  void translate(double x, double y, double z) { matrix(ff::translate(x, y, z)); }
  void rotate(double degrees, double x, double y, double z) { matrix(ff::rotate(degrees, x, y, z)); }
  void scale(double x, double y, double z) { matrix(ff::scale(x, y, z)); }
  void multMatrix(const glm::mat4& m) { matrix(ff::multMatrix(m)); }
  void matrix(MatrixOp op);
  void flush();

private:
  void vertex(glm::vec4 p, int size, bool integer);
  void add(Geometry g);
  FrameDesc& d_;
  bool inBlock_ = false;
  Immediate block_;
  Vertex current_;
  std::string comment_;
  bool chained_ = false;
  Transform pending_;  // stack ops since the last draw
  int depth_ = 0;
};

}  // namespace lab::ff
