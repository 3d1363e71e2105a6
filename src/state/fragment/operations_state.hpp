#pragma once
// Fog, colour sum, alpha test, blending, logic op and point parameters
// (GL 1.5 tables 6.10, 6.12, 6.19, 6.20), with the initial values the
// specification gives. Stencil and depth state are in core/state_groups.hpp.
#include <glm/glm.hpp>

#include "state/core/gl_types.hpp"

namespace softgl::state {

struct FogState {  // GL_FOG_BIT
  bool enabled = false;
  GLenum mode = GL_EXP;
  float density = 1, start = 0, end = 1, index = 0;
  glm::vec4 color{0, 0, 0, 0};
  GLenum coordSource = GL_FRAGMENT_DEPTH;  // GL_FOG_COORDINATE_SOURCE (1.4)
  bool colorSum = false;                   // GL_COLOR_SUM (1.4), in the fog group
};

struct AlphaTestState {  // GL_COLOR_BUFFER_BIT
  bool enabled = false;
  GLenum func = GL_ALWAYS;
  float ref = 0;  // clamped to [0,1] when specified
};

struct BlendState {  // GL_COLOR_BUFFER_BIT
  bool enabled = false;
  GLenum srcRGB = GL_ONE, dstRGB = GL_ZERO, srcAlpha = GL_ONE, dstAlpha = GL_ZERO;
  GLenum equation = GL_FUNC_ADD;
  glm::vec4 color{0, 0, 0, 0};  // clamped to [0,1] when specified
};

struct LogicOpState {  // GL_COLOR_BUFFER_BIT
  bool colorEnabled = false;
  bool indexEnabled = false;  // stored only: contexts are RGBA
  GLenum op = GL_COPY;
};

struct PointParameterState {  // GL_POINT_BIT
  float sizeMin = 0;
  float sizeMax = 64;  // GL_POINT_SIZE_MAX starts at the largest supported size
  float fadeThreshold = 1;
  glm::vec3 distanceAttenuation{1, 0, 0};
};

struct FragmentOpsState {
  FogState fog;
  AlphaTestState alpha;
  BlendState blend;
  LogicOpState logicOp;
  PointParameterState pointParams;
};

}  // namespace softgl::state
