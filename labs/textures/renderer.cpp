// The modern renderer of a texturing Setup: texture objects made with glTexImage1D/2D (every
// mipmap level uploaded from common/texture's halve()), glTexSubImage2D, glTexParameter with
// GL_CLAMP rebuilt in shaders/textures/tex.frag, and quads split as GL splits GL_QUADS.
#include <cstdint>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "common/gpu.hpp"
#include "common/quadric.hpp"
#include "labs/textures/setup.hpp"

namespace textures {

struct ModernRenderer {
  ~ModernRenderer() {
    if (!ids.empty()) glDeleteTextures(GLsizei(ids.size()), ids.data());
  }
  lab::Program program{"textures/tex.vert", "textures/tex.frag"};
  lab::Mesh mesh{{{0, 3}, {1, 2}, {2, 3}}};    // the quads, a few vertices each frame
  lab::Mesh sphere{{{0, 3}, {1, 2}, {2, 3}}};  // gluSphere's triangles, built once
  // The texture objects of the last Setup drawn, and a fingerprint of what they hold: they are
  // made again only when a parameter changed what the textures are, not every frame.
  uint64_t texturesKey = 0;
  std::vector<GLuint> ids;
};

void ModernRendererDeleter::operator()(ModernRenderer* r) const { delete r; }
ModernRendererPtr makeModernRenderer() { return ModernRendererPtr(new ModernRenderer()); }

namespace {

// FNV-1a over everything a Setup's texture objects depend on.
uint64_t fingerprint(const Setup& s) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  auto texels = [&](const Texels& t) {
    mix(&t.width, sizeof t.width);
    mix(&t.height, sizeof t.height);
    mix(t.rgba.data(), t.rgba.size());
  };
  for (const Texture& t : s.textures) {
    const int rules[6] = {t.dim, t.wrapS, t.wrapT, t.magFilter, t.minFilter, int(t.mipmaps)};
    mix(rules, sizeof rules);
    mix(&t.border[0], sizeof(float) * 4);
    texels(t.image);
    for (const SubImage& sub : t.subImages) {
      mix(&sub.x, sizeof sub.x);
      mix(&sub.y, sizeof sub.y);
      texels(sub.texels);
    }
  }
  const int order[3] = {int(s.textures.size()), s.deleteIndex, s.replacementIndex};
  mix(order, sizeof order);
  return h;
}

// One texture object per Texture.
GLuint makeTexture(const Texture& t) {
  GLuint id = 0;
  glGenTextures(1, &id);
  const GLenum target = t.dim == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
  glBindTexture(target, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const std::vector<Texels> levels = textures::levels(t);
  for (size_t l = 0; l < levels.size(); ++l) {
    const Texels& L = levels[l];
    if (t.dim == 1) glTexImage1D(target, GLint(l), GL_RGBA8, L.width, 0, GL_RGBA, GL_UNSIGNED_BYTE, L.rgba.data());
    else glTexImage2D(target, GLint(l), GL_RGBA8, L.width, L.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, L.rgba.data());
  }
  glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, GLint(levels.size() - 1));
  for (const SubImage& s : t.subImages)
    glTexSubImage2D(target, 0, s.x, s.y, s.texels.width, s.texels.height, GL_RGBA, GL_UNSIGNED_BYTE, s.texels.rgba.data());
  // GL_CLAMP is not a core wrap mode: the shader clamps the coordinate, the sampler does the rest.
  auto wrap = [&](int w) -> GLint {
    if (w != lab::tex::Clamp) return w;
    return t.magFilter == lab::tex::Nearest ? GL_CLAMP_TO_EDGE : GL_CLAMP_TO_BORDER;
  };
  glTexParameteri(target, GL_TEXTURE_WRAP_S, wrap(t.wrapS));
  if (t.dim == 2) glTexParameteri(target, GL_TEXTURE_WRAP_T, wrap(t.wrapT));
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, t.magFilter);
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, t.minFilter);
  glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, &t.border[0]);
  return id;
}

}  // namespace

void drawModern(ModernRenderer& r, const Setup& s, const lab::Frame& f) {
  glClearColor(s.background.r, s.background.g, s.background.b, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const uint64_t key = fingerprint(s);
  if (key != r.texturesKey || r.ids.size() != s.textures.size()) {
    if (!r.ids.empty()) glDeleteTextures(GLsizei(r.ids.size()), r.ids.data());
    r.ids.assign(s.textures.size(), 0);
    for (size_t i = 0; i < s.textures.size(); ++i)
      if (int(i) != s.replacementIndex) r.ids[i] = makeTexture(s.textures[i]);
    if (s.deleteIndex >= 0) {
      // glDeleteTextures frees the name; the next glGenTextures may hand it out again.
      glDeleteTextures(1, &r.ids[size_t(s.deleteIndex)]);
      r.ids[size_t(s.deleteIndex)] = 0;
    }
    if (s.replacementIndex >= 0) r.ids[size_t(s.replacementIndex)] = makeTexture(s.textures[size_t(s.replacementIndex)]);
    r.texturesKey = key;
  }
  const std::vector<GLuint>& ids = r.ids;
  const lab::Program& p = r.program;
  p.use();
  p.set("uTexture1D", 0);
  p.set("uTexture2D", 1);
  auto bind = [&](int index) {
    const Texture& t = s.textures[size_t(index)];
    glActiveTexture(t.dim == 1 ? GL_TEXTURE0 : GL_TEXTURE1);
    glBindTexture(t.dim == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D, ids[size_t(index)]);
    p.set("uOneD", int(t.dim == 1));
    glUniform2i(p.uniform("uClamp"), t.wrapS == lab::tex::Clamp, t.dim == 2 && t.wrapT == lab::tex::Clamp);
  };
  if (s.sphere) {
    glEnable(GL_DEPTH_TEST);
    const glm::mat4 proj = glm::perspective(glm::radians(35.0f), float(f.width) / float(f.height), 1.0f, 100.0f);
    const glm::mat4 mv = glm::rotate(glm::rotate(glm::lookAt(glm::vec3(0, 0, 7), glm::vec3(0), glm::vec3(0, 1, 0)),
                                                 glm::radians(s.sphereAngle), glm::vec3(0, 1, 0)),
                                     glm::radians(-90.0f), glm::vec3(1, 0, 0));
    if (r.sphere.vertexCount() == 0) {
      lab::QuadricStyle style;
      style.texture = true;  // gluQuadricTexture(q, GL_TRUE)
      std::vector<float> data;
      for (const auto& v : lab::triangles(lab::sphere(style, 2.0, 48, 32)))
        data.insert(data.end(), {v.position.x, v.position.y, v.position.z, v.texcoord.x, v.texcoord.y, v.normal.x, v.normal.y, v.normal.z});
      r.sphere.upload(data);
    }
    p.set("uProjection", proj);
    p.set("uModelView", mv);
    p.set("uNormalMatrix", glm::inverseTranspose(glm::mat3(mv)));
    p.set("uLit", 1);
    // GL_LIGHT0 at its defaults, a white material: the texture shows, shaded.
    p.set("uModelAmbient", glm::vec4(0.2f, 0.2f, 0.2f, 1));
    p.set("uLocalViewer", 0);
    p.set("uSeparateSpecular", 0);
    for (int i = 0; i < 8; ++i) p.set("uLights[" + std::to_string(i) + "].enabled", int(i == 0));
    p.set("uLights[0].ambient", glm::vec4(0, 0, 0, 1));
    p.set("uLights[0].diffuse", glm::vec4(1));
    p.set("uLights[0].specular", glm::vec4(1));
    p.set("uLights[0].position", glm::vec4(0.4f, 0.5f, 1, 0));
    p.set("uLights[0].spotCutoff", 180.0f);
    p.set("uLights[0].constantAttenuation", 1.0f);
    p.set("uMaterial.ambient", glm::vec4(1));
    p.set("uMaterial.diffuse", glm::vec4(1));
    p.set("uMaterial.specular", glm::vec4(0, 0, 0, 1));
    p.set("uMaterial.emission", glm::vec4(0, 0, 0, 1));
    p.set("uMaterial.shininess", 0.0f);
    bind(s.sphereTexture);
    r.sphere.draw(GL_TRIANGLES);
    glDisable(GL_DEPTH_TEST);
  }
  p.set("uLit", 0);
  p.set("uProjection", glm::ortho(0.0f, s.width, 0.0f, s.height, -1.0f, 1.0f));  // gluOrtho2D
  p.set("uModelView", glm::mat4(1));
  for (const Quad& q : s.quads) {
    std::vector<float> data;
    for (int k : {0, 1, 3, 1, 2, 3})  // GL_QUADS (a, b, c, d) -> (a, b, d), (b, c, d)
      data.insert(data.end(), {q.corners[k].x, q.corners[k].y, 0, q.texcoords[k].x, q.texcoords[k].y, 0, 0, 1});
    r.mesh.upload(data);
    bind(q.texture);
    r.mesh.draw(GL_TRIANGLES);
  }
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace textures
