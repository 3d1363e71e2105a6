#pragma once
// One glPushAttrib entry: the groups named by the mask, copied by value.
#include <array>
#include <vector>

#include "state/multisample_state.hpp"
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
  CurrentState current;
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
  HintState hints;
  ScissorState scissor;
  GLuint listBase = 0;    // GL_LIST_BIT
  int activeTexture = 0;  // GL_TEXTURE_BIT

  // GL_TEXTURE_BIT: every unit's environment and texgen; GL_ENABLE_BIT: the
  // texgen enables of every unit.
  TextureEnvState textureEnv;
  std::array<std::array<bool, 4>, kMaxTextureUnits> texGenEnabled{};
  MultisampleState multisample;  // GL_MULTISAMPLE_BIT (its enables and coverage)
};

}  // namespace softgl::state
