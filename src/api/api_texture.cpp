// Texture object and parameter entry points (GL 1.5 §3.8.4, §3.8.12, §6.1.3).
// Object management and queries execute at once; bind, parameters and
// priorities are compiled into display lists (§5.4).
#include <vector>

#include "api/dispatch.hpp"
#include "api/param_copy.hpp"
#include "state/texture/commands.hpp"

using namespace softgl;

namespace {

void prioritizeCopied(state::Context& ctx, std::vector<GLuint> names,
                      std::vector<GLfloat> priorities) {
  state::prioritizeTextures(ctx, static_cast<GLsizei>(names.size()), names.data(),
                            priorities.data());
}

// A negative count is an error the command reports: keep it, copy nothing.
void prioritizeListed(state::Context& ctx, GLsizei n, std::vector<GLuint> names,
                      std::vector<GLfloat> priorities) {
  if (n < 0) return state::prioritizeTextures(ctx, n, nullptr, nullptr);
  prioritizeCopied(ctx, std::move(names), std::move(priorities));
}

}  // namespace

extern "C" {

GLAPI void APIENTRY glGenTextures(GLsizei n, GLuint* textures) {
  api::immediate<state::genTextures>(n, textures);
}
GLAPI void APIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
  api::immediate<state::deleteTextures>(n, textures);
}
GLAPI void APIENTRY glBindTexture(GLenum target, GLuint texture) {
  api::listed<state::bindTexture>(target, texture);
}
GLAPI GLboolean APIENTRY glIsTexture(GLuint texture) {
  return api::immediate<state::isTexture>(texture);
}
GLAPI void APIENTRY glPrioritizeTextures(GLsizei n, const GLuint* textures,
                                         const GLfloat* priorities) {
  std::vector<GLuint> names;
  std::vector<GLfloat> prios;
  if (n > 0 && textures && priorities) {
    names.assign(textures, textures + n);
    prios.assign(priorities, priorities + n);
  }
  api::listed<prioritizeListed>(n, std::move(names), std::move(prios));
}
GLAPI GLboolean APIENTRY glAreTexturesResident(GLsizei n, const GLuint* textures,
                                               GLboolean* residences) {
  return api::immediate<state::areTexturesResident>(n, textures, residences);
}

GLAPI void APIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  api::listed<state::texParameterf>(target, pname, param);
}
GLAPI void APIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
  api::listed<state::texParameteri>(target, pname, param);
}
GLAPI void APIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  api::listed<state::texParameterfv>(target, pname,
                                     api::copyParams(params, state::texParameterCount(pname)));
}
GLAPI void APIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  api::listed<state::texParameteriv>(target, pname,
                                     api::copyParams(params, state::texParameterCount(pname)));
}
GLAPI void APIENTRY glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  api::immediate<state::getTexParameterfv>(target, pname, params);
}
GLAPI void APIENTRY glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  api::immediate<state::getTexParameteriv>(target, pname, params);
}
GLAPI void APIENTRY glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname,
                                             GLfloat* params) {
  api::immediate<state::getTexLevelParameterfv>(target, level, pname, params);
}
GLAPI void APIENTRY glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname,
                                             GLint* params) {
  api::immediate<state::getTexLevelParameteriv>(target, level, pname, params);
}

}  // extern "C"
