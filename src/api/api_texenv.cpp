// Texture environment and coordinate generation entry points (GL 1.5 §2.11.4, §3.13).
#include "api/dispatch.hpp"
#include "api/param_copy.hpp"
#include "state/texture/env.hpp"

using namespace softgl;

namespace {

template <typename T>
state::TexParams4d genParams(const T* params, GLenum pname) {
  const auto p = api::copyParams(params, state::texGenParamCount(pname));
  return {double(p[0]), double(p[1]), double(p[2]), double(p[3])};
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  api::listed<state::texEnvf>(target, pname, param);
}
GLAPI void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
  api::listed<state::texEnvi>(target, pname, param);
}
GLAPI void GLAPIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  api::listed<state::texEnvfv>(target, pname,
                               api::copyParams(params, state::texEnvParamCount(pname)));
}
GLAPI void GLAPIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  api::listed<state::texEnviv>(target, pname,
                               api::copyParams(params, state::texEnvParamCount(pname)));
}
GLAPI void GLAPIENTRY glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  api::immediate<state::getTexEnvfv>(target, pname, params);
}
GLAPI void GLAPIENTRY glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  api::immediate<state::getTexEnviv>(target, pname, params);
}

GLAPI void GLAPIENTRY glTexGend(GLenum coord, GLenum pname, GLdouble param) {
  api::listed<state::texGend>(coord, pname, param);
}
GLAPI void GLAPIENTRY glTexGenf(GLenum coord, GLenum pname, GLfloat param) {
  api::listed<state::texGend>(coord, pname, double{param});
}
GLAPI void GLAPIENTRY glTexGeni(GLenum coord, GLenum pname, GLint param) {
  api::listed<state::texGend>(coord, pname, double(param));
}
GLAPI void GLAPIENTRY glTexGendv(GLenum coord, GLenum pname, const GLdouble* params) {
  api::listed<state::texGendv>(coord, pname, genParams(params, pname));
}
GLAPI void GLAPIENTRY glTexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
  api::listed<state::texGendv>(coord, pname, genParams(params, pname));
}
GLAPI void GLAPIENTRY glTexGeniv(GLenum coord, GLenum pname, const GLint* params) {
  api::listed<state::texGendv>(coord, pname, genParams(params, pname));
}
GLAPI void GLAPIENTRY glGetTexGendv(GLenum coord, GLenum pname, GLdouble* params) {
  api::immediate<state::getTexGendv>(coord, pname, params);
}
GLAPI void GLAPIENTRY glGetTexGenfv(GLenum coord, GLenum pname, GLfloat* params) {
  api::immediate<state::getTexGenfv>(coord, pname, params);
}
GLAPI void GLAPIENTRY glGetTexGeniv(GLenum coord, GLenum pname, GLint* params) {
  api::immediate<state::getTexGeniv>(coord, pname, params);
}

}  // extern "C"
