// The modern renderer of a lighting Setup: GLU-exact quadric meshes (common/quadric), one lit
// program (shaders/lighting/lit.*) implementing formula 5.1, and planar shadows.
#include <map>
#include <tuple>

#include <glm/gtc/matrix_inverse.hpp>

#include "common/gpu.hpp"
#include "common/quadric.hpp"
#include "labs/lighting/setup.hpp"

namespace lighting {

struct ModernRenderer {
  lab::Program program{"lighting/lit.vert", "lighting/lit.frag"};
  // One mesh per distinct shape, built the first time it is drawn (not every frame): the key is
  // what the geometry depends on. Parameters dragged in the panel add shapes; past 64 the cache
  // starts over.
  using Key = std::tuple<int, float, float, float, int, int>;
  std::map<Key, lab::Mesh> meshes;
  const lab::Mesh& mesh(const Object& o);
};

void ModernRendererDeleter::operator()(ModernRenderer* r) const { delete r; }
ModernRendererPtr makeModernRenderer() { return ModernRendererPtr(new ModernRenderer()); }

namespace {

// The filled triangles of an object, as gluSphere & co. (or the ground grid) would draw them.
std::vector<lab::QuadricVertex> geometry(const Object& o) {
  switch (o.kind) {
    case Object::Sphere: return lab::triangles(lab::sphere({}, o.radius, o.slices, o.stacks));
    case Object::Cylinder: return lab::triangles(lab::cylinder({}, o.radius, o.topRadius, o.height, o.slices, o.stacks));
    case Object::Disk: return lab::triangles(lab::disk({}, 0.0, o.radius, o.slices, o.stacks));
    case Object::Grid: {
      // The ground: a square of side 2 radius in the plane y = 0, in n x n quads, normal +y,
      // each quad listed counter-clockwise seen from above, as legacy.cpp lists it.
      std::vector<lab::QuadricVertex> v;
      const int n = o.stacks;
      const float s = 2 * o.radius / float(n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const float x0 = -o.radius + float(i) * s, z0 = -o.radius + float(j) * s;
          lab::QuadricVertex a{{x0, 0, z0}, {0, 1, 0}, {}}, b{{x0, 0, z0 + s}, {0, 1, 0}, {}},
              c{{x0 + s, 0, z0 + s}, {0, 1, 0}, {}}, d{{x0 + s, 0, z0}, {0, 1, 0}, {}};
          // Split as GL splits a quad: (a, b, d), (b, c, d), both holding the provoking vertex d;
          // with Gouraud shading the diagonal decides how colours blend across the quad.
          v.insert(v.end(), {a, b, d, b, c, d});
        }
      return v;
    }
  }
  return {};
}

void setMaterial(const lab::Program& p, const char* name, const Material& m) {
  const std::string n = name;
  p.set(n + ".ambient", m.ambient);
  p.set(n + ".diffuse", m.diffuse);
  p.set(n + ".specular", m.specular);
  p.set(n + ".emission", m.emission);
  p.set(n + ".shininess", m.shininess);
}

}  // namespace

const lab::Mesh& ModernRenderer::mesh(const Object& o) {
  const Key key{int(o.kind), o.radius, o.topRadius, o.height, o.slices, o.stacks};
  auto it = meshes.find(key);
  if (it != meshes.end()) return it->second;
  if (meshes.size() >= 64) meshes.clear();
  std::vector<float> data;
  for (const auto& v : geometry(o))
    data.insert(data.end(), {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z});
  lab::Mesh m({{0, 3}, {1, 3}});
  m.upload(data);
  return meshes.emplace(key, std::move(m)).first->second;
}

void drawModern(ModernRenderer& r, const Setup& s, const lab::Frame& f) {
  glEnable(GL_DEPTH_TEST);
  glClearColor(s.background.r, s.background.g, s.background.b, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const glm::mat4 view = viewMatrix(s.camera);
  const glm::mat4 proj = projectionMatrix(s.camera, float(f.width) / float(f.height));
  const lab::light::Lighting eye = eyeLighting(s);
  const lab::Program& p = r.program;
  p.use();
  p.set("uProjection", proj);
  p.set("uModelAmbient", eye.model.ambient);
  p.set("uLocalViewer", int(eye.model.localViewer));
  p.set("uSeparateSpecular", int(eye.model.separateSpecular));
  p.set("uTwoSide", int(eye.model.twoSide));
  p.set("uPerFragment", int(s.perFragment));
  for (int i = 0; i < lab::light::kMaxLights; ++i) {
    const Light& L = eye.lights[size_t(i)];
    const std::string n = "uLights[" + std::to_string(i) + "]";
    p.set(n + ".enabled", int(L.enabled));
    p.set(n + ".ambient", L.ambient);
    p.set(n + ".diffuse", L.diffuse);
    p.set(n + ".specular", L.specular);
    p.set(n + ".position", L.position);
    p.set(n + ".spotDirection", L.spotDirection);
    p.set(n + ".spotExponent", L.spotExponent);
    p.set(n + ".spotCutoff", L.spotCutoff);
    p.set(n + ".constantAttenuation", L.constantAttenuation);
    p.set(n + ".linearAttenuation", L.linearAttenuation);
    p.set(n + ".quadraticAttenuation", L.quadraticAttenuation);
  }
  auto drawObject = [&](const Object& o, const glm::mat4& modelView) {
    p.set("uModelView", modelView);
    p.set("uNormalMatrix", glm::inverseTranspose(glm::mat3(modelView)));
    r.mesh(o).draw(GL_TRIANGLES);
  };
  // The ground first, then the shadows on it, then everything else (the same order as legacy.cpp).
  auto litPass = [&](bool ground) {
    p.set("uLit", 1);
    for (const Object& o : s.objects) {
      if ((o.kind == Object::Grid) != ground) continue;
      setMaterial(p, "uFront", o.front);
      setMaterial(p, "uBack", o.back);
      drawObject(o, view * o.model);
    }
  };
  litPass(true);
  if (s.shadows) {
    // Planar shadows (5.5): each object, flattened onto the plane by the shadow matrix, unlit and
    // dark, drawn over the ground without the depth test (so it cannot fight the ground's depth).
    glDisable(GL_DEPTH_TEST);
    p.set("uLit", 0);
    p.set("uColor", s.shadowColor);
    const glm::mat4 shadow = shadowMatrix(s.shadowPlane, s.lights[size_t(s.shadowLight)].position);
    for (const Object& o : s.objects)
      if (o.kind != Object::Grid) drawObject(o, view * shadow * o.model);
    glEnable(GL_DEPTH_TEST);
  }
  litPass(false);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace lighting
