#include "common/ff/print.hpp"
#include "labs/textures/textures.hpp"

#include <cstdlib>

namespace textures {

lab::ff::FrameDesc describe(const Setup& s, const lab::Frame& f) {
  namespace ff = lab::ff;
  ff::FrameDesc d;
  d.clearColor = glm::vec4(s.background, 1);
  d.textures = s.textures;  // 7.1 step 1: the objects with their texels and rules
  d.deleteIndex = s.deleteIndex;
  d.replacementIndex = s.replacementIndex;
  if (s.sphere) {
    // 7.3: GL_LIGHT0 at its defaults (from (0.4, 0.5, 1) as a direction), a white material, the
    // texture modulating the lit colour; GLU gives the texture coordinates.
    ff::View v;
    v.projection = {ff::perspective(35.0, double(f.width) / double(f.height), 1.0, 100.0)};
    v.view = {ff::lookAt({0, 0, 7}, {0, 0, 0}, {0, 1, 0})};
    v.lights[0].enabled = true;
    v.lights[0].position = {0.4f, 0.5f, 1, 0};
    ff::Draw dr;
    dr.state.depthTest = true;
    dr.state.lighting = true;
    dr.state.front.ambient = dr.state.front.diffuse = glm::vec4(1);
    dr.state.front.specular = glm::vec4(0, 0, 0, 1);
    dr.state.back = dr.state.front;
    dr.state.texture = s.sphereTexture;
    dr.transform = {ff::rotate(s.sphereAngle, 0, 1, 0), ff::rotate(-90, 1, 0, 0)};
    ff::Quadric q;
    q.style.texture = true;  // gluQuadricTexture(q, GL_TRUE): step 4 done by GLU
    q.radius = 2.0;
    q.slices = 48;
    q.stacks = 32;
    dr.geometry = q;
    dr.comment = lab::fill(lab::tr("the globe: a lit sphere of radius 2, its texture coordinates from GLU (gluQuadricTexture), "
                                   "turned {} degrees about y"),
                           {ff::cNumber(s.sphereAngle)});
    v.draws.push_back(dr);
    d.views.push_back(v);
  }
  ff::View flat;
  flat.projection = {ff::ortho2D(0, s.width, 0, s.height)};
  for (const Quad& q : s.quads) {
    ff::Draw dr;
    dr.state.texture = q.texture;  // step 3: texturing on, this object bound
    ff::Immediate b;
    b.mode = ff::gl::Quads;
    b.positionSize = 2;
    const bool oneD = s.textures[size_t(q.texture)].dim == 1;
    b.attribs = oneD ? ff::Immediate::TexCoord1 : ff::Immediate::TexCoord2;
    for (int k = 0; k < 4; ++k) {  // step 4: the texture coordinates, then the vertex
      ff::Vertex v;
      v.position = {q.corners[k].x, q.corners[k].y, 0, 1};
      v.texcoord = {q.texcoords[k].x, oneD ? 0.0f : q.texcoords[k].y, 0, 1};
      b.vertices.push_back(v);
    }
    dr.geometry = b;
    auto pt = [](glm::vec2 p) { return "(" + ff::cNumber(p.x) + ", " + ff::cNumber(p.y) + ")"; };
    const std::string& name = s.textures[size_t(q.texture)].name;
    dr.comment = !q.comment.empty()
                     ? lab::tr(q.comment)
                     : lab::fill(oneD ? lab::tr("the texture {} on the rectangle {} - {}, s from {} to {}")
                                      : lab::tr("the texture {} on the rectangle {} - {}, (s, t) from {} to {}"),
                                 {name.empty() ? std::to_string(q.texture + 1) : name, pt(q.corners[0]), pt(q.corners[2]),
                                  oneD ? ff::cNumber(q.texcoords[0].x) : pt(q.texcoords[0]),
                                  oneD ? ff::cNumber(q.texcoords[2].x) : pt(q.texcoords[2])});
    flat.draws.push_back(dr);
  }
  d.views.push_back(flat);
  return d;
}

Quad rect(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1, int texture) {
  Quad q;
  q.corners[0] = {x0, y0}; q.corners[1] = {x1, y0}; q.corners[2] = {x1, y1}; q.corners[3] = {x0, y1};
  q.texcoords[0] = {s0, t0}; q.texcoords[1] = {s1, t0}; q.texcoords[2] = {s1, t1}; q.texcoords[3] = {s0, t1};
  q.texture = texture;
  return q;
}

void TexScene::build(lab::ff::Builder& b, lab::Frame& f) const {
  Setup s = setup(f);
  s.width = designWidth();
  s.height = designHeight();
  labels(s, f);
  b.frame() = textures::describe(s, f);
}

}  // namespace textures
