#pragma once
// Fog, alpha test, stencil function/operation, blending, logic op, point
// parameters and the accumulation buffer (GL 1.5 §3.3, §3.10, §4.1, §4.2.4).
#include <array>

#include "state/core/context.hpp"

namespace softgl::state {

void alphaFunc(Context& ctx, GLenum func, float ref);
void stencilFunc(Context& ctx, GLenum func, GLint ref, GLuint mask);
void stencilOp(Context& ctx, GLenum fail, GLenum zfail, GLenum zpass);
void blendFunc(Context& ctx, GLenum src, GLenum dst);
void blendFuncSeparate(Context& ctx, GLenum srcRGB, GLenum dstRGB, GLenum srcAlpha,
                       GLenum dstAlpha);
void blendColor(Context& ctx, float r, float g, float b, float a);
void blendEquation(Context& ctx, GLenum mode);
void logicOp(Context& ctx, GLenum op);

// glFog{f,i}[v]: `count` values of `v` were given (1, or 4 for GL_FOG_COLOR);
// `fromInt` says they came from the integer forms (the colour is then mapped
// as a signed integer colour, GL 1.5 table 2.9).
struct FogParams {
  std::array<double, 4> v{};
  int count = 1;
  bool fromInt = false;
};
void fog(Context& ctx, GLenum pname, FogParams p);

// glPointParameter{f,i}[v]; `count` is 1 for the scalar forms.
void pointParameter(Context& ctx, GLenum pname, std::array<float, 3> v, int count);

void accum(Context& ctx, GLenum op, float value);

}  // namespace softgl::state
