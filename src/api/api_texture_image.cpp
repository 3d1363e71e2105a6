// Texture image entry points (GL 1.5 §3.8.1-3.8.2). Compiled into display
// lists with the client image copied at compile time, except for proxy
// targets, which execute at once (§5.4).
#include <GL/glext.h>

#include "api/dispatch.hpp"
#include "state/texture/commands.hpp"

using namespace softgl;

namespace {

bool isProxy(GLenum target) {
  return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D ||
         target == GL_PROXY_TEXTURE_3D || target == GL_PROXY_TEXTURE_CUBE_MAP;
}

void texImageCmd(state::Context& ctx, int dims, GLenum target, GLint level, GLint internalFormat,
                 GLsizei w, GLsizei h, GLsizei d, GLint border, GLenum format, GLenum type,
                 state::TexSource src) {
  state::texImage(ctx, dims, target, level, internalFormat, w, h, d, border, format, type, src);
}

void texSubImageCmd(state::Context& ctx, int dims, GLenum target, GLint level, GLint x, GLint y,
                    GLint z, GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type,
                    state::TexSource src) {
  state::texSubImage(ctx, dims, target, level, x, y, z, w, h, d, format, type, src);
}

void texImage(int dims, GLenum target, GLint level, GLint internalFormat, GLsizei w, GLsizei h,
              GLsizei d, GLint border, GLenum format, GLenum type, const void* pixels) {
  state::Context* ctx = state::currentContext();
  if (!ctx) return;
  if (isProxy(target)) {
    state::texImage(*ctx, dims, target, level, internalFormat, w, h, d, border, format, type,
                    state::texSource(*ctx, 0, 0, 0, format, type, pixels));
    return;
  }
  api::listed<texImageCmd>(dims, target, level, internalFormat, w, h, d, border, format, type,
                           state::texSource(*ctx, w, h, d, format, type, pixels));
}

void texSubImage(int dims, GLenum target, GLint level, GLint x, GLint y, GLint z, GLsizei w,
                 GLsizei h, GLsizei d, GLenum format, GLenum type, const void* pixels) {
  state::Context* ctx = state::currentContext();
  if (!ctx) return;
  api::listed<texSubImageCmd>(dims, target, level, x, y, z, w, h, d, format, type,
                              state::texSource(*ctx, w, h, d, format, type, pixels));
}

}  // namespace

extern "C" {

GLAPI void APIENTRY glTexImage1D(GLenum target, GLint level, GLint internalformat, GLsizei width,
                                 GLint border, GLenum format, GLenum type, const void* pixels) {
  texImage(1, target, level, internalformat, width, 1, 1, border, format, type, pixels);
}
GLAPI void APIENTRY glTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width,
                                 GLsizei height, GLint border, GLenum format, GLenum type,
                                 const void* pixels) {
  texImage(2, target, level, internalformat, width, height, 1, border, format, type, pixels);
}
GLAPI void APIENTRY glTexImage3D(GLenum target, GLint level, GLint internalformat, GLsizei width,
                                 GLsizei height, GLsizei depth, GLint border, GLenum format,
                                 GLenum type, const void* pixels) {
  texImage(3, target, level, internalformat, width, height, depth, border, format, type, pixels);
}
GLAPI void APIENTRY glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width,
                                    GLenum format, GLenum type, const void* pixels) {
  texSubImage(1, target, level, xoffset, 0, 0, width, 1, 1, format, type, pixels);
}
GLAPI void APIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                    GLsizei width, GLsizei height, GLenum format, GLenum type,
                                    const void* pixels) {
  texSubImage(2, target, level, xoffset, yoffset, 0, width, height, 1, format, type, pixels);
}
GLAPI void APIENTRY glTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                    GLint zoffset, GLsizei width, GLsizei height, GLsizei depth,
                                    GLenum format, GLenum type, const void* pixels) {
  texSubImage(3, target, level, xoffset, yoffset, zoffset, width, height, depth, format, type,
              pixels);
}

GLAPI void APIENTRY glCopyTexImage1D(GLenum target, GLint level, GLenum internalformat, GLint x,
                                     GLint y, GLsizei width, GLint border) {
  api::listed<state::copyTexImage>(1, target, level, internalformat, x, y, width, 1, border);
}
GLAPI void APIENTRY glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x,
                                     GLint y, GLsizei width, GLsizei height, GLint border) {
  api::listed<state::copyTexImage>(2, target, level, internalformat, x, y, width, height, border);
}
GLAPI void APIENTRY glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y,
                                        GLsizei width) {
  api::listed<state::copyTexSubImage>(1, target, level, xoffset, 0, 0, x, y, width, 1);
}
GLAPI void APIENTRY glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                        GLint x, GLint y, GLsizei width, GLsizei height) {
  api::listed<state::copyTexSubImage>(2, target, level, xoffset, yoffset, 0, x, y, width, height);
}
GLAPI void APIENTRY glCopyTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                        GLint zoffset, GLint x, GLint y, GLsizei width,
                                        GLsizei height) {
  api::listed<state::copyTexSubImage>(3, target, level, xoffset, yoffset, zoffset, x, y, width,
                                      height);
}

GLAPI void APIENTRY glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type,
                                  void* pixels) {
  api::immediate<state::getTexImage>(target, level, format, type, pixels);
}

}  // extern "C"
