// Fog, alpha test, stencil, blending, logic op and point parameter entry
// points (GL 1.5 §3.3.1, §3.10, §4.1). All are display-listable.
#include "api/dispatch.hpp"
#include "api/param_copy.hpp"
#include "state/fragment/operations.hpp"

using namespace softgl;

namespace {

int fogCount(GLenum pname) {
  return pname == GL_FOG_COLOR ? 4 : 1;
}

template <typename T>
state::FogParams fogParams(GLenum pname, const T* params, bool fromInt) {
  state::FogParams p;
  p.count = fogCount(pname);
  p.fromInt = fromInt;
  const auto v = api::copyParams(params, p.count);
  for (std::size_t i = 0; i < 4; ++i) p.v[i] = static_cast<double>(v[i]);
  return p;
}

int pointParameterCount(GLenum pname) {
  return pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1;
}

template <typename T>
std::array<float, 3> pointParams(GLenum pname, const T* params) {
  const auto v = api::copyParams<T, 3>(params, pointParameterCount(pname));
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glAlphaFunc(GLenum func, GLclampf ref) {
  api::listed<state::alphaFunc>(func, ref);
}
GLAPI void GLAPIENTRY glStencilFunc(GLenum func, GLint ref, GLuint mask) {
  api::listed<state::stencilFunc>(func, ref, mask);
}
GLAPI void GLAPIENTRY glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  api::listed<state::stencilOp>(fail, zfail, zpass);
}
GLAPI void GLAPIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) {
  api::listed<state::blendFunc>(sfactor, dfactor);
}
GLAPI void GLAPIENTRY glBlendFuncSeparate(GLenum srcRGB, GLenum dstRGB, GLenum srcAlpha,
                                          GLenum dstAlpha) {
  api::listed<state::blendFuncSeparate>(srcRGB, dstRGB, srcAlpha, dstAlpha);
}
GLAPI void GLAPIENTRY glBlendColor(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  api::listed<state::blendColor>(red, green, blue, alpha);
}
GLAPI void GLAPIENTRY glBlendEquation(GLenum mode) {
  api::listed<state::blendEquation>(mode);
}
GLAPI void GLAPIENTRY glLogicOp(GLenum opcode) {
  api::listed<state::logicOp>(opcode);
}

GLAPI void GLAPIENTRY glFogf(GLenum pname, GLfloat param) {
  api::listed<state::fog>(pname, state::FogParams{{param, 0, 0, 0}, 1, false});
}
GLAPI void GLAPIENTRY glFogi(GLenum pname, GLint param) {
  api::listed<state::fog>(pname, state::FogParams{{double(param), 0, 0, 0}, 1, true});
}
GLAPI void GLAPIENTRY glFogfv(GLenum pname, const GLfloat* params) {
  api::listed<state::fog>(pname, fogParams(pname, params, false));
}
GLAPI void GLAPIENTRY glFogiv(GLenum pname, const GLint* params) {
  api::listed<state::fog>(pname, fogParams(pname, params, true));
}

GLAPI void GLAPIENTRY glPointParameterf(GLenum pname, GLfloat param) {
  api::listed<state::pointParameter>(pname, std::array<float, 3>{param, 0, 0}, 1);
}
GLAPI void GLAPIENTRY glPointParameteri(GLenum pname, GLint param) {
  api::listed<state::pointParameter>(pname, std::array<float, 3>{float(param), 0, 0}, 1);
}
GLAPI void GLAPIENTRY glPointParameterfv(GLenum pname, const GLfloat* params) {
  api::listed<state::pointParameter>(pname, pointParams(pname, params), pointParameterCount(pname));
}
GLAPI void GLAPIENTRY glPointParameteriv(GLenum pname, const GLint* params) {
  api::listed<state::pointParameter>(pname, pointParams(pname, params), pointParameterCount(pname));
}

GLAPI void GLAPIENTRY glAccum(GLenum op, GLfloat value) {
  api::listed<state::accum>(op, value);
}

}  // extern "C"
