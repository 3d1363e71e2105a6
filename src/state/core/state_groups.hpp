#pragma once
// GL state groups, with the initial values the GL 1.5 specification gives
// (tables 6.5-6.32). Plain data: the semantics live in the per-area files.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "pipeline/vertex_batch.hpp"
#include "state/core/gl_types.hpp"

namespace softgl::state {

constexpr int kMaxLights = 8;
constexpr int kMaxClipPlanes = 6;
constexpr int kMaxTextureUnits = pipeline::kMaxTextureUnits;
constexpr int kMaxModelviewStackDepth = 32;   // as Mesa, spec minimum 32
constexpr int kMaxProjectionStackDepth = 32;  // as Mesa, spec minimum 2
constexpr int kMaxTextureStackDepth = 10;     // as Mesa, spec minimum 2
constexpr int kMaxListNesting = 64;
constexpr int kMaxViewportDim = 16384;          // GL_MAX_VIEWPORT_DIMS
constexpr int kMaxAttribStackDepth = 16;        // as Mesa
constexpr int kMaxClientAttribStackDepth = 16;  // as Mesa
// Supported point sizes and line widths (GL_POINT_SIZE_RANGE,
// GL_LINE_WIDTH_RANGE, *_GRANULARITY; aliased and smooth alike). Sizes are
// clamped to these at validate().
constexpr float kMinPointSize = 1.0f, kMaxPointSize = 64.0f;
constexpr float kMinLineWidth = 1.0f, kMaxLineWidth = 64.0f;
constexpr float kPointSizeGranularity = 0.125f;  // sizes are not quantized; report a fine step
constexpr float kLineWidthGranularity = 0.125f;

// Matrices are kept in double: glLoadMatrixd and long chains of glRotate keep
// their precision; the plan converts to what the fast path uses.
struct MatrixStack {
  std::vector<glm::dmat4> stack{glm::dmat4(1.0)};
  int maxDepth = 1;
  glm::dmat4& top() { return stack.back(); }
  const glm::dmat4& top() const { return stack.back(); }
};

struct TransformState {
  GLenum matrixMode = GL_MODELVIEW;
  MatrixStack modelview{{glm::dmat4(1.0)}, kMaxModelviewStackDepth};
  MatrixStack projection{{glm::dmat4(1.0)}, kMaxProjectionStackDepth};
  std::array<MatrixStack, kMaxTextureUnits> texture{
      MatrixStack{{glm::dmat4(1.0)}, kMaxTextureStackDepth},
      MatrixStack{{glm::dmat4(1.0)}, kMaxTextureStackDepth},
      MatrixStack{{glm::dmat4(1.0)}, kMaxTextureStackDepth},
      MatrixStack{{glm::dmat4(1.0)}, kMaxTextureStackDepth}};
  std::array<glm::dvec4, kMaxClipPlanes> clipPlaneEye{};  // eye coordinates
  std::array<bool, kMaxClipPlanes> clipPlaneEnabled{};
  bool normalize = false;
  bool rescaleNormal = false;
  int activeTexture = 0;  // glActiveTexture unit: selects the GL_TEXTURE matrix stack
};

struct ViewportState {
  int x = 0, y = 0, width = 0, height = 0;  // set to the drawable at first MakeCurrent
  double depthNear = 0.0, depthFar = 1.0;
};

struct CurrentState {
  glm::vec4 color{1, 1, 1, 1};
  glm::vec4 secondaryColor{0, 0, 0, 1};
  float index = 1;
  glm::vec3 normal{0, 0, 1};
  std::array<glm::vec4, kMaxTextureUnits> texcoord{glm::vec4{0, 0, 0, 1}, glm::vec4{0, 0, 0, 1},
                                                   glm::vec4{0, 0, 0, 1}, glm::vec4{0, 0, 0, 1}};
  bool edgeFlag = true;
  float fogCoord = 0;
};

struct Light {
  glm::vec4 ambient{0, 0, 0, 1};
  glm::vec4 diffuse{0, 0, 0, 1};   // light 0: (1,1,1,1)
  glm::vec4 specular{0, 0, 0, 1};  // light 0: (1,1,1,1)
  glm::vec4 positionEye{0, 0, 1, 0};
  glm::vec3 spotDirectionEye{0, 0, -1};
  float spotExponent = 0;
  float spotCutoff = 180;
  float constantAttenuation = 1, linearAttenuation = 0, quadraticAttenuation = 0;
  bool enabled = false;
};

struct LightingState {
  bool enabled = false;
  std::array<Light, kMaxLights> lights = [] {
    std::array<Light, kMaxLights> l{};
    l[0].diffuse = l[0].specular = glm::vec4(1, 1, 1, 1);
    return l;
  }();
  glm::vec4 modelAmbient{0.2f, 0.2f, 0.2f, 1.0f};
  bool localViewer = false;
  bool twoSide = false;
  GLenum colorControl = GL_SINGLE_COLOR;
  std::array<pipeline::Material, 2> material{};  // [0] front, [1] back
  // GL_COLOR_INDEXES (ambient, diffuse, specular) per face: stored for
  // glGetMaterial only, our contexts are RGBA.
  std::array<std::array<float, 3>, 2> colorIndexes{{{0, 1, 1}, {0, 1, 1}}};
  bool colorMaterialEnabled = false;
  GLenum colorMaterialFace = GL_FRONT_AND_BACK;
  GLenum colorMaterialMode = GL_AMBIENT_AND_DIFFUSE;
  GLenum shadeModel = GL_SMOOTH;
};

struct PointState {
  float size = 1;
  bool smooth = false;
};

struct LineState {
  float width = 1;
  bool smooth = false;
  bool stippleEnabled = false;
  int stippleFactor = 1;
  uint16_t stipplePattern = 0xFFFF;
};

struct PolygonState {
  bool cullEnabled = false;
  GLenum cullFace = GL_BACK;
  GLenum frontFace = GL_CCW;
  GLenum modeFront = GL_FILL;
  GLenum modeBack = GL_FILL;
  float offsetFactor = 0, offsetUnits = 0;
  bool offsetPoint = false, offsetLine = false, offsetFill = false;
  bool smooth = false;
  bool stippleEnabled = false;
  std::array<uint8_t, 128> stipple = [] {  // 32x32 bits, all ones initially
    std::array<uint8_t, 128> s{};
    s.fill(0xFF);
    return s;
  }();
};

struct ScissorState {
  bool enabled = false;
  int x = 0, y = 0, width = 0, height = 0;  // set to the drawable at first MakeCurrent
};

struct DepthState {
  bool test = false;
  GLenum func = GL_LESS;
  bool mask = true;
  double clear = 1.0;
};

struct StencilState {
  bool test = false;
  GLenum func = GL_ALWAYS;
  GLint ref = 0;
  GLuint valueMask = ~0u;
  GLenum fail = GL_KEEP, zfail = GL_KEEP, zpass = GL_KEEP;
  GLuint writeMask = ~0u;
  GLint clear = 0;
};

struct ColorBufferState {
  glm::vec4 clearColor{0, 0, 0, 0};
  std::array<bool, 4> colorMask{true, true, true, true};
  bool dither = true;  // GL's initial value; dithering itself is not modelled yet
  GLenum drawBuffer = GL_FRONT;
  GLenum readBuffer = GL_FRONT;
  float clearIndex = 0;
  GLuint indexMask = ~0u;
  // Later issues: alpha test, blend, logic op.
};

struct AccumState {
  glm::vec4 clear{0, 0, 0, 0};
};

struct HintState {
  GLenum perspectiveCorrection = GL_DONT_CARE;
  GLenum pointSmooth = GL_DONT_CARE;
  GLenum lineSmooth = GL_DONT_CARE;
  GLenum polygonSmooth = GL_DONT_CARE;
  GLenum fog = GL_DONT_CARE;
  GLenum textureCompression = GL_DONT_CARE;  // GL 1.3
  GLenum generateMipmap = GL_DONT_CARE;      // GL 1.4
};

struct ArrayPointer {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;  // as given; 0 means tightly packed
  const void* pointer = nullptr;
  // GL_*_ARRAY_BUFFER_BINDING, captured by gl*Pointer; with a buffer the
  // pointer is an offset into its store (state/vertex/array_buffers.hpp).
  GLuint buffer = 0;
};

struct ArrayState {
  ArrayPointer vertex{false, 4, GL_FLOAT, 0, nullptr, 0};
  ArrayPointer normal{false, 3, GL_FLOAT, 0, nullptr, 0};
  ArrayPointer color{false, 4, GL_FLOAT, 0, nullptr, 0};
  ArrayPointer index{false, 1, GL_FLOAT, 0, nullptr, 0};
  ArrayPointer edgeFlag{false, 1, GL_UNSIGNED_BYTE, 0, nullptr, 0};
  std::array<ArrayPointer, kMaxTextureUnits> texcoord{};
  ArrayPointer secondaryColor{false, 3, GL_FLOAT, 0, nullptr};  // GL 1.4
  ArrayPointer fogCoord{false, 1, GL_FLOAT, 0, nullptr};        // GL 1.4
  GLenum clientActiveTexture = GL_TEXTURE0;
};

struct PixelStore {
  bool swapBytes = false, lsbFirst = false;
  GLint rowLength = 0, skipRows = 0, skipPixels = 0, alignment = 4;
  GLint imageHeight = 0, skipImages = 0;
};

struct PixelStoreState {
  PixelStore pack, unpack;
};

}  // namespace softgl::state
