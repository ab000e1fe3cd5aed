#include "common/ff/print.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/ff/emitter.hpp"
#include "common/ff/procedures.hpp"
#include "common/ff/walk.hpp"
#include "common/i18n/i18n.hpp"

namespace lab::ff {

namespace {

// The shortest text that reads back as the same float, written as the course writes numbers
// (1.0, 0.5, 1200.0).
std::string num(float x) {
  char b[32];
  for (int p = 6; p <= 9; ++p) {
    std::snprintf(b, sizeof b, "%.*g", p, double(x));
    if (std::strtof(b, nullptr) == x) break;
  }
  std::string s = b;
  if (s == "-0") s = "0";
  if (s.find_first_of(".e") == std::string::npos && s.find("inf") == std::string::npos) s += ".0";
  return s;
}
std::string num(double x) {
  if (double(float(x)) == x) return num(float(x));  // a float passed on as a double: its own digits
  char b[40];
  for (int p = 6; p <= 17; ++p) {
    std::snprintf(b, sizeof b, "%.*g", p, x);
    if (std::strtod(b, nullptr) == x) break;
  }
  std::string s = b;
  if (s == "-0") s = "0";
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}
std::string integer(float x) { return std::to_string(long(x)); }

struct Name { unsigned v; const char* n; };
const std::map<std::string, std::vector<Name>>& names() {
  static const std::map<std::string, std::vector<Name>> t = {
      {"mode", {{0, "GL_POINTS"}, {1, "GL_LINES"}, {2, "GL_LINE_LOOP"}, {3, "GL_LINE_STRIP"}, {4, "GL_TRIANGLES"},
                {5, "GL_TRIANGLE_STRIP"}, {6, "GL_TRIANGLE_FAN"}, {7, "GL_QUADS"}, {8, "GL_QUAD_STRIP"}, {9, "GL_POLYGON"}}},
      {"cap", {{gl::Lighting, "GL_LIGHTING"}, {gl::Normalize, "GL_NORMALIZE"}, {gl::CullFace, "GL_CULL_FACE"},
               {gl::LineStippleCap, "GL_LINE_STIPPLE"}, {gl::PolygonStippleCap, "GL_POLYGON_STIPPLE"},
               {gl::FogCap, "GL_FOG"}, {gl::BlendCap, "GL_BLEND"}, {gl::ColorLogicOp, "GL_COLOR_LOGIC_OP"},
               {gl::DepthTest, "GL_DEPTH_TEST"}, {gl::AlphaTest, "GL_ALPHA_TEST"}, {gl::ScissorTest, "GL_SCISSOR_TEST"},
               {gl::PolygonOffsetFill, "GL_POLYGON_OFFSET_FILL"},
               {gl::Texture1D, "GL_TEXTURE_1D"}, {gl::Texture2D, "GL_TEXTURE_2D"},
               {gl::Light0, "GL_LIGHT0"}, {gl::Light0 + 1, "GL_LIGHT1"}, {gl::Light0 + 2, "GL_LIGHT2"},
               {gl::Light0 + 3, "GL_LIGHT3"}, {gl::Light0 + 4, "GL_LIGHT4"}, {gl::Light0 + 5, "GL_LIGHT5"},
               {gl::Light0 + 6, "GL_LIGHT6"}, {gl::Light0 + 7, "GL_LIGHT7"}}},
      {"face", {{gl::Front, "GL_FRONT"}, {gl::Back, "GL_BACK"}, {gl::FrontAndBack, "GL_FRONT_AND_BACK"}}},
      {"polygon", {{gl::Point, "GL_POINT"}, {gl::Line, "GL_LINE"}, {gl::Fill, "GL_FILL"}}},
      {"frontface", {{gl::CW, "GL_CW"}, {gl::CCW, "GL_CCW"}}},
      {"shade", {{gl::Flat, "GL_FLAT"}, {gl::Smooth, "GL_SMOOTH"}}},
      {"func", {{gl::Never, "GL_NEVER"}, {gl::Less, "GL_LESS"}, {gl::Equal, "GL_EQUAL"}, {gl::Lequal, "GL_LEQUAL"},
                {gl::Greater, "GL_GREATER"}, {gl::Notequal, "GL_NOTEQUAL"}, {gl::Gequal, "GL_GEQUAL"},
                {gl::Always, "GL_ALWAYS"}}},
      {"blend", {{gl::Zero, "GL_ZERO"}, {gl::One, "GL_ONE"}, {gl::SrcColor, "GL_SRC_COLOR"},
                 {gl::OneMinusSrcColor, "GL_ONE_MINUS_SRC_COLOR"}, {gl::SrcAlpha, "GL_SRC_ALPHA"},
                 {gl::OneMinusSrcAlpha, "GL_ONE_MINUS_SRC_ALPHA"}, {gl::DstAlpha, "GL_DST_ALPHA"},
                 {gl::OneMinusDstAlpha, "GL_ONE_MINUS_DST_ALPHA"}, {gl::DstColor, "GL_DST_COLOR"},
                 {gl::OneMinusDstColor, "GL_ONE_MINUS_DST_COLOR"}, {gl::SrcAlphaSaturate, "GL_SRC_ALPHA_SATURATE"},
                 {gl::ConstantColor, "GL_CONSTANT_COLOR"}, {gl::OneMinusConstantColor, "GL_ONE_MINUS_CONSTANT_COLOR"},
                 {gl::ConstantAlpha, "GL_CONSTANT_ALPHA"}, {gl::OneMinusConstantAlpha, "GL_ONE_MINUS_CONSTANT_ALPHA"}}},
      {"equation", {{gl::FuncAdd, "GL_FUNC_ADD"}, {gl::FuncSubtract, "GL_FUNC_SUBTRACT"},
                    {gl::FuncReverseSubtract, "GL_FUNC_REVERSE_SUBTRACT"}, {gl::Min, "GL_MIN"}, {gl::Max, "GL_MAX"}}},
      {"logic", {{0x1500, "GL_CLEAR"}, {0x1501, "GL_AND"}, {0x1502, "GL_AND_REVERSE"}, {0x1503, "GL_COPY"},
                 {0x1504, "GL_AND_INVERTED"}, {0x1505, "GL_NOOP"}, {0x1506, "GL_XOR"}, {0x1507, "GL_OR"},
                 {0x1508, "GL_NOR"}, {0x1509, "GL_EQUIV"}, {0x150A, "GL_INVERT"}, {0x150B, "GL_OR_REVERSE"},
                 {0x150C, "GL_COPY_INVERTED"}, {0x150D, "GL_OR_INVERTED"}, {0x150E, "GL_NAND"}, {0x150F, "GL_SET"}}},
      {"env", {{gl::Modulate, "GL_MODULATE"}, {gl::Decal, "GL_DECAL"}, {gl::Blend, "GL_BLEND"},
               {gl::Replace, "GL_REPLACE"}, {gl::Add, "GL_ADD"}}},
      {"fogmode", {{gl::Exp, "GL_EXP"}, {gl::Exp2, "GL_EXP2"}, {gl::Linear, "GL_LINEAR"}}},
      {"fog", {{gl::FogMode, "GL_FOG_MODE"}, {gl::FogDensity, "GL_FOG_DENSITY"}, {gl::FogStart, "GL_FOG_START"},
               {gl::FogEnd, "GL_FOG_END"}, {gl::FogColor, "GL_FOG_COLOR"}}},
      {"light", {{gl::Ambient, "GL_AMBIENT"}, {gl::Diffuse, "GL_DIFFUSE"}, {gl::Specular, "GL_SPECULAR"},
                 {gl::Position, "GL_POSITION"}, {gl::SpotDirection, "GL_SPOT_DIRECTION"},
                 {gl::SpotExponent, "GL_SPOT_EXPONENT"}, {gl::SpotCutoff, "GL_SPOT_CUTOFF"},
                 {gl::ConstantAttenuation, "GL_CONSTANT_ATTENUATION"}, {gl::LinearAttenuation, "GL_LINEAR_ATTENUATION"},
                 {gl::QuadraticAttenuation, "GL_QUADRATIC_ATTENUATION"}, {gl::Emission, "GL_EMISSION"},
                 {gl::Shininess, "GL_SHININESS"}}},
      {"model", {{gl::LightModelAmbient, "GL_LIGHT_MODEL_AMBIENT"}, {gl::LightModelLocalViewer, "GL_LIGHT_MODEL_LOCAL_VIEWER"},
                 {gl::LightModelTwoSide, "GL_LIGHT_MODEL_TWO_SIDE"}, {gl::LightModelColorControl, "GL_LIGHT_MODEL_COLOR_CONTROL"},
                 {gl::SingleColor, "GL_SINGLE_COLOR"}, {gl::SeparateSpecularColor, "GL_SEPARATE_SPECULAR_COLOR"}}},
      {"wrap", {{tex::Repeat, "GL_REPEAT"}, {tex::Clamp, "GL_CLAMP"}, {tex::ClampToEdge, "GL_CLAMP_TO_EDGE"},
                {tex::ClampToBorder, "GL_CLAMP_TO_BORDER"}, {tex::MirroredRepeat, "GL_MIRRORED_REPEAT"}}},
      {"filter", {{tex::Nearest, "GL_NEAREST"}, {tex::Linear, "GL_LINEAR"}, {tex::NearestMipmapNearest, "GL_NEAREST_MIPMAP_NEAREST"},
                  {tex::LinearMipmapNearest, "GL_LINEAR_MIPMAP_NEAREST"}, {tex::NearestMipmapLinear, "GL_NEAREST_MIPMAP_LINEAR"},
                  {tex::LinearMipmapLinear, "GL_LINEAR_MIPMAP_LINEAR"}}},
      {"target", {{gl::Texture1D, "GL_TEXTURE_1D"}, {gl::Texture2D, "GL_TEXTURE_2D"}}},
      {"map", {{gl::Map1Color4, "GL_MAP1_COLOR_4"}, {gl::Map1Normal, "GL_MAP1_NORMAL"}, {gl::Map1TexCoord1, "GL_MAP1_TEXTURE_COORD_1"},
               {gl::Map1TexCoord2, "GL_MAP1_TEXTURE_COORD_2"}, {gl::Map1Vertex3, "GL_MAP1_VERTEX_3"},
               {gl::Map1Vertex4, "GL_MAP1_VERTEX_4"}, {gl::Map2Color4, "GL_MAP2_COLOR_4"}, {gl::Map2Normal, "GL_MAP2_NORMAL"},
               {gl::Map2TexCoord1, "GL_MAP2_TEXTURE_COORD_1"}, {gl::Map2TexCoord2, "GL_MAP2_TEXTURE_COORD_2"},
               {gl::Map2Vertex3, "GL_MAP2_VERTEX_3"}, {gl::Map2Vertex4, "GL_MAP2_VERTEX_4"}}},
      {"glu", {{glu::Smooth, "GLU_SMOOTH"}, {glu::Flat, "GLU_FLAT"}, {glu::None, "GLU_NONE"}, {glu::Point, "GLU_POINT"},
               {glu::Line, "GLU_LINE"}, {glu::Fill, "GLU_FILL"}, {glu::Silhouette, "GLU_SILHOUETTE"},
               {glu::Outside, "GLU_OUTSIDE"}, {glu::Inside, "GLU_INSIDE"}}},
  };
  return t;
}

// The number a "W x H texels" takes its noun's form from: the last one, H (Romanian says "8 x 8
// texeli", "128 x 64 de texeli"), or W for a single row ("8 x 1 texels").
static long long texelCount(int w, int h) { return h == 1 ? w : h; }

std::string texelsArray(const std::string& name, const tex::Texels& t) {
  std::ostringstream o;
  o << "static const GLubyte " << name << "[" << t.rgba.size() << "] = {  /* "
    << plural("{} RGBA texel, bottom row first", "{} RGBA texels, bottom row first", texelCount(t.width, t.height),
              std::to_string(t.width) + " x " + std::to_string(t.height))
    << " */";
  // Data, not computation (an image file's texels): as many to a line as fit in 116 columns.
  size_t col = 200;
  for (size_t i = 0; i < t.rgba.size(); ++i) {
    const std::string item = std::to_string(int(t.rgba[i])) + ",";
    if (col + 1 + item.size() > 116) {
      o << "\n   ";
      col = 3;
    }
    o << " " << item;
    col += 1 + item.size();
  }
  o << "\n};\n";
  return o.str();
}

class Printer : public Emitter {
public:
  // indent: the nesting of the code (1 inside a C function, 0 for --print-gl).
  Printer(size_t maxVertices, int indent) : maxVertices_(maxVertices), indent_(indent), base_(indent) {}
  // init (once), reshape (the window's projection: an export's reshape function), display, and
  // restore (what a redraw needs put back, written at the end of display).
  std::string init, reshape, display, restore;
  std::vector<std::pair<std::string, tex::Texels>> arrays;  // texel arrays the code names
  int textureCount = 0;

  void beginFrame(int width, int height) override {
    width_ = width;
    height_ = height;
  }
  void endFrame() override {
    if (quadric_) line("gluDeleteQuadric (quadric);");
    if (!restore.empty()) {
      line(std::string("/* ") + tr("GL's initial state again: the next redraw starts from it, as this one did") + " */");
      display += restore;
    }
    line("glFlush ( );");
  }
  // A comment within the columns: words wrapped onto " * " lines, as the notes' block comments are.
  void comment(const std::string& text) override {
    std::string c = text;  // a "*/" in the text would end the C comment early
    for (size_t at = c.find("*/"); at != std::string::npos; at = c.find("*/", at)) c.replace(at, 2, "* /");
    const size_t width = kColumns - pad(indent_).size();
    std::string row = "/*";
    size_t from = 0;
    while (from < c.size()) {
      size_t to = c.find(' ', from);
      if (to == std::string::npos) to = c.size();
      const std::string word = c.substr(from, to - from);
      if (row.size() + 1 + word.size() > width && row != "/*" && row != " *") {
        line(row);
        row = " *";
      }
      row += " " + word;
      from = to + 1;
    }
    line(row + " */");
  }
  void section(const std::string& s) override {
    const bool exporting = maxVertices_ == ~size_t(0);
    out_ = s == "init" ? &init : exporting && s == "reshape" ? &reshape : exporting && s == "restore" ? &restore : &display;
  }
  bool restoresState() const override { return maxVertices_ == ~size_t(0); }
  bool writesCode() const override { return true; }

  void viewport(int x, int y, int w, int h) override { call("glViewport", {ints(x), ints(y), ints(w), ints(h)}); }
  void scissor(int x, int y, int w, int h) override { call("glScissor", {ints(x), ints(y), ints(w), ints(h)}); }
  void clearColor(const glm::vec4& c) override { call("glClearColor", {num(c.r), num(c.g), num(c.b), num(c.a)}); }
  void clearDepth(double d) override { call("glClearDepth", {num(d)}); }
  void clear(unsigned mask) override {
    std::string m;
    if (mask & gl::ColorBufferBit) m = "GL_COLOR_BUFFER_BIT";
    if (mask & gl::DepthBufferBit) m += std::string(m.empty() ? "" : " | ") + "GL_DEPTH_BUFFER_BIT";
    call("glClear", {m});
  }
  void enable(unsigned cap, bool on) override { call(on ? "glEnable" : "glDisable", {enumName("cap", cap)}); }
  void matrixMode(unsigned m) override { call("glMatrixMode", {m == gl::Projection ? "GL_PROJECTION" : "GL_MODELVIEW"}); }
  void matrix(const MatrixOp& o) override {
    const auto& v = o.v;
    auto f = [&](size_t i) { return num(float(v[i])); };
    auto d = [&](size_t i) { return num(v[i]); };
    switch (o.kind) {
      case MatrixOp::Identity: call("glLoadIdentity", {" "}); break;
      case MatrixOp::Translate: call("glTranslatef", {f(0), f(1), f(2)}); break;
      case MatrixOp::Rotate: call("glRotatef", {f(0), f(1), f(2), f(3)}); break;
      case MatrixOp::Scale: call("glScalef", {f(0), f(1), f(2)}); break;
      case MatrixOp::Mult:
      case MatrixOp::Load: {
        const std::string n = fresh("matrix");
        std::string list;
        for (size_t i = 0; i < 16; ++i) list += (i ? ", " : "") + f(i);
        const std::string one = "GLfloat " + n + "[16] = {" + list + "};  /* " + tr("column by column") + " */";
        if (pad(indent_).size() + one.size() <= kColumns) {
          line(one);
        } else {  // one column of the matrix per line
          line("GLfloat " + n + "[16] = {  /* " + tr("column by column") + " */");
          for (size_t c = 0; c < 4; ++c)
            line("    " + f(4 * c) + ", " + f(4 * c + 1) + ", " + f(4 * c + 2) + ", " + f(4 * c + 3) + (c < 3 ? "," : ""));
          line("};");
        }
        call(o.kind == MatrixOp::Mult ? "glMultMatrixf" : "glLoadMatrixf", {n});
        break;
      }
      case MatrixOp::Push: call("glPushMatrix", {" "}); ++indent_; break;
      case MatrixOp::Pop: if (indent_ > base_) --indent_; call("glPopMatrix", {" "}); break;
      case MatrixOp::Ortho2D: call("gluOrtho2D", {d(0), d(1), d(2), d(3)}); break;
      case MatrixOp::Ortho: call("glOrtho", {d(0), d(1), d(2), d(3), d(4), d(5)}); break;
      case MatrixOp::Frustum: call("glFrustum", {d(0), d(1), d(2), d(3), d(4), d(5)}); break;
      case MatrixOp::Perspective: {
        // In a reshape function, the window's own aspect follows the window.
        const bool windows = out_ == &reshape && height_ > 0 && std::abs(o.v[1] - double(width_) / height_) < 1e-6;
        call("gluPerspective", {d(0), windows ? "(GLdouble) w / h" : d(1), d(2), d(3)});
        break;
      }
      case MatrixOp::LookAt: call("gluLookAt", {d(0), d(1), d(2), d(3), d(4), d(5), d(6), d(7), d(8)}); break;
    }
  }
  void light(int i, unsigned pname, const float* v, int n) override {
    const std::string id = "GL_LIGHT" + std::to_string(i);
    if (n == 1) return call("glLightf", {id, enumName("light", pname), num(v[0])});
    std::string p = enumName("light", pname).substr(3);
    for (auto& ch : p) ch = char(std::tolower(ch));
    call("glLightfv", {id, enumName("light", pname), array("light" + std::to_string(i) + "_" + p, v, n)});
  }
  void lightModel(unsigned pname, const float* v, int n) override {
    if (n == 4) return call("glLightModelfv", {enumName("model", pname), array("global_ambient", v, n)});
    const std::string value = pname == gl::LightModelColorControl ? enumName("model", unsigned(v[0]))
                                                                  : (v[0] != 0 ? "GL_TRUE" : "GL_FALSE");
    call("glLightModeli", {enumName("model", pname), value});
  }
  void material(unsigned face, unsigned pname, const float* v, int n) override {
    if (n == 1) return call("glMaterialf", {enumName("face", face), enumName("light", pname), num(v[0])});
    std::string p = enumName("light", pname).substr(3);
    for (auto& ch : p) ch = char(std::tolower(ch));
    const std::string f = face == gl::Front ? "front_" : face == gl::Back ? "back_" : "mat_";
    call("glMaterialfv", {enumName("face", face), enumName("light", pname), array(f + p, v, n)});
  }
  void color(const glm::vec4& c) override {
    if (c.a == 1) call("glColor3f", {num(c.r), num(c.g), num(c.b)});
    else call("glColor4f", {num(c.r), num(c.g), num(c.b), num(c.a)});
  }
  void shadeModel(unsigned m) override { call("glShadeModel", {enumName("shade", m)}); }
  void polygonMode(unsigned face, unsigned m) override { call("glPolygonMode", {enumName("face", face), enumName("polygon", m)}); }
  void frontFace(unsigned m) override { call("glFrontFace", {enumName("frontface", m)}); }
  void cullFace(unsigned m) override { call("glCullFace", {enumName("face", m)}); }
  void pointSize(float s) override { call("glPointSize", {num(s)}); }
  void lineWidth(float w) override { call("glLineWidth", {num(w)}); }
  void lineStipple(int factor, uint16_t pattern) override {
    char b[16];
    std::snprintf(b, sizeof b, "0x%04X", unsigned(pattern));
    call("glLineStipple", {std::to_string(factor), b});
  }
  void polygonStipple(const std::array<uint8_t, 128>& m) override {
    const std::string n = fresh("mask");
    std::string s = "GLubyte " + n + "[128] = {  /* " + tr("32 rows of 32 bits, bottom row first") + " */";
    for (size_t i = 0; i < 128; ++i) {
      char b[8];
      std::snprintf(b, sizeof b, "0x%02X", unsigned(m[i]));
      s += std::string(i % 8 == 0 ? "\n" + pad(indent_ + 1) : " ") + b + (i + 1 < 128 ? "," : "");
    }
    line(s + "};");
    call("glPolygonStipple", {n});
  }
  void texEnv(unsigned pname, const float* v, int n) override {
    if (n == 1) call("glTexEnvi", {"GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", enumName("env", unsigned(v[0]))});
    else call("glTexEnvfv", {"GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR", array("env_color", v, n)});
    (void)pname;
  }
  void fog(unsigned pname, const float* v, int n) override {
    if (pname == gl::FogMode) call("glFogi", {"GL_FOG_MODE", enumName("fogmode", unsigned(v[0]))});
    else if (n == 1) call("glFogf", {enumName("fog", pname), num(v[0])});
    else call("glFogfv", {"GL_FOG_COLOR", array("fog_color", v, n)});
  }
  void blendFunc(unsigned s, unsigned d, unsigned sa, unsigned da) override {
    if (s == sa && d == da) call("glBlendFunc", {enumName("blend", s), enumName("blend", d)});
    else call("glBlendFuncSeparate", {enumName("blend", s), enumName("blend", d), enumName("blend", sa), enumName("blend", da)});
  }
  void blendEquation(unsigned e) override { call("glBlendEquation", {enumName("equation", e)}); }
  void blendColor(const glm::vec4& c) override { call("glBlendColor", {num(c.r), num(c.g), num(c.b), num(c.a)}); }
  void logicOp(unsigned op) override { call("glLogicOp", {enumName("logic", op)}); }
  void depthFunc(unsigned f) override { call("glDepthFunc", {enumName("func", f)}); }
  void polygonOffset(float factor, float units) override { call("glPolygonOffset", {num(factor), num(units)}); }
  void depthMask(bool on) override { call("glDepthMask", {on ? "GL_TRUE" : "GL_FALSE"}); }
  void depthRange(double n, double f) override { call("glDepthRange", {num(n), num(f)}); }
  void alphaFunc(unsigned f, float ref) override { call("glAlphaFunc", {enumName("func", f), num(ref)}); }
  void colorMask(const std::array<bool, 4>& m) override {
    std::vector<std::string> a;
    for (bool b : m) a.push_back(b ? "GL_TRUE" : "GL_FALSE");
    call("glColorMask", a);
  }
  void newTexture(int index, unsigned target) override {
    textureCount = std::max(textureCount, index + 1);
    const std::string obj = "texture[" + std::to_string(index) + "]";
    call("glGenTextures", {"1", "&" + obj});
    call("glBindTexture", {enumName("target", target), obj});
  }
  void pixelStore(unsigned, int value) override { call("glPixelStorei", {"GL_UNPACK_ALIGNMENT", ints(value)}); }
  void texelsMadeBy(const std::string& name, int level, const Procedure& p, const std::string& previous,
                    const tex::Texels& prev) override {
    if (maxVertices_ != ~size_t(0)) return;  // --print-gl names the array only
    computed.insert(name);
    if (level == 0) {
      define(p);
      std::string c = p.call;
      const size_t at = c.find("TEXELS");
      if (at == std::string::npos) throw std::logic_error("texture procedure " + p.name + " does not say TEXELS");
      return line(c.replace(at, 6, name) + ";  /* " + tr("level 0, computed") + " */");
    }
    define(halveProcedure());
    call("halve", {name, previous, ints(prev.width), ints(prev.height)});
  }
  void texImage(unsigned target, int level, const tex::Texels& t, const std::string& name) override {
    arrays.emplace_back(name, t);
    if (target == gl::Texture1D)
      call("glTexImage1D", {"GL_TEXTURE_1D", ints(level), "GL_RGBA", ints(t.width), "0", "GL_RGBA", "GL_UNSIGNED_BYTE", name});
    else
      call("glTexImage2D", {"GL_TEXTURE_2D", ints(level), "GL_RGBA", ints(t.width), ints(t.height), "0", "GL_RGBA",
                            "GL_UNSIGNED_BYTE", name});
  }
  void texSubImage(unsigned target, int x, int y, const tex::Texels& t, const std::string& name) override {
    arrays.emplace_back(name, t);
    call("glTexSubImage2D", {enumName("target", target), "0", ints(x), ints(y), ints(t.width), ints(t.height), "GL_RGBA",
                             "GL_UNSIGNED_BYTE", name});
  }
  void texParameter(unsigned target, unsigned pname, const float* v, int n) override {
    const std::string t = enumName("target", target);
    if (n == 4) return call("glTexParameterfv", {t, "GL_TEXTURE_BORDER_COLOR", array("border", v, n)});
    const unsigned value = unsigned(v[0]);
    switch (pname) {
      case gl::TextureWrapS: call("glTexParameteri", {t, "GL_TEXTURE_WRAP_S", enumName("wrap", value)}); break;
      case gl::TextureWrapT: call("glTexParameteri", {t, "GL_TEXTURE_WRAP_T", enumName("wrap", value)}); break;
      case gl::TextureMagFilter: call("glTexParameteri", {t, "GL_TEXTURE_MAG_FILTER", enumName("filter", value)}); break;
      case gl::TextureMinFilter: call("glTexParameteri", {t, "GL_TEXTURE_MIN_FILTER", enumName("filter", value)}); break;
      default: call("glTexParameteri", {t, "GL_TEXTURE_MAX_LEVEL", ints(int(value))}); break;
    }
  }
  void deleteTexture(int index) override {
    call("glDeleteTextures", {"1", "&texture[" + std::to_string(index) + "]"});
  }
  void bindTexture(unsigned target, int index) override {
    call("glBindTexture", {enumName("target", target), "texture[" + std::to_string(index) + "]"});
  }
  bool callProcedure(const Procedure& p) override {
    if (maxVertices_ != ~size_t(0)) return false;  // --print-gl shows the calls themselves
    define(p);
    line(p.call + ";");
    hidden_ = out_;  // the run's own state changes are the function's: not printed again
    out_ = &discard_;
    return true;
  }
  void endProcedure() override {
    out_ = hidden_;
    discard_.clear();
  }
  void immediate(const Immediate& b) override {
    if (maxVertices_ == ~size_t(0) && b.procedure) {  // an export: the function that computes it
      define(*b.procedure);
      return line(b.procedure->call + ";");
    }
    // The block's glVertex form (2.3.1): glVertex2s .. glVertex4dv; a v form reads each vertex
    // from its own array, declared at the top of a { } block around glBegin / glEnd.
    const char type = b.typeChar();
    const bool arrays = b.vectorForm && b.vertices.size() <= kLoopFrom;
    auto coordinate = [&](float x) { return type == 's' || type == 'i' ? integer(x) : type == 'd' ? num(double(x)) : num(x); };
    const std::string vertexCall = "glVertex" + std::to_string(b.positionSize) + type + (arrays ? "v" : "");
    if (arrays) {
      static const std::map<char, const char*> ctype = {{'s', "GLshort"}, {'i', "GLint"}, {'f', "GLfloat"}, {'d', "GLdouble"}};
      line("{");
      ++indent_;
      const std::string head = std::string("const ") + ctype.at(type) + " ";
      std::vector<std::string> arraysText;
      for (size_t i = 0; i < std::min(b.vertices.size(), maxVertices_); ++i) {
        std::string one = "p" + std::to_string(i + 1) + "[] = {";
        for (int k = 0; k < b.positionSize; ++k) one += (k ? ", " : "") + coordinate(b.vertices[i].position[k]);
        arraysText.push_back(one + "}");
      }
      std::string decl = head;  // one declaration, or one per array where that runs past the columns
      for (size_t i = 0; i < arraysText.size(); ++i) decl += (i ? ", " : "") + arraysText[i];
      if (pad(indent_).size() + decl.size() + 1 <= kColumns) line(decl + ";");
      else
        for (const std::string& one : arraysText) line(head + one + ";");
    }
    call("glBegin", {enumName("mode", b.mode)});
    ++indent_;
    if (b.attribs & Immediate::BlockNormal) call("glNormal3f", {num(b.normal.x), num(b.normal.y), num(b.normal.z)});
    if (maxVertices_ == ~size_t(0) && b.vertices.size() > kLoopFrom) return vertexLoop(b);
    size_t shown = 0;
    const Vertex* prev = nullptr;  // a current attribute is written again only when it changes
    for (const Vertex& v : b.vertices) {
      if (++shown > maxVertices_) {
        line("/* ... " + plural("{} more vertex (--export-glut writes them all)", "{} more vertices (--export-glut writes them all)",
                                  (long long)(b.vertices.size() - maxVertices_)) + " */");
        break;
      }
      if ((b.attribs & Immediate::Color) && (!prev || prev->color != v.color)) color(v.color);
      if ((b.attribs & Immediate::Normal) && (!prev || prev->normal != v.normal))
        call("glNormal3f", {num(v.normal.x), num(v.normal.y), num(v.normal.z)});
      if ((b.attribs & Immediate::TexCoord1) && (!prev || prev->texcoord.s != v.texcoord.s)) call("glTexCoord1f", {num(v.texcoord.s)});
      if ((b.attribs & Immediate::TexCoord2) && (!prev || prev->texcoord != v.texcoord))
        call("glTexCoord2f", {num(v.texcoord.s), num(v.texcoord.t)});
      prev = &v;
      std::vector<std::string> a;
      if (arrays) a.push_back("p" + std::to_string(shown));
      else
        for (int k = 0; k < b.positionSize; ++k) a.push_back(coordinate(v.position[k]));
      call(vertexCall, a);
    }
    --indent_;
    call("glEnd", {" "});
    if (arrays) {
      --indent_;
      line("}");
    }
  }
  void rect(const Rect& r) override {
    if (r.integer) call("glRecti", {integer(r.x1), integer(r.y1), integer(r.x2), integer(r.y2)});
    else call("glRectf", {num(r.x1), num(r.y1), num(r.x2), num(r.y2)});
  }
  void quadric(const Quadric& q) override {
    // A new quadric has every setting written out, GLU's defaults too: changing one is the
    // exercise (GLU_LINE, GLU_FLAT, GLU_INSIDE, GL_TRUE), so its line must be there to change.
    const bool all = !quadric_;
    if (!quadric_) {
      line("GLUquadric *quadric = gluNewQuadric ( );");
      quadric_ = true;
    }
    if (all || style_.drawStyle != q.style.drawStyle)
      call("gluQuadricDrawStyle", {"quadric", enumName("glu", unsigned(q.style.drawStyle))});
    if (all || style_.normals != q.style.normals) call("gluQuadricNormals", {"quadric", enumName("glu", unsigned(q.style.normals))});
    if (all || style_.orientation != q.style.orientation)
      call("gluQuadricOrientation", {"quadric", enumName("glu", unsigned(q.style.orientation))});
    if (all || style_.texture != q.style.texture) call("gluQuadricTexture", {"quadric", q.style.texture ? "GL_TRUE" : "GL_FALSE"});
    style_ = q.style;
    switch (q.kind) {
      case Quadric::Sphere: call("gluSphere", {"quadric", num(q.radius), ints(q.slices), ints(q.stacks)}); break;
      case Quadric::Cylinder:
        call("gluCylinder", {"quadric", num(q.radius), num(q.topRadius), num(q.height), ints(q.slices), ints(q.stacks)});
        break;
      case Quadric::Disk: call("gluDisk", {"quadric", num(q.innerRadius), num(q.radius), ints(q.slices), ints(q.stacks)}); break;
      case Quadric::PartialDisk:
        call("gluPartialDisk", {"quadric", num(q.innerRadius), num(q.radius), ints(q.slices), ints(q.stacks),
                                num(q.startAngle), num(q.sweepAngle)});
        break;
    }
  }

  void evaluator(const Evaluator& ev) override {
    const bool two = ev.surface();
    for (const Map& m : ev.maps) {
      const int n = mapSize(m.target);
      const std::string name = array("ctrlpoints", m.points.data(), int(m.points.size()));
      if (two)
        call("glMap2f", {enumName("map", m.target), num(m.u1), num(m.u2), ints(n * m.vorder), ints(m.uorder), num(m.v1),
                         num(m.v2), ints(n), ints(m.vorder), name});
      else
        call("glMap1f", {enumName("map", m.target), num(m.u1), num(m.u2), ints(n), ints(m.uorder), name});
      call("glEnable", {enumName("map", m.target)});
    }
    if (ev.autoNormal) call("glEnable", {"GL_AUTO_NORMAL"});
    if (ev.grid) {
      const int i2 = ev.i2 < 0 ? ev.nu : ev.i2, j2 = ev.j2 < 0 ? ev.nv : ev.j2;
      if (two) {
        call("glMapGrid2f", {ints(ev.nu), num(ev.gu1), num(ev.gu2), ints(ev.nv), num(ev.gv1), num(ev.gv2)});
        call("glEvalMesh2", {enumName("polygon", ev.meshMode), ints(ev.i1), ints(i2), ints(ev.j1), ints(j2)});
      } else {
        call("glMapGrid1f", {ints(ev.nu), num(ev.gu1), num(ev.gu2)});
        call("glEvalMesh1", {enumName("polygon", ev.meshMode), ints(ev.i1), ints(i2)});
      }
    } else {
      call("glBegin", {enumName("mode", ev.mode)});
      ++indent_;
      for (const glm::vec2& c : ev.coords) {
        if (two) call("glEvalCoord2f", {num(c.x), num(c.y)});
        else call("glEvalCoord1f", {num(c.x)});
      }
      --indent_;
      call("glEnd", {" "});
    }
    if (ev.autoNormal) call("glDisable", {"GL_AUTO_NORMAL"});
    for (const Map& m : ev.maps) call("glDisable", {enumName("map", m.target)});
  }

  // Tessellated surfaces, in an exported program: one row of a file-scope array per vertex and a
  // loop that sends each row (a program of 30,000 glVertex lines is slow to compile and to read).
  std::vector<std::string> meshes;
  // The functions blocks and textures with a Procedure are made by, each once, in the order first
  // called; the texel arrays such functions fill (declared, not written out).
  std::map<std::string, std::string> functions;
  std::vector<std::string> functionOrder;
  std::set<std::string> computed;
  void define(const Procedure& f) {
    for (const auto& u : f.uses) define(*u);
    auto [it, fresh] = functions.emplace(f.name, f.definition);
    if (!fresh && it->second != f.definition)
      throw std::logic_error("two different C functions are both called " + f.name + " in one export");
    if (fresh) functionOrder.push_back(f.name);
  }

private:
  static constexpr size_t kLoopFrom = 64;  // blocks of more vertices than this become a loop
  static constexpr size_t kColumns = 116;  // printed lines fit in 120 columns
  void vertexLoop(const Immediate& b) {
    struct Column { const char* call; int size; const char* what; };  // what: in the run's language
    std::vector<Column> cols;
    if (b.attribs & Immediate::Color) cols.push_back({"glColor4fv", 4, tr("colour r g b a")});
    if (b.attribs & Immediate::Normal) cols.push_back({"glNormal3fv", 3, tr("normal x y z")});
    if (b.attribs & Immediate::TexCoord1) cols.push_back({"glTexCoord1fv", 1, tr("texture s")});
    if (b.attribs & Immediate::TexCoord2) cols.push_back({"glTexCoord2fv", 2, tr("texture s t")});
    const std::string ps = std::to_string(b.positionSize);
    static const char* const xyzw[] = {"", "x", "x y", "x y z", "x y z w"};
    const std::string vertexCall = "glVertex" + ps + (b.integer ? "iv" : "fv");
    int width = 0;
    std::string what;
    for (const Column& c : cols) {
      width += c.size;
      what += std::string(c.what) + ", ";
    }
    const int positionAt = width;
    width += b.positionSize;
    what += fill(tr("position {}"), {xyzw[b.positionSize]});
    const std::string name = "mesh" + std::to_string(meshes.size() + 1);
    // Integer positions keep their type: a GLint array, its own loop call (glVertex2iv).
    const bool intRows = b.integer && cols.empty();
    std::string a = std::string("static const ") + (intRows ? "GLint " : "GLfloat ") + name + "[" +
                    std::to_string(b.vertices.size()) + "][" + std::to_string(width) + "] = {  /* " +
                    fill(tr("one row per vertex: {}"), {what}) + " */\n";
    for (const Vertex& v : b.vertices) {
      std::vector<std::string> row;
      if (b.attribs & Immediate::Color) for (int k = 0; k < 4; ++k) row.push_back(num(v.color[k]));
      if (b.attribs & Immediate::Normal) for (int k = 0; k < 3; ++k) row.push_back(num(v.normal[k]));
      if (b.attribs & Immediate::TexCoord1) row.push_back(num(v.texcoord.s));
      if (b.attribs & Immediate::TexCoord2) for (int k = 0; k < 2; ++k) row.push_back(num(v.texcoord[k]));
      for (int k = 0; k < b.positionSize; ++k) row.push_back(intRows ? integer(v.position[k]) : num(v.position[k]));
      a += "    {";
      for (size_t k = 0; k < row.size(); ++k) a += (k ? ", " : "") + row[k];
      a += "},\n";
    }
    meshes.push_back(a + "};\n");
    line("for (int i = 0; i < " + std::to_string(b.vertices.size()) + "; i++) {  /* " + fill(tr("the rows of {}"), {name}) + " */");
    ++indent_;
    int at = 0;
    for (const Column& c : cols) {
      call(c.call, {at ? name + "[i] + " + std::to_string(at) : name + "[i]"});
      at += c.size;
    }
    // Integer positions beside float attributes are written as floats (the same values).
    const std::string vc = b.integer && !intRows ? "glVertex" + ps + "fv" : vertexCall;
    call(vc, {positionAt ? name + "[i] + " + std::to_string(positionAt) : name + "[i]"});
    --indent_;
    line("}");
    --indent_;
    call("glEnd", {" "});
  }
  static std::string ints(int v) { return std::to_string(v); }
  static std::string pad(int n) { return std::string(size_t(n) * 4, ' '); }
  void line(const std::string& s) { *out_ += pad(indent_) + s + "\n"; }
  void call(const std::string& fn, const std::vector<std::string>& args) {
    std::string a;
    for (size_t i = 0; i < args.size(); ++i) a += (i ? ", " : "") + args[i];
    line(fn + " (" + a + ");");
  }
  // A fresh C name for an array, numbered when one is needed twice in a function.
  std::string fresh(const std::string& base) {
    const int n = used_[base]++;
    return n == 0 ? base : base + "_" + std::to_string(n + 1);
  }
  std::string array(const std::string& base, const float* v, int n) {
    const std::string name = fresh(base);
    std::string list;
    for (int i = 0; i < n; ++i) list += (i ? ", " : "") + num(v[i]);
    const std::string head = "GLfloat " + name + "[] = {";
    if (pad(indent_).size() + head.size() + list.size() + 2 <= kColumns) {
      line(head + list + "};");
      return name;
    }
    line(head);  // a long list: as many numbers a line as fit
    std::string row;
    for (int i = 0; i < n; ++i) {
      const std::string item = num(v[i]) + (i + 1 < n ? "," : "");
      if (!row.empty() && pad(indent_ + 1).size() + row.size() + 1 + item.size() > kColumns) {
        line("    " + row);
        row.clear();
      }
      row += (row.empty() ? "" : " ") + item;
    }
    line("    " + row);
    line("};");
    return name;
  }
  size_t maxVertices_;
  std::string* out_ = &display;
  int width_ = 0, height_ = 0;
  std::string* hidden_ = nullptr;
  std::string discard_;
  int indent_, base_;
  std::map<std::string, int> used_;
  bool quadric_ = false;
  QuadricStyle style_;
};

}  // namespace

// A comment's text as its words: the lines between /* and */ stripped, a continuation line's
// leading "*" dropped, joined by single spaces (po/code_comments.py reads them the same way).
static std::string commentWords(const std::string& body) {
  std::string words;
  std::istringstream in(body);
  bool first = true;
  for (std::string l; std::getline(in, l); first = false) {
    auto strip = [](std::string& t) {
      const size_t a = t.find_first_not_of(" \t\r"), b = t.find_last_not_of(" \t\r");
      t = a == std::string::npos ? std::string() : t.substr(a, b - a + 1);
    };
    strip(l);
    if (!first && !l.empty() && l[0] == '*') {
      l.erase(0, 1);
      strip(l);
    }
    if (!l.empty()) words += (words.empty() ? "" : " ") + l;
  }
  return words;
}

std::string translateComments(const std::string& code) {
  std::string out;
  size_t at = 0;
  for (size_t open; (open = code.find("/*", at)) != std::string::npos;) {
    const size_t close = code.find("*/", open + 2);
    if (close == std::string::npos) break;
    out += code.substr(at, open - at);
    at = close + 2;
    const std::string body = code.substr(open + 2, close - open - 2);
    const std::string words = commentWords(body);
    const std::string said = words.empty() ? words : tr(words);
    if (said == words) {  // no translation (English): the comment as written
      out += code.substr(open, at - open);
      continue;
    }
    // Wrapped as the original: at its column, continuation lines " * " under its "/*", as wide
    // as its widest line (a one-line comment stays one line up to 120 columns, else wraps at 116).
    auto chars = [](const std::string& w) {  // columns: UTF-8 characters, not bytes
      size_t n = 0;
      for (unsigned char c : w) n += (c & 0xC0) != 0x80;
      return n;
    };
    const size_t lineStart = open == 0 ? 0 : code.rfind('\n', open - 1) + 1;
    const size_t column = open - lineStart;
    size_t width = 116;
    const bool oneLine = body.find('\n') == std::string::npos;
    if (oneLine && column + 3 + chars(said) + 3 <= 120) width = 120;  // "/* " + words + " */"
    if (!oneLine) {
      width = 100;
      std::istringstream lines(code.substr(lineStart, at - lineStart));
      for (std::string l; std::getline(lines, l);) width = std::max(width, l.size());
    }
    std::string row = "/*";
    size_t used = column + 2;
    bool empty = true;
    std::istringstream in(said);
    for (std::string word; in >> word; empty = false) {
      if (!empty && used + 1 + chars(word) + 3 > width) {  // + 3: room for the closing " */"
        out += row + "\n";
        row = std::string(column, ' ') + " *";
        used = column + 2;
      }
      row += " " + word;
      used += 1 + chars(word);
    }
    out += row + " */";
  }
  return out + code.substr(at);
}

std::string cNumber(float x) { return num(x); }
std::string cDouble(double x) { return num(x); }

std::string enumName(const char* context, unsigned value) {
  const auto& t = names();
  auto it = t.find(context);
  if (it != t.end())
    for (const Name& n : it->second)
      if (n.v == value) return n.n;
  char b[16];
  std::snprintf(b, sizeof b, "0x%04X", value);
  return b;
}

std::string printGl(const FrameDesc& f, int width, int height) {
  Printer p(24, 0);
  walk(f, p, width, height);
  std::string s;
  if (p.textureCount) s += "GLuint texture[" + std::to_string(p.textureCount) + "];\n";
  if (!p.init.empty()) s += std::string("/* ") + tr("once, in init ()") + " */\n" + p.init;
  s += std::string("/* ") + tr("every frame, in the display function") + " */\n" + p.display;
  return s;
}

std::string exportGlut(const FrameDesc& frame, int width, int height, const ExportOptions& o) {
  // The depth buffer only where the program tests depth (a 2D scene needs none, nor its clearing).
  bool depth = false;
  for (const View& v : frame.views)
    for (const Draw& dr : v.draws) depth = depth || dr.state.depthTest;
  FrameDesc f = frame;
  if (!depth) f.clearDepthBuffer = false;
  Printer p(~size_t(0), 1);
  walk(f, p, width, height);
  std::ostringstream out;
  out << "/* " << o.title << "\n";
  std::istringstream h(o.header);
  for (std::string l; std::getline(h, l);) {
    while (l.size() > 110) {  // wrapped at a space, to fit 120 columns
      size_t cut = l.rfind(' ', 110);
      if (cut == std::string::npos || cut == 0) break;
      out << " * " << l.substr(0, cut) << "\n";
      l = "  " + l.substr(cut + 1);
    }
    out << " * " << l << "\n";
  }
  out << " * " << tr("Build (C99 or C++):") << "\n"
      << " *   Linux:   cc prog.c -o prog -lglut -lGLU -lGL -lm\n"
      << " *   Windows: gcc prog.c -o prog.exe -Ifreeglut/include -Lfreeglut/lib -lfreeglut -lopengl32 -lglu32\n"
      << " *            " << tr("(the freeglut folder of gl-course-labs-win64.zip; freeglut/bin/libfreeglut.dll beside prog.exe)")
      << "\n */\n";
  bool maths = false;  // a function that calls exp, sqrt, sin, ... needs <math.h>
  for (const auto& f : p.functions)
    for (const char* m : {"exp (", "sqrt (", "sin (", "cos (", "pow (", "fabs ("}) maths = maths || f.second.find(m) != std::string::npos;
  out << "#include <GL/freeglut.h>\n"
      << "#include <GL/glext.h>  /* " << tr("OpenGL's names after 1.1: Windows' own gl.h stops at 1.1") << " */\n";
  if (maths) out << "#include <math.h>\n";
  out << "\n";
  // Calls newer than OpenGL 1.1, which is all that Windows' opengl32 exports: each is a pointer
  // looked up once the window exists (glutGetProcAddress, on Linux too), under the call's name.
  struct Later { const char *name, *type; };
  static const Later kLater[] = {{"glBlendFuncSeparate", "PFNGLBLENDFUNCSEPARATEPROC"},
                                 {"glBlendEquation", "PFNGLBLENDEQUATIONPROC"},
                                 {"glBlendColor", "PFNGLBLENDCOLORPROC"}};
  std::string lookups;
  for (const Later& l : kLater) {
    const std::string call = std::string(l.name) + " (";
    bool used = p.init.find(call) != std::string::npos || p.display.find(call) != std::string::npos;
    for (const auto& f : p.functions) used = used || f.second.find(call) != std::string::npos;
    if (!used) continue;
    if (lookups.empty())
      out << "/* " << tr("Newer than OpenGL 1.1 (all that Windows' opengl32 exports): looked up in init ().") << " */\n";
    out << "static " << l.type << " lab_" << l.name << ";\n"
        << "#define " << l.name << " lab_" << l.name << "\n";
    lookups += std::string("    lab_") + l.name + " = (" + l.type + ") glutGetProcAddress (\"" + l.name + "\");\n";
  }
  if (!lookups.empty()) out << "\n";
  for (const auto& a : p.arrays)
    if (p.computed.count(a.first))
      out << "static GLubyte " << a.first << "[" << a.second.rgba.size() << "];  /* "
          << plural("{} RGBA texel, bottom row first: computed in init ()", "{} RGBA texels, bottom row first: computed in init ()",
                    texelCount(a.second.width, a.second.height),
                    std::to_string(a.second.width) + " x " + std::to_string(a.second.height))
          << " */\n";
    else
      out << texelsArray(a.first, a.second) << "\n";
  if (!p.computed.empty()) out << "\n";
  for (const auto& m : p.meshes) out << m << "\n";
  for (const std::string& f : p.functionOrder) out << translateComments(p.functions.at(f)) << "\n";
  if (p.textureCount) out << "GLuint texture[" << p.textureCount << "];\n\n";
  out << "void init (void)\n{\n" << lookups << p.init << "}\n\n";
  if (!p.reshape.empty())
    out << "/* " << tr("The window's size, at its first showing and each time it changes: the viewport and the projection")
        << " */\n"
        << "void reshape (int w, int h)\n{\n"
        << "    glViewport (0, 0, w, h);\n"
        << p.reshape << "}\n\n";
  out << "void desen (void)\n{\n" << p.display << "}\n\n";
  out << "int main (int argc, char** argv)\n{\n"
      << "    glutInit (&argc, argv);\n"
      << "    glutInitDisplayMode (GLUT_SINGLE | GLUT_RGB" << (depth ? " | GLUT_DEPTH" : "") << ");\n"
      << "    glutInitWindowPosition (100, 100);\n"
      << "    glutInitWindowSize (" << width << ", " << height << ");\n"
      << "    glutCreateWindow (\"" << o.title << "\");\n"
      << "    init ( );\n"
      << (p.reshape.empty() ? "" : "    glutReshapeFunc (reshape);\n")
      << "    glutDisplayFunc (desen);\n"
      << "    glutMainLoop ( );\n"
      << "    return 0;\n}\n";
  return out.str();
}

}  // namespace lab::ff
