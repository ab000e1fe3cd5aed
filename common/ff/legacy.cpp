// The legacy twin's emitter: each call of the walk is the fixed-function call of the same name
// (print.cpp writes the same calls as text). Compiled against <GL/gl.h> and <GL/glu.h>, never glad.
#ifdef _WIN32
// Windows' opengl32 exports OpenGL 1.1 alone: the three later calls the twin makes (1.2's
// glBlendColor and glBlendEquation, 1.4's glBlendFuncSeparate) are looked up in the current
// context with wglGetProcAddress, and the calls below reach them under their own names.
#include <windows.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
namespace {
template <class F>
F later(const char* name) {
  return reinterpret_cast<F>(reinterpret_cast<void*>(wglGetProcAddress(name)));
}
// Looked up once (the twin's contexts are all the same driver's), not at every call of a frame.
void blendFuncSeparateW(GLenum s, GLenum d, GLenum sa, GLenum da) {
  static const auto f = later<PFNGLBLENDFUNCSEPARATEPROC>("glBlendFuncSeparate");
  f(s, d, sa, da);
}
void blendEquationW(GLenum e) {
  static const auto f = later<PFNGLBLENDEQUATIONPROC>("glBlendEquation");
  f(e);
}
void blendColorW(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  static const auto f = later<PFNGLBLENDCOLORPROC>("glBlendColor");
  f(r, g, b, a);
}
}  // namespace
#define glBlendFuncSeparate blendFuncSeparateW
#define glBlendEquation blendEquationW
#define glBlendColor blendColorW
#else
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#endif

#include <vector>

#include "common/ff/emitter.hpp"
#include "common/ff/legacy.hpp"
#include "common/ff/walk.hpp"

namespace lab::ff {

namespace {

class Executor : public Emitter {
public:
  void beginFrame(int w, int h) override {
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glViewport(0, 0, w, h);
  }
  void endFrame() override {
    if (quadric_) gluDeleteQuadric(quadric_);
    quadric_ = nullptr;
    glFlush();
    glPopAttrib();
    for (GLuint& t : textures_)
      if (t) glDeleteTextures(1, &t);
    textures_.clear();
  }
  void viewport(int x, int y, int w, int h) override { glViewport(x, y, w, h); }
  void scissor(int x, int y, int w, int h) override { glScissor(x, y, w, h); }
  void clearColor(const glm::vec4& c) override { glClearColor(c.r, c.g, c.b, c.a); }
  void clearDepth(double d) override { glClearDepth(d); }
  void clear(unsigned mask) override { glClear(mask); }
  void enable(unsigned cap, bool on) override { on ? glEnable(cap) : glDisable(cap); }
  void matrixMode(unsigned m) override { glMatrixMode(m); }
  void matrix(const MatrixOp& o) override {
    const auto& v = o.v;
    auto f = [&](size_t i) { return GLfloat(v[i]); };
    switch (o.kind) {
      case MatrixOp::Identity: glLoadIdentity(); break;
      case MatrixOp::Translate: glTranslatef(f(0), f(1), f(2)); break;
      case MatrixOp::Rotate: glRotatef(f(0), f(1), f(2), f(3)); break;
      case MatrixOp::Scale: glScalef(f(0), f(1), f(2)); break;
      case MatrixOp::Mult:
      case MatrixOp::Load: {
        GLfloat m[16];
        for (size_t i = 0; i < 16; ++i) m[i] = f(i);
        o.kind == MatrixOp::Mult ? glMultMatrixf(m) : glLoadMatrixf(m);
        break;
      }
      case MatrixOp::Push: glPushMatrix(); break;
      case MatrixOp::Pop: glPopMatrix(); break;
      case MatrixOp::Ortho2D: gluOrtho2D(v[0], v[1], v[2], v[3]); break;
      case MatrixOp::Ortho: glOrtho(v[0], v[1], v[2], v[3], v[4], v[5]); break;
      case MatrixOp::Frustum: glFrustum(v[0], v[1], v[2], v[3], v[4], v[5]); break;
      case MatrixOp::Perspective: gluPerspective(v[0], v[1], v[2], v[3]); break;
      case MatrixOp::LookAt: gluLookAt(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]); break;
    }
  }
  void light(int i, unsigned pname, const float* v, int n) override {
    n == 1 ? glLightf(GLenum(GL_LIGHT0 + i), pname, v[0]) : glLightfv(GLenum(GL_LIGHT0 + i), pname, v);
  }
  void lightModel(unsigned pname, const float* v, int n) override {
    n == 4 ? glLightModelfv(pname, v) : glLightModeli(pname, GLint(v[0]));
  }
  void material(unsigned face, unsigned pname, const float* v, int n) override {
    n == 1 ? glMaterialf(face, pname, v[0]) : glMaterialfv(face, pname, v);
  }
  void color(const glm::vec4& c) override { c.a == 1 ? glColor3f(c.r, c.g, c.b) : glColor4f(c.r, c.g, c.b, c.a); }
  void shadeModel(unsigned m) override { glShadeModel(m); }
  void polygonMode(unsigned face, unsigned m) override { glPolygonMode(face, m); }
  void frontFace(unsigned m) override { glFrontFace(m); }
  void cullFace(unsigned m) override { glCullFace(m); }
  void pointSize(float s) override { glPointSize(s); }
  void lineWidth(float w) override { glLineWidth(w); }
  void lineStipple(int factor, uint16_t pattern) override { glLineStipple(factor, pattern); }
  void polygonStipple(const std::array<uint8_t, 128>& m) override { glPolygonStipple(m.data()); }
  void texEnv(unsigned pname, const float* v, int n) override {
    n == 1 ? glTexEnvi(GL_TEXTURE_ENV, pname, GLint(v[0])) : glTexEnvfv(GL_TEXTURE_ENV, pname, v);
  }
  void fog(unsigned pname, const float* v, int n) override {
    if (pname == GL_FOG_MODE) glFogi(pname, GLint(v[0]));
    else n == 1 ? glFogf(pname, v[0]) : glFogfv(pname, v);
  }
  void blendFunc(unsigned s, unsigned d, unsigned sa, unsigned da) override {
    if (s == sa && d == da) glBlendFunc(s, d);
    else glBlendFuncSeparate(s, d, sa, da);
  }
  void blendEquation(unsigned e) override { glBlendEquation(e); }
  void blendColor(const glm::vec4& c) override { glBlendColor(c.r, c.g, c.b, c.a); }
  void logicOp(unsigned op) override { glLogicOp(op); }
  void depthFunc(unsigned f) override { glDepthFunc(f); }
  void polygonOffset(float factor, float units) override { glPolygonOffset(factor, units); }
  void depthMask(bool on) override { glDepthMask(on ? GL_TRUE : GL_FALSE); }
  void depthRange(double n, double f) override { glDepthRange(n, f); }
  void alphaFunc(unsigned f, float ref) override { glAlphaFunc(f, ref); }
  void colorMask(const std::array<bool, 4>& m) override { glColorMask(m[0], m[1], m[2], m[3]); }
  void newTexture(int index, unsigned target) override {
    if (textures_.size() <= size_t(index)) textures_.resize(size_t(index) + 1, 0);
    glGenTextures(1, &textures_[size_t(index)]);
    glBindTexture(target, textures_[size_t(index)]);
  }
  void pixelStore(unsigned pname, int value) override { glPixelStorei(pname, value); }
  void texImage(unsigned target, int level, const tex::Texels& t, const std::string&) override {
    if (target == GL_TEXTURE_1D) glTexImage1D(target, level, GL_RGBA, t.width, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
    else glTexImage2D(target, level, GL_RGBA, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
  }
  void texSubImage(unsigned target, int x, int y, const tex::Texels& t, const std::string&) override {
    glTexSubImage2D(target, 0, x, y, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
  }
  void texParameter(unsigned target, unsigned pname, const float* v, int n) override {
    n == 1 ? glTexParameteri(target, pname, GLint(v[0])) : glTexParameterfv(target, pname, v);
  }
  void deleteTexture(int index) override {
    glDeleteTextures(1, &textures_[size_t(index)]);
    textures_[size_t(index)] = 0;
  }
  void bindTexture(unsigned target, int index) override { glBindTexture(target, textures_[size_t(index)]); }
  // glVertex in the block's own form (2.3.1): 2, 3 or 4 coordinates, s / i / f / d, or the v
  // form from an array. Every form gives GL the same vertex.
  static void vertex(const Immediate& b, const glm::vec4& p) {
    const int n = b.positionSize;
    const bool v = b.vectorForm;
#define LAB_GL_VERTEX(T, X)                                                                \
  {                                                                                        \
    const T a[4] = {T(p.x), T(p.y), T(p.z), T(p.w)};                                       \
    if (v) {                                                                               \
      if (n == 2) glVertex2##X##v(a);                                                      \
      else if (n == 3) glVertex3##X##v(a);                                                 \
      else glVertex4##X##v(a);                                                             \
    } else {                                                                               \
      if (n == 2) glVertex2##X(a[0], a[1]);                                                \
      else if (n == 3) glVertex3##X(a[0], a[1], a[2]);                                     \
      else glVertex4##X(a[0], a[1], a[2], a[3]);                                           \
    }                                                                                      \
  }
    switch (b.typeChar()) {
      case 's': LAB_GL_VERTEX(GLshort, s) break;
      case 'i': LAB_GL_VERTEX(GLint, i) break;
      case 'd': LAB_GL_VERTEX(GLdouble, d) break;
      default: LAB_GL_VERTEX(GLfloat, f) break;
    }
#undef LAB_GL_VERTEX
  }
  void immediate(const Immediate& b) override {
    glBegin(b.mode);
    if (b.attribs & Immediate::BlockNormal) glNormal3f(b.normal.x, b.normal.y, b.normal.z);
    for (const Vertex& v : b.vertices) {
      if (b.attribs & Immediate::Color) color(v.color);
      if (b.attribs & Immediate::Normal) glNormal3f(v.normal.x, v.normal.y, v.normal.z);
      if (b.attribs & Immediate::TexCoord1) glTexCoord1f(v.texcoord.s);
      if (b.attribs & Immediate::TexCoord2) glTexCoord2f(v.texcoord.s, v.texcoord.t);
      vertex(b, v.position);
    }
    glEnd();
  }
  void rect(const Rect& r) override {
    if (r.integer) glRecti(GLint(r.x1), GLint(r.y1), GLint(r.x2), GLint(r.y2));
    else glRectf(r.x1, r.y1, r.x2, r.y2);
  }
  void quadric(const Quadric& q) override {
    if (!quadric_) quadric_ = gluNewQuadric();
    if (style_.drawStyle != q.style.drawStyle) gluQuadricDrawStyle(quadric_, GLenum(q.style.drawStyle));
    if (style_.normals != q.style.normals) gluQuadricNormals(quadric_, GLenum(q.style.normals));
    if (style_.orientation != q.style.orientation) gluQuadricOrientation(quadric_, GLenum(q.style.orientation));
    if (style_.texture != q.style.texture) gluQuadricTexture(quadric_, q.style.texture ? GL_TRUE : GL_FALSE);
    style_ = q.style;
    switch (q.kind) {
      case Quadric::Sphere: gluSphere(quadric_, q.radius, q.slices, q.stacks); break;
      case Quadric::Cylinder: gluCylinder(quadric_, q.radius, q.topRadius, q.height, q.slices, q.stacks); break;
      case Quadric::Disk: gluDisk(quadric_, q.innerRadius, q.radius, q.slices, q.stacks); break;
      case Quadric::PartialDisk:
        gluPartialDisk(quadric_, q.innerRadius, q.radius, q.slices, q.stacks, q.startAngle, q.sweepAngle);
        break;
    }
  }

  void evaluator(const Evaluator& ev) override {
    const bool two = ev.surface();
    for (const Map& m : ev.maps) {
      const int n = mapSize(m.target);
      if (two) glMap2f(m.target, m.u1, m.u2, n * m.vorder, m.uorder, m.v1, m.v2, n, m.vorder, m.points.data());
      else glMap1f(m.target, m.u1, m.u2, n, m.uorder, m.points.data());
      glEnable(m.target);
    }
    if (ev.autoNormal) glEnable(GL_AUTO_NORMAL);
    if (ev.grid) {
      const int i2 = ev.i2 < 0 ? ev.nu : ev.i2, j2 = ev.j2 < 0 ? ev.nv : ev.j2;
      if (two) {
        glMapGrid2f(ev.nu, ev.gu1, ev.gu2, ev.nv, ev.gv1, ev.gv2);
        glEvalMesh2(ev.meshMode, ev.i1, i2, ev.j1, j2);
      } else {
        glMapGrid1f(ev.nu, ev.gu1, ev.gu2);
        glEvalMesh1(ev.meshMode, ev.i1, i2);
      }
    } else {
      glBegin(ev.mode);
      for (const glm::vec2& c : ev.coords) two ? glEvalCoord2f(c.x, c.y) : glEvalCoord1f(c.x);
      glEnd();
    }
    if (ev.autoNormal) glDisable(GL_AUTO_NORMAL);
    for (const Map& m : ev.maps) glDisable(m.target);
  }

private:
  std::vector<GLuint> textures_;
  GLUquadric* quadric_ = nullptr;
  QuadricStyle style_;
};

}  // namespace

void drawLegacy(const FrameDesc& frame, int width, int height) {
  Executor e;
  walk(frame, e, width, height);
}

}  // namespace lab::ff
