// glTexGen and glGetTexGen on the active unit (GL 1.5 §2.11.4).
#include <cmath>

#include "state/transform/clip_planes.hpp"
#include "state/core/gl_checks.hpp"
#include "state/queries/value.hpp"
#include "state/texture/env.hpp"

namespace softgl::state {

namespace {

// S, T, R, Q -> 0..3, or -1.
int coordIndex(GLenum coord) {
  return coord >= GL_S && coord <= GL_Q ? static_cast<int>(coord - GL_S) : -1;
}

// Sphere maps give only S and T; normal and reflection maps S, T and R.
bool validGenMode(GLenum mode, int coord) {
  switch (mode) {
    case GL_OBJECT_LINEAR:
    case GL_EYE_LINEAR:
      return true;
    case GL_SPHERE_MAP:
      return coord <= 1;
    case GL_REFLECTION_MAP:
    case GL_NORMAL_MAP:
      return coord <= 2;
    default:
      return false;
  }
}

TexGenCoord* genCoord(Context& ctx, GLenum coord) {
  const int c = coordIndex(coord);
  if (c < 0) return nullptr;
  return &ctx.texture.env.gen[static_cast<size_t>(ctx.transform.activeTexture)]
              .coord[static_cast<size_t>(c)];
}

QueryResult genValue(Context& ctx, GLenum coord, GLenum pname) {
  if (rejectInsideBeginEnd(ctx)) return std::nullopt;
  const TexGenCoord* g = genCoord(ctx, coord);
  if (g) {
    switch (pname) {
      case GL_TEXTURE_GEN_MODE:
        return integer(g->mode);
      case GL_OBJECT_PLANE:
        return makeValue(QueryKind::Float,
                         {g->objectPlane.x, g->objectPlane.y, g->objectPlane.z, g->objectPlane.w});
      case GL_EYE_PLANE:
        return makeValue(QueryKind::Float,
                         {g->eyePlane.x, g->eyePlane.y, g->eyePlane.z, g->eyePlane.w});
      default:
        break;
    }
  }
  ctx.setError(GL_INVALID_ENUM);
  return std::nullopt;
}

}  // namespace

int texGenParamCount(GLenum pname) {
  return pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE ? 4 : 1;
}

void texGend(Context& ctx, GLenum coord, GLenum pname, double param) {
  if (rejectInsideBeginEnd(ctx)) return;
  // The planes are vectors: the scalar forms take only the mode.
  if (pname != GL_TEXTURE_GEN_MODE) return ctx.setError(GL_INVALID_ENUM);
  texGendv(ctx, coord, pname, {param, 0, 0, 0});
}

void texGendv(Context& ctx, GLenum coord, GLenum pname, const TexParams4d& p) {
  if (rejectInsideBeginEnd(ctx)) return;
  TexGenCoord* g = genCoord(ctx, coord);
  if (!g) return ctx.setError(GL_INVALID_ENUM);
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      const double v = p[0];
      const GLenum mode =
          v >= 0.0 && v < 4294967296.0 && std::floor(v) == v ? static_cast<GLenum>(v) : GL_NONE;
      if (!validGenMode(mode, coordIndex(coord))) return ctx.setError(GL_INVALID_ENUM);
      g->mode = mode;
      break;
    }
    case GL_OBJECT_PLANE:
      g->objectPlane = {p[0], p[1], p[2], p[3]};
      break;
    case GL_EYE_PLANE:
      g->eyePlane = planeToEye({p[0], p[1], p[2], p[3]}, ctx.transform.modelview.top());
      break;
    default:
      return ctx.setError(GL_INVALID_ENUM);
  }
  ctx.dirty |= kDirtyTexture;
}

void getTexGendv(Context& ctx, GLenum coord, GLenum pname, GLdouble* params) {
  const QueryResult r = genValue(ctx, coord, pname);
  if (!r || !params) return;
  for (int i = 0; i < r->count; ++i) params[i] = r->v[static_cast<size_t>(i)];
}

void getTexGenfv(Context& ctx, GLenum coord, GLenum pname, GLfloat* params) {
  const QueryResult r = genValue(ctx, coord, pname);
  if (!r || !params) return;
  for (int i = 0; i < r->count; ++i) params[i] = static_cast<GLfloat>(r->v[static_cast<size_t>(i)]);
}

void getTexGeniv(Context& ctx, GLenum coord, GLenum pname, GLint* params) {
  const QueryResult r = genValue(ctx, coord, pname);
  if (!r || !params) return;
  for (int i = 0; i < r->count; ++i) params[i] = toInteger(r->kind, r->v[static_cast<size_t>(i)]);
}

}  // namespace softgl::state
