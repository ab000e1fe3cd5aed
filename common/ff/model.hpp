// The fixed-function model: one frame as the course's OpenGL sees it, as plain data (GL-free).
//
// A scene builds a FrameDesc from its parameters: viewports, each with its projection, its
// viewing transform, its lights and an ordered list of draws; each draw carries its modelling
// transform (recorded glTranslate / glRotate / glScale / glMultMatrix operations), its complete
// fixed-function state (colour, material, shade model, polygon modes, culling, stipples, texture,
// fog, blending, depth, alpha test, logic op, colour mask) and its geometry (a glBegin block, a
// glRect, a GLU quadric). One walk over it (walk.hpp) issues the very calls of the course to an
// emitter: the modern renderer (OpenGL 3.3 core, shaders/common/ff.*), the legacy twin (Mesa's
// fixed-function pipeline) or the printer (C code, --print-gl and --export-glut). The CPU probes
// and exercises read the same description.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "common/math/lighting.hpp"
#include "common/math/quadric.hpp"
#include "common/math/texture.hpp"

namespace lab::ff {

// GL enum values used by the model (identical to <GL/gl.h>; the model is GL-free).
namespace gl {
constexpr unsigned Points = 0x0000, Lines = 0x0001, LineLoop = 0x0002, LineStrip = 0x0003, Triangles = 0x0004,
                   TriangleStrip = 0x0005, TriangleFan = 0x0006, Quads = 0x0007, QuadStrip = 0x0008, Polygon = 0x0009;
constexpr unsigned Point = 0x1B00, Line = 0x1B01, Fill = 0x1B02;  // glPolygonMode
constexpr unsigned Front = 0x0404, Back = 0x0405, FrontAndBack = 0x0408;
constexpr unsigned CW = 0x0900, CCW = 0x0901;
constexpr unsigned Flat = 0x1D00, Smooth = 0x1D01;
constexpr unsigned Never = 0x0200, Less = 0x0201, Equal = 0x0202, Lequal = 0x0203, Greater = 0x0204,
                   Notequal = 0x0205, Gequal = 0x0206, Always = 0x0207;
constexpr unsigned Zero = 0, One = 1, SrcColor = 0x0300, OneMinusSrcColor = 0x0301, SrcAlpha = 0x0302,
                   OneMinusSrcAlpha = 0x0303, DstAlpha = 0x0304, OneMinusDstAlpha = 0x0305, DstColor = 0x0306,
                   OneMinusDstColor = 0x0307, SrcAlphaSaturate = 0x0308, ConstantColor = 0x8001,
                   OneMinusConstantColor = 0x8002, ConstantAlpha = 0x8003, OneMinusConstantAlpha = 0x8004;
constexpr unsigned FuncAdd = 0x8006, Min = 0x8007, Max = 0x8008, FuncSubtract = 0x800A, FuncReverseSubtract = 0x800B;
constexpr unsigned Copy = 0x1503;  // glLogicOp: GL_CLEAR 0x1500 .. GL_SET 0x150F
constexpr unsigned Modulate = 0x2100, Decal = 0x2101, Blend = 0x0BE2, Replace = 0x1E01, Add = 0x0104;  // glTexEnv
constexpr unsigned Exp = 0x0800, Exp2 = 0x0801, Linear = 0x2601;  // glFog GL_FOG_MODE
constexpr unsigned Texture1D = 0x0DE0, Texture2D = 0x0DE1;
}  // namespace gl

// ---- transforms -------------------------------------------------------------------------------

// One matrix call, recorded so that every emitter replays exactly it.
struct MatrixOp {
  enum Kind { Identity, Translate, Rotate, Scale, Mult, Load, Push, Pop, Ortho2D, Ortho, Frustum, Perspective, LookAt };
  Kind kind = Identity;
  std::array<double, 16> v{};  // the call's arguments in order (Mult / Load: column-major)
};
using Transform = std::vector<MatrixOp>;

MatrixOp identity();
MatrixOp translate(double x, double y, double z);
MatrixOp rotate(double degrees, double x, double y, double z);
MatrixOp scale(double x, double y, double z);
MatrixOp multMatrix(const glm::mat4& m);
MatrixOp loadMatrix(const glm::mat4& m);
MatrixOp push();
MatrixOp pop();
MatrixOp ortho2D(double left, double right, double bottom, double top);
MatrixOp ortho(double left, double right, double bottom, double top, double zNear, double zFar);
MatrixOp frustum(double left, double right, double bottom, double top, double zNear, double zFar);
MatrixOp perspective(double fovy, double aspect, double zNear, double zFar);
MatrixOp lookAt(glm::dvec3 eye, glm::dvec3 center, glm::dvec3 up);

// The matrix an operation multiplies the current one by (GL's and GLU's definitions, in double).
glm::dmat4 matrixOf(const MatrixOp& op);
// The matrix left on top of the stack by `ops` applied to `start` (Push / Pop nest).
glm::dmat4 evaluate(const Transform& ops, const glm::dmat4& start = glm::dmat4(1.0));

// ---- state ------------------------------------------------------------------------------------

using lab::light::Light;
using lab::light::LightModel;
using lab::light::Material;

struct Fog {
  unsigned mode = gl::Exp;  // GL_FOG_MODE
  float density = 1, start = 0, end = 1;
  glm::vec4 color{0, 0, 0, 0};
  bool operator==(const Fog& o) const {
    return mode == o.mode && density == o.density && start == o.start && end == o.end && color == o.color;
  }
};

// Everything a draw sets, with GL's initial values as defaults. The walk emits only what differs
// from what GL holds, and returns GL to these values at the end of the frame.
struct State {
  glm::vec4 color{1, 1, 1, 1};                 // glColor
  bool lighting = false;                       // glEnable(GL_LIGHTING)
  Material front, back;                        // glMaterial(GL_FRONT / GL_BACK, ...)
  bool normalize = false;                      // glEnable(GL_NORMALIZE)
  unsigned shadeModel = gl::Smooth;
  unsigned polygonFront = gl::Fill, polygonBack = gl::Fill;
  unsigned frontFace = gl::CCW;
  bool cull = false;
  unsigned cullFace = gl::Back;
  float pointSize = 1, lineWidth = 1;
  bool lineStipple = false;
  int stippleFactor = 1;
  uint16_t stipplePattern = 0xFFFF;
  bool polygonStipple = false;
  std::array<uint8_t, 128> polygonPattern = allOnes();  // 32 rows x 4 bytes, bottom row first
  int texture = -1;                            // index into FrameDesc::textures; -1: texturing off
  unsigned texEnv = gl::Modulate;
  glm::vec4 texEnvColor{0, 0, 0, 0};
  bool fog = false;
  Fog fogParams;
  bool blend = false;
  unsigned blendSrcRGB = gl::One, blendDstRGB = gl::Zero, blendSrcAlpha = gl::One, blendDstAlpha = gl::Zero;
  unsigned blendEquation = gl::FuncAdd;
  glm::vec4 blendColor{0, 0, 0, 0};
  bool logicOp = false;
  unsigned logicOpMode = gl::Copy;
  bool depthTest = false;
  unsigned depthFunc = gl::Less;
  bool depthMask = true;
  double depthNear = 0, depthFar = 1;          // glDepthRange
  bool polygonOffsetFill = false;              // glEnable(GL_POLYGON_OFFSET_FILL)
  float offsetFactor = 0, offsetUnits = 0;     // glPolygonOffset
  bool alphaTest = false;
  unsigned alphaFunc = gl::Always;
  float alphaRef = 0;
  std::array<bool, 4> colorMask{true, true, true, true};

  static std::array<uint8_t, 128> allOnes() {
    std::array<uint8_t, 128> a;
    a.fill(0xFF);
    return a;
  }
};

// ---- geometry ---------------------------------------------------------------------------------

struct Vertex {
  glm::vec4 position{0, 0, 0, 1};
  glm::vec4 color{1, 1, 1, 1};
  glm::vec3 normal{0, 0, 1};
  glm::vec4 texcoord{0, 0, 0, 1};
};

// What an exported program writes in place of a block of computed vertices (a ground grid, a
// surface): a C function that draws the very same glBegin ... glEnd block, the same calls with the
// same values in the same order, and the call that draws this block. A student reads the loop
// that computes the geometry, not its thousands of vertices (the export tests prove both draw one
// picture). The renderers never look at it.
struct Procedure {
  std::string name;        // the C function's name ("ground")
  std::string definition;  // its whole C99 / C++ definition, the comment above it included
  std::string call;        // the statement that draws this block, without its ';' ("ground (3.5, 70)")
  // A texture's procedure: the texels its call makes (RGBA). The export uses the call only while
  // the texture's level 0 is exactly these (a scene that paints on a checkerboard afterwards
  // gets its texels written out, not a checkerboard that is no longer its own).
  std::vector<uint8_t> texels;
  // Functions this one calls, written before it (each once in an export).
  std::vector<std::shared_ptr<const Procedure>> uses = {};
};

// One glBegin(mode) ... glEnd() block. Per vertex, the attributes named in `attribs` are given
// before glVertex (glColor, glNormal, glTexCoord); the others stay at the draw's current values.
struct Immediate {
  // BlockNormal: one glNormal3f right after glBegin, for every vertex (`normal`).
  enum Attrib { Color = 1, Normal = 2, TexCoord1 = 4, TexCoord2 = 8, BlockNormal = 16 };
  unsigned mode = gl::Triangles;
  std::vector<Vertex> vertices;
  int attribs = 0;
  glm::vec3 normal{0, 0, 1};  // with BlockNormal
  int positionSize = 3;  // glVertex2 / glVertex3 / glVertex4
  bool integer = false;  // glVertex2i / glVertex3i: the coordinates are whole numbers
  // The glVertex form the block is written in (2.3.1): 's' GLshort, 'i' GLint, 'f' GLfloat, 'd'
  // GLdouble (0: 'i' when `integer`, else 'f'), and `vectorForm` glVertex*v from an array per
  // vertex. The same vertices whatever the form: it changes the calls, not the picture.
  char type = 0;
  bool vectorForm = false;
  char typeChar() const { return type ? type : integer ? 'i' : 'f'; }
  std::shared_ptr<const Procedure> procedure;  // exports draw the block by calling it
};

// glRect(x1, y1, x2, y2): GL_POLYGON (x1, y1), (x2, y1), (x2, y2), (x1, y2).
struct Rect {
  float x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  bool integer = false;  // glRecti
};

// A GLU quadric drawn with its object's settings.
struct Quadric {
  enum Kind { Sphere, Cylinder, Disk, PartialDisk } kind = Sphere;
  QuadricStyle style;  // gluQuadricDrawStyle / Normals / Orientation / Texture
  double radius = 1;                      // sphere; disk: outer radius; cylinder: base radius
  double topRadius = 1, height = 1;       // cylinder
  double innerRadius = 0;                 // disks
  double startAngle = 0, sweepAngle = 360;  // partial disk
  int slices = 16, stacks = 8;            // disks: stacks = loops
};

// An evaluator map (glMap1f / glMap2f) with its control points, u-major and packed: point (i, j)
// of a surface at (i vorder + j) size(target).
namespace gl {
constexpr unsigned Map1Color4 = 0x0D90, Map1Normal = 0x0D92, Map1TexCoord1 = 0x0D93, Map1TexCoord2 = 0x0D94,
                   Map1Vertex3 = 0x0D97, Map1Vertex4 = 0x0D98, Map2Color4 = 0x0DB0, Map2Normal = 0x0DB2,
                   Map2TexCoord1 = 0x0DB3, Map2TexCoord2 = 0x0DB4, Map2Vertex3 = 0x0DB7, Map2Vertex4 = 0x0DB8,
                   AutoNormal = 0x0D80;
}  // namespace gl
struct Map {
  unsigned target = gl::Map1Vertex3;
  float u1 = 0, u2 = 1, v1 = 0, v2 = 1;
  int uorder = 2, vorder = 1;  // a curve: vorder 1
  std::vector<float> points;
};
int mapSize(unsigned target);   // floats per control point (GL_MAP1_VERTEX_3: 3)
bool isMap2(unsigned target);

// Points of a Bézier curve or surface made by GL's evaluators (8.2.2): the maps are enabled,
// then either glEvalCoord1f / glEvalCoord2f inside glBegin(mode) at `coords`, or glMapGrid and
// glEvalMesh over the grid (meshMode GL_POINT, GL_LINE, or GL_FILL for surfaces).
struct Evaluator {
  std::vector<Map> maps;  // all glMap1 or all glMap2; a vertex map among them
  bool autoNormal = false;  // glEnable(GL_AUTO_NORMAL): surface normals from the partials
  bool grid = true;
  int nu = 10, nv = 10;     // glMapGrid1f (nu, gu1, gu2) / glMapGrid2f (nu, gu1, gu2, nv, gv1, gv2)
  float gu1 = 0, gu2 = 1, gv1 = 0, gv2 = 1;
  unsigned meshMode = gl::Line;
  int i1 = 0, i2 = -1, j1 = 0, j2 = -1;  // glEvalMesh's range; -1: nu / nv
  unsigned mode = gl::LineStrip;          // without a grid: the block of glEvalCoord calls
  std::vector<glm::vec2> coords;
  bool surface() const { return !maps.empty() && isMap2(maps.front().target); }
};

using Geometry = std::variant<Immediate, Rect, Quadric, Evaluator>;

struct Draw {
  Transform transform;  // after the view, inside glPushMatrix / glPopMatrix
  State state;
  Geometry geometry;
  std::string comment;  // printed above the draw
  // A hierarchy (3.3, the matrix stack): the transform continues the modelview the previous
  // draw left, with no glPushMatrix / glPopMatrix around it; the draws write their own push and
  // pop ops, and `after` holds the ops that follow the geometry (the last pops). A view's
  // chained draws must leave the stack as they found it (the walk throws std::logic_error).
  bool chained = false;
  Transform after;
  // An exported program draws this draw and the next procedureDraws - 1 of its view (a table of
  // cells in two loops) by one call of `procedure`, which makes the same calls and leaves GL as
  // the last of them does. The renderers and --print-gl draw them one by one.
  std::shared_ptr<const Procedure> procedure;
  size_t procedureDraws = 0;
};

// ---- textures ---------------------------------------------------------------------------------

struct SubImage {  // glTexSubImage2D(GL_TEXTURE_2D, 0, x, y, w, h, ...): (0, 0) is bottom-left
  int x = 0, y = 0;
  tex::Texels texels;
};

struct Texture {
  int dim = 2;  // GL_TEXTURE_1D or GL_TEXTURE_2D
  tex::Texels image;
  int wrapS = tex::Repeat, wrapT = tex::Repeat;
  int magFilter = tex::Linear;
  int minFilter = tex::Linear;  // (GL's default is GL_NEAREST_MIPMAP_LINEAR)
  bool mipmaps = false;         // upload levels 1.. as well (common/texture halve())
  glm::vec4 border{0, 0, 0, 0};
  std::vector<SubImage> subImages;
  std::string name;  // what printed code calls its texel array
  // How an exported program makes level 0 (a checkerboard, a grid): the call fills the array
  // named TEXELS in its text; the mipmap levels are then halved from it in C, as levels() does.
  // Without one, the texels are written out (an image file's, or a scene's hand-made ones).
  std::shared_ptr<const Procedure> procedure;
};
// The texel levels every pipeline uploads: level 0, and with mipmaps every halving to 1 x 1.
std::vector<tex::Texels> levels(const Texture& t);

// ---- the frame --------------------------------------------------------------------------------

// One glViewport with what is drawn in it.
struct View {
  int x = 0, y = 0, width = 0, height = 0;  // pixels; width 0: the whole frame
  bool clear = false;                       // clear this viewport only (glScissor + glClear)
  glm::vec4 clearColor{0, 0, 0, 0};
  double clearDepth = -1;                   // glClearDepth for this viewport's clear (< 0: the frame's)
  Transform projection;                     // on GL_PROJECTION after glLoadIdentity
  Transform view;                           // on GL_MODELVIEW after glLoadIdentity
  LightModel lightModel;
  // The lights, set right after the view: positions and spot directions in world coordinates,
  // transformed by the view as glLight does. Disabled lights are not emitted.
  std::array<Light, lab::light::kMaxLights> lights = lab::light::Lighting::defaultLights();
  std::vector<Draw> draws;
};

// The calls a scene's parameters govern (issue 30): printed code (an export, --print-gl) writes
// them even where they hold GL's initial value, so that editing the call is the exercise
// (`glLineWidth (1.0);` for a width parameter left at 1). Bits of FrameDesc::governs.
namespace governs {
enum : unsigned {
  PointSize = 1u << 0, LineWidth = 1u << 1, ShadeModel = 1u << 2, PolygonMode = 1u << 3, FrontFace = 1u << 4,
  CullFace = 1u << 5,       // glEnable / glDisable (GL_CULL_FACE) and glCullFace
  BlendEquation = 1u << 6,  // where blending is on
  DepthFunc = 1u << 7,      // where the depth test is on
  Fog = 1u << 8,            // GL_FOG_MODE, DENSITY, START, END, COLOR where fog is on
  Light0 = 1u << 9,         // every parameter of GL_LIGHT0 where it is on
  LightModel = 1u << 10,    // the four glLightModel settings
  Material = 1u << 11,      // the five glMaterial properties of the first lit draw
};
}

struct FrameDesc {
  unsigned governs = 0;  // governs:: bits
  glm::vec4 clearColor{0, 0, 0, 0};
  double clearDepth = 1;
  bool clearDepthBuffer = true;
  std::vector<Texture> textures;
  // 7.3.1: after all textures are made, delete texture `deleteIndex`'s object and make texture
  // `replacementIndex` only then, with glGenTextures handing out a name again (-1: none).
  int deleteIndex = -1, replacementIndex = -1;
  std::vector<View> views;
  // The modern renderer only: formula 5.1 per fragment (Phong), which fixed-function GL cannot do.
  bool phong = false;
};

// What the CPU side needs: a view's matrices and its lights in eye coordinates, as GL holds them.
glm::dmat4 projectionMatrix(const View& v);
glm::dmat4 viewMatrix(const View& v);
lab::light::Lighting eyeLighting(const View& v);

// A quadric's primitives as GLU emits them (common/quadric).
QuadricMesh mesh(const Quadric& q);

}  // namespace lab::ff
