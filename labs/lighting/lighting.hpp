// What a lighting scene is, GL-free: a camera, the light model, up to 8 lights, and objects
// (GLU quadrics or a ground grid) each with its front and back material. describe() turns it
// into the fixed-function model (common/ff), which the framework draws with the modern renderer
// and the legacy twin (glLight, glMaterial, gluSphere); the CPU probes shade the same Setup with
// common/lighting.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <cstdio>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "common/kit/kit.hpp"
#include "common/math/lighting.hpp"
#include "common/app/scene.hpp"

namespace lighting {

using lab::kit::kWhite;

using lab::light::Light;
using lab::light::LightModel;
using lab::light::Material;

struct Object {
  enum Kind { Sphere, Cylinder, Disk, Grid } kind = Sphere;
  float radius = 1, topRadius = 1, height = 1;  // sphere / cylinder / disk (radius: outer)
  int slices = 48, stacks = 32;                 // grid: stacks = divisions per side
  glm::mat4 model{1.0f};                        // applied after the camera (glMultMatrix)
  Material front, back;
  std::string comment;  // what an export says it is; empty: its shape and material (describe)
  int texture = -1;     // a quadric's texture (Setup::textures, GLU's coordinates, GL_MODULATE); -1: none
};

struct Camera {
  float fovy = 35, znear = 1, zfar = 100;  // gluPerspective (aspect = frame width / height)
  glm::vec3 eye{0, 0, 8}, center{0, 0, 0}, up{0, 1, 0};
};

struct Setup {
  Camera camera;
  LightModel model;
  // Positions and spot directions in *world* coordinates: the lights are set right after
  // gluLookAt, so GL transforms them by the viewing matrix, as the course does.
  std::array<Light, lab::light::kMaxLights> lights = lab::light::Lighting::defaultLights();
  std::vector<Object> objects;
  glm::vec3 background{0, 0, 0};
  bool perFragment = false;  // Phong instead of the fixed-function Gouraud
  // Planar shadows (5.5): objects squashed onto the plane by the shadow matrix of one light.
  bool shadows = false;
  glm::vec4 shadowPlane{0, 1, 0, 0};  // a x + b y + c z + d = 0, world coordinates
  int shadowLight = 0;
  glm::vec4 shadowColor{0.1f, 0.1f, 0.12f, 1};
  // 7.1's texture objects, for objects with a texture (5.2's separate specular colour shows on them).
  std::vector<lab::ff::Texture> textures;
  // The same scene side by side, one view per entry, left to right, each as wide as the frame over
  // their number (empty: one view with `model`). The views differ in GL_LIGHT_MODEL_COLOR_CONTROL
  // only (each entry's separateSpecular); the rest of each is `model`'s (adjust).
  std::vector<LightModel> sideBySide;
};

glm::mat4 viewMatrix(const Camera& c);                        // gluLookAt
glm::mat4 projectionMatrix(const Camera& c, float aspect);    // gluPerspective
// The planar projected shadow matrix: points -> their shadow on `plane` seen from `light`.
glm::mat4 shadowMatrix(const glm::vec4& plane, const glm::vec4& light);
// The lights moved to eye coordinates, as glLight stores them.
lab::light::Lighting eyeLighting(const Setup& s);

// The lighting chapter's description: the Setup as the fixed-function model (gluPerspective,
// gluLookAt, glLight after the view, glMaterial, GLU quadrics, the ground as GL_QUADS with one
// normal, planar shadows unlit without the depth test).
lab::ff::FrameDesc describe(const Setup& s, const lab::Frame& f);

// The base of every lighting scene: a scene builds its Setup from its parameters and adds its
// labels; the kit's frame is the Setup described, drawn modern or legacy (the fixed-function
// pipeline lights per vertex only).
class LitScene : public lab::kit::KitScene {
public:
  LitScene() : KitScene(Still) {}
  // The scene's Setup for its own parameters (the CPU probes shade it too).
  virtual Setup setup(const lab::Frame& f) const = 0;

protected:
  virtual void labels(const Setup&, lab::Frame&) const {}
  void build(lab::ff::Builder& b, lab::Frame& f) const final;
protected:
  // The parameters every lighting scene has: per-fragment lighting, and every property of
  // light 0, the light model and the material, with the values this scene draws by default —
  // less those the scene has a parameter of its own for (`own`: their keys, e.g. spot's `cutoff`
  // is GL_SPOT_CUTOFF, so the spot scene has no light0.spot_cutoff): one value, one parameter.
  // A property that is set (--set or the panel) overrides what the scene chose, for light 0 and
  // every object.
  void declareCommon(lab::ParamList& l, const std::vector<std::string>& own = {});
  bool perFragment_ = false;
  // The last word on a Setup before it is drawn: the common parameters that are set.
  Setup adjust(Setup s) const;

private:
  // Light 0, the light model and the first object's material as the scene draws them by default:
  // the values the common parameters start from (the panel and --list-params show them).
  void show(const Setup& s);
  Light light_ = Light::defaults(0);
  lab::Color lightAmbient_{0, 0, 0, 1}, lightDiffuse_{1, 1, 1, 1}, lightSpecular_{1, 1, 1, 1};
  lab::Vec3 lightPosition_{0, 0, 1}, spotDirection_{0, 0, -1};
  float lightW_ = 0;
  // Light 0 as the last frame drew it (adjust): what the panel asks whether a spot or attenuation
  // parameter does anything.
  mutable Light drawn_ = Light::defaults(0);
  LightModel model_;
  lab::Color modelAmbient_{0.2f, 0.2f, 0.2f, 1};
  Material material_;
  lab::Color matAmbient_{0.2f, 0.2f, 0.2f, 1}, matDiffuse_{0.8f, 0.8f, 0.8f, 1}, matSpecular_{0, 0, 0, 1},
      matEmission_{0, 0, 0, 1};
  std::vector<lab::Param> common_;  // the light0.*, model.* and material.* parameters declared
};

// Where a world point lands in the frame, in label coordinates (pixels, origin bottom-left).
glm::vec2 toWindow(const Setup& s, const lab::Frame& f, const glm::vec3& world);

// A gluSphere of `radius` at `centre`, the same material front and back (48 slices, 32 stacks).
Object sphereAt(const glm::vec3& centre, float radius, const Material& m);
// The ground: a square of side 2 half in the plane y = lift, in divisions x divisions quads.
Object groundGrid(float half, int divisions, const Material& m, float lift = 0);
// A small sphere that marks where a point light is: emission only, lit by nothing.
Object lampMarker(const glm::vec3& at, float radius, int slices, int stacks);

// Named materials for the scenes.
Material material(glm::vec3 diffuse, glm::vec3 specular = glm::vec3(0), float shininess = 0);

}  // namespace lighting
