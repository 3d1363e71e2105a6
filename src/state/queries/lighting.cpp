// Lighting state (GL 1.5 tables 6.10-6.12): glGet of the light model and
// colour material, glGetLight and glGetMaterial.
#include "state/core/gl_checks.hpp"
#include "state/queries/commands.hpp"
#include "state/queries/value.hpp"

namespace softgl::state {

QueryResult queryLighting(Context& ctx, GLenum pname) {
  const LightingState& l = ctx.lighting;
  switch (pname) {
    case GL_SHADE_MODEL:
      return integer(l.shadeModel);
    case GL_COLOR_MATERIAL_FACE:
      return integer(l.colorMaterialFace);
    case GL_COLOR_MATERIAL_PARAMETER:
      return integer(l.colorMaterialMode);
    case GL_LIGHT_MODEL_AMBIENT:
      return vec(QueryKind::Normalized, l.modelAmbient);
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      return boolean(l.localViewer);
    case GL_LIGHT_MODEL_TWO_SIDE:
      return boolean(l.twoSide);
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      return integer(l.colorControl);
    default:
      return std::nullopt;
  }
}

namespace {

// A light parameter with its conversion for glGetLightiv: colours map
// linearly onto the integer range, everything else rounds.
QueryResult lightValue(Context& ctx, GLenum light, GLenum pname) {
  if (rejectInsideBeginEnd(ctx)) return std::nullopt;
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + static_cast<GLenum>(kMaxLights)) {
    ctx.setError(GL_INVALID_ENUM);
    return std::nullopt;
  }
  const Light& l = ctx.lighting.lights[light - GL_LIGHT0];
  switch (pname) {
    case GL_AMBIENT:
      return vec(QueryKind::Normalized, l.ambient);
    case GL_DIFFUSE:
      return vec(QueryKind::Normalized, l.diffuse);
    case GL_SPECULAR:
      return vec(QueryKind::Normalized, l.specular);
    case GL_POSITION:
      return vec(QueryKind::Float, l.positionEye);  // eye coordinates
    case GL_SPOT_DIRECTION:
      return vec(QueryKind::Float, l.spotDirectionEye);
    case GL_SPOT_EXPONENT:
      return real(l.spotExponent);
    case GL_SPOT_CUTOFF:
      return real(l.spotCutoff);
    case GL_CONSTANT_ATTENUATION:
      return real(l.constantAttenuation);
    case GL_LINEAR_ATTENUATION:
      return real(l.linearAttenuation);
    case GL_QUADRATIC_ATTENUATION:
      return real(l.quadraticAttenuation);
    default:
      ctx.setError(GL_INVALID_ENUM);
      return std::nullopt;
  }
}

QueryResult materialValue(Context& ctx, GLenum face, GLenum pname) {
  if (rejectInsideBeginEnd(ctx)) return std::nullopt;
  if (face != GL_FRONT && face != GL_BACK) {
    ctx.setError(GL_INVALID_ENUM);
    return std::nullopt;
  }
  const size_t f = face == GL_FRONT ? 0 : 1;
  const pipeline::Material& m = ctx.lighting.material[f];
  switch (pname) {
    case GL_AMBIENT:
      return vec(QueryKind::Normalized, m.ambient);
    case GL_DIFFUSE:
      return vec(QueryKind::Normalized, m.diffuse);
    case GL_SPECULAR:
      return vec(QueryKind::Normalized, m.specular);
    case GL_EMISSION:
      return vec(QueryKind::Normalized, m.emission);
    case GL_SHININESS:
      return real(m.shininess);
    case GL_COLOR_INDEXES: {
      const auto& ci = ctx.lighting.colorIndexes[f];
      return makeValue(QueryKind::Float, {double(ci[0]), double(ci[1]), double(ci[2])});
    }
    default:
      ctx.setError(GL_INVALID_ENUM);
      return std::nullopt;
  }
}

void copyFloats(const QueryResult& r, GLfloat* params) {
  if (!r || !params) return;
  for (int i = 0; i < r->count; ++i) params[i] = static_cast<GLfloat>(r->v[static_cast<size_t>(i)]);
}

void copyInts(const QueryResult& r, GLint* params) {
  if (!r || !params) return;
  for (int i = 0; i < r->count; ++i) params[i] = toInteger(r->kind, r->v[static_cast<size_t>(i)]);
}

}  // namespace

void getLightfv(Context& ctx, GLenum light, GLenum pname, GLfloat* params) {
  copyFloats(lightValue(ctx, light, pname), params);
}
void getLightiv(Context& ctx, GLenum light, GLenum pname, GLint* params) {
  copyInts(lightValue(ctx, light, pname), params);
}
void getMaterialfv(Context& ctx, GLenum face, GLenum pname, GLfloat* params) {
  copyFloats(materialValue(ctx, face, pname), params);
}
void getMaterialiv(Context& ctx, GLenum face, GLenum pname, GLint* params) {
  copyInts(materialValue(ctx, face, pname), params);
}

}  // namespace softgl::state
