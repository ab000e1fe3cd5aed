#include "labs/blending/blending.hpp"

namespace blending {

namespace gl = lab::ff::gl;

const std::vector<unsigned>& factors() {
  static const std::vector<unsigned> f = {gl::Zero, gl::One, gl::SrcAlpha, gl::OneMinusSrcAlpha, gl::DstAlpha,
                                          gl::OneMinusDstAlpha, gl::SrcColor, gl::OneMinusSrcColor, gl::DstColor,
                                          gl::OneMinusDstColor, gl::ConstantColor, gl::OneMinusConstantColor,
                                          gl::ConstantAlpha, gl::OneMinusConstantAlpha, gl::SrcAlphaSaturate};
  return f;
}
const std::vector<unsigned>& equations() {
  static const std::vector<unsigned> e = {gl::FuncAdd, gl::FuncSubtract, gl::FuncReverseSubtract, gl::Min, gl::Max};
  return e;
}
std::string name(const char* context, unsigned v) {
  const std::string n = lab::ff::enumName(context, v);
  return n.rfind("GL_", 0) == 0 ? n.substr(3) : n;
}
std::vector<std::pair<std::string, int>> factorChoices() {
  std::vector<std::pair<std::string, int>> c;
  for (unsigned f : factors()) c.push_back({lab::ff::enumName("blend", f), int(f)});
  return c;
}
std::vector<std::pair<std::string, int>> equationChoices() {
  std::vector<std::pair<std::string, int>> c;
  for (unsigned e : equations()) c.push_back({lab::ff::enumName("equation", e), int(e)});
  return c;
}

glm::vec4 color(const lab::Color& c) { return {c[0], c[1], c[2], c[3]}; }

void flat(Builder& b, double w, double h) { b.view().projection = {ff::ortho2D(0, w, 0, h)}; }

void rect(Builder& b, float x, float y, float w, float h, const glm::vec4& c) {
  b.color(c.r, c.g, c.b, c.a);
  b.begin(gl::Quads);
  b.vertex2f(x, y);
  b.vertex2f(x + w, y);
  b.vertex2f(x + w, y + h);
  b.vertex2f(x, y + h);
  b.end();
}

}  // namespace blending
