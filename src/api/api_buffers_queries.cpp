// Occlusion query entry points (GL 1.5 §4.1.6), also under their
// ARB_occlusion_query names. glBeginQuery and glEndQuery are compiled into
// display lists; the others run at once.
#define GL_GLEXT_PROTOTYPES 1
#include "api/dispatch.hpp"
#include "state/fragment/occlusion_queries.hpp"

using namespace softgl;

extern "C" {

GLAPI void APIENTRY glGenQueries(GLsizei n, GLuint* ids) {
  api::immediate<state::genQueries>(n, ids);
}
GLAPI void APIENTRY glDeleteQueries(GLsizei n, const GLuint* ids) {
  api::immediate<state::deleteQueries>(n, ids);
}
GLAPI GLboolean APIENTRY glIsQuery(GLuint id) {
  return api::immediate<state::isQuery>(id);
}
GLAPI void APIENTRY glBeginQuery(GLenum target, GLuint id) {
  api::listed<state::beginQuery>(target, id);
}
GLAPI void APIENTRY glEndQuery(GLenum target) {
  api::listed<state::endQuery>(target);
}
GLAPI void APIENTRY glGetQueryiv(GLenum target, GLenum pname, GLint* params) {
  api::immediate<state::getQueryiv>(target, pname, params);
}
GLAPI void APIENTRY glGetQueryObjectiv(GLuint id, GLenum pname, GLint* params) {
  api::immediate<state::getQueryObjectiv>(id, pname, params);
}
GLAPI void APIENTRY glGetQueryObjectuiv(GLuint id, GLenum pname, GLuint* params) {
  api::immediate<state::getQueryObjectuiv>(id, pname, params);
}

// ARB_occlusion_query.
GLAPI void APIENTRY glGenQueriesARB(GLsizei n, GLuint* ids) {
  api::immediate<state::genQueries>(n, ids);
}
GLAPI void APIENTRY glDeleteQueriesARB(GLsizei n, const GLuint* ids) {
  api::immediate<state::deleteQueries>(n, ids);
}
GLAPI GLboolean APIENTRY glIsQueryARB(GLuint id) {
  return api::immediate<state::isQuery>(id);
}
GLAPI void APIENTRY glBeginQueryARB(GLenum target, GLuint id) {
  api::listed<state::beginQuery>(target, id);
}
GLAPI void APIENTRY glEndQueryARB(GLenum target) {
  api::listed<state::endQuery>(target);
}
GLAPI void APIENTRY glGetQueryivARB(GLenum target, GLenum pname, GLint* params) {
  api::immediate<state::getQueryiv>(target, pname, params);
}
GLAPI void APIENTRY glGetQueryObjectivARB(GLuint id, GLenum pname, GLint* params) {
  api::immediate<state::getQueryObjectiv>(id, pname, params);
}
GLAPI void APIENTRY glGetQueryObjectuivARB(GLuint id, GLenum pname, GLuint* params) {
  api::immediate<state::getQueryObjectuiv>(id, pname, params);
}

}  // extern "C"
