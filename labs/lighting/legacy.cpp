// The legacy twin of every lighting scene: the Setup drawn with the course's calls — glLight,
// glLightModel, glMaterial, gluSphere, gluCylinder, gluDisk — in an OSMesa compatibility context.
#include <GL/gl.h>
#include <GL/glu.h>

#include <glm/gtc/type_ptr.hpp>

#include "labs/lighting/setup.hpp"

namespace lighting {

static void materialfv(GLenum face, const Material& m) {
  glMaterialfv(face, GL_AMBIENT, glm::value_ptr(m.ambient));
  glMaterialfv(face, GL_DIFFUSE, glm::value_ptr(m.diffuse));
  glMaterialfv(face, GL_SPECULAR, glm::value_ptr(m.specular));
  glMaterialfv(face, GL_EMISSION, glm::value_ptr(m.emission));
  glMaterialf(face, GL_SHININESS, m.shininess);
}

static void drawShape(GLUquadric* q, const Object& o) {
  switch (o.kind) {
    case Object::Sphere: gluSphere(q, o.radius, o.slices, o.stacks); break;
    case Object::Cylinder: gluCylinder(q, o.radius, o.topRadius, o.height, o.slices, o.stacks); break;
    case Object::Disk: gluDisk(q, 0.0, o.radius, o.slices, o.stacks); break;
    case Object::Grid: {
      const int n = o.stacks;
      const float s = 2 * o.radius / float(n);
      glBegin(GL_QUADS);
      glNormal3f(0, 1, 0);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const float x0 = -o.radius + float(i) * s, z0 = -o.radius + float(j) * s;
          glVertex3f(x0, 0, z0);
          glVertex3f(x0, 0, z0 + s);
          glVertex3f(x0 + s, 0, z0 + s);
          glVertex3f(x0 + s, 0, z0);
        }
      glEnd();
      break;
    }
  }
}

void drawLegacySetup(const Setup& s, const lab::Frame& f) {
  glViewport(0, 0, f.width, f.height);
  glClearColor(s.background.r, s.background.g, s.background.b, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(s.camera.fovy, double(f.width) / double(f.height), s.camera.znear, s.camera.zfar);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(s.camera.eye.x, s.camera.eye.y, s.camera.eye.z, s.camera.center.x, s.camera.center.y, s.camera.center.z,
            s.camera.up.x, s.camera.up.y, s.camera.up.z);

  // 5.2: the lighting model.
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(s.model.ambient));
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s.model.localViewer ? GL_TRUE : GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s.model.twoSide ? GL_TRUE : GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, s.model.separateSpecular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);

  // 5.1: the lights, set after gluLookAt, so their positions are transformed by the view.
  for (int i = 0; i < lab::light::kMaxLights; ++i) {
    const Light& L = s.lights[size_t(i)];
    const GLenum id = GLenum(GL_LIGHT0 + i);
    if (!L.enabled) { glDisable(id); continue; }
    glEnable(id);
    glLightfv(id, GL_AMBIENT, glm::value_ptr(L.ambient));
    glLightfv(id, GL_DIFFUSE, glm::value_ptr(L.diffuse));
    glLightfv(id, GL_SPECULAR, glm::value_ptr(L.specular));
    glLightfv(id, GL_POSITION, glm::value_ptr(L.position));
    glLightfv(id, GL_SPOT_DIRECTION, glm::value_ptr(L.spotDirection));
    glLightf(id, GL_SPOT_EXPONENT, L.spotExponent);
    glLightf(id, GL_SPOT_CUTOFF, L.spotCutoff);
    glLightf(id, GL_CONSTANT_ATTENUATION, L.constantAttenuation);
    glLightf(id, GL_LINEAR_ATTENUATION, L.linearAttenuation);
    glLightf(id, GL_QUADRATIC_ATTENUATION, L.quadraticAttenuation);
  }
  glEnable(GL_LIGHTING);

  GLUquadric* q = gluNewQuadric();  // GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE
  auto pass = [&](bool ground) {
    for (const Object& o : s.objects) {
      if ((o.kind == Object::Grid) != ground) continue;
      // 5.3: the material of each face.
      materialfv(GL_FRONT, o.front);
      materialfv(GL_BACK, o.back);
      glPushMatrix();
      glMultMatrixf(glm::value_ptr(o.model));
      drawShape(q, o);
      glPopMatrix();
    }
  };
  pass(true);
  if (s.shadows) {
    // 5.5: planar shadows, unlit and dark, squashed onto the ground by the shadow matrix.
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glColor4fv(glm::value_ptr(s.shadowColor));
    const glm::mat4 shadow = shadowMatrix(s.shadowPlane, s.lights[size_t(s.shadowLight)].position);
    for (const Object& o : s.objects) {
      if (o.kind == Object::Grid) continue;
      glPushMatrix();
      glMultMatrixf(glm::value_ptr(shadow));
      glMultMatrixf(glm::value_ptr(o.model));
      drawShape(q, o);
      glPopMatrix();
    }
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
  }
  pass(false);
  gluDeleteQuadric(q);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glFlush();
}

}  // namespace lighting
