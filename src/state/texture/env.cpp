// glTexEnv and glGetTexEnv on the active unit (GL 1.5 §3.13).
#include "state/texture/env.hpp"

#include <algorithm>
#include <cmath>

#include "state/core/gl_checks.hpp"
#include "state/core/int_conversion.hpp"
#include "state/queries/value.hpp"

namespace softgl::state {

static_assert(kTexEnvUnits == kMaxTextureUnits);

namespace {

TexEnvUnit& activeEnv(Context& ctx) {
  return ctx.texture.env.units[static_cast<size_t>(ctx.transform.activeTexture)];
}

bool validMode(GLenum m) {
  return m == GL_MODULATE || m == GL_DECAL || m == GL_BLEND || m == GL_REPLACE || m == GL_ADD ||
         m == GL_COMBINE;
}

bool validCombine(GLenum f, bool rgb) {
  switch (f) {
    case GL_REPLACE:
    case GL_MODULATE:
    case GL_ADD:
    case GL_ADD_SIGNED:
    case GL_INTERPOLATE:
    case GL_SUBTRACT:
      return true;
    case GL_DOT3_RGB:
    case GL_DOT3_RGBA:
      return rgb;  // table 3.24 has no dot product for alpha
    default:
      return false;
  }
}

// TEXTUREn names an existing unit only (crossbar, GL 1.4).
bool validSource(GLenum s) {
  return s == GL_TEXTURE || s == GL_CONSTANT || s == GL_PRIMARY_COLOR || s == GL_PREVIOUS ||
         (s >= GL_TEXTURE0 && s < GL_TEXTURE0 + static_cast<GLenum>(kMaxTextureUnits));
}

bool validOperand(GLenum o, bool rgb) {
  if (o == GL_SRC_ALPHA || o == GL_ONE_MINUS_SRC_ALPHA) return true;
  return rgb && (o == GL_SRC_COLOR || o == GL_ONE_MINUS_SRC_COLOR);
}

// The enum a scalar parameter names; a non-integral float names none.
GLenum enumOf(float v) {
  if (!(v >= 0.0f && v < 4294967296.0f) || std::floor(v) != v) return GL_NONE;
  return static_cast<GLenum>(v);
}

void setEnv(Context& ctx, GLenum target, GLenum pname, const TexParams4f& p) {
  if (rejectInsideBeginEnd(ctx)) return;
  TexEnvUnit& u = activeEnv(ctx);
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    if (pname != GL_TEXTURE_LOD_BIAS) return ctx.setError(GL_INVALID_ENUM);
    u.lodBias = p[0];
    ctx.dirty |= kDirtyTexture;
    return;
  }
  if (target != GL_TEXTURE_ENV) return ctx.setError(GL_INVALID_ENUM);
  const GLenum e = enumOf(p[0]);
  switch (pname) {
    case GL_TEXTURE_ENV_MODE:
      if (!validMode(e)) return ctx.setError(GL_INVALID_ENUM);
      u.mode = e;
      break;
    case GL_TEXTURE_ENV_COLOR:
      for (int i = 0; i < 4; ++i) u.color[i] = std::clamp(p[static_cast<size_t>(i)], 0.0f, 1.0f);
      break;
    case GL_COMBINE_RGB:
    case GL_COMBINE_ALPHA: {
      const bool rgb = pname == GL_COMBINE_RGB;
      if (!validCombine(e, rgb)) return ctx.setError(GL_INVALID_ENUM);
      (rgb ? u.combineRgb : u.combineAlpha) = e;
      break;
    }
    case GL_SOURCE0_RGB:
    case GL_SOURCE1_RGB:
    case GL_SOURCE2_RGB:
      if (!validSource(e)) return ctx.setError(GL_INVALID_ENUM);
      u.sourceRgb[pname - GL_SOURCE0_RGB] = e;
      break;
    case GL_SOURCE0_ALPHA:
    case GL_SOURCE1_ALPHA:
    case GL_SOURCE2_ALPHA:
      if (!validSource(e)) return ctx.setError(GL_INVALID_ENUM);
      u.sourceAlpha[pname - GL_SOURCE0_ALPHA] = e;
      break;
    case GL_OPERAND0_RGB:
    case GL_OPERAND1_RGB:
    case GL_OPERAND2_RGB:
      if (!validOperand(e, true)) return ctx.setError(GL_INVALID_ENUM);
      u.operandRgb[pname - GL_OPERAND0_RGB] = e;
      break;
    case GL_OPERAND0_ALPHA:
    case GL_OPERAND1_ALPHA:
    case GL_OPERAND2_ALPHA:
      if (!validOperand(e, false)) return ctx.setError(GL_INVALID_ENUM);
      u.operandAlpha[pname - GL_OPERAND0_ALPHA] = e;
      break;
    case GL_RGB_SCALE:
    case GL_ALPHA_SCALE:
      // Only 1, 2 and 4 (§3.13.2).
      if (p[0] != 1.0f && p[0] != 2.0f && p[0] != 4.0f) return ctx.setError(GL_INVALID_VALUE);
      (pname == GL_RGB_SCALE ? u.rgbScale : u.alphaScale) = p[0];
      break;
    default:
      return ctx.setError(GL_INVALID_ENUM);
  }
  ctx.dirty |= kDirtyTexture;
}

QueryResult envValue(Context& ctx, GLenum target, GLenum pname) {
  if (rejectInsideBeginEnd(ctx)) return std::nullopt;
  const TexEnvUnit& u = activeEnv(ctx);
  if (target == GL_TEXTURE_FILTER_CONTROL && pname == GL_TEXTURE_LOD_BIAS) return real(u.lodBias);
  if (target == GL_TEXTURE_ENV) {
    switch (pname) {
      case GL_TEXTURE_ENV_MODE:
        return integer(u.mode);
      case GL_TEXTURE_ENV_COLOR:
        return vec(QueryKind::Normalized, u.color);
      case GL_COMBINE_RGB:
        return integer(u.combineRgb);
      case GL_COMBINE_ALPHA:
        return integer(u.combineAlpha);
      case GL_SOURCE0_RGB:
      case GL_SOURCE1_RGB:
      case GL_SOURCE2_RGB:
        return integer(u.sourceRgb[pname - GL_SOURCE0_RGB]);
      case GL_SOURCE0_ALPHA:
      case GL_SOURCE1_ALPHA:
      case GL_SOURCE2_ALPHA:
        return integer(u.sourceAlpha[pname - GL_SOURCE0_ALPHA]);
      case GL_OPERAND0_RGB:
      case GL_OPERAND1_RGB:
      case GL_OPERAND2_RGB:
        return integer(u.operandRgb[pname - GL_OPERAND0_RGB]);
      case GL_OPERAND0_ALPHA:
      case GL_OPERAND1_ALPHA:
      case GL_OPERAND2_ALPHA:
        return integer(u.operandAlpha[pname - GL_OPERAND0_ALPHA]);
      case GL_RGB_SCALE:
        return real(u.rgbScale);
      case GL_ALPHA_SCALE:
        return real(u.alphaScale);
      default:
        break;
    }
  }
  ctx.setError(GL_INVALID_ENUM);
  return std::nullopt;
}

}  // namespace

int texEnvParamCount(GLenum pname) {
  return pname == GL_TEXTURE_ENV_COLOR ? 4 : 1;
}

void texEnvf(Context& ctx, GLenum target, GLenum pname, float param) {
  // The colour is a vector: the scalar forms do not take it.
  if (pname == GL_TEXTURE_ENV_COLOR && !ctx.insideBeginEnd) return ctx.setError(GL_INVALID_ENUM);
  setEnv(ctx, target, pname, {param, 0, 0, 0});
}

void texEnvi(Context& ctx, GLenum target, GLenum pname, GLint param) {
  texEnvf(ctx, target, pname, static_cast<float>(param));
}

void texEnvfv(Context& ctx, GLenum target, GLenum pname, const TexParams4f& params) {
  setEnv(ctx, target, pname, params);
}

void texEnviv(Context& ctx, GLenum target, GLenum pname, const TexParams4i& params) {
  TexParams4f f{};
  // Integer colours map onto [-1,1] (table 2.6) before the clamp.
  for (size_t i = 0; i < 4; ++i)
    f[i] = pname == GL_TEXTURE_ENV_COLOR ? normalizeInt(params[i]) : static_cast<float>(params[i]);
  setEnv(ctx, target, pname, f);
}

void getTexEnvfv(Context& ctx, GLenum target, GLenum pname, GLfloat* params) {
  const QueryResult r = envValue(ctx, target, pname);
  if (!r || !params) return;
  for (int i = 0; i < r->count; ++i) params[i] = static_cast<GLfloat>(r->v[static_cast<size_t>(i)]);
}

void getTexEnviv(Context& ctx, GLenum target, GLenum pname, GLint* params) {
  const QueryResult r = envValue(ctx, target, pname);
  if (!r || !params) return;
  for (int i = 0; i < r->count; ++i) params[i] = toInteger(r->kind, r->v[static_cast<size_t>(i)]);
}

}  // namespace softgl::state
