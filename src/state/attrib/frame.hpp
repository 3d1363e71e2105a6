#pragma once
// One glPushAttrib / glPushClientAttrib entry: the groups named by the mask,
// copied by value. To add state to a group: add the member here (next to the
// group's other members) and copy it in that group's entry of kAttribGroups
// (server_stack.cpp) or kClientAttribGroups (client_stack.cpp).
#include <array>
#include <vector>

#include "state/lists/evaluator_state.hpp"
#include "state/fragment/operations_state.hpp"
#include "state/fragment/multisample_state.hpp"
#include "state/pixels/pixel_state.hpp"
#include "state/core/state_groups.hpp"
#include "state/texture/env_state.hpp"
#include "state/texture/object_state.hpp"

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
  CurrentState current;
  RasterPosition rasterPos;  // GL_CURRENT_BIT
  PointState point;
  LineState line;
  PolygonState polygon;                       // GL_POLYGON_BIT without the pattern
  std::array<uint8_t, 128> polygonStipple{};  // GL_POLYGON_STIPPLE_BIT
  LightingState lighting;
  DepthState depth;
  StencilState stencil;
  AccumState accum;
  ViewportState viewport;
  TransformAttribs transform;
  std::vector<bool> enables;     // GL_ENABLE_BIT, in enableCapabilities() order
  ColorBufferState colorBuffer;  // GL_COLOR_BUFFER_BIT: all but readBuffer
  GLenum readBuffer = GL_FRONT;  // GL_PIXEL_MODE_BIT

  // GL_PIXEL_MODE_BIT: the transfer modes and zoom (not the pixel maps).
  raster::PixelTransferModes pixelTransfer;
  float zoomX = 1.0f, zoomY = 1.0f;

  HintState hints;
  ScissorState scissor;
  GLuint listBase = 0;    // GL_LIST_BIT
  int activeTexture = 0;  // GL_TEXTURE_BIT

  // GL_TEXTURE_BIT: every unit's environment and texgen; GL_ENABLE_BIT: the
  // texgen enables of every unit.
  TextureEnvState textureEnv;
  std::array<std::array<bool, 4>, kMaxTextureUnits> texGenEnabled{};
  // GL_FOG_BIT: fog; GL_COLOR_BUFFER_BIT: alpha, blend, logic op;
  // GL_POINT_BIT: point parameters.
  FragmentOpsState fragmentOps;
  // GL_TEXTURE_BIT: each unit's bound objects and those objects' parameters.
  std::array<std::array<std::shared_ptr<TextureObject>, kTexTargetCount>, kMaxTextureUnits>
      textureBound{};
  std::array<std::array<TexParams, kTexTargetCount>, kMaxTextureUnits> textureParams{};
  // GL_ENABLE_BIT and GL_TEXTURE_BIT: each unit's target enables.
  std::array<std::array<bool, kTexTargetCount>, kMaxTextureUnits> textureEnabled{};
  MultisampleState multisample;  // GL_MULTISAMPLE_BIT (its enables and coverage)
  EvalAttribs eval;              // GL_EVAL_BIT (map enables in `enables` too)
};

struct ClientAttribFrame {
  GLbitfield mask = 0;
  PixelStoreState pixelStore;                      // GL_CLIENT_PIXEL_STORE_BIT
  ArrayState arrays;                               // GL_CLIENT_VERTEX_ARRAY_BIT, with the two
  GLuint arrayBuffer = 0, elementArrayBuffer = 0;  // buffer bindings of tables 6.7-6.8
};

}  // namespace softgl::state
