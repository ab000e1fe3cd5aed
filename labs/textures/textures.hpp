// What a texturing scene is, GL-free: textures (texels from code or a file, wrap and filter
// rules, border colour, mipmap levels, sub-images) and textured quads in a 2D view — or one lit,
// textured GLU sphere. describe() turns it into the fixed-function model (common/ff), drawn by
// the modern renderer and the legacy twin (glTexImage2D, glTexParameter, glTexCoord); the CPU
// probes sample the same Setup with common/texture.
#pragma once
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/kit/kit.hpp"
#include "common/math/texture.hpp"

namespace textures {

using lab::kit::kWhite;

using lab::tex::Texels;

// Texture objects are the model's own (common/ff/model.hpp): texels, wrap and filter rules,
// border colour, mipmap levels, sub-images.
using lab::ff::SubImage;
using lab::ff::Texture;

struct Quad {
  glm::vec2 corners[4];    // counter-clockwise, in design units (gluOrtho2D(0, width, 0, height))
  glm::vec2 texcoords[4];  // (s, t); 1D textures use s only
  int texture = 0;         // index into Setup::textures
  std::string comment;     // what an export says it shows; empty: the texture, the rectangle, its (s, t)
};

struct Setup {
  float width = 800, height = 600;  // the design size: TexScene sets it to LAB_SCENE's
  glm::vec3 background{0.12f, 0.12f, 0.14f};
  std::vector<Texture> textures;
  std::vector<Quad> quads;
  // 7.3.1: after all textures are made, delete texture `deleteIndex`'s object and make texture
  // `replacementIndex` only then, with glGenTextures handing out a name again (-1: none).
  int deleteIndex = -1, replacementIndex = -1;
  // A lit, textured gluSphere (GLU's texture coordinates), GL_MODULATE with the lit colour.
  bool sphere = false;
  int sphereTexture = 0;
  float sphereAngle = 0;  // degrees about the vertical axis
};

// The textures chapter's description: the quads in gluOrtho2D with glTexCoord before each
// glVertex in glBegin(GL_QUADS), after the lit, textured gluSphere.
lab::ff::FrameDesc describe(const Setup& s, const lab::Frame& f);

// The base of every textures scene: a scene builds its Setup from its parameters and adds its
// labels; the kit's frame is the Setup described.
class TexScene : public lab::kit::KitScene {
public:
  TexScene() : KitScene(Still) {}
  virtual Setup setup(const lab::Frame& f) const = 0;

protected:
  virtual void labels(const Setup&, lab::Frame&) const {}
  void build(lab::ff::Builder& b, lab::Frame& f) const final;
};

// An axis-aligned quad (x0, y0)-(x1, y1) with texture coordinates (s0, t0)-(s1, t1).
Quad rect(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1, int texture);

}  // namespace textures
