#include "labs/lighting/lighting.hpp"

#include "common/ff/print.hpp"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

namespace lighting {

glm::mat4 viewMatrix(const Camera& c) { return glm::lookAt(c.eye, c.center, c.up); }

glm::mat4 projectionMatrix(const Camera& c, float aspect) {
  return glm::perspective(glm::radians(c.fovy), aspect, c.znear, c.zfar);
}

glm::mat4 shadowMatrix(const glm::vec4& p, const glm::vec4& l) {
  // M = (p . l) I - l p^T: maps a point X to the intersection of the line from the light
  // through X with the plane p (for w = 0, a directional light, the parallel projection).
  const float d = glm::dot(p, l);
  glm::mat4 m(0.0f);
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) m[col][row] = (row == col ? d : 0.0f) - l[row] * p[col];
  return m;
}

lab::light::Lighting eyeLighting(const Setup& s) {
  lab::light::Lighting l;
  l.model = s.model;
  const glm::mat4 v = viewMatrix(s.camera);
  for (size_t i = 0; i < s.lights.size(); ++i) {
    l.lights[i] = s.lights[i];
    l.lights[i].position = v * s.lights[i].position;
    l.lights[i].spotDirection = glm::mat3(v) * s.lights[i].spotDirection;
  }
  return l;
}

glm::vec2 toWindow(const Setup& s, const lab::Frame& f, const glm::vec3& world) {
  glm::vec4 c = projectionMatrix(s.camera, float(f.width) / float(f.height)) * viewMatrix(s.camera) * glm::vec4(world, 1);
  return {(c.x / c.w * 0.5f + 0.5f) * float(f.width), (c.y / c.w * 0.5f + 0.5f) * float(f.height)};
}

// The ground's loop as an exported program writes it.
static const char* const kGround =
    "/* The ground (5.4): the square -half..half of the plane y = 0, cut into n x n quads, each\n"
    " * counter-clockwise seen from above. GL lights the vertices only (Gouraud), so a light's cone\n"
    " * or its falloff shows on a floor cut this finely, and not on one big quad. */\n"
    "void ground (float half, int n)\n"
    "{\n"
    "    float s = 2 * half / n;  /* the side of one quad */\n"
    "    glBegin (GL_QUADS);\n"
    "    glNormal3f (0.0, 1.0, 0.0);  /* the floor faces up */\n"
    "    for (int i = 0; i < n; i++)\n"
    "        for (int j = 0; j < n; j++) {\n"
    "            float x0 = -half + i * s, z0 = -half + j * s;  /* the quad's corner nearest (-half, -half) */\n"
    "            glVertex3f (x0, 0.0, z0);\n"
    "            glVertex3f (x0, 0.0, z0 + s);\n"
    "            glVertex3f (x0 + s, 0.0, z0 + s);\n"
    "            glVertex3f (x0 + s, 0.0, z0);\n"
    "        }\n"
    "    glEnd ( );\n"
    "}\n";

static lab::ff::Geometry geometry(const Object& o) {
  using lab::ff::Quadric;
  Quadric q;
  q.radius = o.radius;
  q.slices = o.slices;
  q.stacks = o.stacks;
  switch (o.kind) {
    case Object::Sphere: q.kind = Quadric::Sphere; q.style.texture = o.texture >= 0; return q;
    case Object::Cylinder:
      q.kind = Quadric::Cylinder;
      q.topRadius = o.topRadius;
      q.height = o.height;
      return q;
    case Object::Disk: q.kind = Quadric::Disk; return q;
    case Object::Grid: {
      // The ground: a square of side 2 radius in the plane y = 0, in n x n quads, normal +y, each
      // quad listed counter-clockwise seen from above. An exported program draws it with the
      // same loop, written in C (kGround: the same float operations, so the same vertices).
      lab::ff::Immediate b;
      b.procedure = std::make_shared<const lab::ff::Procedure>(lab::ff::Procedure{
          "ground", kGround, "ground (" + lab::ff::cNumber(o.radius) + ", " + std::to_string(o.stacks) + ")", {}});
      b.mode = lab::ff::gl::Quads;
      b.attribs = lab::ff::Immediate::BlockNormal;
      b.normal = {0, 1, 0};
      const int n = o.stacks;
      const float s = 2 * o.radius / float(n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const float x0 = -o.radius + float(i) * s, z0 = -o.radius + float(j) * s;
          for (glm::vec2 c : {glm::vec2(x0, z0), glm::vec2(x0, z0 + s), glm::vec2(x0 + s, z0 + s), glm::vec2(x0 + s, z0)})
            b.vertices.push_back({{c.x, 0, c.y, 1}, {1, 1, 1, 1}, {0, 1, 0}, {0, 0, 0, 1}});
        }
      return b;
    }
  }
  return q;
}

// What an exported program's comment says of an object: its shape and where it stands ...
static std::string shapeOf(const Object& o) {
  using lab::ff::cNumber;
  using lab::fill;
  using lab::tr;
  const glm::vec3 at(o.model[3]);
  const bool moved = at != glm::vec3(0);
  const std::string where = "(" + cNumber(at.x) + ", " + cNumber(at.y) + ", " + cNumber(at.z) + ")";
  switch (o.kind) {
    case Object::Sphere:
      return moved ? fill(tr("a sphere of radius {} at {}"), {cNumber(o.radius), where}) : fill(tr("a sphere of radius {}"), {cNumber(o.radius)});
    case Object::Cylinder:
      return moved ? fill(tr("a cylinder {} high at {}"), {cNumber(o.height), where}) : fill(tr("a cylinder {} high"), {cNumber(o.height)});
    case Object::Disk:
      return moved ? fill(tr("a disk of radius {} at {}"), {cNumber(o.radius), where}) : fill(tr("a disk of radius {}"), {cNumber(o.radius)});
    case Object::Grid: break;
  }
  return fill(tr("the ground: a square of side {} in {}, normal +y, so that light varies across it"),
              {cNumber(2 * o.radius), lab::plural("{} quad", "{} quads", o.stacks, std::to_string(o.stacks) + " x " + std::to_string(o.stacks))});
}

// ... and its material.
static std::string describeObject(const Object& o) {
  using lab::ff::cNumber;
  using lab::fill;
  using lab::tr;
  if (!o.comment.empty()) return tr(o.comment);
  if (o.kind == Object::Grid) return shapeOf(o);
  auto rgb = [](const glm::vec4& c) { return "(" + cNumber(c.r) + ", " + cNumber(c.g) + ", " + cNumber(c.b) + ")"; };
  std::string what = fill(tr("{}: diffuse {}"), {shapeOf(o), rgb(o.front.diffuse)});
  if (o.front.specular != glm::vec4(0, 0, 0, 1))
    what += fill(tr(", specular {}, shininess {}"), {rgb(o.front.specular), cNumber(o.front.shininess)});
  if (o.front.emission != glm::vec4(0, 0, 0, 1)) what += fill(tr(", emission {}"), {rgb(o.front.emission)});
  return what;
}

lab::ff::FrameDesc describe(const Setup& s, const lab::Frame& f) {
  namespace ff = lab::ff;
  ff::FrameDesc d;
  // Every lighting scene has light 0's, the light model's and the material's parameters: their
  // calls are written even at GL's defaults (5.1's defaults scene writes them all).
  d.governs = ff::governs::Light0 | ff::governs::LightModel | ff::governs::Material;
  d.clearColor = glm::vec4(s.background, 1);
  d.phong = s.perFragment;  // the legacy twin ignores it: fixed-function GL lights vertices
  ff::View v;
  const Camera& c = s.camera;
  v.projection = {ff::perspective(c.fovy, double(f.width) / double(f.height), c.znear, c.zfar)};
  v.view = {ff::lookAt(c.eye, c.center, c.up)};
  v.lightModel = s.model;
  v.lights = s.lights;
  ff::State lit;
  lit.depthTest = true;
  lit.lighting = true;
  auto object = [&](const Object& o, ff::Transform t, const ff::State& st, const std::string& comment) {
    ff::Draw dr;
    dr.comment = comment;
    // A translation is written as glTranslatef, anything else as glMultMatrixf.
    glm::mat4 m = o.model;
    const glm::vec3 move(m[3]);
    m[3] = glm::vec4(0, 0, 0, 1);
    if (m == glm::mat4(1.0f)) {
      if (move != glm::vec3(0)) t.push_back(ff::translate(move.x, move.y, move.z));
    } else {
      t.push_back(ff::multMatrix(o.model));
    }
    dr.transform = t;
    dr.state = st;
    dr.geometry = geometry(o);
    v.draws.push_back(std::move(dr));
  };
  // The ground first, then the shadows on it, then everything else.
  auto litPass = [&](bool ground) {
    for (const Object& o : s.objects) {
      if ((o.kind == Object::Grid) != ground) continue;
      ff::State st = lit;
      st.front = o.front;  // 5.3: the material of each face
      st.back = o.back;
      st.texture = o.texture;  // 7.3: bound, GLU's coordinates, the texel times the lit colour
      object(o, {}, st, describeObject(o));
    }
  };
  litPass(true);
  if (s.shadows) {
    // 5.5: planar shadows, unlit and dark, squashed onto the ground by the shadow matrix, drawn
    // without the depth test (so that they cannot fight the ground's depth).
    ff::State st;
    st.color = s.shadowColor;
    const glm::mat4 shadow = shadowMatrix(s.shadowPlane, s.lights[size_t(s.shadowLight)].position);
    for (const Object& o : s.objects)
      if (o.kind != Object::Grid) {
        object(o, {ff::multMatrix(shadow)}, st,
               lab::fill(lab::tr("the shadow of {}: flattened onto the ground by the shadow matrix, unlit"), {shapeOf(o)}));
      }
  }
  litPass(false);
  d.textures = s.textures;
  if (s.sideBySide.empty()) {
    d.views.push_back(std::move(v));
    return d;
  }
  // 5.2: one view per light model, side by side, each with the camera's aspect for its width.
  const int n = int(s.sideBySide.size());
  for (int i = 0; i < n; ++i) {
    ff::View side = v;
    side.x = f.width * i / n;
    side.width = f.width * (i + 1) / n - side.x;
    side.height = f.height;
    side.projection = {ff::perspective(c.fovy, double(side.width) / double(f.height), c.znear, c.zfar)};
    side.lightModel = s.sideBySide[size_t(i)];
    d.views.push_back(std::move(side));
  }
  return d;
}

Object sphereAt(const glm::vec3& centre, float radius, const Material& m) {
  Object o;
  o.radius = radius;
  o.model = glm::translate(glm::mat4(1), centre);
  o.front = o.back = m;
  return o;
}

Object groundGrid(float half, int divisions, const Material& m, float lift) {
  Object o;
  o.kind = Object::Grid;
  o.radius = half;
  o.stacks = divisions;
  if (lift != 0) o.model = glm::translate(glm::mat4(1), glm::vec3(0, lift, 0));
  o.front = o.back = m;
  return o;
}

Object lampMarker(const glm::vec3& at, float radius, int slices, int stacks) {
  Object m;
  m.radius = radius;
  m.slices = slices;
  m.stacks = stacks;
  m.model = glm::translate(glm::mat4(1), at);
  m.front = m.back = material({0, 0, 0});
  m.front.ambient = m.back.ambient = {0, 0, 0, 1};
  m.front.emission = m.back.emission = {1, 0.9f, 0.3f, 1};
  return m;
}

Material material(glm::vec3 diffuse, glm::vec3 specular, float shininess) {
  Material m;
  m.ambient = glm::vec4(diffuse * 0.25f, 1);
  m.diffuse = glm::vec4(diffuse, 1);
  m.specular = glm::vec4(specular, 1);
  m.shininess = shininess;
  return m;
}

void LitScene::show(const Setup& s0) {
  auto c = [](const glm::vec4& v) { return lab::Color{v.r, v.g, v.b, v.a}; };
  light_ = s0.lights[0];
  lightAmbient_ = c(light_.ambient);
  lightDiffuse_ = c(light_.diffuse);
  lightSpecular_ = c(light_.specular);
  lightPosition_ = {light_.position.x, light_.position.y, light_.position.z};
  lightW_ = light_.position.w;
  spotDirection_ = {light_.spotDirection.x, light_.spotDirection.y, light_.spotDirection.z};
  model_ = s0.model;
  modelAmbient_ = c(model_.ambient);
  if (!s0.objects.empty()) {
    material_ = s0.objects.front().front;
    matAmbient_ = c(material_.ambient);
    matDiffuse_ = c(material_.diffuse);
    matSpecular_ = c(material_.specular);
    matEmission_ = c(material_.emission);
  }
}

void LitScene::declareCommon(lab::ParamList& l, const std::vector<std::string>& own) {
  // The values in effect: light 0, the light model and the first object's material as this scene
  // draws them by default, so that the panel and --list-params show what is drawn (a spot's
  // position), not GL's initial values.
  lab::Frame f;
  f.width = 800;
  f.height = 600;
  show(setup(f));
  l.add("per_fragment", perFragment_, "evaluate formula 5.1 per fragment (Phong) instead of per vertex (Gouraud)");
  lab::ParamList c;  // the common parameters, before those the scene has its own for are left out
  // 5.1: light 0.
  c.color("light0.ambient", lightAmbient_, "GL_AMBIENT of light 0");
  c.color("light0.diffuse", lightDiffuse_, "GL_DIFFUSE of light 0");
  c.color("light0.specular", lightSpecular_, "GL_SPECULAR of light 0");
  c.vec3("light0.position", lightPosition_, -20, 20, "GL_POSITION x, y, z of light 0 (world)");
  c.add("light0.w", lightW_, 0, 1, "GL_POSITION w of light 0: 0 directional, 1 positional");
  // The panel hides what does nothing (5.1): a spot's direction and exponent while the cutoff is
  // 180 (no spot), the attenuation of a directional light (w = 0: the factor is 1).
  auto spot = [this] { return drawn_.spotCutoff != 180; };
  auto positional = [this] { return drawn_.position.w != 0; };
  c.vec3("light0.spot_direction", spotDirection_, -1, 1, "GL_SPOT_DIRECTION of light 0").shown = spot;
  c.add("light0.spot_exponent", light_.spotExponent, 0, 128, "GL_SPOT_EXPONENT of light 0").shown = spot;
  c.add("light0.spot_cutoff", light_.spotCutoff, 0, 90, "GL_SPOT_CUTOFF of light 0 (degrees)").alsoAllowed = {180};
  c.add("light0.constant", light_.constantAttenuation, 0, 10, "GL_CONSTANT_ATTENUATION of light 0").shown = positional;
  c.add("light0.linear", light_.linearAttenuation, 0, 10, "GL_LINEAR_ATTENUATION of light 0").shown = positional;
  c.add("light0.quadratic", light_.quadraticAttenuation, 0, 10, "GL_QUADRATIC_ATTENUATION of light 0").shown = positional;
  // 5.2: the lighting model.
  c.color("model.ambient", modelAmbient_, "GL_LIGHT_MODEL_AMBIENT");
  c.add("model.local_viewer", model_.localViewer, "GL_LIGHT_MODEL_LOCAL_VIEWER");
  c.add("model.two_side", model_.twoSide, "GL_LIGHT_MODEL_TWO_SIDE");
  c.add("model.separate_specular", model_.separateSpecular, "GL_LIGHT_MODEL_COLOR_CONTROL = GL_SEPARATE_SPECULAR_COLOR");
  // 5.3: the material (front and back of every object).
  c.color("material.ambient", matAmbient_, "GL_AMBIENT of every object");
  c.color("material.diffuse", matDiffuse_, "GL_DIFFUSE of every object");
  c.color("material.specular", matSpecular_, "GL_SPECULAR of every object");
  c.color("material.emission", matEmission_, "GL_EMISSION of every object");
  c.add("material.shininess", material_.shininess, 0, 128, "GL_SHININESS of every object");
  // Copies of these parameters point at this scene's fields, so they tell what was set wherever
  // the list itself moves.
  for (const auto& p : c.all()) {
    if (std::find(own.begin(), own.end(), p.key) != own.end()) continue;
    l.all().push_back(p);
    common_.push_back(p);
  }
}

static glm::vec4 v4(const lab::Color& c) { return {c[0], c[1], c[2], c[3]}; }

Setup LitScene::adjust(Setup s) const {
  s.perFragment = perFragment_;  // the legacy twin ignores it: fixed-function GL lights vertices
  // A property counts as set when its parameter no longer holds its default text.
  auto changed = [&](const std::string& key) {
    for (const auto& p : common_)
      if (p.key == key) return p.changed();
    return false;
  };
  Light& L = s.lights[0];
  bool touched = false;
  auto light = [&](const char* key, auto& dst, const auto& src) { if (changed(key)) { dst = src; touched = true; } };
  light("light0.ambient", L.ambient, v4(lightAmbient_));
  light("light0.diffuse", L.diffuse, v4(lightDiffuse_));
  light("light0.specular", L.specular, v4(lightSpecular_));
  if (changed("light0.position") || changed("light0.w")) {
    L.position = glm::vec4(lightPosition_[0], lightPosition_[1], lightPosition_[2], lightW_);
    touched = true;
  }
  light("light0.spot_direction", L.spotDirection, glm::vec3(spotDirection_[0], spotDirection_[1], spotDirection_[2]));
  light("light0.spot_exponent", L.spotExponent, light_.spotExponent);
  light("light0.spot_cutoff", L.spotCutoff, light_.spotCutoff);
  light("light0.constant", L.constantAttenuation, light_.constantAttenuation);
  light("light0.linear", L.linearAttenuation, light_.linearAttenuation);
  light("light0.quadratic", L.quadraticAttenuation, light_.quadraticAttenuation);
  if (touched) L.enabled = true;
  if (changed("model.ambient")) s.model.ambient = v4(modelAmbient_);
  if (changed("model.local_viewer")) s.model.localViewer = model_.localViewer;
  if (changed("model.two_side")) s.model.twoSide = model_.twoSide;
  if (changed("model.separate_specular")) s.model.separateSpecular = model_.separateSpecular;
  // Side-by-side views differ from the light model only in what the scene sets them apart by.
  for (LightModel& m : s.sideBySide) {
    const bool separate = m.separateSpecular;
    m = s.model;
    m.separateSpecular = separate;
  }
  // Which material properties are set is asked once a frame, not once per object and face.
  const bool ambient = changed("material.ambient"), diffuse = changed("material.diffuse"),
             specular = changed("material.specular"), emission = changed("material.emission"),
             shininess = changed("material.shininess");
  for (Object& o : s.objects)
    for (Material* m : {&o.front, &o.back}) {
      if (ambient) m->ambient = v4(matAmbient_);
      if (diffuse) m->diffuse = v4(matDiffuse_);
      if (specular) m->specular = v4(matSpecular_);
      if (emission) m->emission = v4(matEmission_);
      if (shininess) m->shininess = material_.shininess;
    }
  drawn_ = s.lights[0];
  return s;
}

void LitScene::build(lab::ff::Builder& b, lab::Frame& f) const {
  const Setup s = adjust(setup(f));
  labels(s, f);
  b.frame() = lighting::describe(s, f);
}

}  // namespace lighting
