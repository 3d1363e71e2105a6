// Fog, alpha test, stencil, blending, logic op and point parameter state with
// the errors of GL 1.5 §3.3.1, §3.10, §4.1.
#include "state/fragment/operations.hpp"

#include <algorithm>
#include <cmath>

#include "state/core/gl_checks.hpp"
#include "state/core/int_conversion.hpp"

namespace softgl::state {
namespace {

bool isCompareFunc(GLenum f) {
  return f >= GL_NEVER && f <= GL_ALWAYS;
}

bool isStencilOp(GLenum op) {
  switch (op) {
    case GL_KEEP:
    case GL_ZERO:
    case GL_REPLACE:
    case GL_INCR:
    case GL_DECR:
    case GL_INVERT:
    case GL_INCR_WRAP:
    case GL_DECR_WRAP:
      return true;
    default:
      return false;
  }
}

// GL 1.4 table 4.1/4.2: every factor is a source factor; SRC_ALPHA_SATURATE
// is not a destination factor.
bool isBlendFactor(GLenum f, bool dst) {
  switch (f) {
    case GL_ZERO:
    case GL_ONE:
    case GL_SRC_COLOR:
    case GL_ONE_MINUS_SRC_COLOR:
    case GL_DST_COLOR:
    case GL_ONE_MINUS_DST_COLOR:
    case GL_SRC_ALPHA:
    case GL_ONE_MINUS_SRC_ALPHA:
    case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA:
    case GL_CONSTANT_COLOR:
    case GL_ONE_MINUS_CONSTANT_COLOR:
    case GL_CONSTANT_ALPHA:
    case GL_ONE_MINUS_CONSTANT_ALPHA:
      return true;
    case GL_SRC_ALPHA_SATURATE:
      return !dst;
    default:
      return false;
  }
}

float clamp01(float v) {
  return std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
}

}  // namespace

void alphaFunc(Context& ctx, GLenum func, float ref) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (!isCompareFunc(func)) return ctx.setError(GL_INVALID_ENUM);
  ctx.fragmentOps.alpha.func = func;
  ctx.fragmentOps.alpha.ref = clamp01(ref);
  ctx.dirty |= kDirtyFragment;
}

void stencilFunc(Context& ctx, GLenum func, GLint ref, GLuint mask) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (!isCompareFunc(func)) return ctx.setError(GL_INVALID_ENUM);
  ctx.stencil.func = func;
  ctx.stencil.ref = ref;  // clamped to the buffer's range where it is used
  ctx.stencil.valueMask = mask;
  ctx.dirty |= kDirtyFragment;
}

void stencilOp(Context& ctx, GLenum fail, GLenum zfail, GLenum zpass) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (!isStencilOp(fail) || !isStencilOp(zfail) || !isStencilOp(zpass))
    return ctx.setError(GL_INVALID_ENUM);
  ctx.stencil.fail = fail;
  ctx.stencil.zfail = zfail;
  ctx.stencil.zpass = zpass;
  ctx.dirty |= kDirtyFragment;
}

void blendFuncSeparate(Context& ctx, GLenum srcRGB, GLenum dstRGB, GLenum srcAlpha,
                       GLenum dstAlpha) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (!isBlendFactor(srcRGB, false) || !isBlendFactor(dstRGB, true) ||
      !isBlendFactor(srcAlpha, false) || !isBlendFactor(dstAlpha, true))
    return ctx.setError(GL_INVALID_ENUM);
  BlendState& b = ctx.fragmentOps.blend;
  b.srcRGB = srcRGB;
  b.dstRGB = dstRGB;
  b.srcAlpha = srcAlpha;
  b.dstAlpha = dstAlpha;
  ctx.dirty |= kDirtyFragment;
}

void blendFunc(Context& ctx, GLenum src, GLenum dst) {
  blendFuncSeparate(ctx, src, dst, src, dst);
}

void blendColor(Context& ctx, float r, float g, float b, float a) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.fragmentOps.blend.color = {clamp01(r), clamp01(g), clamp01(b), clamp01(a)};
  ctx.dirty |= kDirtyFragment;
}

void blendEquation(Context& ctx, GLenum mode) {
  if (rejectInsideBeginEnd(ctx)) return;
  switch (mode) {
    case GL_FUNC_ADD:
    case GL_FUNC_SUBTRACT:
    case GL_FUNC_REVERSE_SUBTRACT:
    case GL_MIN:
    case GL_MAX:
      break;
    default:
      return ctx.setError(GL_INVALID_ENUM);
  }
  ctx.fragmentOps.blend.equation = mode;
  ctx.dirty |= kDirtyFragment;
}

void logicOp(Context& ctx, GLenum op) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (op < GL_CLEAR || op > GL_SET) return ctx.setError(GL_INVALID_ENUM);
  ctx.fragmentOps.logicOp.op = op;
  ctx.dirty |= kDirtyFragment;
}

void fog(Context& ctx, GLenum pname, FogParams p) {
  if (rejectInsideBeginEnd(ctx)) return;
  FogState& f = ctx.fragmentOps.fog;
  const double v = p.v[0];
  switch (pname) {
    case GL_FOG_MODE: {
      const auto mode = static_cast<GLenum>(v);
      if (static_cast<double>(mode) != v ||
          (mode != GL_LINEAR && mode != GL_EXP && mode != GL_EXP2))
        return ctx.setError(GL_INVALID_ENUM);
      f.mode = mode;
      break;
    }
    case GL_FOG_COORDINATE_SOURCE: {
      const auto src = static_cast<GLenum>(v);
      if (static_cast<double>(src) != v || (src != GL_FOG_COORDINATE && src != GL_FRAGMENT_DEPTH))
        return ctx.setError(GL_INVALID_ENUM);
      f.coordSource = src;
      break;
    }
    case GL_FOG_DENSITY:
      if (!(v >= 0.0)) return ctx.setError(GL_INVALID_VALUE);
      f.density = static_cast<float>(v);
      break;
    case GL_FOG_START:
      f.start = static_cast<float>(v);
      break;
    case GL_FOG_END:
      f.end = static_cast<float>(v);
      break;
    case GL_FOG_INDEX:
      f.index = static_cast<float>(v);
      break;
    case GL_FOG_COLOR: {
      if (p.count < 4) return ctx.setError(GL_INVALID_ENUM);  // only the vector forms
      for (int i = 0; i < 4; ++i) {
        const double c = p.v[static_cast<std::size_t>(i)];
        const float fc = p.fromInt ? normalizeInt(static_cast<GLint>(c)) : static_cast<float>(c);
        f.color[i] = clamp01(fc);
      }
      break;
    }
    default:
      return ctx.setError(GL_INVALID_ENUM);
  }
  ctx.dirty |= kDirtyFragment | kDirtyPrimitive;
}

void pointParameter(Context& ctx, GLenum pname, std::array<float, 3> v, int count) {
  if (rejectInsideBeginEnd(ctx)) return;
  PointParameterState& pp = ctx.fragmentOps.pointParams;
  switch (pname) {
    case GL_POINT_SIZE_MIN:
    case GL_POINT_SIZE_MAX:
    case GL_POINT_FADE_THRESHOLD_SIZE:
      if (!(v[0] >= 0.0f)) return ctx.setError(GL_INVALID_VALUE);
      (pname == GL_POINT_SIZE_MIN   ? pp.sizeMin
       : pname == GL_POINT_SIZE_MAX ? pp.sizeMax
                                    : pp.fadeThreshold) = v[0];
      break;
    case GL_POINT_DISTANCE_ATTENUATION:
      if (count < 3) return ctx.setError(GL_INVALID_ENUM);  // only the vector forms
      pp.distanceAttenuation = {v[0], v[1], v[2]};
      break;
    default:
      return ctx.setError(GL_INVALID_ENUM);
  }
  ctx.dirty |= kDirtyPrimitive;
}

}  // namespace softgl::state
