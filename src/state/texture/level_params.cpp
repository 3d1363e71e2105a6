// glGetTexLevelParameter (GL 1.5 §6.1.3).
#include <GL/glext.h>

#include "state/core/gl_checks.hpp"
#include "state/texture/commands.hpp"
#include "state/texture/internal_formats.hpp"

namespace softgl::state {

namespace {

bool levelTarget(GLenum target, ImageTarget& it) {
  for (int dims = 1; dims <= 3; ++dims)
    if (imageTargetOf(target, dims, true, it)) return true;
  return false;
}

// The value of a level parameter, or false after setting the error.
bool levelParameter(Context& ctx, GLenum target, GLint level, GLenum pname, GLint& out) {
  if (rejectInsideBeginEnd(ctx)) return false;
  ImageTarget it;
  if (!levelTarget(target, it)) {
    ctx.setError(GL_INVALID_ENUM);
    return false;
  }
  if (level < 0 || level >= maxLevelsOf(it.target)) {
    ctx.setError(GL_INVALID_VALUE);
    return false;
  }
  const TexImage& im =
      imageObject(ctx, it).images[static_cast<size_t>(it.face)][static_cast<size_t>(level)];
  const auto fmt = internalFormatOf(im.internalFormat);
  const bool defined = im.defined() && fmt;
  auto bits = [&](uint8_t b) { return defined ? GLint{b} : 0; };
  switch (pname) {
    case GL_TEXTURE_WIDTH:
      out = im.width;
      return true;
    case GL_TEXTURE_HEIGHT:
      out = im.height;
      return true;
    case GL_TEXTURE_DEPTH:
      out = im.depth;
      return true;
    case GL_TEXTURE_BORDER:
      out = im.border;
      return true;
    case GL_TEXTURE_INTERNAL_FORMAT:
      out = defined ? static_cast<GLint>(im.internalFormat) : 1;
      return true;
    case GL_TEXTURE_RED_SIZE:
      out = bits(fmt ? fmt->red : 0);
      return true;
    case GL_TEXTURE_GREEN_SIZE:
      out = bits(fmt ? fmt->green : 0);
      return true;
    case GL_TEXTURE_BLUE_SIZE:
      out = bits(fmt ? fmt->blue : 0);
      return true;
    case GL_TEXTURE_ALPHA_SIZE:
      out = bits(fmt ? fmt->alpha : 0);
      return true;
    case GL_TEXTURE_LUMINANCE_SIZE:
      out = bits(fmt ? fmt->luminance : 0);
      return true;
    case GL_TEXTURE_INTENSITY_SIZE:
      out = bits(fmt ? fmt->intensity : 0);
      return true;
    case GL_TEXTURE_DEPTH_SIZE:
      out = bits(fmt ? fmt->depth : 0);
      return true;
    case GL_TEXTURE_COMPRESSED:
      out = GL_FALSE;  // no compressed formats are stored compressed
      return true;
    case GL_TEXTURE_COMPRESSED_IMAGE_SIZE:
      ctx.setError(GL_INVALID_OPERATION);  // only for compressed images
      return false;
    default:
      ctx.setError(GL_INVALID_ENUM);
      return false;
  }
}

}  // namespace

void getTexLevelParameteriv(Context& ctx, GLenum target, GLint level, GLenum pname, GLint* params) {
  GLint v = 0;
  if (levelParameter(ctx, target, level, pname, v) && params) *params = v;
}

void getTexLevelParameterfv(Context& ctx, GLenum target, GLint level, GLenum pname,
                            GLfloat* params) {
  GLint v = 0;
  if (levelParameter(ctx, target, level, pname, v) && params) *params = static_cast<GLfloat>(v);
}

}  // namespace softgl::state
