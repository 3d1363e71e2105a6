// State query entry points (GL 1.5 §6). Queries are never compiled.
#include "api/dispatch.hpp"
#include "state/queries/commands.hpp"

using namespace softgl;

extern "C" {

GLAPI void APIENTRY glGetBooleanv(GLenum pname, GLboolean* params) {
  api::immediate<state::getBooleanv>(pname, params);
}
GLAPI void APIENTRY glGetIntegerv(GLenum pname, GLint* params) {
  api::immediate<state::getIntegerv>(pname, params);
}
GLAPI void APIENTRY glGetFloatv(GLenum pname, GLfloat* params) {
  api::immediate<state::getFloatv>(pname, params);
}
GLAPI void APIENTRY glGetDoublev(GLenum pname, GLdouble* params) {
  api::immediate<state::getDoublev>(pname, params);
}
GLAPI GLboolean APIENTRY glIsEnabled(GLenum cap) {
  return api::immediate<state::isEnabledQuery>(cap);
}
GLAPI GLenum APIENTRY glGetError(void) {
  return api::immediate<state::getError>();
}
GLAPI const GLubyte* APIENTRY glGetString(GLenum name) {
  return api::immediate<state::getString>(name);
}
GLAPI void APIENTRY glGetLightfv(GLenum light, GLenum pname, GLfloat* params) {
  api::immediate<state::getLightfv>(light, pname, params);
}
GLAPI void APIENTRY glGetLightiv(GLenum light, GLenum pname, GLint* params) {
  api::immediate<state::getLightiv>(light, pname, params);
}
GLAPI void APIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  api::immediate<state::getMaterialfv>(face, pname, params);
}
GLAPI void APIENTRY glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  api::immediate<state::getMaterialiv>(face, pname, params);
}
GLAPI void APIENTRY glGetClipPlane(GLenum plane, GLdouble* equation) {
  api::immediate<state::getClipPlane>(plane, equation);
}
GLAPI void APIENTRY glGetPolygonStipple(GLubyte* mask) {
  api::immediate<state::getPolygonStipple>(mask);
}

}  // extern "C"
