#include "common/ff/builder.hpp"

#include <stdexcept>

namespace lab::ff {

Builder::Builder(FrameDesc& d) : d_(d) {
  if (d_.views.empty()) d_.views.emplace_back();
}

void Builder::newView(int x, int y, int width, int height) {
  flush();
  if (depth_ != 0) throw std::logic_error("a view ends with glPushMatrix not popped");
  chained_ = false;
  View v;
  v.x = x;
  v.y = y;
  v.width = width;
  v.height = height;
  d_.views.push_back(v);
}

void Builder::color(float r, float g, float b, float a) {
  state.color = {r, g, b, a};  // GL's current colour, which a block's glColor changes too
  if (inBlock_) block_.attribs |= Immediate::Color;
}
void Builder::normal(float x, float y, float z) {
  current_.normal = {x, y, z};
  if (inBlock_) block_.attribs |= Immediate::Normal;
}
void Builder::texCoord1(float s) {
  current_.texcoord = {s, 0, 0, 1};
  if (inBlock_) block_.attribs |= Immediate::TexCoord1;
}
void Builder::texCoord2(float s, float t) {
  current_.texcoord = {s, t, 0, 1};
  if (inBlock_) block_.attribs |= Immediate::TexCoord2;
}

void Builder::begin(unsigned mode) {
  if (inBlock_) throw std::logic_error("glBegin inside glBegin");
  inBlock_ = true;
  block_ = Immediate();
  block_.mode = mode;
  block_.integer = true;
}

void Builder::vertex(glm::vec4 p, int size, bool integer) {
  if (!inBlock_) throw std::logic_error("glVertex outside glBegin / glEnd");
  Vertex v = current_;
  v.position = p;
  v.color = state.color;
  if (block_.vertices.empty()) block_.positionSize = size;
  block_.positionSize = std::max(block_.positionSize, size);
  block_.integer = block_.integer && integer;
  block_.vertices.push_back(v);
}
void Builder::vertexForm(char type, bool vectorForm) {
  if (!inBlock_) throw std::logic_error("a glVertex form outside glBegin / glEnd");
  if (type != 's' && type != 'i' && type != 'f' && type != 'd') throw std::logic_error("glVertex type must be s, i, f or d");
  block_.type = type;
  block_.vectorForm = vectorForm;
}

void Builder::vertex2i(int x, int y) { vertex({float(x), float(y), 0, 1}, 2, true); }
void Builder::vertex2f(float x, float y) { vertex({x, y, 0, 1}, 2, false); }
void Builder::vertex3f(float x, float y, float z) { vertex({x, y, z, 1}, 3, false); }
void Builder::vertex4f(float x, float y, float z, float w) { vertex({x, y, z, w}, 4, false); }

void Builder::matrix(MatrixOp op) {
  if (inBlock_) throw std::logic_error("a matrix call between glBegin and glEnd");
  chained_ = true;
  if (op.kind == MatrixOp::Push) ++depth_;
  if (op.kind == MatrixOp::Pop && --depth_ < 0) throw std::logic_error("glPopMatrix with nothing pushed");
  pending_.push_back(op);
}

void Builder::flush() {
  if (pending_.empty()) return;
  if (view().draws.empty() || !view().draws.back().chained) throw std::logic_error("matrix calls after the view's last draw only");
  for (const MatrixOp& o : pending_) view().draws.back().after.push_back(o);
  pending_.clear();
}

void Builder::end() {
  if (!inBlock_) throw std::logic_error("glEnd without glBegin");
  inBlock_ = false;
  if (block_.type == 's' || block_.type == 'i')
    for (const Vertex& v : block_.vertices)
      for (int k = 0; k < block_.positionSize; ++k)
        if (v.position[k] != float(long(v.position[k]))) throw std::logic_error("glVertex*s / *i with a fractional coordinate");
  if (block_.vertices.empty()) block_.integer = false;
  add(block_);
}

void Builder::end(std::shared_ptr<const Procedure> p) {
  block_.procedure = std::move(p);
  end();
}

void Builder::drawnBy(size_t mark, std::shared_ptr<const Procedure> p) {
  std::vector<Draw>& ds = view().draws;
  if (mark >= ds.size()) throw std::logic_error("drawnBy: no draw since the mark");
  for (size_t i = mark; i < ds.size(); ++i)
    if (ds[i].chained || !ds[i].transform.empty() || ds[i].procedure)
      throw std::logic_error("drawnBy: a procedure's draws have no transform of their own");
  ds[mark].procedure = std::move(p);
  ds[mark].procedureDraws = ds.size() - mark;
}

void Builder::rect(float x1, float y1, float x2, float y2) { add(Rect{x1, y1, x2, y2, false}); }
void Builder::recti(int x1, int y1, int x2, int y2) { add(Rect{float(x1), float(y1), float(x2), float(y2), true}); }
void Builder::quadric(const Quadric& q) { add(q); }
void Builder::evaluator(const Evaluator& e) { add(e); }

void Builder::add(Geometry g) {
  Draw dr;
  if (chained_) {
    if (!transform.empty()) throw std::logic_error("Builder::transform set inside a hierarchy: use the stack calls");
    dr.chained = true;
    dr.transform = std::move(pending_);
    pending_.clear();
  } else {
    dr.transform = transform;
  }
  dr.state = state;
  dr.geometry = std::move(g);
  dr.comment = std::move(comment_);
  comment_.clear();
  view().draws.push_back(std::move(dr));
}

}  // namespace lab::ff
