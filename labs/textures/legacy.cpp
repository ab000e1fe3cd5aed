// The legacy twin of every texturing scene: the four steps of 7.1 in the course's calls —
// glGenTextures / glBindTexture, glTexImage1D / glTexImage2D / glTexSubImage2D, glTexParameter
// (GL_CLAMP included), glEnable(GL_TEXTURE_2D), and glTexCoord before each glVertex.
#include <GL/gl.h>
#include <GL/glu.h>

#include "labs/textures/setup.hpp"

namespace textures {

static GLuint makeTexture(const Texture& t) {
  GLuint id = 0;
  glGenTextures(1, &id);  // step 1: a texture object, its texels and its rules
  const GLenum target = t.dim == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
  glBindTexture(target, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const std::vector<Texels> levels = textures::levels(t);
  for (size_t l = 0; l < levels.size(); ++l) {
    const Texels& L = levels[l];
    if (t.dim == 1) glTexImage1D(target, GLint(l), GL_RGBA, L.width, 0, GL_RGBA, GL_UNSIGNED_BYTE, L.rgba.data());
    else glTexImage2D(target, GLint(l), GL_RGBA, L.width, L.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, L.rgba.data());
  }
  glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, GLint(levels.size() - 1));
  for (const SubImage& s : t.subImages)
    glTexSubImage2D(target, 0, s.x, s.y, s.texels.width, s.texels.height, GL_RGBA, GL_UNSIGNED_BYTE, s.texels.rgba.data());
  glTexParameteri(target, GL_TEXTURE_WRAP_S, t.wrapS);  // step 2: how texels meet pixels
  if (t.dim == 2) glTexParameteri(target, GL_TEXTURE_WRAP_T, t.wrapT);
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, t.magFilter);
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, t.minFilter);
  glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, &t.border[0]);
  return id;
}

void drawLegacySetup(const Setup& s, const lab::Frame& f) {
  glViewport(0, 0, f.width, f.height);
  glClearColor(s.background.r, s.background.g, s.background.b, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  std::vector<GLuint> ids(s.textures.size(), 0);
  for (size_t i = 0; i < s.textures.size(); ++i)
    if (int(i) != s.replacementIndex) ids[i] = makeTexture(s.textures[i]);
  if (s.deleteIndex >= 0) {
    // glDeleteTextures frees the name; the next glGenTextures may hand it out again.
    glDeleteTextures(1, &ids[size_t(s.deleteIndex)]);
    ids[size_t(s.deleteIndex)] = 0;
  }
  if (s.replacementIndex >= 0) ids[size_t(s.replacementIndex)] = makeTexture(s.textures[size_t(s.replacementIndex)]);
  auto bind = [&](int index) {  // step 3: texturing on, this object active
    const Texture& t = s.textures[size_t(index)];
    glDisable(GL_TEXTURE_1D);
    glDisable(GL_TEXTURE_2D);
    glEnable(t.dim == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D);
    glBindTexture(t.dim == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D, ids[size_t(index)]);
  };
  if (s.sphere) {
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(35.0, double(f.width) / double(f.height), 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 0, 7, 0, 0, 0, 0, 1, 0);
    const GLfloat position[] = {0.4f, 0.5f, 1, 0}, white[] = {1, 1, 1, 1}, black[] = {0, 0, 0, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
    glRotatef(s.sphereAngle, 0, 1, 0);
    glRotatef(-90, 1, 0, 0);
    bind(s.sphereTexture);
    GLUquadric* q = gluNewQuadric();
    gluQuadricTexture(q, GL_TRUE);  // step 4: GLU supplies the texture coordinates
    gluSphere(q, 2.0, 48, 32);
    gluDeleteQuadric(q);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
  }
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0, s.width, 0, s.height);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1, 1, 1);
  for (const Quad& q : s.quads) {
    bind(q.texture);
    const bool oneD = s.textures[size_t(q.texture)].dim == 1;
    glBegin(GL_QUADS);  // step 4: texture coordinates, then the vertex
    for (int k = 0; k < 4; ++k) {
      if (oneD) glTexCoord1f(q.texcoords[k].x);
      else glTexCoord2f(q.texcoords[k].x, q.texcoords[k].y);
      glVertex2f(q.corners[k].x, q.corners[k].y);
    }
    glEnd();
  }
  glDisable(GL_TEXTURE_1D);
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(GLsizei(ids.size()), ids.data());
  glFlush();
}

}  // namespace textures
