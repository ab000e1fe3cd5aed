// Texture rules of course chapter 7 on the CPU (GL-free): the wrap modes of glTexParameter
// (GL 2.1, 3.8.7), nearest and linear sampling, mipmap levels, and the affine map that three
// correspondences fix between modelling and texture coordinates (7.3.3, exercise 7.4.2).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace lab::tex {

// GL enum values (the same in <GL/gl.h> and glad).
enum : int {
  Repeat = 0x2901, Clamp = 0x2900, ClampToEdge = 0x812F, ClampToBorder = 0x812D, MirroredRepeat = 0x8370,
  Nearest = 0x2600, Linear = 0x2601, NearestMipmapNearest = 0x2700, LinearMipmapNearest = 0x2701,
  NearestMipmapLinear = 0x2702, LinearMipmapLinear = 0x2703,
};

// RGBA8 texels, row 0 first: row 0 is the *bottom* row (t = 0), as glTexImage2D reads them.
struct Texels {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
  uint8_t* at(int x, int y) { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
  const uint8_t* at(int x, int y) const { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
  static Texels filled(int w, int h, glm::u8vec4 c);
};

// The texel index that nearest filtering picks for coordinate s on n texels (i = floor(n s)
// wrapped), or -1 for the border (GL_CLAMP_TO_BORDER outside the texture).
int nearestIndex(int wrap, float s, int n);
// Linear filtering: the two texel indices (or -1: the border) and the weight of the second.
struct LinearTaps { int i0, i1; float beta; };
LinearTaps linearTaps(int wrap, float s, int n);

// Sampling with GL's rules (magnification: nearest or linear), border colour for -1 taps.
glm::vec4 sample(const Texels& t, int wrapS, int wrapT, int filter, glm::vec2 st, glm::vec4 border = glm::vec4(0));

// The next mipmap level: each texel the average of a 2x2 block (rounded), as GL requires no
// particular filter we fix this one, and upload every level ourselves in both pipelines.
Texels halve(const Texels& t);
std::vector<Texels> mipmaps(const Texels& base);  // level 0 .. 1x1

// The affine map (x, y) -> (s, t) fixed by three non-collinear correspondences.
struct Affine2 {
  glm::dmat3 m{1.0};  // column-major: (s, t, 1) = m * (x, y, 1)
  glm::dvec2 operator()(glm::dvec2 p) const { glm::dvec3 r = m * glm::dvec3(p, 1); return {r.x, r.y}; }
};
// Returns false when the three model points are collinear (no unique map).
bool affineFromPoints(const glm::dvec2 model[3], const glm::dvec2 texture[3], Affine2& out);

// Procedural textures (every scene's texels come from code or from a PNG or JPEG file).
Texels checker(int w, int h, int cells, glm::u8vec4 a, glm::u8vec4 b);
Texels numberedGrid(int w, int h);       // each texel a distinct colour: its index visible by hue
Texels rainbow1D(int n);                  // n texels: red .. violet

}  // namespace lab::tex
