// What a texturing scene is, GL-free: textures (texels from code or a file, wrap and filter
// rules, border colour, mipmap levels, sub-images) and textured quads in a 2D view — or one lit,
// textured GLU sphere. renderer.cpp draws a Setup with shaders, legacy.cpp with glTexImage2D,
// glTexParameter and glTexCoord; the CPU probes sample it with common/texture.
#pragma once
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/described_scene.hpp"
#include "common/texture.hpp"

namespace textures {

using lab::tex::Texels;

struct SubImage {  // glTexSubImage2D(GL_TEXTURE_2D, 0, x, y, w, h, ...): (0, 0) is bottom-left
  int x = 0, y = 0;
  Texels texels;
};

struct Texture {
  int dim = 2;                                 // GL_TEXTURE_1D or GL_TEXTURE_2D
  Texels image;
  int wrapS = lab::tex::Repeat, wrapT = lab::tex::Repeat;  // GL's defaults
  int magFilter = lab::tex::Linear;
  int minFilter = lab::tex::Linear;            // (GL's default is GL_NEAREST_MIPMAP_LINEAR)
  bool mipmaps = false;                        // upload levels 1.. as well (common/texture halve())
  glm::vec4 border{0, 0, 0, 0};                // GL_TEXTURE_BORDER_COLOR
  std::vector<SubImage> subImages;             // applied in order after glTexImage
};

struct Quad {
  glm::vec2 corners[4];    // counter-clockwise, in design units (gluOrtho2D(0, width, 0, height))
  glm::vec2 texcoords[4];  // (s, t); 1D textures use s only
  int texture = 0;         // index into Setup::textures
};

struct Setup {
  float width = 800, height = 600;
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

// The texel levels both pipelines upload: level 0, and with mipmaps every halving down to 1 x 1.
std::vector<Texels> levels(const Texture& t);

// Drawn by renderer.cpp (core profile) and legacy.cpp (fixed function).
struct ModernRenderer;
struct ModernRendererDeleter {
  void operator()(ModernRenderer*) const;
};
using ModernRendererPtr = std::unique_ptr<ModernRenderer, ModernRendererDeleter>;
ModernRendererPtr makeModernRenderer();
void drawModern(ModernRenderer&, const Setup&, const lab::Frame&);
void drawLegacySetup(const Setup&, const lab::Frame&);

// The textures chapter's two pipelines, for lab::DescribedScene.
struct Pipelines {
  using Setup = textures::Setup;
  using RendererPtr = ModernRendererPtr;
  static RendererPtr makeRenderer() { return makeModernRenderer(); }
  static void drawModern(ModernRenderer& r, const Setup& s, const lab::Frame& f) { textures::drawModern(r, s, f); }
  static void drawLegacy(const Setup& s, const lab::Frame& f) { drawLegacySetup(s, f); }
};
using TexScene = lab::DescribedScene<Pipelines>;

// An axis-aligned quad (x0, y0)-(x1, y1) with texture coordinates (s0, t0)-(s1, t1).
Quad rect(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1, int texture);
void label(const Setup& s, lab::Frame& f, float x, float y, const std::string& text, lab::Color c = {1, 1, 1, 1});
// Where the framework finds the images the build makes (textures/*.png): $LAB_TEXTURE_DIR or
// the folder configured at build time.
std::string textureDir();

}  // namespace textures
