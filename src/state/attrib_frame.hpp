#pragma once
// One glPushAttrib / glPushClientAttrib entry: the groups named by the mask,
// copied by value. To add state to a group: add the member here (next to the
// group's other members) and copy it in that group's entry of kAttribGroups
// (attrib_stack.cpp) or kClientAttribGroups (client_attrib_stack.cpp).
#include <array>
#include <vector>

#include "state/evaluator_state.hpp"
#include "state/state_groups.hpp"
#include "state/texture_env_state.hpp"

namespace softgl::state {

// GL_TRANSFORM_BIT covers these, not the matrix stacks.
struct TransformAttribs {
  GLenum matrixMode = GL_MODELVIEW;
  std::array<glm::dvec4, kMaxClipPlanes> clipPlaneEye{};
  std::array<bool, kMaxClipPlanes> clipPlaneEnabled{};
  bool normalize = false, rescaleNormal = false;
};

struct AttribFrame {
  GLbitfield mask = 0;
  CurrentState current;                       // GL_CURRENT_BIT
  PointState point;                           // GL_POINT_BIT
  LineState line;                             // GL_LINE_BIT
  PolygonState polygon;                       // GL_POLYGON_BIT without the pattern
  std::array<uint8_t, 128> polygonStipple{};  // GL_POLYGON_STIPPLE_BIT
  LightingState lighting;                     // GL_LIGHTING_BIT
  DepthState depth;                           // GL_DEPTH_BUFFER_BIT
  StencilState stencil;                       // GL_STENCIL_BUFFER_BIT
  AccumState accum;                           // GL_ACCUM_BUFFER_BIT
  ViewportState viewport;                     // GL_VIEWPORT_BIT
  TransformAttribs transform;                 // GL_TRANSFORM_BIT
  std::vector<bool> enables;                  // GL_ENABLE_BIT, in enableCapabilities() order
  ColorBufferState colorBuffer;               // GL_COLOR_BUFFER_BIT: all but readBuffer
  GLenum readBuffer = GL_FRONT;               // GL_PIXEL_MODE_BIT
  HintState hints;                            // GL_HINT_BIT
  ScissorState scissor;                       // GL_SCISSOR_BIT
  GLuint listBase = 0;                        // GL_LIST_BIT
  int activeTexture = 0;                      // GL_TEXTURE_BIT
  EvalAttribs eval;                           // GL_EVAL_BIT (map enables in `enables` too)

  // GL_TEXTURE_BIT: every unit's environment and texgen; GL_ENABLE_BIT: the
  // texgen enables of every unit.
  TextureEnvState textureEnv;
  std::array<std::array<bool, 4>, kMaxTextureUnits> texGenEnabled{};
};

struct ClientAttribFrame {
  GLbitfield mask = 0;
  PixelStoreState pixelStore;  // GL_CLIENT_PIXEL_STORE_BIT
  ArrayState arrays;           // GL_CLIENT_VERTEX_ARRAY_BIT
};

}  // namespace softgl::state
