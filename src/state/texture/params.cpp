// glTexParameter / glGetTexParameter (GL 1.5 §3.8.4, §6.1.3, table 6.19).
#include <algorithm>
#include <cmath>

#include <GL/glext.h>

#include "state/core/gl_checks.hpp"
#include "state/core/int_conversion.hpp"
#include "state/queries/value.hpp"
#include "state/texture/commands.hpp"

namespace softgl::state {

namespace {

bool validMinFilter(GLenum f) {
  switch (f) {
    case GL_NEAREST:
    case GL_LINEAR:
    case GL_NEAREST_MIPMAP_NEAREST:
    case GL_LINEAR_MIPMAP_NEAREST:
    case GL_NEAREST_MIPMAP_LINEAR:
    case GL_LINEAR_MIPMAP_LINEAR:
      return true;
    default:
      return false;
  }
}

bool validWrap(GLenum w) {
  return w == GL_REPEAT || w == GL_CLAMP || w == GL_CLAMP_TO_EDGE || w == GL_CLAMP_TO_BORDER ||
         w == GL_MIRRORED_REPEAT;
}

bool validCompareFunc(GLenum f) {
  return f >= GL_NEVER && f <= GL_ALWAYS;
}

// An enum-valued parameter given as a float or integer.
GLenum asEnum(double v) {
  return v >= 0 && v < 4294967296.0 ? static_cast<GLenum>(v) : 0xFFFFFFFFu;
}

// Sets one parameter; `v` has texParameterCount(pname) values.
void setParam(Context& ctx, GLenum target, GLenum pname, const double* v) {
  if (rejectInsideBeginEnd(ctx)) return;
  const int t = targetIndexOf(target);
  if (t < 0) return ctx.setError(GL_INVALID_ENUM);
  TexParams& p = boundTexture(ctx, t).params;
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      if (!validMinFilter(asEnum(v[0]))) return ctx.setError(GL_INVALID_ENUM);
      p.minFilter = asEnum(v[0]);
      break;
    case GL_TEXTURE_MAG_FILTER:
      if (asEnum(v[0]) != GL_NEAREST && asEnum(v[0]) != GL_LINEAR)
        return ctx.setError(GL_INVALID_ENUM);
      p.magFilter = asEnum(v[0]);
      break;
    case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T:
    case GL_TEXTURE_WRAP_R:
      if (!validWrap(asEnum(v[0]))) return ctx.setError(GL_INVALID_ENUM);
      (pname == GL_TEXTURE_WRAP_S   ? p.wrapS
       : pname == GL_TEXTURE_WRAP_T ? p.wrapT
                                    : p.wrapR) = asEnum(v[0]);
      break;
    case GL_TEXTURE_BORDER_COLOR:
      for (size_t i = 0; i < 4; ++i)
        p.borderColor[i] = std::clamp(static_cast<float>(v[i] == v[i] ? v[i] : 0.0), 0.0f, 1.0f);
      break;
    case GL_TEXTURE_PRIORITY:
      p.priority = std::clamp(static_cast<float>(v[0] == v[0] ? v[0] : 0.0), 0.0f, 1.0f);
      return;  // no effect on rendering
    case GL_TEXTURE_MIN_LOD:
      if (!(v[0] == v[0])) return ctx.setError(GL_INVALID_VALUE);
      p.minLod = static_cast<float>(v[0]);
      break;
    case GL_TEXTURE_MAX_LOD:
      if (!(v[0] == v[0])) return ctx.setError(GL_INVALID_VALUE);
      p.maxLod = static_cast<float>(v[0]);
      break;
    case GL_TEXTURE_BASE_LEVEL:
    case GL_TEXTURE_MAX_LEVEL: {
      const double r = std::nearbyint(v[0]);
      if (!(r >= 0)) return ctx.setError(GL_INVALID_VALUE);
      const int level = r > 1e9 ? 1000000000 : static_cast<int>(r);
      (pname == GL_TEXTURE_BASE_LEVEL ? p.baseLevel : p.maxLevel) = level;
      break;
    }
    case GL_TEXTURE_LOD_BIAS:
      if (!(v[0] == v[0])) return ctx.setError(GL_INVALID_VALUE);
      p.lodBias = static_cast<float>(v[0]);
      break;
    case GL_GENERATE_MIPMAP:
      p.generateMipmap = v[0] != 0.0;
      return;  // applies at the next image specification
    case GL_TEXTURE_COMPARE_MODE:
      if (asEnum(v[0]) != GL_NONE && asEnum(v[0]) != GL_COMPARE_R_TO_TEXTURE)
        return ctx.setError(GL_INVALID_ENUM);
      p.compareMode = asEnum(v[0]);
      break;
    case GL_TEXTURE_COMPARE_FUNC:
      if (!validCompareFunc(asEnum(v[0]))) return ctx.setError(GL_INVALID_ENUM);
      p.compareFunc = asEnum(v[0]);
      break;
    case GL_DEPTH_TEXTURE_MODE:
      if (asEnum(v[0]) != GL_LUMINANCE && asEnum(v[0]) != GL_INTENSITY && asEnum(v[0]) != GL_ALPHA)
        return ctx.setError(GL_INVALID_ENUM);
      p.depthTextureMode = asEnum(v[0]);
      break;
    default:
      return ctx.setError(GL_INVALID_ENUM);
  }
  ctx.dirty |= kDirtyTexture;
}

struct ParamValue {
  int count = 0;
  double v[4] = {};
  bool normalized = false;  // colour: glGetTexParameteriv maps [0,1] onto the integer range
};

bool getParam(Context& ctx, GLenum target, GLenum pname, ParamValue& out) {
  if (rejectInsideBeginEnd(ctx)) return false;
  const int t = targetIndexOf(target);
  if (t < 0) {
    ctx.setError(GL_INVALID_ENUM);
    return false;
  }
  const TexParams& p = boundTexture(ctx, t).params;
  out.count = 1;
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      out.v[0] = p.minFilter;
      break;
    case GL_TEXTURE_MAG_FILTER:
      out.v[0] = p.magFilter;
      break;
    case GL_TEXTURE_WRAP_S:
      out.v[0] = p.wrapS;
      break;
    case GL_TEXTURE_WRAP_T:
      out.v[0] = p.wrapT;
      break;
    case GL_TEXTURE_WRAP_R:
      out.v[0] = p.wrapR;
      break;
    case GL_TEXTURE_BORDER_COLOR:
      out.count = 4;
      out.normalized = true;
      for (int i = 0; i < 4; ++i) out.v[i] = p.borderColor[static_cast<size_t>(i)];
      break;
    case GL_TEXTURE_PRIORITY:
      out.v[0] = p.priority;
      break;
    case GL_TEXTURE_RESIDENT:
      out.v[0] = GL_TRUE;
      break;
    case GL_TEXTURE_MIN_LOD:
      out.v[0] = p.minLod;
      break;
    case GL_TEXTURE_MAX_LOD:
      out.v[0] = p.maxLod;
      break;
    case GL_TEXTURE_BASE_LEVEL:
      out.v[0] = p.baseLevel;
      break;
    case GL_TEXTURE_MAX_LEVEL:
      out.v[0] = p.maxLevel;
      break;
    case GL_TEXTURE_LOD_BIAS:
      out.v[0] = p.lodBias;
      break;
    case GL_GENERATE_MIPMAP:
      out.v[0] = p.generateMipmap ? 1 : 0;
      break;
    case GL_TEXTURE_COMPARE_MODE:
      out.v[0] = p.compareMode;
      break;
    case GL_TEXTURE_COMPARE_FUNC:
      out.v[0] = p.compareFunc;
      break;
    case GL_DEPTH_TEXTURE_MODE:
      out.v[0] = p.depthTextureMode;
      break;
    default:
      ctx.setError(GL_INVALID_ENUM);
      return false;
  }
  return true;
}

}  // namespace

int texParameterCount(GLenum pname) {
  return pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1;
}

void texParameterf(Context& ctx, GLenum target, GLenum pname, GLfloat param) {
  // The border colour needs the vector form.
  if (pname == GL_TEXTURE_BORDER_COLOR) {
    if (rejectInsideBeginEnd(ctx)) return;
    return ctx.setError(GL_INVALID_ENUM);
  }
  const double v[4] = {param, 0, 0, 0};
  setParam(ctx, target, pname, v);
}

void texParameteri(Context& ctx, GLenum target, GLenum pname, GLint param) {
  if (pname == GL_TEXTURE_BORDER_COLOR) {
    if (rejectInsideBeginEnd(ctx)) return;
    return ctx.setError(GL_INVALID_ENUM);
  }
  const double v[4] = {static_cast<double>(param), 0, 0, 0};
  setParam(ctx, target, pname, v);
}

void texParameterfv(Context& ctx, GLenum target, GLenum pname, std::array<GLfloat, 4> params) {
  const double v[4] = {params[0], params[1], params[2], params[3]};
  setParam(ctx, target, pname, v);
}

void texParameteriv(Context& ctx, GLenum target, GLenum pname, std::array<GLint, 4> params) {
  double v[4];
  for (size_t i = 0; i < 4; ++i) {
    // Integer colours map linearly onto [-1, 1] (GL 1.5 table 2.9).
    v[i] = pname == GL_TEXTURE_BORDER_COLOR ? double{normalizeInt(params[i])}
                                            : static_cast<double>(params[i]);
  }
  setParam(ctx, target, pname, v);
}

void getTexParameterfv(Context& ctx, GLenum target, GLenum pname, GLfloat* params) {
  ParamValue p;
  if (!getParam(ctx, target, pname, p) || params == nullptr) return;
  for (int i = 0; i < p.count; ++i) params[i] = static_cast<GLfloat>(p.v[i]);
}

void getTexParameteriv(Context& ctx, GLenum target, GLenum pname, GLint* params) {
  ParamValue p;
  if (!getParam(ctx, target, pname, p) || params == nullptr) return;
  for (int i = 0; i < p.count; ++i) {
    if (p.normalized) {
      params[i] = toInteger(QueryKind::Normalized, p.v[i]);
    } else if (pname == GL_TEXTURE_MIN_LOD || pname == GL_TEXTURE_MAX_LOD ||
               pname == GL_TEXTURE_LOD_BIAS || pname == GL_TEXTURE_PRIORITY) {
      params[i] = toInteger(QueryKind::Float, p.v[i]);
    } else {
      params[i] = static_cast<GLint>(p.v[i]);
    }
  }
}

}  // namespace softgl::state
