// gluBuild1DMipmaps, gluBuild2DMipmaps, gluBuild3DMipmaps and their *Levels forms (GLU 1.3
// §3.2): argument checks and level counts in libGLU's order, then the cores
// in glu/mipmap_build. A NULL image is refused with GLU_INVALID_VALUE
// (libGLU would read through it).
#include <GL/glu.h>

#include <algorithm>

#include "glu/mipmap_build.hpp"

using namespace softgl::glu;

namespace {

GLint check(GLenum format, GLenum type, const void* data, bool sizesOk) {
  if (const GLint rc = checkMipmapArgs(format, type)) return rc;
  if (!sizesOk || data == nullptr) return GLU_INVALID_VALUE;
  return 0;
}

// libGLU's 3D order: arguments, sizes, then GL_BITMAP (which 3D refuses).
GLint check3D(GLenum format, GLenum type, const void* data, GLsizei w, GLsizei h, GLsizei d) {
  if (const GLint rc = checkMipmapArgs(format, type)) return rc;
  if (w < 1 || h < 1 || d < 1) return GLU_INVALID_VALUE;
  if (type == GL_BITMAP) return GLU_INVALID_ENUM;
  return data == nullptr ? GLU_INVALID_VALUE : 0;
}

}  // namespace

extern "C" {

GLAPI GLint GLAPIENTRY gluBuild1DMipmaps(GLenum target, GLint internalFormat, GLsizei width,
                                         GLenum format, GLenum type, const void* data) {
  if (const GLint rc = check(format, type, data, width >= 1)) return rc;
  GLint w = 0, unused = 0;
  closestFit(target, width, 1, internalFormat, format, type, w, unused);
  return build1DMipmapLevels(
      {target, internalFormat, width, 1, w, 1, format, type, 0, 0, exactLog2(w), data});
}

GLAPI GLint GLAPIENTRY gluBuild1DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width,
                                              GLenum format, GLenum type, GLint level, GLint base,
                                              GLint max, const void* data) {
  if (const GLint rc = check(format, type, data, width >= 1)) return rc;
  if (!legalLevels(level, base, max, exactLog2(width) + level)) return GLU_INVALID_VALUE;
  return build1DMipmapLevels(
      {target, internalFormat, width, 1, width, 1, format, type, level, base, max, data});
}

GLAPI GLint GLAPIENTRY gluBuild2DMipmaps(GLenum target, GLint internalFormat, GLsizei width,
                                         GLsizei height, GLenum format, GLenum type,
                                         const void* data) {
  if (const GLint rc = check(format, type, data, width >= 1 && height >= 1)) return rc;
  GLint w = 0, h = 0;
  closestFit(target, width, height, internalFormat, format, type, w, h);
  const GLint levels = std::max(exactLog2(w), exactLog2(h));
  return build2DMipmapLevels(
      {target, internalFormat, width, height, w, h, format, type, 0, 0, levels, data});
}

GLAPI GLint GLAPIENTRY gluBuild2DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width,
                                              GLsizei height, GLenum format, GLenum type,
                                              GLint level, GLint base, GLint max,
                                              const void* data) {
  if (const GLint rc = check(format, type, data, width >= 1 && height >= 1)) return rc;
  const GLint levels = std::max(exactLog2(width), exactLog2(height)) + level;
  if (!legalLevels(level, base, max, levels)) return GLU_INVALID_VALUE;
  return build2DMipmapLevels(
      {target, internalFormat, width, height, width, height, format, type, level, base, max, data});
}

GLAPI GLint GLAPIENTRY gluBuild3DMipmaps(GLenum target, GLint internalFormat, GLsizei width,
                                         GLsizei height, GLsizei depth, GLenum format, GLenum type,
                                         const void* data) {
  if (const GLint rc = check3D(format, type, data, width, height, depth)) return rc;
  GLint w = 0, h = 0, d = 0;
  closestFit3D(target, width, height, depth, internalFormat, format, type, w, h, d);
  const GLint levels = std::max({exactLog2(w), exactLog2(h), exactLog2(d)});
  return build3DMipmapLevels(
      {target, internalFormat, width, height, w, h, format, type, 0, 0, levels, data, depth, d});
}

GLAPI GLint GLAPIENTRY gluBuild3DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width,
                                              GLsizei height, GLsizei depth, GLenum format,
                                              GLenum type, GLint level, GLint base, GLint max,
                                              const void* data) {
  if (const GLint rc = check3D(format, type, data, width, height, depth)) return rc;
  const GLint levels = std::max({exactLog2(width), exactLog2(height), exactLog2(depth)}) + level;
  if (!legalLevels(level, base, max, levels)) return GLU_INVALID_VALUE;
  return build3DMipmapLevels({target, internalFormat, width, height, width, height, format, type,
                              level, base, max, data, depth, depth});
}

}  // extern "C"
