// The calls of fixed-function OpenGL that the model is made of, as an interface (GL-free).
//
// walk() (walk.hpp) turns a FrameDesc into a sequence of these calls, the same sequence for every
// emitter: the legacy twin executes them in a compatibility context (legacy.cpp), the printer
// writes them as the course's C code (print.cpp), and the modern renderer (modern.cpp) follows
// them as a state machine over OpenGL 3.3 core. So what is printed is what the twin runs, and
// what the modern renderer is asked to reproduce.
#pragma once
#include <string>

#include <glm/glm.hpp>

#include "common/ff/model.hpp"

namespace lab::ff {

// GL enum values of the calls (identical to <GL/gl.h>).
namespace gl {
constexpr unsigned Projection = 0x1701, Modelview = 0x1700;
constexpr unsigned ColorBufferBit = 0x4000, DepthBufferBit = 0x0100;
// glEnable capabilities
constexpr unsigned Lighting = 0x0B50, Light0 = 0x4000, Normalize = 0x0BA1, CullFace = 0x0B44,
                   LineStippleCap = 0x0B24, PolygonStippleCap = 0x0B42, FogCap = 0x0B60, BlendCap = 0x0BE2,
                   ColorLogicOp = 0x0BF2, DepthTest = 0x0B71, AlphaTest = 0x0BC0, ScissorTest = 0x0C11,
                   PolygonOffsetFill = 0x8037;
// glLight / glMaterial / glLightModel parameters
constexpr unsigned Ambient = 0x1200, Diffuse = 0x1201, Specular = 0x1202, Position = 0x1203,
                   SpotDirection = 0x1204, SpotExponent = 0x1205, SpotCutoff = 0x1206,
                   ConstantAttenuation = 0x1207, LinearAttenuation = 0x1208, QuadraticAttenuation = 0x1209,
                   Emission = 0x1600, Shininess = 0x1601;
constexpr unsigned LightModelAmbient = 0x0B53, LightModelLocalViewer = 0x0B51, LightModelTwoSide = 0x0B52,
                   LightModelColorControl = 0x81F8, SingleColor = 0x81F9, SeparateSpecularColor = 0x81FA;
constexpr unsigned FogMode = 0x0B65, FogDensity = 0x0B62, FogStart = 0x0B63, FogEnd = 0x0B64, FogColor = 0x0B66;
constexpr unsigned TextureEnv = 0x2300, TextureEnvMode = 0x2200, TextureEnvColor = 0x2201;
constexpr unsigned UnpackAlignment = 0x0CF5;
constexpr unsigned TextureMagFilter = 0x2800, TextureMinFilter = 0x2801, TextureWrapS = 0x2802,
                   TextureWrapT = 0x2803, TextureBorderColor = 0x1004, TextureMaxLevel = 0x813D;
}  // namespace gl

class Emitter {
public:
  virtual ~Emitter() = default;
  // A frame starts from GL's initial state and leaves it as it found it (the twin: glPushAttrib
  // / glPopAttrib; the modern renderer: its mirror of GL's state).
  virtual void beginFrame(int width, int height) = 0;
  virtual void endFrame() = 0;
  virtual void comment(const std::string&) {}
  // Sections of the printed program: "init" (once) and "display" (every frame).
  virtual void section(const std::string&) {}
  // A run of draws that an exported program makes by one call (Draw::procedure): true when this
  // emitter writes the call; the walk then passes the run's state changes on, which it keeps to
  // itself until endProcedure (what GL holds after the call), and none of the run's geometry.
  virtual bool callProcedure(const Procedure&) { return false; }
  virtual void endProcedure() {}
  // A printed program's display function, called again for every redraw, must end in GL's
  // initial state, which its first calls assume: true, and the walk puts back what it changed.
  // (The twin and the modern renderer start each frame from that state on their own.)
  virtual bool restoresState() const { return false; }
  // Code for a reader (an export, --print-gl): it writes the calls FrameDesc::governs names even
  // at GL's initial values.
  virtual bool writesCode() const { return false; }

  virtual void viewport(int x, int y, int w, int h) = 0;
  virtual void scissor(int x, int y, int w, int h) = 0;
  virtual void clearColor(const glm::vec4& c) = 0;
  virtual void clearDepth(double d) = 0;
  virtual void clear(unsigned mask) = 0;
  virtual void enable(unsigned cap, bool on) = 0;  // glEnable / glDisable

  virtual void matrixMode(unsigned mode) = 0;
  virtual void matrix(const MatrixOp& op) = 0;  // glLoadIdentity, glTranslated, ..., gluLookAt

  virtual void light(int index, unsigned pname, const float* v, int n) = 0;  // glLightfv / glLightf
  virtual void lightModel(unsigned pname, const float* v, int n) = 0;         // glLightModelfv / i
  virtual void material(unsigned face, unsigned pname, const float* v, int n) = 0;
  virtual void color(const glm::vec4& c) = 0;

  virtual void shadeModel(unsigned mode) = 0;
  virtual void polygonMode(unsigned face, unsigned mode) = 0;
  virtual void frontFace(unsigned mode) = 0;
  virtual void cullFace(unsigned mode) = 0;
  virtual void pointSize(float s) = 0;
  virtual void lineWidth(float w) = 0;
  virtual void lineStipple(int factor, uint16_t pattern) = 0;
  virtual void polygonStipple(const std::array<uint8_t, 128>& mask) = 0;

  virtual void texEnv(unsigned pname, const float* v, int n) = 0;  // mode as one float value
  virtual void fog(unsigned pname, const float* v, int n) = 0;     // mode as one float value
  virtual void blendFunc(unsigned srcRGB, unsigned dstRGB, unsigned srcA, unsigned dstA) = 0;  // Separate if they differ
  virtual void blendEquation(unsigned e) = 0;
  virtual void blendColor(const glm::vec4& c) = 0;
  virtual void logicOp(unsigned op) = 0;
  virtual void depthFunc(unsigned f) = 0;
  virtual void depthMask(bool on) = 0;
  virtual void depthRange(double n, double f) = 0;
  virtual void polygonOffset(float factor, float units) = 0;
  virtual void alphaFunc(unsigned f, float ref) = 0;
  virtual void colorMask(const std::array<bool, 4>& m) = 0;

  // Texture objects, named by their index in FrameDesc::textures. genTexture is 7.1's step 1 for
  // one texture; it issues the calls below in GL's order, setting only the parameters that
  // differ from GL's initial values (walk.cpp). `name`: what printed code calls the texel array.
  virtual void genTexture(int index, const Texture& t);
  virtual void newTexture(int index, unsigned target) = 0;  // glGenTextures (1, &texture[index]) + glBindTexture
  virtual void pixelStore(unsigned pname, int value) = 0;
  virtual void texImage(unsigned target, int level, const tex::Texels& t, const std::string& name) = 0;
  // Before texImage, for a texture with a Procedure: level 0 is made by `p`, level l > 0 by
  // halving level l - 1 (`previous`). Only printed code cares.
  virtual void texelsMadeBy(const std::string& name, int level, const Procedure& p, const std::string& previous,
                            const tex::Texels& previousTexels) {
    (void)name, (void)level, (void)p, (void)previous, (void)previousTexels;
  }
  virtual void texSubImage(unsigned target, int x, int y, const tex::Texels& t, const std::string& name) = 0;
  virtual void texParameter(unsigned target, unsigned pname, const float* v, int n) = 0;
  virtual void deleteTexture(int index) = 0;
  virtual void bindTexture(unsigned target, int index) = 0;

  // glBegin .. glEnd: the attributes not in block.attribs stay GL's current values.
  virtual void immediate(const Immediate& block) = 0;
  virtual void rect(const Rect& r) = 0;
  virtual void quadric(const Quadric& q) = 0;
  // glMap, glEnable of each map (and GL_AUTO_NORMAL), the evaluation, glDisable again.
  virtual void evaluator(const Evaluator& ev) = 0;
};

}  // namespace lab::ff
