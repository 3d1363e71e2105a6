// Lighting entry points (GL 1.5 §2.14).
#include "api/dispatch.hpp"
#include "api/param_copy.hpp"
#include "state/transform/lighting.hpp"

using namespace softgl;

extern "C" {

GLAPI void GLAPIENTRY glLightf(GLenum light, GLenum pname, GLfloat param) {
  api::listed<state::lightf>(light, pname, param);
}
GLAPI void GLAPIENTRY glLighti(GLenum light, GLenum pname, GLint param) {
  api::listed<state::lighti>(light, pname, param);
}
GLAPI void GLAPIENTRY glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
  api::listed<state::lightfv>(light, pname, api::copyParams(params, state::lightParamCount(pname)));
}
GLAPI void GLAPIENTRY glLightiv(GLenum light, GLenum pname, const GLint* params) {
  api::listed<state::lightiv>(light, pname, api::copyParams(params, state::lightParamCount(pname)));
}

GLAPI void GLAPIENTRY glLightModelf(GLenum pname, GLfloat param) {
  api::listed<state::lightModelf>(pname, param);
}
GLAPI void GLAPIENTRY glLightModeli(GLenum pname, GLint param) {
  api::listed<state::lightModeli>(pname, param);
}
GLAPI void GLAPIENTRY glLightModelfv(GLenum pname, const GLfloat* params) {
  api::listed<state::lightModelfv>(pname,
                                   api::copyParams(params, state::lightModelParamCount(pname)));
}
GLAPI void GLAPIENTRY glLightModeliv(GLenum pname, const GLint* params) {
  api::listed<state::lightModeliv>(pname,
                                   api::copyParams(params, state::lightModelParamCount(pname)));
}

GLAPI void GLAPIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  api::listed<state::materialf>(face, pname, param);
}
GLAPI void GLAPIENTRY glMateriali(GLenum face, GLenum pname, GLint param) {
  api::listed<state::materiali>(face, pname, param);
}
GLAPI void GLAPIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  api::listed<state::materialfv>(face, pname,
                                 api::copyParams(params, state::materialParamCount(pname)));
}
GLAPI void GLAPIENTRY glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
  api::listed<state::materialiv>(face, pname,
                                 api::copyParams(params, state::materialParamCount(pname)));
}

GLAPI void GLAPIENTRY glColorMaterial(GLenum face, GLenum mode) {
  api::listed<state::colorMaterial>(face, mode);
}
GLAPI void GLAPIENTRY glShadeModel(GLenum mode) {
  api::listed<state::shadeModel>(mode);
}

}  // extern "C"
